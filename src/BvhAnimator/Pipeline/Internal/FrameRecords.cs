using System.Runtime.InteropServices;

namespace BvhAnimator.Internal;

/// <summary>
/// The records of doubles a binary sink's formatter appended for a block (native doubles made in this process), one frame's
/// record of <c>length</c> doubles at a time, in frame order: <c>foreach (ReadOnlySpan&lt;double&gt; record in new FrameRecords(bytes, length))</c>.
/// </summary>
internal ref struct FrameRecords(ReadOnlySpan<byte> bytes, int length)
{
    private readonly ReadOnlySpan<double> _records = MemoryMarshal.Cast<byte, double>(bytes);
    private int _next;

    /// <summary>The record <see cref="MoveNext"/> moved to.</summary>
    public ReadOnlySpan<double> Current { get; private set; }

    public readonly FrameRecords GetEnumerator() => this;

    public bool MoveNext()
    {
        if (_next + length > _records.Length)
        {
            return false;
        }

        Current = _records.Slice(_next, length);
        _next += length;
        return true;
    }
}
