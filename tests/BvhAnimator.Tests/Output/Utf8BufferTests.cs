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
}
