namespace BvhAnimator.Internal;

/// <summary>Frames <c>[start, end)</c> of a take in memory.</summary>
internal sealed class DataFrameSource(BvhData data, int start, int end)
    : FrameSource(data.Skeleton, data.FrameTime, data.SourceName, Math.Max(0, Math.Min(end, data.FrameCount) - start))
{
    private readonly int _end = Math.Min(end, data.FrameCount);

    public override ReadOnlySpan<double> Values => Index < start || Index >= _end ? default : data.GetFrame(Index);

    public override bool MoveNext()
    {
        int next = Index < 0 ? start : Index + 1;
        if (next >= _end)
        {
            Index = Math.Max(Index, _end);
            return false;
        }

        Index = next;
        return true;
    }
}
