using System.Buffers.Binary;
using BvhAnimator.Internal;
using BvhAnimator.IO;

namespace BvhAnimator.Gltf;

/// <summary>
/// Builds a glTF 2.0 file from frames given one at a time, in bounded memory whatever the length of the take, and writes
/// it when <see cref="Complete(Stream)"/> is called. The content is <see cref="GltfWriter"/>'s.
/// </summary>
/// <remarks>
/// <para>
/// glTF lays each animated property's keys out contiguously over all frames, after a JSON part that needs the frame
/// count, so nothing can be written before the last frame. <see cref="WriteFrame"/> computes each frame's keys at once
/// (float32: about 16 bytes per rotated joint and 12 per translated joint) and keeps them in blocks: the first 8 MiB in
/// memory, the rest in a temporary file in the system's temporary folder (<c>TMPDIR</c>), which on Unix has no name from
/// the start and elsewhere is deleted on <see cref="Dispose"/>, on exit and on SIGINT, SIGTERM and SIGHUP. So a failed
/// frame (bad values, a translation beyond float32) throws before anything is written to the destination.
/// </para>
/// <para>
/// Call <see cref="WriteFrame"/> for frames 0, 1, 2... (key time <c>frame * frameTime</c> seconds), then one
/// <c>Complete</c> overload, then <see cref="Dispose"/>. <see cref="GltfFrameSink"/> does this for a <see cref="FrameSource"/>
/// driven by <see cref="FramePipeline.Run"/> (or <see cref="FrameWriter"/> with a <see cref="GltfWriteOptions"/>).
/// </para>
/// </remarks>
public sealed class GltfStreamWriter : IDisposable
{
    private const uint GlbMagic = 0x46546C67;
    private const uint JsonChunk = 0x4E4F534A;
    private const uint BinChunk = 0x004E4942;
    private static readonly GltfWriteOptions s_defaultOptions = new();

    private readonly GltfKeyStore _store = new();
    private readonly List<GltfClip> _clips = [];
    private readonly string _sourceName;
    private readonly long _meshBytes;
    private bool _completed;
    private bool _disposed;

    /// <summary>Creates the writer; nothing is written until a <c>Complete</c> overload is called.</summary>
    /// <param name="skeleton">The hierarchy: one node per joint and End Site.</param>
    /// <param name="frameTime">Seconds per frame, finite and not negative (0 only for a single frame).</param>
    /// <param name="sourceName">The source's name: the scene and, by default, the animation are named after it.</param>
    /// <param name="options">The container and content; binary, replace, with a bone mesh when null.</param>
    /// <exception cref="ArgumentNullException"><paramref name="skeleton"/> or <paramref name="sourceName"/> is null.</exception>
    /// <exception cref="ArgumentException">The frame time is negative or not finite.</exception>
    public GltfStreamWriter(BvhSkeleton skeleton, double frameTime, string sourceName, GltfWriteOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(skeleton);
        ArgumentNullException.ThrowIfNull(sourceName);
        if (!double.IsFinite(frameTime) || frameTime < 0.0)
        {
            throw new ArgumentException("The frame time must be a finite, non-negative number of seconds.", nameof(frameTime));
        }

        Options = options ?? s_defaultOptions;
        Skeleton = skeleton;
        _sourceName = sourceName;
        CheckOffsets(skeleton, sourceName);
        _meshBytes = new GltfPlan(skeleton, [], sourceName, Options).BufferLength;
        _clips.Add(new GltfClip(Options.AnimationName ?? GltfJson.SourceStem(sourceName), frameTime, skeleton, new GltfKeys(skeleton, Options.TranslationMode, frameTime, sourceName, _meshBytes, _store)));
    }

    /// <summary>The hierarchy written.</summary>
    public BvhSkeleton Skeleton { get; }

    /// <summary>The container and content.</summary>
    public GltfWriteOptions Options { get; }

    /// <summary>The current animation's seconds per frame: its frame <c>f</c> (0-based, in the order taken) has key time <c>f * FrameTime</c>.</summary>
    public double FrameTime => Current.FrameTime;

    /// <summary>The frames the current animation has taken so far.</summary>
    public int FrameCount => Current.Keys.FrameCount;

    /// <summary>The current animation's name: <see cref="GltfWriteOptions.AnimationName"/> or the source's for the first, else the one <see cref="BeginAnimation"/> gave.</summary>
    public string AnimationName => Current.Name;

    /// <summary>The animations begun: 1, plus one per <see cref="BeginAnimation"/> that followed frames (one begun without frames is replaced by the next).</summary>
    public int AnimationCount => _clips.Count;

