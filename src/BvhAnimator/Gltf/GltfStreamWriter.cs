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

    private readonly GltfKeys _keys;
    private readonly string _sourceName;
    private readonly double _frameTime;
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
        _frameTime = frameTime;
        _sourceName = sourceName;
        foreach (BvhJoint joint in skeleton.Joints)
        {
            if (!IsFloat(joint.Offset))
            {
                throw new ArgumentException($"{sourceName}: joint '{BvhText.EscapeControls(joint.UniqueName)}': an OFFSET does not fit glTF's float32 (its magnitude exceeds 3.4e38)");
            }
        }

        _meshBytes = new GltfPlan(skeleton, 0, frameTime, sourceName, Options).BufferLength;
        _keys = new GltfKeys(skeleton, Options.TranslationMode, frameTime, sourceName, _meshBytes);
    }

    /// <summary>The hierarchy written.</summary>
    public BvhSkeleton Skeleton { get; }

    /// <summary>The container and content.</summary>
    public GltfWriteOptions Options { get; }

    /// <summary>Seconds per frame: frame <c>f</c> taken (0-based, in the order taken) has key time <c>f * FrameTime</c>.</summary>
    public double FrameTime => _frameTime;

    /// <summary>The frames taken so far.</summary>
    public int FrameCount => _keys.FrameCount;

    /// <summary>The most frames this skeleton's glTF can hold: its buffer's lengths are 32-bit (about 4 GiB, less the bone mesh).</summary>
    /// <remarks>Check a take's frame count against it before its frames are read; <see cref="WriteFrame"/> refuses frame <c>MaxFrames</c>.</remarks>
    public int MaxFrames => _keys.MaxFrames;

    /// <summary>
    /// The length in bytes of the buffer a <c>Complete</c> overload would write now, for the frames taken so far: the
    /// bone mesh, the key times and the keys. 0 when there is nothing to buffer (no bone mesh, and no frames or no
    /// channels): glTF allows no empty buffer, so the file then has none (no <c>buffers</c>, no GLB BIN chunk), nothing is
    /// written to <see cref="Complete(Stream, Stream, string)"/>'s buffer stream and <see cref="CompleteFile"/> writes no <c>.bin</c>.
    /// </summary>
    public long BufferLength => _meshBytes + (_keys.FrameCount > 0 && _keys.FloatsPerFrame > 0 ? 4L * _keys.FrameCount * (1L + _keys.FloatsPerFrame) : 0L);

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

        _keys.Add(channels);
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
        GltfJson.Write(json, plan, Options, bufferUri);
        json.Flush();
        GltfBody.Write(buffer, plan, _frameTime, _keys);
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
        _keys.Dispose();
    }

    private GltfPlan Plan() => new(Skeleton, _keys.FrameCount, _frameTime, _sourceName, Options);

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
        long jsonBytes = GltfJson.Length(plan, Options);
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
        GltfJson.Write(output, plan, Options, uri: null);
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
        GltfBody.Write(output, plan, _frameTime, _keys);
    }

    private void WriteEmbedded(Stream output, GltfPlan plan) =>
        GltfJson.Write(output, plan, Options, uri: null, embed: stream =>
        {
            stream.Write("data:application/octet-stream;base64,"u8);
            var base64 = new Base64WriteStream(stream);
            GltfBody.Write(base64, plan, _frameTime, _keys);
            base64.Complete();
        });
}
