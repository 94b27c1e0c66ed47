using BvhAnimator.Internal;

namespace BvhAnimator.Numpy;

/// <summary>Writes a take's world positions as a NumPy <c>.npy</c> array, or its poses and skeleton as a <c>.npz</c> archive.</summary>
/// <remarks>
/// <para>
/// <b><c>.npy</c></b> (<see cref="WritePositions(BvhReader, Stream, NumpyExportOptions?, IProgress{int}?)"/>): float64
/// <c>[frames, nodes, 3]</c>, C order; node <c>k</c> is the k-th selected node in HIERARCHY order (every joint and End Site
/// by default, as the text and CSV outputs list them), <c>x, y, z</c> in the file's length unit, world axes as the file has them.
/// </para>
/// <para>
/// <b><c>.npz</c></b> (<see cref="WriteArchive(BvhReader, Stream, NumpyExportOptions?, IProgress{int}?)"/>), entries in this order:
/// <c>names</c> (<c>&lt;U<i>n</i></c> [nodes], <see cref="BvhJoint.UniqueName"/>: End Sites <c>Parent_End</c>);
/// <c>parents</c> (int64 [nodes], the index in <c>names</c> of the nearest selected ancestor, -1 for none, as the JSON output);
/// <c>offsets</c> (float64 [nodes, 3], each node's OFFSET from its BVH parent);
/// <c>rotation_nodes</c> (int64 [joints], the index in <c>names</c> of each joint of <c>local_rotations</c>: the selected nodes that are not End Sites);
/// <c>frame_time</c> (float64 scalar, seconds per frame written); <c>quaternion_order</c> (<c>&lt;U4</c> scalar, <c>"wxyz"</c> or <c>"xyzw"</c>);
/// <c>positions</c> (float64 [frames, nodes, 3], as the <c>.npy</c>);
/// <c>local_rotations</c> (float64 [frames, joints, 4], unit quaternions as <see cref="ForwardKinematics.ComputeLocalRotations(ReadOnlySpan{double}, Span{Quaterniond})"/>
/// gives them: the <c>R</c> of <c>M = T * R</c>, relative to the joint's BVH parent, in <see cref="NumpyExportOptions.QuaternionOrder"/>).
/// </para>
/// <para>
/// Memory stays bounded whatever the take's length. The <c>.npy</c> header needs the frame count first: it is the declared
/// count (clamped by the range), which a strict reader guarantees (a file that ends early is an error). A lenient reader's file
/// may end early: then the rows go to a temporary file in the system's temporary folder (<c>TMPDIR</c>; see
/// <see cref="NpzStreamedArray"/>) and are copied behind a header with the true count. In the archive, where each array is one
/// contiguous entry, <c>local_rotations</c> always waits in such a file while <c>positions</c> streams (both wait when the count is unsure).
/// </para>
/// <para>
/// Every frame is written: a range is the source's (<see cref="FrameSource.FromReader"/> and <see cref="FrameSource.FromData"/> take
/// one), and frame <c>k</c> of the array is the source's <c>k</c>-th frame. The output is written forward only (a pipe will do), then flushed, not closed.
/// </para>
/// </remarks>
public static class NumpyExport
{
    private static readonly NumpyExportOptions s_defaultOptions = new();

    /// <summary>Streams the world positions of a reader's frames as a <c>.npy</c> array, float64 <c>[frames, nodes, 3]</c>.</summary>
    /// <param name="reader">A reader positioned at its first frame.</param>
    /// <param name="destination">The stream written to.</param>
    /// <param name="options">Nodes, translation mode; every node when null. <see cref="NumpyExportOptions.Fps"/> must be null.</param>
    /// <param name="progress">Told the number of frames read so far, now and then.</param>
    /// <returns>The number of frames written.</returns>
    /// <exception cref="ArgumentException">The options resample, or select nodes of another skeleton.</exception>
    /// <exception cref="BvhFormatException">The motion data is malformed.</exception>
    /// <exception cref="BvhOverflowException">A position is not finite.</exception>
    public static int WritePositions(BvhReader reader, Stream destination, NumpyExportOptions? options = null, IProgress<int>? progress = null)
    {
        ArgumentNullException.ThrowIfNull(reader);
        ArgumentNullException.ThrowIfNull(destination);
        options = ForReader(options);
        using var source = FrameSource.FromReader(reader, 0, int.MaxValue, progress);
        return Write(source, destination, archive: false, options);
    }

