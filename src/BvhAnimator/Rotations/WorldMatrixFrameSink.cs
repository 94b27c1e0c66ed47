using BvhAnimator.Internal;

namespace BvhAnimator.Rotations;

/// <summary>The world matrices sink: evaluates each frame's world matrices <c>M'</c> with <see cref="ForwardKinematics"/> and writes them as CSV or JSON (<see cref="WorldMatrixWriteOptions.Format"/>).</summary>
/// <remarks>
/// <para>
/// Feed it with <see cref="FramePipeline.Run"/>, or let <see cref="FrameWriter"/> do it with a <see cref="WorldMatrixWriteOptions"/>; each
/// frame is written with its index and time (<c>Index * FrameTime</c> seconds).
/// </para>
/// <para>
/// CSV: header <c>frame,time,joint,m11,m12,...,m44</c>, one row per node per frame, the 16 elements
/// row by row (column-vector convention, <c>p' = M' * p</c>: the translation is <c>m14, m24, m34</c>). JSON:
/// <c>{"source", "frameTime", "joints", "parents", "frames": [{"frame", "time", "matrices": [[16 numbers], ...]}]}</c>.
/// <see cref="MotionWriteOptions.Nodes"/> limits the nodes written (JSON parents then index the selection, as <see cref="NodeSelection.ParentIndices"/> says).
/// Numbers use the invariant culture and <see cref="MotionWriteOptions.Precision"/> decimals; frames are 0-based and times in seconds.
/// </para>
/// </remarks>
public sealed class WorldMatrixFrameSink : IFrameSink, IParallelFrameSink
{
    private readonly PoseSinkState<WorldMatrixWriter, Matrix4d> _state;

    /// <summary>Creates a sink that makes its writer when it begins, for the source's skeleton, frame time and name.</summary>
    /// <param name="destination">The stream written to; flushed by <see cref="Complete"/>, never closed (the sink only borrows it).</param>
    /// <param name="options">Format, digits, nodes and translation mode.</param>
    /// <exception cref="ArgumentNullException"><paramref name="destination"/> or <paramref name="options"/> is null.</exception>
    public WorldMatrixFrameSink(Stream destination, WorldMatrixWriteOptions options)
    {
        ArgumentNullException.ThrowIfNull(destination);
        ArgumentNullException.ThrowIfNull(options);
        _state = new(
            (skeleton, frameTime, sourceName) => new WorldMatrixWriter(destination, skeleton, frameTime, sourceName, options.Format, options.Precision, options.Nodes),
            options.TranslationMode);
    }

    /// <summary>The writer the matrices go to, made by <see cref="Begin"/>.</summary>
    internal WorldMatrixWriter Writer => _state.Writer;

    bool IParallelFrameSink.CanFormatFramesApart => Writer.CanFormatFramesApart;

    long IParallelFrameSink.FormattedFrameBytes => Writer.FormattedFrameBytes;

    /// <inheritdoc/>
    /// <exception cref="ArgumentNullException"><paramref name="skeleton"/> or <paramref name="sourceName"/> is null.</exception>
    public void Begin(BvhSkeleton skeleton, double frameTime, string sourceName, int? frameCount)
        => _state.Begin(skeleton, frameTime, sourceName);

    /// <inheritdoc/>
    /// <exception cref="InvalidOperationException"><see cref="Begin"/> was not called.</exception>
    /// <exception cref="BvhOverflowException">A matrix element or the time is not finite.</exception>
    public void WriteFrame(int index, double time, ReadOnlySpan<double> values)
    {
        _state.Kinematics.ComputeWorldMatrices(values, _state.Pose);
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

    /// <summary>One worker's forward kinematics and matrices.</summary>
    private sealed class Formatter(WorldMatrixWriter writer, ForwardKinematics kinematics) : IFrameFormatter
    {
        private readonly Matrix4d[] _world = new Matrix4d[kinematics.NodeCount];

        public void Format(int index, double time, ReadOnlySpan<double> values, Utf8Buffer output)
        {
            kinematics.ComputeWorldMatrices(values, _world);
            writer.FormatFrame(index, time, _world, output);
        }
    }
}
