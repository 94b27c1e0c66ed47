using BvhAnimator.Internal;

namespace BvhAnimator;

/// <summary>
/// Frames a <see cref="PoseSampler"/> samples from a take at chosen playback times: at a frame rate (<see cref="AtRate"/>) or at
/// a list of times (<see cref="AtTimes"/>). The source of <c>positions --fps</c> (its NumPy outputs
/// included) and <c>sample</c>: resampling is a source, written by any <see cref="IFrameOutput"/> through <see cref="FrameWriter"/>.
/// </summary>
/// <remarks>
/// <para>
/// The sampler interpolates each joint's local transform (its translation linearly, its rotation by SLERP); a sink that writes
/// poses asks this source for them (<see cref="ComputePositions"/>, <see cref="ComputeLocalRotations"/>) rather than evaluating
/// <see cref="Values"/>, so that its output is exactly the sampler's: <see cref="Positions.PositionFrameSink"/> and
/// <see cref="Numpy.NumpyFrameSink"/> fed by this source. <see cref="Values"/> holds channel values for any other sink: a frame's
/// own values at a frame, else those <see cref="BvhResampler"/> interpolates between the same two frames; their forward
/// kinematics give the sampler's pose up to rounding.
/// </para>
/// <para>
/// <see cref="MoveNext"/> checks the time against the take (<see cref="PoseSampler.FrameAt"/>), so a time outside it with
/// <see cref="PlaybackEnd.Error"/> fails there, with the frames before it already given. A <see cref="BvhOverflowException"/>
/// raised while a pose is computed gets its file and frame from <see cref="FramePipeline.Run"/>.
/// </para>
/// </remarks>
public sealed class SampledFrameSource : FrameSource
{
    private readonly PoseSampler _sampler;
    private readonly double _fps;
    private readonly double[]? _times;
    private readonly int _first;
    private readonly int _end;
    private readonly double[] _values;
    private bool _current;
    private bool _valuesReady;
    private double _time;

    private SampledFrameSource(PoseSampler sampler, double frameTime, double fps, double[]? times, int first, int end)
        : base(sampler.Data.Skeleton, frameTime, sampler.Data.SourceName, Math.Max(0, end - first))
    {
        _sampler = sampler;
        _fps = fps;
        _times = times;
        _first = first;
        _end = end;
        _values = new double[sampler.Data.Skeleton.ChannelCount];
    }

    /// <summary>The sampler the poses come from.</summary>
    public PoseSampler Sampler => _sampler;

    /// <summary>The playback time in seconds the current frame is sampled at: <c>Index / fps</c> for <see cref="AtRate"/>, the listed time for <see cref="AtTimes"/>.</summary>
    public double SampleTime { get; private set; }

    /// <summary>The current frame's time in seconds, the time the writers write: <c>Index * FrameTime</c> for <see cref="AtRate"/>, the listed time for <see cref="AtTimes"/>.</summary>
    public override double Time => _times is null ? base.Time : _time;

    /// <summary>The current frame's channel values (see the remarks), computed when first asked for.</summary>
    public override ReadOnlySpan<double> Values
    {
        get
        {
            if (!_current)
            {
                return default;
            }

            if (!_valuesReady)
            {
                _sampler.SampleChannels(SampleTime, _values);
                _valuesReady = true;
            }

            return _values;
        }
    }

    /// <summary>Samples <paramref name="sampler"/> at <paramref name="fps"/>: frame <c>k</c> is the pose at <c>k / fps</c> seconds of playback, for <c>k</c> in <c>[start, end)</c> (0-based).</summary>
    /// <param name="sampler">The sampler; its take, interpolation, end rule and speed apply.</param>
    /// <param name="fps">Frames per second, positive and finite, with <c>1 / fps</c> finite.</param>
    /// <param name="start">The first frame given.</param>
    /// <param name="end">One past the last frame given; clamped to the frames up to the last frame's playback time.</param>
    /// <returns>
    /// The source, with <c>FrameTime = 1 / fps</c>. The frames in all are <c>floor(lastFrameTime * fps + 1e-9) + 1</c> (as
    /// <see cref="BvhEdit.ResampledFrameCount(BvhData, double)"/> counts them at speed 1), where <c>lastFrameTime</c> is
    /// <c>(FrameCount - 1) * (FrameTime / Speed)</c> of the take.
    /// </returns>
    /// <exception cref="ArgumentNullException"><paramref name="sampler"/> is null.</exception>
    /// <exception cref="ArgumentOutOfRangeException">The rate is not positive and finite, <paramref name="start"/> is negative, or the frames in all are more than <see cref="int.MaxValue"/>.</exception>
    /// <exception cref="BvhOverflowException">The last frame's playback time is not finite.</exception>
    public static SampledFrameSource AtRate(PoseSampler sampler, double fps, int start = 0, int end = int.MaxValue)
    {
        ArgumentNullException.ThrowIfNull(sampler);
        if (!(fps > 0.0) || !double.IsFinite(fps))
        {
            throw new ArgumentOutOfRangeException(nameof(fps), fps, "The frame rate must be positive and finite.");
        }

        ArgumentOutOfRangeException.ThrowIfNegative(start);
        BvhData data = sampler.Data;
        long count = FrameTiming.ResampledFrameCount(data.FrameCount, data.FrameTime / sampler.Speed, fps);
        if (count < 0)
        {
            throw new BvhOverflowException(data.SourceName, data.FrameCount - 1, null, "time");
        }

        if (count > int.MaxValue)
        {
            throw new ArgumentOutOfRangeException(nameof(fps), fps, $"Resampling would make more than {int.MaxValue} frames.");
        }

        return new SampledFrameSource(sampler, 1.0 / fps, fps, times: null, start, Math.Max(start, (int)Math.Min(end, count)));
    }