    /// <summary>Writes the world positions of a loaded take (resampled with <see cref="NumpyExportOptions.Fps"/>) as a <c>.npy</c> array.</summary>
    /// <param name="data">The take.</param>
    /// <param name="destination">The stream written to.</param>
    /// <param name="options">Nodes, translation mode, resampling; every node when null.</param>
    /// <returns>The number of frames written.</returns>
    /// <exception cref="ArgumentException">The options select nodes of another skeleton.</exception>
    /// <exception cref="ArgumentOutOfRangeException">Resampling would make more than <see cref="int.MaxValue"/> frames.</exception>
    /// <exception cref="BvhOverflowException">A position is not finite.</exception>
    public static int WritePositions(BvhData data, Stream destination, NumpyExportOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(data);
        ArgumentNullException.ThrowIfNull(destination);
        options ??= s_defaultOptions;
        using FrameSource source = ForData(data, options);
        return Write(source, destination, archive: false, options);
    }

    /// <summary>Streams a reader's frames and skeleton as a <c>.npz</c> archive (the arrays in the remarks above).</summary>
    /// <param name="reader">A reader positioned at its first frame.</param>
    /// <param name="destination">The stream written to.</param>
    /// <param name="options">Nodes, translation mode, quaternion order, compression; <see cref="NumpyExportOptions.Fps"/> must be null.</param>
    /// <param name="progress">Told the number of frames read so far, now and then.</param>
    /// <returns>The number of frames written.</returns>
    /// <exception cref="ArgumentException">The options resample, or select nodes of another skeleton.</exception>
    /// <exception cref="BvhFormatException">The motion data is malformed.</exception>
    /// <exception cref="BvhOverflowException">A position is not finite.</exception>
    /// <exception cref="IOException">The output or the temporary files cannot be written.</exception>
    public static int WriteArchive(BvhReader reader, Stream destination, NumpyExportOptions? options = null, IProgress<int>? progress = null)
    {
        ArgumentNullException.ThrowIfNull(reader);
        ArgumentNullException.ThrowIfNull(destination);
        options = ForReader(options);
        using var source = FrameSource.FromReader(reader, 0, int.MaxValue, progress);
        return Write(source, destination, archive: true, options);
    }

    /// <summary>Writes a loaded take (resampled with <see cref="NumpyExportOptions.Fps"/>) and its skeleton as a <c>.npz</c> archive.</summary>
    /// <param name="data">The take.</param>
    /// <param name="destination">The stream written to.</param>
    /// <param name="options">Nodes, translation mode, quaternion order, resampling, compression.</param>
    /// <returns>The number of frames written.</returns>
    /// <exception cref="ArgumentException">The options select nodes of another skeleton.</exception>
    /// <exception cref="ArgumentOutOfRangeException">Resampling would make more than <see cref="int.MaxValue"/> frames.</exception>
    /// <exception cref="BvhOverflowException">A position is not finite.</exception>
    /// <exception cref="IOException">The output or the temporary files cannot be written.</exception>
    public static int WriteArchive(BvhData data, Stream destination, NumpyExportOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(data);
        ArgumentNullException.ThrowIfNull(destination);
        options ??= s_defaultOptions;
        using FrameSource source = ForData(data, options);
        return Write(source, destination, archive: true, options);
    }

