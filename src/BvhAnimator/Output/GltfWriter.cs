using System.Buffers.Binary;
using System.Text;
using BvhAnimator.Internal;

namespace BvhAnimator.Output;

/// <summary>Writes a take as glTF 2.0: a node per joint and End Site, one animation, and a bone mesh skinned to the joints.</summary>
/// <remarks>
/// <para>
/// <b>Nodes.</b> One per joint and End Site, node index = <see cref="BvhJoint.Index"/> (HIERARCHY order), named
/// <see cref="BvhJoint.UniqueName"/> (End Sites <c>&lt;Parent&gt;_End</c>), as in the positions output; its
/// <c>translation</c> is the OFFSET (the rest pose; every rest rotation is the identity) and its <c>children</c>
/// are its children in order. The scene's nodes are the roots (several roots are several scene nodes), then the
/// bone mesh nodes.
/// </para>
/// <para>
/// <b>Animation.</b> One animation named after the source file. Key times are <c>frame * FrameTime</c> seconds
/// (0-based frames) as float32, with <c>min</c> and <c>max</c>. Every joint with rotation channels has a LINEAR
/// <c>rotation</c> sampler: the unit quaternion (x, y, z, w) of its rotation channels composed in CHANNELS order,
/// exactly <see cref="ForwardKinematics.ComputeLocalRotations(ReadOnlySpan{double}, Span{QuaternionD})"/>, made
/// sign-continuous from frame to frame. Every joint with position channels (the root or any other) has a LINEAR
/// <c>translation</c> sampler: <see cref="ForwardKinematics.ComputeLocalTranslations(ReadOnlySpan{double}, Span{Vector3d})"/>
/// under <see cref="GltfWriteOptions.TranslationMode"/>. So a viewer's world positions at a frame's time are
/// <see cref="ForwardKinematics.ComputePositions(ReadOnlySpan{double}, Span{Vector3d})"/>'s to float32 precision, and
/// between frames <see cref="PoseSampler"/>'s (glTF's LINEAR is slerp for rotations). A take without frames or
/// channels has no animation; a frame time of 0 with more than one frame is refused (glTF times must increase).
/// </para>
/// <para>
/// <b>Bone mesh</b> (<see cref="GltfWriteOptions.BoneMesh"/>): per root, a mesh of octahedra along the bones in the
/// rest pose with <c>POSITION</c>, <c>NORMAL</c>, <c>JOINTS_0</c> and <c>WEIGHTS_0</c>, a grey material, and a
/// <c>skin</c> whose joints are every node of that root's tree and whose <c>inverseBindMatrices</c> invert the rest
/// world transforms. The mesh node is a scene root without a transform, as glTF asks of skinned meshes.
/// </para>
/// <para>
/// <b>Units and axes.</b> Lengths are the file's (glTF means metres: scale a centimetre file by 0.01 first, with
/// <see cref="BvhEdit.Scale"/>); axes are the file's, and glTF is right-handed with +Y up, as most BVH files are.
/// </para>
/// <para>
/// <b>Memory.</b> The buffer is written front to back as it is computed, never held whole: the JSON (whose size does
/// not grow with the frames) first, then each sampler's keys over all frames. An embedded buffer is base64-encoded
/// on the way. Only the <see cref="BvhData"/> itself is in memory.
/// </para>
/// </remarks>
public static class GltfWriter
{
    private const uint GlbMagic = 0x46546C67;
    private const uint JsonChunk = 0x4E4F534A;
    private const uint BinChunk = 0x004E4942;
    private static readonly GltfWriteOptions s_defaultOptions = new();

