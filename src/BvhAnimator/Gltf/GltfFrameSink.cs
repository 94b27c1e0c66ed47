namespace BvhAnimator.Gltf;

/// <summary>The glTF sink: each frame's keys go into a <see cref="GltfStreamWriter"/>, and the file is written when the last frame is in.</summary>
/// <remarks>
/// <para>
/// Feed it with <see cref="FramePipeline.Run"/>. The writer is made for the source's skeleton and frame time (after its edits);
/// frames are taken in the order they come, the first at key time 0, whatever their <see cref="FrameSource.Index"/>.
/// <see cref="Complete"/> writes the glTF: to the stream given, or through the completion given (for example
/// <c>writer =&gt; writer.CompleteFile(path)</c>, or a separate buffer's <c>writer.Complete(json, buffer, uri)</c>).
/// </para>
/// <para>
/// A local translation that is not finite (an edit made it overflow a double) is a <see cref="BvhOverflowException"/> naming
/// the joint, to which the driver adds the file and frame; one that is finite but beyond float32 is the writer's
/// <see cref="ArgumentException"/>. Nothing is written to the destination before <see cref="Complete"/>, so a failed frame
/// leaves it untouched.
/// </para>
/// </remarks>
public sealed class GltfFrameSink : IFrameSink
{
    private readonly Action<GltfStreamWriter> _complete;
    private readonly GltfWriteOptions? _options;
    private readonly string? _animationName;
    private GltfStreamWriter? _writer;
    private ForwardKinematics? _kinematics;
    private int[] _translated = [];

    /// <summary>Creates a sink that makes its writer when it begins (for the source's skeleton, frame time and name) and writes a binary or embedded-buffer glTF to <paramref name="destination"/>; it disposes that writer with itself.</summary>
    /// <param name="destination">A writable stream, written forward only by <see cref="Complete"/>, then flushed; it is not closed (the sink only borrows it).</param>
    /// <param name="options">The container and content; binary, replace, with a bone mesh when null. Not <see cref="GltfFormat.SeparateBuffer"/>.</param>
    /// <exception cref="ArgumentNullException"><paramref name="destination"/> is null.</exception>
    /// <exception cref="ArgumentException">The stream is not writable, or the format is <see cref="GltfFormat.SeparateBuffer"/> (use <see cref="GltfWriter.WriteFile(BvhData, string, GltfWriteOptions?)"/>, or a writer and a completion that writes both streams).</exception>
    public GltfFrameSink(Stream destination, GltfWriteOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(destination);
        if (!destination.CanWrite)
        {
            throw new ArgumentException("The stream is not writable.", nameof(destination));
        }

        if (options?.Format == GltfFormat.SeparateBuffer)
        {
            throw new ArgumentException("A separate buffer needs a second stream: use GltfWriter.WriteFile, or a GltfStreamWriter and Complete(json, buffer, bufferUri).", nameof(options));
        }

        _options = options ?? new GltfWriteOptions();
        _complete = w => w.Complete(destination);
    }

    /// <summary>Creates the sink that writes a binary or embedded-buffer glTF (as the writer's options say) to <paramref name="destination"/>.</summary>
    /// <param name="writer">The writer, made for the source's skeleton and frame time; it belongs to the caller, who disposes it.</param>
    /// <param name="destination">A writable stream, written forward only by <see cref="Complete"/>, then flushed; it is not closed.</param>
    /// <exception cref="ArgumentNullException"><paramref name="writer"/> or <paramref name="destination"/> is null.</exception>
    /// <exception cref="ArgumentException">The stream is not writable, or the writer's format is <see cref="GltfFormat.SeparateBuffer"/> (give a completion that writes both streams).</exception>
    public GltfFrameSink(GltfStreamWriter writer, Stream destination)
        : this(writer, Completion(writer, destination))
    {
    }

    /// <summary>Creates the sink that writes the glTF through <paramref name="complete"/> once the last frame is in.</summary>
    /// <param name="writer">The writer, made for the source's skeleton and frame time; it belongs to the caller, who disposes it.</param>
    /// <param name="complete">Writes the glTF: calls one <c>Complete</c> overload of the writer it is given (this sink's <paramref name="writer"/>).</param>
    /// <exception cref="ArgumentNullException"><paramref name="writer"/> or <paramref name="complete"/> is null.</exception>
    public GltfFrameSink(GltfStreamWriter writer, Action<GltfStreamWriter> complete)
    {
        ArgumentNullException.ThrowIfNull(writer);
        ArgumentNullException.ThrowIfNull(complete);
        _writer = writer;
        _complete = complete;
    }

