using BvhAnimator.Internal;
using BvhAnimator.Positions;
using BvhAnimator.Rotations;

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
/// <c>frame_time</c> (float64 scalar, seconds per frame written); <c>quaternion_order</c> (<c>&lt;U4</c> scalar, <c>"xyzw"</c> or <c>"wxyz"</c>);
/// <c>positions</c> (float64 [frames, nodes, 3], as the <c>.npy</c>);
/// <c>local_rotations</c> (float64 [frames, joints, 4], unit quaternions as <see cref="ForwardKinematics.ComputeLocalRotations(ReadOnlySpan{double}, Span{QuaternionD})"/>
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
/// Frames <c>[Start, End)</c> of the options are written; frame numbers are 0-based, and frame <c>k</c> of the array is frame
/// <c>Start + k</c> of the take. The output is written forward only (a pipe will do), then flushed, not closed.
/// </para>
/// </remarks>
public static class NumpyExport
{
    private static readonly NumpyExportOptions s_defaultOptions = new();

    /// <summary>Streams the world positions of a reader's frames as a <c>.npy</c> array, float64 <c>[frames, nodes, 3]</c>.</summary>
    /// <param name="reader">A reader positioned at its first frame.</param>
    /// <param name="destination">The stream written to.</param>
    /// <param name="options">Frames, nodes, translation mode; every frame and node when null. <see cref="NumpyExportOptions.Fps"/> must be null.</param>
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
        return WritePositions(NumpyPoses.FromReader(reader, options.TranslationMode, options.Start, options.End, progress), destination, options);
    }

    /// <summary>Writes the world positions of a loaded take (resampled with <see cref="NumpyExportOptions.Fps"/>) as a <c>.npy</c> array.</summary>
    /// <param name="data">The take.</param>
    /// <param name="destination">The stream written to.</param>
    /// <param name="options">Frames, nodes, translation mode, resampling; every frame and node when null.</param>
    /// <returns>The number of frames written.</returns>
    /// <exception cref="ArgumentException">The options select nodes of another skeleton.</exception>
    /// <exception cref="ArgumentOutOfRangeException">Resampling would make more than <see cref="int.MaxValue"/> frames.</exception>
    /// <exception cref="BvhOverflowException">A position is not finite.</exception>
    public static int WritePositions(BvhData data, Stream destination, NumpyExportOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(data);
        ArgumentNullException.ThrowIfNull(destination);
        options ??= s_defaultOptions;
        return WritePositions(ForData(data, options), destination, options);
    }

    /// <summary>Streams a reader's frames and skeleton as a <c>.npz</c> archive (the arrays in the remarks above).</summary>
    /// <param name="reader">A reader positioned at its first frame.</param>
    /// <param name="destination">The stream written to.</param>
    /// <param name="options">Frames, nodes, translation mode, quaternion order, compression; <see cref="NumpyExportOptions.Fps"/> must be null.</param>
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
        return WriteArchive(NumpyPoses.FromReader(reader, options.TranslationMode, options.Start, options.End, progress), destination, options);
    }

    /// <summary>Writes a loaded take (resampled with <see cref="NumpyExportOptions.Fps"/>) and its skeleton as a <c>.npz</c> archive.</summary>
    /// <param name="data">The take.</param>
    /// <param name="destination">The stream written to.</param>
    /// <param name="options">Frames, nodes, translation mode, quaternion order, resampling, compression.</param>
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
        return WriteArchive(ForData(data, options), destination, options);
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

    private static int WritePositions(NumpyPoses poses, Stream destination, NumpyExportOptions options)
    {
        int[] nodes = BvhPositionWriter.Selection(poses.Skeleton, options.Nodes).IndexArray;
        var positions = new Vector3d[poses.Skeleton.Joints.Count];
        double[] row = new double[nodes.Length * 3];
        if (poses.CountIsCertain)
        {
            var writer = NpyWriter.Create(destination, NpyDataType.Float64, [poses.ExpectedCount, nodes.Length, 3]);
            int written = 0;
            while (written < poses.ExpectedCount && poses.Next(positions, default))
            {
                writer.Write(PositionRow(positions, nodes, row));
                written++;
            }

            poses.Finish();
            writer.Complete();
            return written;
        }

        using var rows = new NpzStreamedArray("positions", NpyDataType.Float64, [nodes.Length, 3]);
        while (poses.Next(positions, default))
        {
            rows.WriteRow(PositionRow(positions, nodes, row));
        }

        poses.Finish();
        rows.WriteTo(destination);
        return checked((int)rows.Rows);
    }

    private static int WriteArchive(NumpyPoses poses, Stream destination, NumpyExportOptions options)
    {
        NodeSelection selection = BvhPositionWriter.Selection(poses.Skeleton, options.Nodes);
        int[] nodes = selection.IndexArray;
        int[] joints = [.. nodes.Where(i => !poses.Skeleton.Joints[i].IsEndSite)];
        using var npz = new NpzWriter(destination, options.Compression);
        WriteSkeleton(npz, poses, selection, joints, options.QuaternionOrder);
        var frame = new ArchiveRows(poses, nodes, joints, options.QuaternionOrder == QuaternionOrder.Wxyz);
        int written = 0;
        if (poses.CountIsCertain)
        {
            // Positions stream straight into their entry; only the rotations wait in a temporary file.
            NpzStreamedArray rotationRows = npz.AddStreamedArray("local_rotations", [joints.Length, 4]);
            npz.WriteArray("positions", NpyDataType.Float64, [poses.ExpectedCount, nodes.Length, 3], writer =>
            {
                while (written < poses.ExpectedCount && frame.Next())
                {
                    writer.Write(frame.Positions);
                    rotationRows.WriteRow(frame.Rotations);
                    written++;
                }
            });
        }
        else
        {
            NpzStreamedArray positionRows = npz.AddStreamedArray("positions", [nodes.Length, 3]);
            NpzStreamedArray rotationRows = npz.AddStreamedArray("local_rotations", [joints.Length, 4]);
            for (; frame.Next(); written++)
            {
                positionRows.WriteRow(frame.Positions);
                rotationRows.WriteRow(frame.Rotations);
            }
        }

        poses.Finish();
        npz.Complete();
        return written;
    }

    /// <summary>The arrays that do not grow with the frames.</summary>
    private static void WriteSkeleton(NpzWriter npz, NumpyPoses poses, NodeSelection selection, int[] joints, QuaternionOrder order)
    {
        IReadOnlyList<BvhJoint> all = poses.Skeleton.Joints;
        int[] nodes = selection.IndexArray;
        npz.WriteStrings("names", [.. nodes.Select(i => all[i].UniqueName)]);
        npz.WriteInt64("parents", [.. selection.ParentArray.Select(p => (long)p)], [nodes.Length]);
        double[] offsets = [.. nodes.SelectMany(i => new[] { all[i].Offset.X, all[i].Offset.Y, all[i].Offset.Z })];
        npz.WriteFloat64("offsets", offsets, [nodes.Length, 3]);
        long[] rotationNodes = [.. joints.Select(j => (long)Array.IndexOf(nodes, j))];
        npz.WriteInt64("rotation_nodes", rotationNodes, [joints.Length]);
        npz.WriteScalar("frame_time", poses.FrameTime);
        npz.WriteArray("quaternion_order", NpyDataType.Unicode(4), [], writer => writer.Write(order == QuaternionOrder.Wxyz ? "wxyz" : "xyzw"));
    }

    /// <summary>One frame's rows of the archive's growing arrays, evaluated by <see cref="Next"/>.</summary>
    private sealed class ArchiveRows(NumpyPoses poses, int[] nodes, int[] joints, bool wxyz)
    {
        private readonly Vector3d[] _positions = new Vector3d[poses.Skeleton.Joints.Count];
        private readonly QuaternionD[] _rotations = new QuaternionD[poses.Skeleton.Joints.Count];

        public double[] Positions { get; } = new double[nodes.Length * 3];

        public double[] Rotations { get; } = new double[joints.Length * 4];

        public bool Next()
        {
            if (!poses.Next(_positions, _rotations))
            {
                return false;
            }

            PositionRow(_positions, nodes, Positions);
            RotationRow(_rotations, joints, wxyz, Rotations);
            return true;
        }
    }

    private static double[] PositionRow(Vector3d[] positions, int[] nodes, double[] row)
    {
        for (int k = 0; k < nodes.Length; k++)
        {
            Vector3d p = positions[nodes[k]];
            row[3 * k] = p.X;
            row[(3 * k) + 1] = p.Y;
            row[(3 * k) + 2] = p.Z;
        }

        return row;
    }

    private static double[] RotationRow(QuaternionD[] rotations, int[] joints, bool wxyz, double[] row)
    {
        for (int k = 0; k < joints.Length; k++)
        {
            QuaternionD q = rotations[joints[k]];
            Span<double> target = row.AsSpan(4 * k, 4);
            (target[0], target[1], target[2], target[3]) = wxyz ? (q.W, q.X, q.Y, q.Z) : (q.X, q.Y, q.Z, q.W);
        }

        return row;
    }

    private static NumpyExportOptions ForReader(NumpyExportOptions? options)
    {
        options ??= s_defaultOptions;
        return options.Fps is null ? options : throw new ArgumentException("Resampling (Fps) needs the whole take: pass a BvhData.", nameof(options));
    }

    private static NumpyPoses ForData(BvhData data, NumpyExportOptions options) => options.Fps is double fps
        ? NumpyPoses.Resampled(data, options.TranslationMode, fps, options.Interpolation, options.Start, options.End)
        : NumpyPoses.FromData(data, options.TranslationMode, options.Start, options.End);
}
