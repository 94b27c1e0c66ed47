using BvhAnimator.Internal;

namespace BvhAnimator.Tests;

/// <summary><see cref="Utf8Buffer.AppendLarge"/>: spans written past the buffer reach the stream in order with what it held.</summary>
public sealed class Utf8BufferTests
{
    [Theory]
    [InlineData(0, 1 << 16)]
    [InlineData(100, 1 << 16)]
    [InlineData(65_000, (1 << 20) + 7)]
    [InlineData(3, 65_535)]
    public void AppendLarge_AfterBufferedBytes_StreamHoldsEverythingInOrder(int before, int large)
    {
        var random = new Random(before + large);
        byte[] head = new byte[before];
        byte[] block = new byte[large];
        byte[] tail = new byte[10];
        random.NextBytes(head);
        random.NextBytes(block);
        random.NextBytes(tail);
        using var stream = new MemoryStream();
        var buffer = new Utf8Buffer(stream);

        buffer.Append(head);
        buffer.AppendLarge(block);
        buffer.Append(tail);
        buffer.AppendLarge(tail);
        buffer.Flush();

        Assert.Equal([.. head, .. block, .. tail, .. tail], stream.ToArray());
    }

    [Fact]
    public void AppendLarge_MemoryMode_KeepsEveryByte()
    {
        byte[] block = new byte[(1 << 17) + 3];
        new Random(5).NextBytes(block);
        var buffer = new Utf8Buffer(null);

        buffer.Append("ab"u8);
        buffer.AppendLarge(block);

        Assert.Equal([(byte)'a', (byte)'b', .. block], buffer.Written.ToArray());
    }

    /// <summary>A buffer made larger or smaller than the default keeps every byte as it grows, in memory, or as it flushes, to a stream.</summary>
    [Theory]
    [InlineData(0, false)]
    [InlineData(5000, false)]
    [InlineData(1 << 20, false)]
    [InlineData(0, true)]
    [InlineData(5000, true)]
    [InlineData(1 << 20, true)]
    public void Append_GivenCapacity_KeepsEveryByte(int capacity, bool toStream)
    {
        byte[] bytes = new byte[(1 << 18) + 11];
        new Random(7).NextBytes(bytes);
        using var stream = new MemoryStream();
        var buffer = new Utf8Buffer(toStream ? stream : null, capacity);

        for (int at = 0; at < bytes.Length; at += 1000)
        {
            buffer.Append(bytes.AsSpan(at, Math.Min(1000, bytes.Length - at)));
        }

        buffer.AppendLarge(bytes);
        if (toStream)
        {
            buffer.Flush();
        }

        byte[] expected = [.. bytes, .. bytes];
        Assert.Equal(expected, toStream ? stream.ToArray() : buffer.Written.ToArray());
    }
}