    /// <summary>Writes the world positions of a source's frames as a <c>.npy</c> array, float64 <c>[frames, nodes, 3]</c>: the function the others wrap.</summary>
    /// <param name="source">The frames, not started (for example <see cref="FrameSource.FromReader"/> with edits); a <see cref="SampledFrameSource"/> gives its sampler's poses.</param>
    /// <param name="destination">The stream written to.</param>
    /// <param name="options">Nodes and translation mode (see <see cref="NumpyFrameSink"/>: the frames are the source's, <see cref="NumpyExportOptions.Fps"/> is not used); the defaults when null.</param>
    /// <returns>The number of frames written.</returns>
    /// <exception cref="ArgumentException">The options select nodes of another skeleton.</exception>
    /// <exception cref="BvhFormatException">The motion data is malformed.</exception>
    /// <exception cref="BvhOverflowException">A position is not finite; the message names the file and frame.</exception>
    public static int WritePositions(FrameSource source, Stream destination, NumpyExportOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(source);
        ArgumentNullException.ThrowIfNull(destination);
        return Write(source, destination, archive: false, options);
    }

    /// <summary>Writes a source's frames and skeleton as a <c>.npz</c> archive (the arrays in the remarks above): the function the others wrap.</summary>
    /// <param name="source">The frames, not started; a <see cref="SampledFrameSource"/> gives its sampler's poses.</param>
    /// <param name="destination">The stream written to.</param>
    /// <param name="options">Nodes, translation mode, quaternion order, compression (the frames are the source's, as for <see cref="WritePositions(FrameSource, Stream, NumpyExportOptions?)"/>); the defaults when null.</param>
    /// <returns>The number of frames written.</returns>
    /// <exception cref="ArgumentException">The options select nodes of another skeleton.</exception>
    /// <exception cref="BvhFormatException">The motion data is malformed.</exception>
    /// <exception cref="BvhOverflowException">A position is not finite; the message names the file and frame.</exception>
    /// <exception cref="IOException">The output or the temporary files cannot be written.</exception>
    public static int WriteArchive(FrameSource source, Stream destination, NumpyExportOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(source);
        ArgumentNullException.ThrowIfNull(destination);
        return Write(source, destination, archive: true, options);
    }

    /// <summary>Writes a <c>.npy</c> (<paramref name="archive"/> false) or <c>.npz</c> file, atomically, as <see cref="BvhWriter.WriteFile"/> does.</summary>
    /// <param name="data">The take.</param>
    /// <param name="path">The file's path; an existing file is replaced only once the whole output is written. Its folder must exist.</param>
    /// <param name="archive">Whether to write the <c>.npz</c> archive rather than the positions' <c>.npy</c>.</param>
    /// <param name="options">As for <see cref="WritePositions(BvhData, Stream, NumpyExportOptions?)"/>.</param>
    /// <returns>The number of frames written.</returns>
    /// <exception cref="ArgumentException">The path is empty.</exception>
    /// <exception cref="IOException">The file cannot be written or replaced.</exception>
    public static int WriteFile(BvhData data, string path, bool archive, NumpyExportOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(data);
        ArgumentException.ThrowIfNullOrEmpty(path);
        int frames = 0;
        OutputTargets.ToFile(path, stream => frames = archive ? WriteArchive(data, stream, options) : WritePositions(data, stream, options));
        return frames;
    }

    private static NumpyExportOptions ForReader(NumpyExportOptions? options)
    {
        options ??= s_defaultOptions;
        return options.Fps is null ? options : throw new ArgumentException("Resampling (Fps) needs the whole take: pass a BvhData.", nameof(options));
    }

    /// <summary>The frames of the options: the take's, or with <see cref="NumpyExportOptions.Fps"/> sampled by a <see cref="PoseSampler"/>.</summary>
    private static FrameSource ForData(BvhData data, NumpyExportOptions options) => options.Fps is double fps
        ? SampledFrameSource.AtRate(new PoseSampler(data, options.TranslationMode) { Interpolation = options.Interpolation }, fps)
        : FrameSource.FromData(data);

    private static int Write(FrameSource source, Stream destination, bool archive, NumpyExportOptions? options)
    {
        using var sink = new NumpyFrameSink(destination, archive, options, source as SampledFrameSource);
        return FramePipeline.Run(source, sink, threads: 1);
    }
}