    /// <summary>Samples <paramref name="sampler"/> at each of <paramref name="times"/> in turn: frame <c>i</c> (0-based) is the pose at <c>times[i]</c> seconds of playback, and its <see cref="Time"/>.</summary>
    /// <param name="sampler">The sampler; its take, interpolation, end rule and speed apply.</param>
    /// <param name="times">Playback times in seconds, in any order; copied.</param>
    /// <returns>The source, with the take's <see cref="BvhData.FrameTime"/>.</returns>
    /// <exception cref="ArgumentNullException"><paramref name="sampler"/> or <paramref name="times"/> is null.</exception>
    public static SampledFrameSource AtTimes(PoseSampler sampler, IReadOnlyList<double> times)
    {
        ArgumentNullException.ThrowIfNull(sampler);
        ArgumentNullException.ThrowIfNull(times);
        double[] copy = [.. times];
        return new SampledFrameSource(sampler, sampler.Data.FrameTime, fps: 0.0, copy, first: 0, copy.Length);
    }

    /// <inheritdoc/>
    /// <exception cref="ArgumentOutOfRangeException">The next time is not finite, or outside the take with <see cref="PlaybackEnd.Error"/>.</exception>
    /// <exception cref="InvalidOperationException">The sampler's speed is not positive and finite.</exception>
    public override bool MoveNext()
    {
        _current = false;
        _valuesReady = false;
        int next = Index < 0 ? _first : Index + 1;
        if (next >= _end)
        {
            Index = Math.Max(Index, _end);
            return false;
        }

        Index = next;
        SampleTime = _times is null ? FrameTiming.SampleTime(next, _fps) : _times[next];
        _time = SampleTime;
        _sampler.FrameAt(SampleTime); // checks the time against the take
        _current = true;
        return true;
    }

    /// <summary>Computes every node's world position of the current frame, as <see cref="PoseSampler.SamplePositions(double, Span{Vector3d})"/> at <see cref="SampleTime"/>.</summary>
    /// <param name="positions">Receives <see cref="PoseSampler.NodeCount"/> positions, by <see cref="BvhJoint.Index"/>.</param>
    /// <exception cref="InvalidOperationException">There is no current frame.</exception>
    /// <exception cref="BvhOverflowException">A position is not finite.</exception>
    public void ComputePositions(Span<Vector3d> positions) => _sampler.SamplePositions(Current(), positions);

    /// <summary>Computes every node's local rotation of the current frame, as <see cref="PoseSampler.SampleLocalRotations(double, Span{Quaterniond})"/> at <see cref="SampleTime"/>.</summary>
    /// <param name="rotations">Receives <see cref="PoseSampler.NodeCount"/> unit quaternions, by <see cref="BvhJoint.Index"/>.</param>
    /// <exception cref="InvalidOperationException">There is no current frame.</exception>
    public void ComputeLocalRotations(Span<Quaterniond> rotations) => _sampler.SampleLocalRotations(Current(), rotations);

    /// <summary>Computes every node's local translation of the current frame, as <see cref="PoseSampler.SampleLocalTranslations(double, Span{Vector3d})"/> at <see cref="SampleTime"/>.</summary>
    /// <param name="translations">Receives <see cref="PoseSampler.NodeCount"/> vectors, by <see cref="BvhJoint.Index"/>.</param>
    /// <exception cref="InvalidOperationException">There is no current frame.</exception>
    public void ComputeLocalTranslations(Span<Vector3d> translations) => _sampler.SampleLocalTranslations(Current(), translations);

    private double Current() => _current ? SampleTime : throw new InvalidOperationException("There is no current frame: call MoveNext first.");
}
