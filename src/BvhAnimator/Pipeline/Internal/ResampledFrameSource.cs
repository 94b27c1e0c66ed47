namespace BvhAnimator.Internal;

/// <summary>A source resampled to another rate through a <see cref="BvhResampler"/>, holding two frames.</summary>
internal sealed class ResampledFrameSource : FrameSource
{
    private readonly FrameSource _inner;
    private readonly BvhResampler _resampler;
    private readonly double[] _values;
    private bool _current;

    public ResampledFrameSource(FrameSource inner, double fps, InterpolationMode interpolation)
        : this(inner, Resampler(inner, fps, interpolation))
    {
    }

    private ResampledFrameSource(FrameSource inner, BvhResampler resampler)
        : base(inner.Skeleton, resampler.FrameTime, inner.SourceName, (int)resampler.FrameCount)
    {
        _inner = inner;
        _resampler = resampler;
        _values = new double[inner.Skeleton.ChannelCount];
    }

    public override ReadOnlySpan<double> Values => _current ? _values : default;

    public override bool MoveNext()
    {
        _current = false;
        while (!_resampler.TryRead(_values))
        {
            // Every input frame is added, so that a reader's last MoveNext checks what follows its frames.
            if (!_inner.MoveNext())
            {
                return false;
            }

            _resampler.Add(_inner.Values);
        }

        Index = (int)_resampler.FramesRead - 1;
        _current = true;
        return true;
    }

    protected override void Dispose(bool disposing)
    {
        if (disposing)
        {
            _inner.Dispose();
        }
    }

    private static BvhResampler Resampler(FrameSource inner, double fps, InterpolationMode interpolation)
    {
        if (inner.FrameCount is not int count)
        {
            throw new InvalidOperationException("Resampling needs the frame count in advance; this source does not know it (a lenient reader): load the take first.");
        }

        var resampler = new BvhResampler(inner.Skeleton, count, inner.FrameTime, fps, interpolation);
        return resampler.FrameCount <= int.MaxValue
            ? resampler
            : throw new ArgumentOutOfRangeException(nameof(fps), fps, $"Resampling would make more than {int.MaxValue} frames.");
    }
}
