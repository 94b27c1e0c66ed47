namespace BvhAnimator.Internal;

/// <summary>The rows of a channel table as frames numbered from 0, read one at a time; the count is not known in advance.</summary>
internal sealed class ChannelTableFrameSource(ChannelTableRows rows, BvhSkeleton skeleton, double frameTime, string sourceName, IDisposable? owned)
    : FrameSource(skeleton, frameTime, sourceName, frameCount: null)
{
    private readonly double[] _values = new double[skeleton.ChannelCount];
    private bool _current;

    public override ReadOnlySpan<double> Values => _current ? _values : default;

    public override bool MoveNext()
    {
        _current = false;
        if (!rows.Next(out int frame))
        {
            Index = Math.Max(Index, rows.Count);
            return false;
        }

        Index = rows.Count;
        rows.ReadValues(frame, _values);
        _current = true;
        return true;
    }

    protected override void Dispose(bool disposing)
    {
        if (disposing)
        {
            owned?.Dispose();
        }
    }
}