    /// <summary>The most frames the current animation can still take: the buffer's lengths are 32-bit (about 4 GiB, less the bone mesh and the animations before it).</summary>
    /// <remarks>Check a take's frame count against it before its frames are read; <see cref="WriteFrame"/> refuses frame <c>MaxFrames</c>.</remarks>
    public int MaxFrames => Current.Keys.MaxFrames;

    private GltfClip Current => _clips[^1];

    /// <summary>
    /// The length in bytes of the buffer a <c>Complete</c> overload would write now, for the frames taken so far: the
    /// bone mesh, the key times and the keys. 0 when there is nothing to buffer (no bone mesh, and no frames or no
    /// channels): glTF allows no empty buffer, so the file then has none (no <c>buffers</c>, no GLB BIN chunk), nothing is
    /// written to <see cref="Complete(Stream, Stream, string)"/>'s buffer stream and <see cref="CompleteFile"/> writes no <c>.bin</c>.
    /// </summary>
    public long BufferLength => Plan().BufferLength;

    /// <summary>Takes the next frame's channel values, frame <see cref="FrameCount"/>.</summary>
    /// <param name="channels">The frame's values, <see cref="BvhSkeleton.ChannelCount"/> of them in CHANNELS order (as <see cref="BvhData.GetFrame(int)"/> and <see cref="BvhReader.ReadFrame(Span{double})"/> give them).</param>
    /// <exception cref="ArgumentException">
    /// The span has another length; the frame's float32 key time is not after the previous one's (a frame time too small
    /// for the frame number); a translation beyond float32; the buffer would exceed 4 GiB. The frame is not taken then.
    /// </exception>
    /// <exception cref="InvalidOperationException">The writer has completed.</exception>
    /// <exception cref="IOException">The temporary file cannot be written (a full disk).</exception>
    public void WriteFrame(ReadOnlySpan<double> channels)
    {
        ThrowIfDone();
        if (channels.Length != Skeleton.ChannelCount)
        {
            throw new ArgumentException($"A frame holds {Skeleton.ChannelCount} channel values, not {channels.Length}.", nameof(channels));
        }

        Current.Keys.Add(channels);
    }

    /// <summary>
    /// Ends the current animation and begins another, for another take of the same skeleton: the frames written next are
    /// its frames 0, 1, 2... at key times <c>f * frameTime</c>. One file then holds one animation per take (an engine
    /// imports them as clips of one rig).
    /// </summary>
    /// <remarks>
    /// <para>
    /// The nodes stay the writer's <see cref="Skeleton"/>. The take's skeleton must have its names, hierarchy and channels;
    /// its OFFSETs may differ: then every animation also sets the translation of each node whose OFFSET differs (and that
    /// has no position channels) to its own take's, one key at 0 s, so that each animation poses the nodes exactly as its
    /// take does whichever played before.
    /// </para>
    /// <para>
    /// A name already given gets <c>~2</c>, <c>~3</c>... (<c>walk</c>, <c>walk~2</c>). When the current animation has no
    /// frames, it is replaced: so a caller may begin an animation before every take, the first included. An animation
    /// with no frames is not written (glTF has no empty animation).
    /// </para>
    /// </remarks>
    /// <param name="name">The animation's name, for example the take's file name without folder and extension.</param>
    /// <param name="frameTime">Its seconds per frame, finite and not negative (0 only for a single frame).</param>
    /// <param name="skeleton">The take's skeleton: <see cref="Skeleton"/>'s names, hierarchy and channels, its own OFFSETs; null for <see cref="Skeleton"/> itself.</param>
    /// <returns>The name given: <paramref name="name"/>, or with <c>~N</c> when that name is taken.</returns>
    /// <exception cref="ArgumentNullException"><paramref name="name"/> is null.</exception>
    /// <exception cref="ArgumentException">The name is empty; the frame time is negative or not finite; the skeleton's names, hierarchy or channels differ (the message says where), or an OFFSET does not fit float32.</exception>
    /// <exception cref="InvalidOperationException">The writer has completed.</exception>
    public string BeginAnimation(string name, double frameTime, BvhSkeleton? skeleton = null)
    {
        ArgumentException.ThrowIfNullOrEmpty(name);
        ThrowIfDone();
        if (!double.IsFinite(frameTime) || frameTime < 0.0)
        {
            throw new ArgumentException("The frame time must be a finite, non-negative number of seconds.", nameof(frameTime));
        }

        skeleton ??= Skeleton;
        if (!ReferenceEquals(skeleton, Skeleton))
        {
            if (TakeMatch.Difference(Skeleton, skeleton, "the writer's skeleton") is string difference)
            {
                throw new ArgumentException($"The take's skeleton does not match the writer's: {difference}.", nameof(skeleton));
            }

            CheckOffsets(skeleton, name);
        }

        if (Current.Keys.FrameCount == 0)
        {
            _clips.RemoveAt(_clips.Count - 1);
        }
        else
        {
            Current.Keys.Seal();
        }

        string unique = name;
        for (int n = 2; _clips.Any(c => c.Name == unique); n++)
        {
            unique = FormattableString.Invariant($"{name}~{n}");
        }

        long used = _meshBytes + _clips.Sum(c => 4L * c.Keys.FrameCount * (1L + c.Keys.FloatsPerFrame));
        _clips.Add(new GltfClip(unique, frameTime, skeleton, new GltfKeys(skeleton, Options.TranslationMode, frameTime, unique, used, _store)));
        return unique;
    }

