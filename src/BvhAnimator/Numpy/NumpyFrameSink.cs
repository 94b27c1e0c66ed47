using System.Runtime.InteropServices;
using BvhAnimator.Internal;
using BvhAnimator.Rotations;

namespace BvhAnimator.Numpy;

/// <summary>The NumPy sink: writes the frames it is given as the world positions' <c>.npy</c> array or as the <c>.npz</c> archive of poses and skeleton (<see cref="NumpyWriteOptions.Archive"/>).</summary>
/// <remarks>
/// <para>
/// Feed it with <see cref="FramePipeline.Run"/>, or let <see cref="FrameWriter"/> do it with a <see cref="NumpyWriteOptions"/>
/// (<c>FrameWriter.WriteFile(FrameSource.FromData(take), "take.npz", new NumpyWriteOptions { Archive = true })</c>). Each frame is
/// evaluated with <see cref="ForwardKinematics"/> in <see cref="NumpyWriteOptions.TranslationMode"/>, or, when a
/// <see cref="SampledFrameSource"/> feeds it, is that source's pose (exactly the <see cref="PoseSampler"/>'s). Which frames arrive is
/// the source's business: a range is <see cref="FrameSource.FromReader"/>'s or <see cref="FrameSource.FromData"/>'s, resampling is
/// <see cref="SampledFrameSource.AtRate"/>; frame <c>k</c> of the arrays is the source's <c>k</c>-th frame.
/// </para>
/// <para>
/// <b><c>.npy</c></b> (<see cref="NumpyWriteOptions.Archive"/> false): float64
/// <c>[frames, nodes, 3]</c>, C order; node <c>k</c> is the k-th selected node in HIERARCHY order (every joint and End Site
/// by default, as the text and CSV outputs list them), <c>x, y, z</c> in the file's length unit, world axes as the file has them.
/// </para>
/// <para>
/// <b><c>.npz</c></b> (<see cref="NumpyWriteOptions.Archive"/> true): the take's complete skeleton and its poses. Over the N
/// selected nodes (joints and End Sites, HIERARCHY order): <c>names</c> (<c>&lt;U<i>n</i></c> [N], <see cref="BvhJoint.UniqueName"/>:
/// End Sites <c>Parent_End</c>); <c>parents</c> (int64 [N], the index in <c>names</c> of the nearest selected ancestor, -1 for none,
/// as the JSON output); <c>offsets</c> (float64 [N, 3], each node's OFFSET from its BVH parent); <c>is_end_site</c> (uint8 [N], 1
/// for an End Site, so a joint named <c>L_Wrist_End</c> is told apart). Over the J selected joints: <c>rotation_nodes</c> (int64 [J],
/// each one's index in <c>names</c>); <c>rotation_orders</c> (<c>&lt;U3</c> [J], the axes of its rotation channels in CHANNELS
/// order, such as <c>ZXY</c>, empty without). Then <c>frame_time</c> (float64 scalar, seconds per frame written);
/// <c>quaternion_order</c> (<c>&lt;U4</c> scalar, <c>"wxyz"</c> or <c>"xyzw"</c>); <c>times</c> (float64 [F], each frame's time in seconds);
/// <c>positions</c> (float64 [F, N, 3], as the <c>.npy</c>); <c>local_rotations</c> (float64 [F, J, 4], unit quaternions as
/// <see cref="ForwardKinematics.ComputeLocalRotations(ReadOnlySpan{double}, Span{Quaterniond})"/> gives them: the <c>R</c> of
/// <c>M = T * R</c>, relative to the joint's BVH parent, in <see cref="NumpyWriteOptions.QuaternionOrder"/>); and
/// <c>local_translations</c> (float64 [F, J, 3], the <c>T</c>: the OFFSET, or the position channels as
/// <see cref="NumpyWriteOptions.TranslationMode"/> applies them, as
/// <see cref="ForwardKinematics.ComputeLocalTranslations(ReadOnlySpan{double}, Span{Vector3d})"/>). Without a node selection,
/// <c>positions</c> rebuild from these alone: a joint's world transform is its parent's times <c>T * R</c>, an End Site's its
/// parent's times its OFFSET. Values are float64, indices int64, flags uint8.
/// </para>
/// <para>
/// Memory stays bounded whatever the take's length. When <see cref="IFrameSink.Begin"/> is told the frame count (a strict reader's
/// declared count, clamped by the range), the <c>.npy</c> (and the archive's <c>positions</c>) stream straight out; otherwise (a
/// lenient reader's file may end early) their rows wait in temporary files in the system's temporary folder (<c>TMPDIR</c>; see
/// <see cref="NpzStreamedArray"/>) and are copied behind a header with the true count. In the archive, where each array is one
/// contiguous entry, the other growing arrays also go straight to their places when the count is told and the output is a file
/// (<see cref="NpzWriter.WritesInPlace"/>); otherwise they wait in such files and the output is written forward only (a pipe will
/// do). The output is flushed, not closed; <see cref="Dispose"/> removes the temporary files.
/// </para>
/// </remarks>
public sealed class NumpyFrameSink : IFrameSink, ISampledPoseSink, IParallelFrameSink
{
    private readonly Stream _destination;
    private readonly NumpyWriteOptions _options;
    private SampledFrameSource? _poses;
    private ForwardKinematics? _kinematics;
    private int[] _nodes = [];
    private int[] _joints = [];
    private Vector3d[] _positions = [];
    private Quaterniond[] _rotations = [];
    private double[] _positionRow = [];
    private double[] _rotationRow = [];
    private double[] _translationRow = [];
    private NpzWriter? _npz;
    private Stream? _entry;
    private NpyWriter? _positionArray;
    private NpzStreamedArray? _positionRows;
    private NpzStreamedArray? _rotationRows;
    private NpzTakeRows? _takeRows;
    private Vector3d[] _translations = [];
    private bool _begun;

