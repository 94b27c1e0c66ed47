using BvhAnimator.Internal;

namespace BvhAnimator.Rotations;

/// <summary>The world matrices sink: evaluates each frame's world matrices with <see cref="ForwardKinematics"/> and writes them through a <see cref="WorldMatrixWriter"/>.</summary>
/// <remarks>Feed it with <see cref="FramePipeline.Run"/>; each frame is written with its index and time (<c>Index * FrameTime</c> seconds).</remarks>
public sealed class WorldMatrixFrameSink : IFrameSink, IParallelFrameSink
{
    private readonly Func<BvhSkeleton, double, string, WorldMatrixWriter>? _open;
    private WorldMatrixWriter? _writer;
    private ForwardKinematics? _kinematics;
    private Matrix4d[] _world = [];

    /// <summary>Creates the sink.</summary>
    /// <param name="writer">The writer, made for the source's skeleton; <see cref="WorldMatrixWriter.Complete"/> is called by <see cref="Complete"/>.</param>
    /// <param name="translationMode">How position channels combine with OFFSETs.</param>
    /// <exception cref="ArgumentNullException"><paramref name="writer"/> is null.</exception>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="translationMode"/> is not defined.</exception>
    public WorldMatrixFrameSink(WorldMatrixWriter writer, BvhTranslationMode translationMode = BvhTranslationMode.Replace)
    {
        ArgumentNullException.ThrowIfNull(writer);
        _writer = writer;
        TranslationMode = Guard.Defined(translationMode);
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
        TranslationMode = options.TranslationMode;
        _open = (skeleton, frameTime, sourceName) => new WorldMatrixWriter(destination, skeleton, frameTime, sourceName, options.Format, options.Precision, nodes);
    }

    /// <summary>The writer the matrices go to (made by <see cref="Begin"/> when the sink was created for a stream).</summary>
    /// <exception cref="InvalidOperationException">The sink was created for a stream and has not begun.</exception>
    public WorldMatrixWriter Writer => _writer ?? throw new InvalidOperationException("Begin was not called.");

    /// <summary>How position channels combine with OFFSETs.</summary>
    public BvhTranslationMode TranslationMode { get; }

    bool IParallelFrameSink.CanFormatFramesApart => Writer.CanFormatFramesApart;

    long IParallelFrameSink.FormattedFrameBytes => Writer.FormattedFrameBytes;

    /// <inheritdoc/>
    /// <exception cref="ArgumentNullException"><paramref name="skeleton"/> or <paramref name="sourceName"/> is null.</exception>
    public void Begin(BvhSkeleton skeleton, double frameTime, string sourceName, int? frameCount)
    {
        ArgumentNullException.ThrowIfNull(skeleton);
        ArgumentNullException.ThrowIfNull(sourceName);
        _writer ??= _open!(skeleton, frameTime, sourceName);
        _kinematics = new ForwardKinematics(skeleton, TranslationMode);
        _world = new Matrix4d[_kinematics.NodeCount];
    }

    /// <inheritdoc/>
    /// <exception cref="InvalidOperationException"><see cref="Begin"/> was not called.</exception>
    /// <exception cref="BvhOverflowException">A matrix element or the time is not finite.</exception>
    public void WriteFrame(int index, double time, ReadOnlySpan<double> values)
    {
        ForwardKinematics kinematics = _kinematics ?? throw new InvalidOperationException("Begin was not called.");
        kinematics.ComputeWorldMatrices(values, _world);
        Writer.WriteFrame(index, time, _world);
    }

    /// <inheritdoc/>
    public void Complete() => Writer.Complete();

    /// <summary>Does nothing: the writer's stream belongs to the caller.</summary>
    public void Dispose()
    {
    }

    IFrameFormatter IParallelFrameSink.CreateFormatter() =>
        new Formatter(Writer, new ForwardKinematics(_kinematics?.Skeleton ?? Writer.Skeleton, TranslationMode));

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