    /// <summary>Writes <paramref name="data"/> as a binary (<c>.glb</c>) or embedded-buffer (<c>.gltf</c>) glTF to a stream, then flushes it; it is not closed.</summary>
    /// <param name="data">The take.</param>
    /// <param name="destination">A writable stream, written from its current position.</param>
    /// <param name="options">The container and content; binary, replace, with a bone mesh when null.</param>
    /// <exception cref="ArgumentNullException"><paramref name="data"/> or <paramref name="destination"/> is null.</exception>
    /// <exception cref="ArgumentException">
    /// The stream is not writable; <see cref="GltfFormat.SeparateBuffer"/> (use the overload with a buffer stream);
    /// a frame time that makes two key times equal; a translation beyond float32; a buffer beyond 4 GiB. Nothing has been written then.
    /// </exception>
    /// <exception cref="IOException">The stream fails.</exception>
    public static void Write(BvhData data, Stream destination, GltfWriteOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(data);
        ArgumentNullException.ThrowIfNull(destination);
        options ??= s_defaultOptions;
        if (!destination.CanWrite)
        {
            throw new ArgumentException("The stream is not writable.", nameof(destination));
        }

        if (options.Format == GltfFormat.SeparateBuffer)
        {
            throw new ArgumentException("A separate buffer needs a second stream: use Write(data, json, buffer, bufferUri, options), or WriteFile.", nameof(options));
        }

        (GltfPlan plan, ForwardKinematics kinematics) = Prepare(data, options);
        if (options.Format == GltfFormat.Binary)
        {
            WriteGlb(destination, data, plan, options, kinematics);
        }
        else
        {
            WriteEmbedded(destination, data, plan, options, kinematics);
        }

        destination.Flush();
    }

    /// <summary>Writes <paramref name="data"/> as a JSON glTF whose buffer goes to a second stream and is named by <paramref name="bufferUri"/>; both are flushed, not closed.</summary>
    /// <param name="data">The take.</param>
    /// <param name="json">Receives the <c>.gltf</c> JSON (UTF-8).</param>
    /// <param name="buffer">Receives the buffer (the <c>.bin</c> file's bytes).</param>
    /// <param name="bufferUri">The buffer's URI as the JSON names it, relative to the JSON file (for example <c>walk.bin</c>).</param>
    /// <param name="options">The content; <see cref="GltfWriteOptions.Format"/> is ignored.</param>
    /// <exception cref="ArgumentNullException">An argument other than <paramref name="options"/> is null.</exception>
    /// <exception cref="ArgumentException">A stream is not writable, the URI is empty, or the take does not fit glTF (as for <see cref="Write(BvhData, Stream, GltfWriteOptions?)"/>).</exception>
    /// <exception cref="IOException">A stream fails.</exception>
    public static void Write(BvhData data, Stream json, Stream buffer, string bufferUri, GltfWriteOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(data);
        ArgumentNullException.ThrowIfNull(json);
        ArgumentNullException.ThrowIfNull(buffer);
        ArgumentException.ThrowIfNullOrEmpty(bufferUri);
        if (!json.CanWrite || !buffer.CanWrite)
        {
            throw new ArgumentException("The stream is not writable.", json.CanWrite ? nameof(buffer) : nameof(json));
        }

        options ??= s_defaultOptions;
        (GltfPlan plan, ForwardKinematics kinematics) = Prepare(data, options);
        json.Write(GltfJson.Write(data, plan, options, bufferUri));
        json.Flush();
        GltfBody.Write(buffer, data, plan, kinematics);
        buffer.Flush();
    }