    /// <summary>Creates the sink.</summary>
    /// <param name="destination">The stream written to, forward only; it is left open (the sink only borrows it).</param>
    /// <param name="options">Array or archive, nodes, translation mode, quaternion order, compression; the positions' <c>.npy</c> of every node when null.</param>
    /// <exception cref="ArgumentNullException"><paramref name="destination"/> is null.</exception>
    public NumpyFrameSink(Stream destination, NumpyWriteOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(destination);
        _destination = destination;
        _options = options ?? new NumpyWriteOptions();
        Archive = _options.Archive;
    }

    /// <summary>Whether the sink writes the <c>.npz</c> archive (else the positions' <c>.npy</c>).</summary>
    public bool Archive { get; }

    /// <summary>The frames written so far.</summary>
    public int FramesWritten { get; private set; }

    void ISampledPoseSink.UsePoses(SampledFrameSource poses) => _poses = poses;

    /// <inheritdoc/>
    /// <exception cref="ArgumentNullException"><paramref name="skeleton"/> or <paramref name="sourceName"/> is null.</exception>
    /// <exception cref="ArgumentException">The options select nodes of another skeleton, or the sampled source that feeds the sink is of another skeleton.</exception>
    /// <exception cref="InvalidOperationException">The sink has begun already.</exception>
    /// <exception cref="IOException">The output or a temporary file cannot be written.</exception>
    public void Begin(BvhSkeleton skeleton, double frameTime, string sourceName, int? frameCount)
    {
        ArgumentNullException.ThrowIfNull(skeleton);
        ArgumentNullException.ThrowIfNull(sourceName);
        if (_begun)
        {
            throw new InvalidOperationException("The sink has begun already.");
        }

        if (_poses is not null && !ReferenceEquals(_poses.Skeleton, skeleton))
        {
            throw new ArgumentException("The sink is fed by another source than the sampled one it was made with.", nameof(skeleton));
        }

        _begun = true;
        NodeSelection selection = BvhPositionWriter.Selection(skeleton, _options.Nodes);
        _nodes = selection.IndexArray;
        _joints = NpzSkeleton.Joints(skeleton, selection);
        _kinematics = _poses is null ? new ForwardKinematics(skeleton, _options.TranslationMode) : null;
        _positions = new Vector3d[skeleton.Joints.Count];
        _positionRow = new double[_nodes.Length * 3];
        long[] positionsShape = [frameCount ?? 0, _nodes.Length, 3];
        if (!Archive)
        {
            if (frameCount is null)
            {
                _positionRows = new NpzStreamedArray("positions", NpyDataType.Float64, positionsShape.AsSpan(1));
            }
            else
            {
                _positionArray = NpyWriter.Create(_destination, NpyDataType.Float64, positionsShape);
            }

            return;
        }

        _rotations = new Quaterniond[skeleton.Joints.Count];
        _translations = new Vector3d[skeleton.Joints.Count];
        _rotationRow = new double[_joints.Length * 4];
        _translationRow = new double[_joints.Length * 3];
        _npz = new NpzWriter(_destination, _options.Compression);
        NpzSkeleton.Write(_npz, skeleton, selection, frameTime);
        _npz.WriteArray("quaternion_order", NpyDataType.Unicode(4), [], writer => writer.Write(_options.QuaternionOrder == QuaternionOrder.Wxyz ? "wxyz" : "xyzw"));
        if (frameCount is not int rows)
        {
            _positionRows = _npz.AddStreamedArray("positions", [_nodes.Length, 3]);
            _rotationRows = _npz.AddStreamedArray("local_rotations", [_joints.Length, 4]);
        }
        else
        {
            // Positions stream straight into their entry; the other arrays go to their places too when the archive is written in
            // place (a file), else they wait in temporary files.
            (_entry, _positionArray) = _npz.OpenArray("positions", NpyDataType.Float64, positionsShape);
            _rotationRows = _npz.AddStreamedArray("local_rotations", NpyDataType.Float64, [_joints.Length, 4], rows);
        }

        _takeRows = new NpzTakeRows(_npz, _joints, frameCount);
    }

