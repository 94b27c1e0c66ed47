using BvhAnimator.Internal;

namespace BvhAnimator.Rotations;

/// <summary>The rotations sink: evaluates each frame's local rotations with <see cref="ForwardKinematics"/> and writes them through a <see cref="RotationWriter"/>.</summary>
/// <remarks>
/// Feed it with <see cref="FramePipeline.Run"/>. Rotations do not depend on position channels, so there is no translation mode; each frame
/// is written with its index and time (<c>Index * FrameTime</c> seconds), as <see cref="RotationExport"/> writes it.
/// </remarks>
public sealed class RotationFrameSink : IFrameSink, IParallelFrameSink
{
    private readonly PoseSinkState<RotationWriter, Quaterniond> _state;

    /// <summary>Creates the sink.</summary>
    /// <param name="writer">The writer, made for the source's skeleton; <see cref="RotationWriter.Complete"/> is called by <see cref="Complete"/>. It is not disposed with the sink.</param>
    /// <exception cref="ArgumentNullException"><paramref name="writer"/> is null.</exception>
    public RotationFrameSink(RotationWriter writer)
    {
        _state = new(writer, BvhTranslationMode.Replace);
    }

    /// <summary>Creates a sink that makes its writer when it begins, for the source's skeleton, frame time and name, and disposes it with itself.</summary>
    /// <param name="destination">The stream written to; flushed by <see cref="Complete"/>, never closed.</param>
    /// <param name="options">What to write; text, local quaternions <c>wxyz</c>, 6 decimals when null.</param>
    /// <param name="nodes">The joints written, of the skeleton the sink will begin with; every joint when null.</param>
    /// <exception cref="ArgumentNullException"><paramref name="destination"/> is null.</exception>
    public RotationFrameSink(Stream destination, RotationWriteOptions? options, NodeSelection? nodes = null)
    {
        ArgumentNullException.ThrowIfNull(destination);
        _state = new((skeleton, frameTime, sourceName) => new RotationWriter(destination, skeleton, frameTime, sourceName, options, nodes), BvhTranslationMode.Replace);
    }

    /// <summary>The writer the rotations go to (made by <see cref="Begin"/> when the sink was created for a stream).</summary>
    /// <exception cref="InvalidOperationException">The sink was created for a stream and has not begun.</exception>
    public RotationWriter Writer => _state.Writer;

    bool IParallelFrameSink.CanFormatFramesApart => Writer.CanFormatFramesApart;

    long IParallelFrameSink.FormattedFrameBytes => Writer.FormattedFrameBytes;

    /// <inheritdoc/>
    /// <exception cref="ArgumentNullException"><paramref name="skeleton"/> or <paramref name="sourceName"/> is null.</exception>
    public void Begin(BvhSkeleton skeleton, double frameTime, string sourceName, int? frameCount)
        => _state.Begin(skeleton, frameTime, sourceName);

    /// <inheritdoc/>
    /// <exception cref="InvalidOperationException"><see cref="Begin"/> was not called.</exception>
    /// <exception cref="BvhOverflowException">The time is not finite.</exception>
    public void WriteFrame(int index, double time, ReadOnlySpan<double> values)
    {
        _state.Kinematics.ComputeLocalRotations(values, _state.Pose);
        Writer.WriteFrame(index, time, _state.Pose);
    }

    /// <inheritdoc/>
    public void Complete() => Writer.Complete();

    /// <summary>Disposes the writer the sink made for a stream; a writer given to the constructor belongs to the caller.</summary>
    public void Dispose()
    {
        if (_state.OwnsWriter)
        {
            _state.WriterOrNull?.Dispose();
        }
    }

    IFrameFormatter IParallelFrameSink.CreateFormatter() => new Formatter(Writer, _state.WorkerKinematics(Writer.Skeleton));

    void IParallelFrameSink.WriteFormatted(ReadOnlySpan<byte> bytes) => Writer.WriteFormatted(bytes);

    /// <summary>One worker's forward kinematics and rotation buffers.</summary>
    private sealed class Formatter(RotationWriter writer, ForwardKinematics kinematics) : IFrameFormatter
    {
        private readonly Quaterniond[] _local = new Quaterniond[kinematics.NodeCount];
        private readonly (Quaterniond[] World, double[] Values) _buffers = writer.CreateFormatBuffers();

        public void Format(int index, double time, ReadOnlySpan<double> values, Utf8Buffer output)
        {
            kinematics.ComputeLocalRotations(values, _local);
            writer.FormatFrame(index, time, _local, _buffers.World, _buffers.Values, output);
        }
    }
}