    /// <summary>
    /// Creates the sink for one take of several in one glTF: <see cref="Begin"/> begins an animation named
    /// <paramref name="animationName"/> (<see cref="GltfStreamWriter.BeginAnimation"/>, with the source's frame time and
    /// skeleton), the frames go to it, and <see cref="Complete"/> writes nothing: the caller completes the writer after the
    /// last take. <see cref="GltfWriter.Write(IEnumerable{FrameSource}, Stream, GltfWriteOptions?)"/> runs one per take.
    /// </summary>
    /// <param name="writer">The writer, made for the first take's skeleton; it belongs to the caller, who completes and disposes it.</param>
    /// <param name="animationName">The animation's name (made unique with <c>~2</c>, <c>~3</c>...).</param>
    /// <exception cref="ArgumentNullException">An argument is null.</exception>
    /// <exception cref="ArgumentException">The name is empty.</exception>
    public GltfFrameSink(GltfStreamWriter writer, string animationName)
    {
        ArgumentNullException.ThrowIfNull(writer);
        ArgumentException.ThrowIfNullOrEmpty(animationName);
        _writer = writer;
        _animationName = animationName;
        _complete = _ => { };
    }

    /// <summary>The writer the frames go to: the one given, or the one the sink made when it began.</summary>
    /// <exception cref="InvalidOperationException">The sink makes its writer and has not begun.</exception>
    public GltfStreamWriter Writer => _writer ?? throw new InvalidOperationException("Begin was not called.");

    /// <inheritdoc/>
    /// <exception cref="ArgumentNullException"><paramref name="skeleton"/> or <paramref name="sourceName"/> is null.</exception>
    /// <exception cref="ArgumentException">The skeleton has another channel count than the writer's, or the frame time is not the writer's; for one take of several, the skeleton's names, hierarchy or channels are not the writer's.</exception>
    public void Begin(BvhSkeleton skeleton, double frameTime, string sourceName, int? frameCount)
    {
        ArgumentNullException.ThrowIfNull(skeleton);
        ArgumentNullException.ThrowIfNull(sourceName);
        _writer ??= new GltfStreamWriter(skeleton, frameTime, sourceName, _options);
        if (_animationName is not null)
        {
            _writer.BeginAnimation(_animationName, frameTime, ReferenceEquals(skeleton, _writer.Skeleton) ? null : skeleton);
        }

        if (skeleton.ChannelCount != Writer.Skeleton.ChannelCount)
        {
            throw new ArgumentException($"The source's frames hold {skeleton.ChannelCount} channel values and the writer's {Writer.Skeleton.ChannelCount}: make the writer for the source's skeleton.", nameof(skeleton));
        }

        if (BitConverter.DoubleToInt64Bits(frameTime) != BitConverter.DoubleToInt64Bits(Writer.FrameTime))
        {
            throw new ArgumentException(FormattableString.Invariant($"The source's frame time is {frameTime:R} s and the writer's {Writer.FrameTime:R} s: make the writer for the source's frame time."), nameof(frameTime));
        }

        _kinematics = new ForwardKinematics(Writer.Skeleton, Writer.Options.TranslationMode);
        _translated = [.. Writer.Skeleton.Joints.Where(j => j.HasPositionChannels).Select(j => j.Index)];
    }

    /// <inheritdoc/>
    /// <exception cref="InvalidOperationException"><see cref="Begin"/> has not been called.</exception>
    /// <exception cref="BvhOverflowException">A local translation is not finite.</exception>
    /// <exception cref="ArgumentException">The frame does not fit glTF (see <see cref="GltfStreamWriter.WriteFrame"/>).</exception>
    /// <exception cref="IOException">The writer's temporary file cannot be written.</exception>
    public void WriteFrame(int index, double time, ReadOnlySpan<double> values)
    {
        ForwardKinematics kinematics = _kinematics ?? throw new InvalidOperationException("Begin has not been called.");
        foreach (int node in _translated)
        {
            Vector3d t = kinematics.LocalTranslation(values, node);
            if (!double.IsFinite(t.X) || !double.IsFinite(t.Y) || !double.IsFinite(t.Z))
            {
                throw new BvhOverflowException(null, -1, Writer.Skeleton.Joints[node].Name, "local translation");
            }
        }

        Writer.WriteFrame(values);
    }

    /// <inheritdoc/>
    /// <exception cref="ArgumentException">The file does not fit glTF (a GLB beyond 4 GiB); nothing is written then.</exception>
    /// <exception cref="IOException">The destination fails.</exception>
    public void Complete() => _complete(Writer);

    /// <summary>Disposes the writer the sink made (its temporary file goes); a writer given to the constructor, and the destination, belong to the caller.</summary>
    public void Dispose()
    {
        if (_options is not null)
        {
            _writer?.Dispose();
        }
    }

    private static Action<GltfStreamWriter> Completion(GltfStreamWriter writer, Stream destination)
    {
        ArgumentNullException.ThrowIfNull(writer);
        ArgumentNullException.ThrowIfNull(destination);
        if (!destination.CanWrite)
        {
            throw new ArgumentException("The stream is not writable.", nameof(destination));
        }

        if (writer.Options.Format == GltfFormat.SeparateBuffer)
        {
            throw new ArgumentException("A separate buffer needs a second stream: give a completion that calls Complete(json, buffer, bufferUri), or CompleteFile.", nameof(writer));
        }

        return w => w.Complete(destination);
    }
}
