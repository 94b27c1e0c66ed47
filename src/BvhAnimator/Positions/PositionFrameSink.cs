using BvhAnimator.Internal;

namespace BvhAnimator.Positions;

/// <summary>The world positions sink: evaluates each frame with <see cref="ForwardKinematics"/> and writes it as text, CSV, wide CSV or JSON (<see cref="PositionWriteOptions.Format"/>).</summary>
/// <remarks>
/// <para>
/// Feed it with <see cref="FramePipeline.Run"/>, or let <see cref="FrameWriter"/> do it with a <see cref="PositionWriteOptions"/>. Rows follow
/// HIERARCHY order (<see cref="BvhJoint.Index"/>), End Sites included (only the <see cref="MotionWriteOptions.Nodes"/> selected, when a
/// selection is given); each frame is written with the source's index and time (<c>Index * FrameTime</c> seconds, or a
/// <see cref="SampledFrameSource"/>'s times). Numbers use the invariant culture and <see cref="MotionWriteOptions.Precision"/> decimals
/// (times at least 6); a value that rounds to zero is written without a minus sign.
/// </para>
/// <para>
/// Fed by a <see cref="SampledFrameSource"/>, the sink writes the sampler's poses exactly (<see cref="SampledFrameSource.ComputePositions"/>),
/// not the forward kinematics of its channel values. The text and CSV layouts format frames apart, so the pipeline may format them on
/// several threads (a source straight from a <see cref="BvhReader"/>); the output is byte-identical to one thread's.
/// </para>
/// </remarks>
public sealed class PositionFrameSink : IFrameSink, IParallelFrameSink, ISampledPoseSink
{
    private readonly PoseSinkState<BvhPositionWriter, Vector3d> _state;
    private SampledFrameSource? _poses;

    /// <summary>Creates a sink that makes its writer when it begins, for the source's skeleton, frame time and name.</summary>
    /// <param name="destination">The stream written to; flushed by <see cref="Complete"/>, never closed (the sink only borrows it).</param>
    /// <param name="options">Format, digits, nodes and translation mode.</param>
    /// <exception cref="ArgumentNullException"><paramref name="destination"/> or <paramref name="options"/> is null.</exception>
    public PositionFrameSink(Stream destination, PositionWriteOptions options)
    {
        ArgumentNullException.ThrowIfNull(destination);
        ArgumentNullException.ThrowIfNull(options);
        _state = new(
            (skeleton, frameTime, sourceName) => BvhPositionWriter.Create(options.Format, destination, skeleton, frameTime, sourceName, options.Precision, options.Nodes),
            options.TranslationMode);
    }

    /// <summary>The writer the positions go to, made by <see cref="Begin"/>.</summary>
    internal BvhPositionWriter Writer => _state.Writer;

    bool IParallelFrameSink.CanFormatFramesApart => _poses is null && Writer.CanFormatFramesApart;

    long IParallelFrameSink.FormattedFrameBytes
    {
        get
        {
            BvhSkeleton skeleton = Writer.Skeleton;
            long nameBytes = skeleton.Joints.Max(j => (long)j.Name.Length) * 3; // UTF-8, worst case per char
            return skeleton.Joints.Count * (nameBytes + (3L * (Writer.Precision + 24)) + 48);
        }
    }

    void ISampledPoseSink.UsePoses(SampledFrameSource poses) => _poses = poses;

    /// <inheritdoc/>
    /// <exception cref="ArgumentNullException"><paramref name="skeleton"/> or <paramref name="sourceName"/> is null.</exception>
    /// <exception cref="ArgumentException">The options' <see cref="MotionWriteOptions.Nodes"/> are of another skeleton.</exception>
    public void Begin(BvhSkeleton skeleton, double frameTime, string sourceName, int? frameCount)
        => _state.Begin(skeleton, frameTime, sourceName);

    /// <inheritdoc/>
    /// <exception cref="InvalidOperationException"><see cref="Begin"/> was not called.</exception>
    /// <exception cref="BvhOverflowException">A position or the time is not finite.</exception>
    public void WriteFrame(int index, double time, ReadOnlySpan<double> values)
    {
        if (_poses is not null)
        {
            if (index != _poses.Index)
            {
                throw new InvalidOperationException($"Frame {index} is not the sampled source's current frame ({_poses.Index}).");
            }

            _poses.ComputePositions(_state.Pose);
        }
        else
        {
            _state.Kinematics.ComputePositions(values, _state.Pose);
        }

        Writer.WriteFrame(index, time, _state.Pose);
    }

    /// <inheritdoc/>
    public void Complete() => Writer.Complete();

    /// <summary>Releases what the sink made; the stream belongs to the caller and stays open.</summary>
    public void Dispose()
    {
    }

    IFrameFormatter IParallelFrameSink.CreateFormatter() =>
        new Formatter(Writer, _state.WorkerKinematics());

    void IParallelFrameSink.WriteFormatted(ReadOnlySpan<byte> bytes) => Writer.WriteFormatted(bytes);

    /// <summary>One worker's forward kinematics and positions.</summary>
    private sealed class Formatter(BvhPositionWriter writer, ForwardKinematics kinematics) : IFrameFormatter
    {
        private readonly Vector3d[] _positions = new Vector3d[kinematics.NodeCount];

        public void Format(int index, double time, ReadOnlySpan<double> values, Utf8Buffer output)
        {
            kinematics.ComputePositions(values, _positions);
            BvhOverflowException.CheckTime(time, index);
            writer.FormatFrame(index, time, _positions, output);
        }
    }
}
