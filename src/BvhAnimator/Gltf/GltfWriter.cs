using BvhAnimator.Internal;

namespace BvhAnimator.Gltf;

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
/// exactly <see cref="ForwardKinematics.ComputeLocalRotations(ReadOnlySpan{double}, Span{Quaterniond})"/>, made
/// sign-continuous from frame to frame. Every joint with position channels (the root or any other) has a LINEAR
/// <c>translation</c> sampler: <see cref="ForwardKinematics.ComputeLocalTranslations(ReadOnlySpan{double}, Span{Vector3d})"/>
/// under <see cref="GltfWriteOptions.TranslationMode"/>. So a viewer's world positions at a frame's time are
/// <see cref="ForwardKinematics.ComputePositions(ReadOnlySpan{double}, Span{Vector3d})"/>'s to float32 precision, and
/// between frames <see cref="PoseSampler"/>'s (glTF's LINEAR is slerp for rotations). A take without frames or
/// channels has no animation, and without a bone mesh as well no buffer at all (glTF allows no empty accessor, buffer
/// view, buffer or GLB BIN chunk: the file is then nodes only, and no <c>.bin</c> is written); a frame time of 0 with
/// more than one frame is refused (glTF times must increase).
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
/// <b>Memory.</b> The file is written front to back, never held whole: the JSON (whose size does not grow with the
/// frames) first, then the buffer, each sampler's keys over all frames; an embedded buffer is base64-encoded on the
/// way. The keys are computed first, through a <see cref="GltfStreamWriter"/> (its first 8 MiB in memory, the rest
/// in a temporary file), so a take that does not fit glTF is refused before anything is written, and a
/// <see cref="BvhReader"/> is exported in bounded memory whatever its length: any <see cref="FrameSource"/> (a range of a
/// reader's frames, edited or not) goes through <see cref="FrameWriter"/> with a <see cref="GltfWriteOptions"/>, as
/// <c>FrameWriter.Write(FrameSource.FromReader(reader, start, end), stream, new GltfWriteOptions())</c>.
/// </para>
/// </remarks>
public static class GltfWriter
{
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
    /// <exception cref="BvhOverflowException">A local translation is not finite (it overflows a double); the message names the file, frame and joint. Nothing has been written then.</exception>
    public static void Write(BvhData data, Stream destination, GltfWriteOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(destination);
        if (!destination.CanWrite)
        {
            throw new ArgumentException("The stream is not writable.", nameof(destination));
        }

        if (options?.Format == GltfFormat.SeparateBuffer)
        {
            throw new ArgumentException("A separate buffer needs a second stream: use Write(data, json, buffer, bufferUri, options), or WriteFile.", nameof(options));
        }

        Write(data, options, writer => writer.Complete(destination));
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
    /// <exception cref="BvhOverflowException">A local translation is not finite (it overflows a double); the message names the file, frame and joint. Nothing has been written then.</exception>
    public static void Write(BvhData data, Stream json, Stream buffer, string bufferUri, GltfWriteOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(json);
        ArgumentNullException.ThrowIfNull(buffer);
        ArgumentException.ThrowIfNullOrEmpty(bufferUri);
        if (!json.CanWrite || !buffer.CanWrite)
        {
            throw new ArgumentException("The stream is not writable.", json.CanWrite ? nameof(buffer) : nameof(json));
        }

        Write(data, options, writer => writer.Complete(json, buffer, bufferUri));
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
    /// <exception cref="BvhOverflowException">A local translation is not finite (it overflows a double); the message names the file, frame and joint. Nothing has been written then.</exception>
    public static void WriteFile(BvhData data, string path, GltfWriteOptions? options = null)
    {
        ArgumentException.ThrowIfNullOrEmpty(path);
        Write(data, options, writer => writer.CompleteFile(path));
    }

    /// <summary>
    /// Writes several takes of one skeleton as one binary (<c>.glb</c>) or embedded-buffer (<c>.gltf</c>) glTF: the first
    /// take's nodes and bone mesh, and one animation per take, named after its source (its file name without folder and
    /// extension, <c>~2</c>, <c>~3</c>... for a name already given), so that an engine imports one rig with many clips.
    /// </summary>
    /// <remarks>
    /// <para>
    /// Each take's frames are streamed into its animation as it comes from the sequence, at key times
    /// <c>f * FrameTime</c> of its own frame time (rates may differ); the file is written after the last. Every take must
    /// have the first's names, hierarchy and channels (<see cref="BvhEdit.FindDifference"/>). Its OFFSETs may differ: a
    /// node whose OFFSET differs then gets a one-key translation in every animation, so that each animation evaluates to
    /// its own take's <see cref="ForwardKinematics.ComputePositions(ReadOnlySpan{double}, Span{Vector3d})"/> (to float32)
    /// whichever played before. A take without frames makes no animation. <see cref="GltfWriteOptions.AnimationName"/> is
    /// not used.
    /// </para>
    /// <para>
    /// The sources belong to the caller. A sequence that opens each file as it is asked for, and disposes it when the next
    /// is asked for, holds one file open at a time:
    /// <c>IEnumerable&lt;FrameSource&gt; Takes(string[] paths) { foreach (string p in paths) { using var reader = BvhReader.Open(p); yield return FrameSource.FromReader(reader); } }</c>.
    /// </para>
    /// </remarks>
    /// <param name="takes">The takes, in the order of their animations; at least one.</param>
    /// <param name="destination">A writable stream, written from its current position, forward only, after the last take.</param>
    /// <param name="options">The container and content; binary, replace, with a bone mesh when null. Not <see cref="GltfFormat.SeparateBuffer"/>.</param>
    /// <exception cref="ArgumentNullException"><paramref name="takes"/>, a take or <paramref name="destination"/> is null.</exception>
    /// <exception cref="ArgumentException">
    /// There is no take; a take's names, hierarchy or channels differ from the first's (the message names the take, the
    /// first and the difference); the stream is not writable or the format is <see cref="GltfFormat.SeparateBuffer"/>;
    /// the takes do not fit one glTF (as for <see cref="Write(BvhData, Stream, GltfWriteOptions?)"/>). Nothing has been written then.
    /// </exception>
    /// <exception cref="IOException">The stream fails.</exception>
    /// <exception cref="BvhOverflowException">A local translation is not finite. Nothing has been written then.</exception>
    public static void Write(IEnumerable<FrameSource> takes, Stream destination, GltfWriteOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(takes);
        ArgumentNullException.ThrowIfNull(destination);
        if (!destination.CanWrite)
        {
            throw new ArgumentException("The stream is not writable.", nameof(destination));
        }

        if (options?.Format == GltfFormat.SeparateBuffer)
        {
            throw new ArgumentException("A separate buffer needs a second stream: use WriteFile.", nameof(options));
        }

        Write(takes, options, writer => writer.Complete(destination));
    }

    /// <summary>
    /// Writes several takes of one skeleton as one glTF file, atomically, as <see cref="Write(IEnumerable{FrameSource}, Stream, GltfWriteOptions?)"/>
    /// lays it out; with <see cref="GltfFormat.SeparateBuffer"/> the buffer goes to <c>Path.ChangeExtension(path, ".bin")</c>.
    /// </summary>
    /// <param name="takes">The takes, in the order of their animations; at least one.</param>
    /// <param name="path">The file; an existing one is replaced. Its folder must exist.</param>
    /// <param name="options">The container and content; binary, replace, with a bone mesh when null.</param>
    /// <exception cref="ArgumentNullException"><paramref name="takes"/>, a take or <paramref name="path"/> is null.</exception>
    /// <exception cref="ArgumentException">The path is empty; there is no take; a take's hierarchy differs from the first's; the takes do not fit one glTF.</exception>
    /// <exception cref="IOException">The file cannot be written or replaced.</exception>
    /// <exception cref="UnauthorizedAccessException">The file or its folder may not be written.</exception>
    /// <exception cref="BvhOverflowException">A local translation is not finite. Nothing has been written then.</exception>
    public static void WriteFile(IEnumerable<FrameSource> takes, string path, GltfWriteOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(takes);
        ArgumentException.ThrowIfNullOrEmpty(path);
        Write(takes, options, writer => writer.CompleteFile(path));
    }

    private static void Write(IEnumerable<FrameSource> takes, GltfWriteOptions? options, Action<GltfStreamWriter> complete)
    {
        GltfStreamWriter? writer = null;
        FrameSource? first = null;
        try
        {
            foreach (FrameSource take in takes)
            {
                ArgumentNullException.ThrowIfNull(take, nameof(takes));
                first ??= take;
                writer ??= new GltfStreamWriter(take.Skeleton, take.FrameTime, take.SourceName, options);
                if (!ReferenceEquals(take, first) && BvhEdit.FindDifference(first.Skeleton, take.Skeleton, first.SourceName) is string difference)
                {
                    throw new ArgumentException($"{take.SourceName}: does not match {first.SourceName}: {difference}", nameof(takes));
                }

                FramePipeline.Run(take, new GltfFrameSink(writer, GltfJson.SourceStem(take.SourceName)), threads: 1);
            }

            complete(writer ?? throw new ArgumentException("There are no takes: one glTF of several takes needs at least one.", nameof(takes)));
        }
        finally
        {
            writer?.Dispose();
        }
    }

    /// <summary>Writes every frame of <paramref name="data"/> through a <see cref="GltfFrameSink"/>, then the file through <paramref name="complete"/>.</summary>
    private static void Write(BvhData data, GltfWriteOptions? options, Action<GltfStreamWriter> complete)
    {
        ArgumentNullException.ThrowIfNull(data);
        using var writer = new GltfStreamWriter(data.Skeleton, data.FrameTime, data.SourceName, options);
        using var source = FrameSource.FromData(data);
        FramePipeline.Run(source, new GltfFrameSink(writer, complete), threads: 1);
    }
}