    /// <inheritdoc/>
    /// <exception cref="InvalidOperationException"><see cref="Begin"/> was not called, or more frames came than it was told.</exception>
    /// <exception cref="BvhOverflowException">A position or the time is not finite.</exception>
    /// <exception cref="IOException">The output or a temporary file cannot be written.</exception>
    public void WriteFrame(int index, double time, ReadOnlySpan<double> values)
    {
        if (!_begun)
        {
            throw new InvalidOperationException("Begin was not called.");
        }

        BvhOverflowException.CheckTime(time, index);
        if (_poses is not null)
        {
            _poses.ComputePositions(_positions);
            if (Archive)
            {
                _poses.ComputeLocalRotations(_rotations);
                _poses.ComputeLocalTranslations(_translations);
            }
        }
        else
        {
            if (Archive)
            {
                _kinematics!.ComputePositionsAndLocalRotations(values, _positions, _rotations);
                _kinematics.ComputeLocalTranslations(values, _translations);
            }
            else
            {
                _kinematics!.ComputePositions(values, _positions);
            }
        }

        PositionRow(_nodes, _positions, _positionRow);
        if (Archive)
        {
            RotationRow(_joints, _rotations, _options.QuaternionOrder == QuaternionOrder.Wxyz, _rotationRow);
            TranslationRow(_joints, _translations, _translationRow);
        }

        WriteRows(time, _positionRow, _rotationRow, _translationRow);
    }

    /// <inheritdoc/>
    /// <exception cref="InvalidOperationException"><see cref="Begin"/> was not called, or fewer frames came than it was told.</exception>
    /// <exception cref="IOException">The output or a temporary file cannot be written.</exception>
    public void Complete()
    {
        if (!_begun)
        {
            throw new InvalidOperationException("Begin was not called.");
        }

        _positionArray?.Complete();
        _entry?.Dispose();
        _entry = null;
        if (_npz is not null)
        {
            _npz.Complete();
        }
        else if (_positionRows is not null)
        {
            _positionRows.WriteTo(_destination);
        }
    }

    /// <summary>Removes the temporary files; an archive not completed is left unfinished.</summary>
    public void Dispose()
    {
        _entry?.Dispose();
        _entry = null;
        if (_npz is not null)
        {
            _npz.Dispose();
        }
        else
        {
            _positionRows?.Dispose();
        }
    }

    bool IParallelFrameSink.CanFormatFramesApart => _begun && _poses is null;

    long IParallelFrameSink.FormattedFrameBytes => 8L * RecordLength;

    /// <summary>The doubles of one frame's record: the time, the positions' row, then (archive) the rotations' and translations' rows.</summary>
    private int RecordLength => 1 + (3 * _nodes.Length) + (Archive ? 7 * _joints.Length : 0);

