namespace BvhAnimator.Internal;

/// <summary>A stream that keeps nothing and counts the bytes written to it: the length of what a writer would write.</summary>
internal sealed class CountingStream : WriteOnlyStream
{
    /// <summary>The bytes written so far.</summary>
    public long Count { get; private set; }

    public override void Write(byte[] buffer, int offset, int count) => Count += count;

    public override void Write(ReadOnlySpan<byte> buffer) => Count += buffer.Length;

    public override void WriteByte(byte value) => Count++;

    public override void Flush()
    {
    }
}
