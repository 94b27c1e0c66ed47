using BvhAnimator.Internal;

namespace BvhAnimator.Rotations;

/// <summary>The world matrices sink: evaluates each frame's world matrices with <see cref="ForwardKinematics"/> and writes them through a <see cref="WorldMatrixWriter"/>.</summary>
/// <remarks>Feed it with <see cref="FramePipeline.Run"/>; each frame is written with its index and time (<c>Index * FrameTime</c> seconds).</remarks>
public sealed class WorldMatrixFrameSink : IFrameSink, IParallelFrameSink
{
    private readonly PoseSinkState<WorldMatrixWriter, Matrix4d> _state;

    /// <summary>Creates the sink.</summary>
    /// <param name="writer">The writer, made for the source's skeleton; <see cref="WorldMatrixWriter.Complete"/> is called by <see cref="Complete"/>.</param>
    /// <param name="translationMode">How position channels combine with OFFSETs.</param>
    /// <exception cref="ArgumentNullException"><paramref name="writer"/> is null.</exception>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="translationMode"/> is not defined.</exception>
    public WorldMatrixFrameSink(WorldMatrixWriter writer, BvhTranslationMode translationMode = BvhTranslationMode.Replace)
    {
        _state = new(writer, translationMode);
    }

    /// <summary>Creates a sink that makes its writer when it begins, for the source's skeleton, frame time and name.</summary>
    /// <param name="destination">The stream written to; flushed by <see cref="Complete"/>, never closed.</param>
    /// <param name="options">Format, decimals and translation mode.</param>
    /// <param name="nodes">The nodes written, of the skeleton the sink will begin with; every node when null.</param>
    /// <exception cref="ArgumentNullException"><paramref name="destination"/> or <paramref name="options"/> is null.</exception>
    public WorldMatrixFrameSink(Stream destination, WorldMatrixWriteOptions options, NodeSelection? nodes = null)
    {
        ArgumentNullException.ThrowIfNull(destination);
        ArgumentNullException.ThrowIfNull(options);
        _state = new(
            (skeleton, frameTime, sourceName) => new WorldMatrixWriter(destination, skeleton, frameTime, sourceName, options.Format, options.Precision, nodes),
            options.TranslationMode);
    }

    /// <summary>The writer the matrices go to (made by <see cref="Begin"/> when the sink was created for a stream).</summary>
    /// <exception cref="InvalidOperationException">The sink was created for a stream and has not begun.</exception>
    public WorldMatrixWriter Writer => _state.Writer;

    /// <summary>How position channels combine with OFFSETs.</summary>
    public BvhTranslationMode TranslationMode => _state.TranslationMode;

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

    /// <summary>Does nothing: the writer's stream belongs to the caller.</summary>
    public void Dispose()
    {
    }

    IFrameFormatter IParallelFrameSink.CreateFormatter() =>
        new Formatter(Writer, _state.WorkerKinematics(Writer.Skeleton));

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