    /// <summary>Writes the glTF, binary (<c>.glb</c>) or with an embedded buffer (<c>.gltf</c>) as <see cref="GltfWriteOptions.Format"/> says, then flushes the stream; it is not closed.</summary>
    /// <param name="destination">A writable stream, written from its current position, forward only (a pipe will do).</param>
    /// <exception cref="ArgumentNullException"><paramref name="destination"/> is null.</exception>
    /// <exception cref="ArgumentException">The stream is not writable; the format is <see cref="GltfFormat.SeparateBuffer"/> (use the overload with a buffer stream); a GLB would exceed 4 GiB (nothing is written then).</exception>
    /// <exception cref="InvalidOperationException">The writer has completed already.</exception>
    /// <exception cref="IOException">A stream fails.</exception>
    public void Complete(Stream destination)
    {
        ArgumentNullException.ThrowIfNull(destination);
        ThrowIfDone();
        if (!destination.CanWrite)
        {
            throw new ArgumentException("The stream is not writable.", nameof(destination));
        }

        if (Options.Format == GltfFormat.SeparateBuffer)
        {
            throw new ArgumentException("A separate buffer needs a second stream: use Complete(json, buffer, bufferUri), or CompleteFile.", nameof(destination));
        }

        _completed = true;
        GltfPlan plan = Plan();
        if (Options.Format == GltfFormat.Binary)
        {
            WriteGlb(destination, plan);
        }
        else
        {
            WriteEmbedded(destination, plan);
        }

        destination.Flush();
    }

    /// <summary>Writes the glTF as JSON whose buffer goes to a second stream and is named by <paramref name="bufferUri"/>; both are flushed, not closed. <see cref="GltfWriteOptions.Format"/> is ignored.</summary>
    /// <param name="json">Receives the <c>.gltf</c> JSON (UTF-8).</param>
    /// <param name="buffer">Receives the buffer (the <c>.bin</c> file's bytes).</param>
    /// <param name="bufferUri">The buffer's URI as the JSON names it, relative to the JSON file (for example <c>walk.bin</c>).</param>
    /// <exception cref="ArgumentNullException">An argument is null.</exception>
    /// <exception cref="ArgumentException">A stream is not writable, or the URI is empty.</exception>
    /// <exception cref="InvalidOperationException">The writer has completed already.</exception>
    /// <exception cref="IOException">A stream fails.</exception>
    public void Complete(Stream json, Stream buffer, string bufferUri)
    {
        ArgumentNullException.ThrowIfNull(json);
        ArgumentNullException.ThrowIfNull(buffer);
        ArgumentException.ThrowIfNullOrEmpty(bufferUri);
        ThrowIfDone();
        if (!json.CanWrite || !buffer.CanWrite)
        {
            throw new ArgumentException("The stream is not writable.", json.CanWrite ? nameof(buffer) : nameof(json));
        }

        _completed = true;
        GltfPlan plan = Plan();
        GltfJson.Write(json, plan, bufferUri);
        json.Flush();
        GltfBody.Write(buffer, plan);
        buffer.Flush();
    }

