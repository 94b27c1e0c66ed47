namespace BvhAnimator.Internal;

/// <summary>A source whose frames go through a per-frame edit, on the edit's skeleton.</summary>
internal sealed class EditedFrameSource(FrameSource inner, FrameEdit edit)
    : FrameSource(edit.Output, inner.FrameTime, inner.SourceName, inner.FrameCount)
{
    private readonly double[] _values = new double[edit.Output.ChannelCount];
    private bool _current;

    public override ReadOnlySpan<double> Values => _current ? _values : default;

    public override bool MoveNext()
    {
        _current = false;
        if (!inner.MoveNext())
        {
            return false;
        }

        Index = inner.Index;
        edit.Apply(inner.Values, _values);
        _current = true;
        return true;
    }

    protected override void Dispose(bool disposing)
    {
        if (disposing)
        {
            inner.Dispose();
        }
    }
}