    /// <summary>
    /// Writes <paramref name="data"/> to a file atomically, as <see cref="BvhWriter.WriteFile"/> does (a temporary file
    /// renamed over <paramref name="path"/> when complete). With <see cref="GltfFormat.SeparateBuffer"/> the buffer goes
    /// to <c>Path.ChangeExtension(path, ".bin")</c>, also atomically, renamed before the JSON.
    /// </summary>
    /// <param name="data">The take.</param>
    /// <param name="path">The file; an existing one is replaced. Its folder must exist.</param>
    /// <param name="options">The container and content; binary, replace, with a bone mesh when null.</param>
    /// <exception cref="ArgumentNullException"><paramref name="data"/> or <paramref name="path"/> is null.</exception>
    /// <exception cref="ArgumentException">The path is empty, the buffer file would be the same path, or the take does not fit glTF.</exception>
    /// <exception cref="IOException">The file cannot be written or replaced.</exception>
    /// <exception cref="UnauthorizedAccessException">The file or its folder may not be written.</exception>
    public static void WriteFile(BvhData data, string path, GltfWriteOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(data);
        ArgumentException.ThrowIfNullOrEmpty(path);
        options ??= s_defaultOptions;
        if (options.Format != GltfFormat.SeparateBuffer)
        {
            Prepare(data, options);
            OutputTargets.ToFile(path, stream => Write(data, stream, options));
            return;
        }

        string binPath = Path.ChangeExtension(path, ".bin");
        if (string.Equals(Path.GetFullPath(binPath), Path.GetFullPath(path), StringComparison.Ordinal))
        {
            throw new ArgumentException("The buffer file would be the glTF file itself; give the glTF file another extension than .bin.", nameof(path));
        }

        Prepare(data, options);
        using var bin = SafeFileOutput.Open(binPath);
        using var json = SafeFileOutput.Open(path);
        Write(data, json.Stream, bin.Stream, Path.GetFileName(binPath), options);
        bin.Commit(flushToDisk: true);
        json.Commit(flushToDisk: true);
    }

    private static (GltfPlan Plan, ForwardKinematics Kinematics) Prepare(BvhData data, GltfWriteOptions options)
    {
        var kinematics = new ForwardKinematics(data.Skeleton, options.TranslationMode);
        GltfBody.Check(data, kinematics);
        return (new GltfPlan(data, options), kinematics);
    }

    private static void WriteGlb(Stream output, BvhData data, GltfPlan plan, GltfWriteOptions options, ForwardKinematics kinematics)
    {
        byte[] json = GltfJson.Write(data, plan, options, uri: null);
        int jsonLength = (json.Length + 3) & ~3;
        long total = 12 + 8 + jsonLength + 8 + plan.BufferLength;
        if (total > uint.MaxValue)
        {
            throw new ArgumentException("The GLB would exceed 4 GiB; export fewer frames.", nameof(data));
        }

        Span<byte> header = stackalloc byte[20];
        BinaryPrimitives.WriteUInt32LittleEndian(header, GlbMagic);
        BinaryPrimitives.WriteUInt32LittleEndian(header[4..], 2);
        BinaryPrimitives.WriteUInt32LittleEndian(header[8..], (uint)total);
        BinaryPrimitives.WriteUInt32LittleEndian(header[12..], (uint)jsonLength);
        BinaryPrimitives.WriteUInt32LittleEndian(header[16..], JsonChunk);
        output.Write(header);
        output.Write(json);
        for (int i = json.Length; i < jsonLength; i++)
        {
            output.WriteByte((byte)' ');
        }

        BinaryPrimitives.WriteUInt32LittleEndian(header, (uint)plan.BufferLength);
        BinaryPrimitives.WriteUInt32LittleEndian(header[4..], BinChunk);
        output.Write(header[..8]);
        GltfBody.Write(output, data, plan, kinematics);
    }

    private static void WriteEmbedded(Stream output, BvhData data, GltfPlan plan, GltfWriteOptions options, ForwardKinematics kinematics)
    {
        byte[] json = GltfJson.Write(data, plan, options, GltfJson.UriPlaceholder);
        int at = json.AsSpan().LastIndexOf(Encoding.ASCII.GetBytes(GltfJson.UriPlaceholder));
        output.Write(json, 0, at);
        output.Write("data:application/octet-stream;base64,"u8);
        var base64 = new Base64WriteStream(output);
        GltfBody.Write(base64, data, plan, kinematics);
        base64.Complete();
        int after = at + GltfJson.UriPlaceholder.Length;
        output.Write(json, after, json.Length - after);
    }
}