    /// <summary>
    /// Writes the glTF to a file atomically, as <see cref="BvhWriter.WriteFile"/> does (a temporary file renamed over
    /// <paramref name="path"/> when complete). With <see cref="GltfFormat.SeparateBuffer"/> the buffer goes to
    /// <c>Path.ChangeExtension(path, ".bin")</c>, also atomically, renamed before the JSON; when there is nothing to
    /// buffer (<see cref="BufferLength"/> is 0) no <c>.bin</c> is written.
    /// </summary>
    /// <param name="path">The file; an existing one is replaced. Its folder must exist.</param>
    /// <exception cref="ArgumentNullException"><paramref name="path"/> is null.</exception>
    /// <exception cref="ArgumentException">The path is empty, or the buffer file would be the same path.</exception>
    /// <exception cref="InvalidOperationException">The writer has completed already.</exception>
    /// <exception cref="IOException">The file cannot be written or replaced.</exception>
    /// <exception cref="UnauthorizedAccessException">The file or its folder may not be written.</exception>
    public void CompleteFile(string path)
    {
        ArgumentException.ThrowIfNullOrEmpty(path);
        ThrowIfDone();
        if (Options.Format != GltfFormat.SeparateBuffer)
        {
            OutputTargets.ToFile(path, Complete);
            return;
        }

        string binPath = Path.ChangeExtension(path, ".bin");
        if (string.Equals(Path.GetFullPath(binPath), Path.GetFullPath(path), StringComparison.Ordinal))
        {
            throw new ArgumentException("The buffer file would be the glTF file itself; give the glTF file another extension than .bin.", nameof(path));
        }

        if (BufferLength == 0)
        {
            // Nothing to buffer (no bone mesh, no animation): the JSON names no buffer and no .bin is written.
            OutputTargets.ToFile(path, stream => Complete(stream, Stream.Null, Path.GetFileName(binPath)));
            return;
        }

        using var bin = SafeFileOutput.Open(binPath);
        using var json = SafeFileOutput.Open(path);
        Complete(json.Stream, bin.Stream, Path.GetFileName(binPath));
        bin.Commit(flushToDisk: true);
        json.Commit(flushToDisk: true);
    }

    /// <summary>Removes the temporary file, if any; the writer cannot be used afterwards.</summary>
    public void Dispose()
    {
        _disposed = true;
        _store.Dispose();
    }

    private GltfPlan Plan() => new(Skeleton, _clips, _sourceName, Options);

    private static void CheckOffsets(BvhSkeleton skeleton, string sourceName)
    {
        foreach (BvhJoint joint in skeleton.Joints)
        {
            if (!IsFloat(joint.Offset))
            {
                throw new ArgumentException($"{sourceName}: joint '{BvhText.EscapeControls(joint.UniqueName)}': an OFFSET does not fit glTF's float32 (its magnitude exceeds 3.4e38)");
            }
        }
    }

    private void ThrowIfDone()
    {
        ObjectDisposedException.ThrowIf(_disposed, this);
        if (_completed)
        {
            throw new InvalidOperationException("The glTF has been written already.");
        }
    }

    private static bool IsFloat(Vector3d v) => float.IsFinite((float)v.X) && float.IsFinite((float)v.Y) && float.IsFinite((float)v.Z);

    private void WriteGlb(Stream output, GltfPlan plan)
    {
        // The JSON is written twice, to nowhere for its length (the header needs it) and then to the output: a large
        // skeleton's JSON (30 MB for 60,000 joints) is never held.
        long jsonBytes = GltfJson.Length(plan);
        long jsonLength = (jsonBytes + 3) & ~3L;
        long total = 12 + 8 + jsonLength + (plan.BufferLength > 0 ? 8 + plan.BufferLength : 0);
        if (total > uint.MaxValue)
        {
            throw new ArgumentException($"{_sourceName}: the GLB would exceed 4 GiB; export fewer frames.");
        }

        Span<byte> header = stackalloc byte[20];
        BinaryPrimitives.WriteUInt32LittleEndian(header, GlbMagic);
        BinaryPrimitives.WriteUInt32LittleEndian(header[4..], 2);
        BinaryPrimitives.WriteUInt32LittleEndian(header[8..], (uint)total);
        BinaryPrimitives.WriteUInt32LittleEndian(header[12..], (uint)jsonLength);
        BinaryPrimitives.WriteUInt32LittleEndian(header[16..], JsonChunk);
        output.Write(header);
        GltfJson.Write(output, plan, uri: null);
        for (long i = jsonBytes; i < jsonLength; i++)
        {
            output.WriteByte((byte)' ');
        }

        if (plan.BufferLength == 0)
        {
            return; // glTF wants no BIN chunk rather than an empty one
        }

        BinaryPrimitives.WriteUInt32LittleEndian(header, (uint)plan.BufferLength);
        BinaryPrimitives.WriteUInt32LittleEndian(header[4..], BinChunk);
        output.Write(header[..8]);
        GltfBody.Write(output, plan);
    }

    private void WriteEmbedded(Stream output, GltfPlan plan) =>
        GltfJson.Write(output, plan, uri: null, embed: stream =>
        {
            stream.Write("data:application/octet-stream;base64,"u8);
            var base64 = new Base64WriteStream(stream);
            GltfBody.Write(base64, plan);
            base64.Complete();
        });
}
