namespace BvhAnimator.Positions;

/// <summary>The world positions sink of a <see cref="SampledFrameSource"/>: writes the sampler's poses (not the forward kinematics of the channel values) through a <see cref="BvhPositionWriter"/>.</summary>
/// <remarks>
/// Feed it with <see cref="FramePipeline.Run"/>, from the source it was made with. Each frame is written with the frame's index and
/// time (<see cref="FrameSource.Time"/>), so the bytes are those of <see cref="BvhPositionWriter.WriteFrame(int, double, ReadOnlySpan{Vector3d})"/>
/// given <see cref="PoseSampler.SamplePositions(double, Span{Vector3d})"/> at each <see cref="SampledFrameSource.SampleTime"/>.
/// </remarks>
public sealed class SampledPositionSink : IFrameSink
{
    private readonly SampledFrameSource _poses;
    private readonly Vector3d[] _positions;

    /// <summary>Creates the sink.</summary>
    /// <param name="writer">The writer, made for the source's skeleton; <see cref="BvhPositionWriter.Complete"/> is called by <see cref="Complete"/>.</param>
    /// <param name="poses">The source that feeds the sink: each frame's positions are its current pose.</param>
    /// <exception cref="ArgumentNullException">An argument is null.</exception>
    /// <exception cref="ArgumentException">The writer is of another skeleton than the source.</exception>
    public SampledPositionSink(BvhPositionWriter writer, SampledFrameSource poses)
    {
        ArgumentNullException.ThrowIfNull(writer);
        ArgumentNullException.ThrowIfNull(poses);
        if (!ReferenceEquals(writer.Skeleton, poses.Skeleton))
        {
            throw new ArgumentException("The writer is of another skeleton than the source.", nameof(writer));
        }

        Writer = writer;
        _poses = poses;
        _positions = new Vector3d[poses.Sampler.NodeCount];
    }

    /// <summary>The writer the positions go to.</summary>
    public BvhPositionWriter Writer { get; }

    /// <inheritdoc/>
    /// <exception cref="ArgumentNullException"><paramref name="skeleton"/> or <paramref name="sourceName"/> is null.</exception>
    /// <exception cref="ArgumentException"><paramref name="skeleton"/> is not the source's.</exception>
    public void Begin(BvhSkeleton skeleton, double frameTime, string sourceName, int? frameCount)
    {
        ArgumentNullException.ThrowIfNull(skeleton);
        ArgumentNullException.ThrowIfNull(sourceName);
        if (!ReferenceEquals(skeleton, _poses.Skeleton))
        {
            throw new ArgumentException("The sink is fed by another source than the one it was made with.", nameof(skeleton));
        }
    }

    /// <inheritdoc/>
    /// <exception cref="InvalidOperationException"><paramref name="index"/> is not the source's current frame.</exception>
    /// <exception cref="BvhOverflowException">A position or the time is not finite.</exception>
    public void WriteFrame(int index, double time, ReadOnlySpan<double> values)
    {
        if (index != _poses.Index)
        {
            throw new InvalidOperationException($"Frame {index} is not the source's current frame ({_poses.Index}).");
        }

        _poses.ComputePositions(_positions);
        Writer.WriteFrame(index, time, _positions);
    }

    /// <inheritdoc/>
    public void Complete() => Writer.Complete();

    /// <summary>Does nothing: the writer's stream belongs to the caller.</summary>
    public void Dispose()
    {
    }
}