    IFrameFormatter IParallelFrameSink.CreateFormatter() => new Formatter(this);

    /// <summary>Puts records made by <see cref="Formatter"/> into the arrays, in frame order, as <see cref="WriteFrame"/> does.</summary>
    void IParallelFrameSink.WriteFormatted(ReadOnlySpan<byte> bytes)
    {
        int positions = 3 * _nodes.Length;
        foreach (ReadOnlySpan<double> record in new FrameRecords(bytes, RecordLength))
        {
            ReadOnlySpan<double> poses = record[(1 + positions)..]; // empty for the .npy
            WriteRows(record[0], record.Slice(1, positions), Archive ? poses[..(4 * _joints.Length)] : default, Archive ? poses[(4 * _joints.Length)..] : default);
        }
    }

    /// <summary>Writes one frame's rows: the same for <see cref="WriteFrame"/> and the formatted records.</summary>
    private void WriteRows(double time, ReadOnlySpan<double> positionRow, ReadOnlySpan<double> rotationRow, ReadOnlySpan<double> translationRow)
    {
        if (_positionArray is not null)
        {
            _positionArray.Write(positionRow);
        }
        else
        {
            _positionRows!.WriteRow(positionRow);
        }

        if (Archive)
        {
            _rotationRows!.WriteRow(rotationRow);
            _takeRows!.WriteRow(time, translationRow);
        }

        FramesWritten++;
    }

    private static void PositionRow(int[] nodes, ReadOnlySpan<Vector3d> positions, Span<double> row)
    {
        for (int k = 0; k < nodes.Length; k++)
        {
            Vector3d p = positions[nodes[k]];
            (row[3 * k], row[(3 * k) + 1], row[(3 * k) + 2]) = (p.X, p.Y, p.Z);
        }
    }

    private static void RotationRow(int[] joints, ReadOnlySpan<Quaterniond> rotations, bool wxyz, Span<double> row)
    {
        for (int k = 0; k < joints.Length; k++)
        {
            Quaterniond q = rotations[joints[k]];
            Span<double> target = row.Slice(4 * k, 4);
            (target[0], target[1], target[2], target[3]) = wxyz ? (q.W, q.X, q.Y, q.Z) : (q.X, q.Y, q.Z, q.W);
        }
    }

    private static void TranslationRow(int[] joints, ReadOnlySpan<Vector3d> translations, Span<double> row)
    {
        for (int k = 0; k < joints.Length; k++)
        {
            Vector3d t = translations[joints[k]];
            (row[3 * k], row[(3 * k) + 1], row[(3 * k) + 2]) = (t.X, t.Y, t.Z);
        }
    }

    /// <summary>One worker's forward kinematics and buffers: each frame evaluated into a record of doubles.</summary>
    private sealed class Formatter(NumpyFrameSink sink) : IFrameFormatter
    {
        private readonly ForwardKinematics _kinematics = new(sink._kinematics!.Skeleton, sink._options.TranslationMode);
        private readonly Vector3d[] _positions = new Vector3d[sink._positions.Length];
        private readonly Quaterniond[] _rotations = new Quaterniond[sink._positions.Length];
        private readonly Vector3d[] _translations = new Vector3d[sink._positions.Length];
        private readonly double[] _record = new double[sink.RecordLength];

        public void Format(int index, double time, ReadOnlySpan<double> values, Utf8Buffer output)
        {
            BvhOverflowException.CheckTime(time, index);
            if (sink.Archive)
            {
                _kinematics.ComputePositionsAndLocalRotations(values, _positions, _rotations);
            }
            else
            {
                _kinematics.ComputePositions(values, _positions);
            }

            int positions = 3 * sink._nodes.Length;
            _record[0] = time;
            PositionRow(sink._nodes, _positions, _record.AsSpan(1, positions));
            if (sink.Archive)
            {
                _kinematics.ComputeLocalTranslations(values, _translations);
                RotationRow(sink._joints, _rotations, sink._options.QuaternionOrder == QuaternionOrder.Wxyz, _record.AsSpan(1 + positions, 4 * sink._joints.Length));
                TranslationRow(sink._joints, _translations, _record.AsSpan(1 + positions + (4 * sink._joints.Length)));
            }

            output.Append(MemoryMarshal.AsBytes(_record.AsSpan()));
        }
    }
}
