using BvhAnimator.Internal;

namespace BvhAnimator.Positions;

/// <summary>The world positions sink: evaluates each frame with <see cref="ForwardKinematics"/> and writes it through a <see cref="BvhPositionWriter"/> (text, CSV, wide CSV, JSON).</summary>
/// <remarks>
/// Feed it with <see cref="FramePipeline.Run"/>. Each frame's positions are written with the frame's index and time (<c>Index * FrameTime</c>
/// seconds), so the bytes are those of <see cref="BvhPositionWriter.WriteFrame(int, ReadOnlySpan{Vector3d})"/> for a writer made with the
/// source's frame time. The text and CSV writers format frames apart, so the pipeline may format them on several threads.
/// </remarks>
public sealed class PositionFrameSink : IFrameSink, IParallelFrameSink
{
    private readonly PoseSinkState<BvhPositionWriter, Vector3d> _state;

    /// <summary>Creates the sink.</summary>
    /// <param name="writer">The writer, made for the source's skeleton (after any edits) and frame time; <see cref="BvhPositionWriter.Complete"/> is called by <see cref="Complete"/>.</param>
    /// <param name="translationMode">How position channels combine with OFFSETs.</param>
    /// <exception cref="ArgumentNullException"><paramref name="writer"/> is null.</exception>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="translationMode"/> is not defined.</exception>
    public PositionFrameSink(BvhPositionWriter writer, BvhTranslationMode translationMode = BvhTranslationMode.Replace)
    {
        _state = new(writer, translationMode);
    }

    /// <summary>Creates a sink that makes its writer when it begins, for the source's skeleton, frame time and name.</summary>
    /// <param name="destination">The stream written to; flushed by <see cref="Complete"/>, never closed.</param>
    /// <param name="options">Format, decimals and translation mode.</param>
    /// <param name="nodes">The nodes written, of the skeleton the sink will begin with; every node when null.</param>
    /// <exception cref="ArgumentNullException"><paramref name="destination"/> or <paramref name="options"/> is null.</exception>
    public PositionFrameSink(Stream destination, PositionWriteOptions options, NodeSelection? nodes = null)
    {
        ArgumentNullException.ThrowIfNull(destination);
        ArgumentNullException.ThrowIfNull(options);
        _state = new(
            (skeleton, frameTime, sourceName) => BvhPositionWriter.Create(options.Format, destination, skeleton, frameTime, sourceName, options.Precision, nodes),
            options.TranslationMode);
    }

    /// <summary>The writer the positions go to (made by <see cref="Begin"/> when the sink was created for a stream).</summary>
    /// <exception cref="InvalidOperationException">The sink was created for a stream and has not begun.</exception>
    public BvhPositionWriter Writer => _state.Writer;

    /// <summary>How position channels combine with OFFSETs.</summary>
    public BvhTranslationMode TranslationMode => _state.TranslationMode;

    bool IParallelFrameSink.CanFormatFramesApart => Writer.CanFormatFramesApart;

    long IParallelFrameSink.FormattedFrameBytes
    {
        get
        {
            BvhSkeleton skeleton = Writer.Skeleton;
            long nameBytes = skeleton.Joints.Max(j => (long)j.Name.Length) * 3; // UTF-8, worst case per char
            return skeleton.Joints.Count * (nameBytes + (3L * (Writer.Precision + 24)) + 48);
        }
    }

    /// <inheritdoc/>
    /// <exception cref="ArgumentNullException"><paramref name="skeleton"/> or <paramref name="sourceName"/> is null.</exception>
    public void Begin(BvhSkeleton skeleton, double frameTime, string sourceName, int? frameCount)
        => _state.Begin(skeleton, frameTime, sourceName);

    /// <inheritdoc/>
    /// <exception cref="InvalidOperationException"><see cref="Begin"/> was not called.</exception>
    /// <exception cref="BvhOverflowException">A position or the time is not finite.</exception>
    public void WriteFrame(int index, double time, ReadOnlySpan<double> values)
    {
        _state.Kinematics.ComputePositions(values, _state.Pose);
        Writer.WriteFrame(index, time, _state.Pose);
    }

    /// <inheritdoc/>
    public void Complete() => Writer.Complete();

    /// <summary>Does nothing: the writer's stream belongs to the caller.</summary>
    public void Dispose()
    {
    }

    IFrameFormatter IParallelFrameSink.CreateFormatter() =>
        new Formatter(Writer, _state.WorkerKinematics(Writer.Skeleton));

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
