using System.Runtime.InteropServices;
using BvhAnimator.Internal;
using BvhAnimator.Numpy;
using BvhAnimator.Rotations;

namespace BvhAnimator.Features;

/// <summary>
/// The features sink: per frame, every node's world and root-relative position, velocity and acceleration, the feet's contacts
/// and the root's trajectory, with the complete skeleton, as a NumPy <c>.npz</c> archive or a CSV (<see cref="FeaturesWriteOptions"/>).
/// </summary>
/// <remarks>
/// <para>
/// Feed it with <see cref="FramePipeline.Run"/>, or let <see cref="FrameWriter"/> do it:
/// <c>FrameWriter.WriteFile(FrameSource.FromReader(reader), "take.npz", new FeaturesWriteOptions())</c>. Each frame is evaluated once
/// with <see cref="ForwardKinematics"/> in <see cref="FeaturesWriteOptions.TranslationMode"/>. Nodes are every joint and End Site,
/// in HIERARCHY order (N of them); <c>dt</c> is the source's frame time; F is the number of frames written.
/// </para>
/// <para>
/// Differences: interior frames use central differences, velocity <c>(x[t+1] - x[t-1]) / (2 dt)</c> and acceleration
/// <c>(x[t+1] - 2 x[t] + x[t-1]) / dt²</c>; the first and last frames take the one-sided velocities <c>(x[1] - x[0]) / dt</c> and
/// <c>(x[F-1] - x[F-2]) / dt</c>, and the acceleration of the nearest interior frame. With one frame both are 0; with two,
/// the acceleration is 0. Units: file units per second and per second squared. A frame is written once the frame after it has
/// arrived (the first once the third has, for its acceleration), so the sink holds three frames' positions, whatever the length.
/// </para>
/// <para>
/// Contacts: for each foot (<see cref="FeaturesWriteOptions.Feet"/>, <see cref="FeaturesWriteOptions.FeetPatterns"/>, or
/// <see cref="DefaultFeet"/>), 1 while its height (its world coordinate along <see cref="FeaturesWriteOptions.Up"/>, from 0) is
/// below <see cref="ContactHeight"/> and its speed (the length of its velocity) below <see cref="ContactSpeed"/>, else 0. The
/// thresholds default to <see cref="FeaturesWriteOptions.DefaultContactHeightFraction"/> of the <see cref="RestHeight"/> and
/// <see cref="FeaturesWriteOptions.DefaultContactSpeedFraction"/> of it per second.
/// </para>
/// <para>
/// <b>Archive</b> (<see cref="FeaturesFormat.Npz"/>): the skeleton, <c>names</c>, <c>parents</c>, <c>offsets</c>, <c>is_end_site</c>,
/// <c>rotation_nodes</c>, <c>rotation_orders</c>, <c>frame_time</c>, as every archive (<see cref="NumpyFrameSink"/>); <c>quaternion_order</c>
/// (<c>&lt;U4</c> scalar); <c>edges</c> (int64 [E, 2], (parent, child) node indices for every node with a parent); <c>mirror_pairs</c>
/// (int64 [P, 2], the partners of <see cref="MirrorPairs"/>, End Sites included, each pair once, lower index first, no node with
/// itself); <c>contact_names</c> (<c>&lt;U<i>n</i></c> [K], the feet's <see cref="BvhJoint.UniqueName"/>s); then float64
/// <c>positions</c> [F, N, 3] (world), <c>root_relative_positions</c> [F, N, 3] (minus the first root's world position, world axes),
/// <c>velocities</c> and <c>accelerations</c> [F, N, 3]; uint8 <c>contacts</c> [F, K]; float64 <c>root_trajectory</c> [F, 4] (the
/// first root's two horizontal coordinates and its unwrapped heading in degrees, as <see cref="RootMotion"/> measures them, and its
/// planar speed: the length of the velocity of those two coordinates, by the differences above); <c>local_rotations</c> [F, J, 4]
/// (unit quaternions in <see cref="FeaturesWriteOptions.QuaternionOrder"/>), <c>times</c> [F] and <c>local_translations</c> [F, J, 3],
/// from which the positions rebuild. Memory stays bounded: written to a file with the frame count known, every growing array is
/// filled in place (<see cref="NpzWriter.WritesInPlace"/>); otherwise each waits in a temporary file (<see cref="NpzStreamedArray"/>)
/// until <see cref="Complete"/>, and the disk holds the rows once meanwhile.
/// </para>
/// <para>
/// <b>CSV</b> (<see cref="FeaturesFormat.Csv"/>): the header <c>frame,time,node,x,y,z,rel_x,rel_y,rel_z,vx,vy,vz,ax,ay,az,contact</c>,
/// then one row per frame and node (F * N rows): the frame's 0-based number, its time in seconds, the node's name, and the values
/// above with <see cref="FeaturesWriteOptions.Precision"/> decimals; <c>contact</c> is 0 or 1 for a foot, empty for the other nodes.
/// </para>
/// </remarks>
public sealed class FeaturesFrameSink : IFrameSink, IParallelFrameSink
{
    private readonly Stream _destination;
    private readonly FeaturesWriteOptions _options;
    private readonly Slot[] _window = [new(), new(), new()];
    private RootMotion? _rootMotion;
    private IFeatureWriter? _writer;
    private FeatureFrame? _frame;
    private Evaluator? _evaluator;
    private double[] _record = [];
    private int[] _joints = [];
    private Vector3d[] _lastAcceleration = [];
    private (double X, double Y) _centralRoot;
    private int[] _feet = [];
    private BvhSkeleton? _skeleton;
    private double _dt;
    private int _received;
    private bool _begun;

    /// <summary>Creates the sink.</summary>
    /// <param name="destination">The stream written to, forward only; it is left open (the sink only borrows it).</param>
    /// <param name="options">Format, feet, thresholds, up axis...; the archive with the default feet and thresholds when null.</param>
    /// <exception cref="ArgumentNullException"><paramref name="destination"/> is null.</exception>
    public FeaturesFrameSink(Stream destination, FeaturesWriteOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(destination);
        _destination = destination;
        _options = options ?? new FeaturesWriteOptions();
    }

    /// <summary>The feet whose contacts are written, resolved by <see cref="Begin"/>: the options' or the default ones; null before.</summary>
    public NodeSelection? Feet { get; private set; }

    /// <summary>The rest pose's extent along the up axis (the highest minus the lowest rest world position of all nodes), set by <see cref="Begin"/>.</summary>
    public double RestHeight { get; private set; }

    /// <summary>The contact height in force, in file units, set by <see cref="Begin"/>.</summary>
    public double ContactHeight { get; private set; }

    /// <summary>The contact speed in force, in file units per second, set by <see cref="Begin"/>.</summary>
    public double ContactSpeed { get; private set; }

    /// <summary>The frames written so far.</summary>
    public int FramesWritten { get; private set; }

    /// <summary>
    /// The default feet of <paramref name="skeleton"/>: on each side (left and right, as the mirror partner rule of
    /// <see cref="MirrorPairs"/> tells them: a node that is its own partner has no side), the lowest node in the rest pose along
    /// <paramref name="up"/> among the End Sites of joints whose names contain <c>toe</c>, <c>foot</c> or <c>ankle</c> (any case);
    /// of equal heights the first in HIERARCHY order.
    /// </summary>
    /// <param name="skeleton">The skeleton.</param>
    /// <param name="up">The up axis.</param>
    /// <returns>At most two End Sites, in HIERARCHY order; empty when none qualifies.</returns>
    /// <exception cref="ArgumentNullException"><paramref name="skeleton"/> is null.</exception>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="up"/> is not a defined axis.</exception>
    public static NodeSelection DefaultFeet(BvhSkeleton skeleton, UpAxis up = UpAxis.Y)
    {
        ArgumentNullException.ThrowIfNull(skeleton);
        return FootFinder.Find(skeleton, Guard.Defined(up));
    }

    /// <summary>The rest height of <paramref name="skeleton"/>: the highest minus the lowest rest world position (every rotation the identity, every node at its OFFSET) of all nodes along <paramref name="up"/>.</summary>
    /// <param name="skeleton">The skeleton.</param>
    /// <param name="up">The up axis.</param>
    /// <returns>The extent, in file units, 0 or more.</returns>
    /// <exception cref="ArgumentNullException"><paramref name="skeleton"/> is null.</exception>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="up"/> is not a defined axis.</exception>
    public static double RestHeightOf(BvhSkeleton skeleton, UpAxis up = UpAxis.Y)
    {
        ArgumentNullException.ThrowIfNull(skeleton);
        Guard.Defined(up);
        double[] heights = [.. GltfBoneMesh.RestPositions(skeleton.Joints).Select(p => FootFinder.Height(p, up))];
        return heights.Length == 0 ? 0.0 : heights.Max() - heights.Min();
    }

    /// <inheritdoc/>
    /// <exception cref="ArgumentNullException"><paramref name="skeleton"/> or <paramref name="sourceName"/> is null.</exception>
    /// <exception cref="ArgumentException">The options' feet are of another skeleton, or both <see cref="FeaturesWriteOptions.Feet"/> and <see cref="FeaturesWriteOptions.FeetPatterns"/> are given.</exception>
    /// <exception cref="KeyNotFoundException">A pattern of <see cref="FeaturesWriteOptions.FeetPatterns"/> matches no node.</exception>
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

        Feet = ResolveFeet(skeleton);
        _begun = true;
        _skeleton = skeleton;
        _dt = frameTime;
        _feet = Feet.IndexArray;
        int n = skeleton.Joints.Count;
        RestHeight = RestHeightOf(skeleton, _options.Up);
        ContactHeight = _options.ContactHeight ?? (FeaturesWriteOptions.DefaultContactHeightFraction * RestHeight);
        ContactSpeed = _options.ContactSpeed ?? (FeaturesWriteOptions.DefaultContactSpeedFraction * RestHeight);
        _rootMotion = new RootMotion(skeleton, _options.Up, _options.TranslationMode);
        _lastAcceleration = new Vector3d[n];
        foreach (Slot slot in _window)
        {
            slot.Positions = new Vector3d[n];
        }

        _frame = new FeatureFrame(n, _feet.Length);
        _writer = _options.Format == FeaturesFormat.Csv
            ? new FeaturesCsvWriter(_destination, skeleton, _feet, _options.Precision)
            : new FeaturesNpzWriter(_destination, skeleton, frameTime, _feet, _options, frameCount);
        _joints = _writer.WritesPoses ? NpzSkeleton.Joints(skeleton, NodeSelection.All(skeleton)) : [];
        _evaluator = new Evaluator(this);
        _record = new double[RecordLength];
    }

    /// <inheritdoc/>
    /// <exception cref="InvalidOperationException"><see cref="Begin"/> was not called.</exception>
    /// <exception cref="BvhOverflowException">A position, the time, or a velocity or acceleration (a frame time of 0) is not finite.</exception>
    /// <exception cref="IOException">The output or a temporary file cannot be written.</exception>
    public void WriteFrame(int index, double time, ReadOnlySpan<double> values)
    {
        if (!_begun)
        {
            throw new InvalidOperationException("Begin was not called.");
        }

        _evaluator!.Evaluate(index, time, values, _record);
        Step(_record);
    }

    /// <inheritdoc/>
    /// <exception cref="InvalidOperationException"><see cref="Begin"/> was not called.</exception>
    /// <exception cref="BvhOverflowException">A velocity is not finite (a frame time of 0).</exception>
    /// <exception cref="IOException">The output or a temporary file cannot be written.</exception>
    public void Complete()
    {
        if (!_begun)
        {
            throw new InvalidOperationException("Begin was not called.");
        }

        FeatureFrame frame = _frame!;
        if (_received == 1)
        {
            Array.Clear(frame.Velocities);
            Array.Clear(frame.Accelerations);
            Emit(At(0), (0.0, 0.0), copyAcceleration: false);
        }
        else if (_received == 2)
        {
            Array.Clear(_lastAcceleration);
            Emit(At(0), OneSided(At(0), At(1)), copyAcceleration: true);
            Emit(At(1), OneSided(At(0), At(1)), copyAcceleration: true);
        }
        else if (_received > 2)
        {
            Emit(At(_received - 1), OneSided(At(_received - 2), At(_received - 1)), copyAcceleration: true);
        }

        _writer!.Complete();
    }

    /// <summary>Removes the temporary files; an archive not completed is left unfinished.</summary>
    public void Dispose() => _writer?.Dispose();

    bool IParallelFrameSink.CanFormatFramesApart => _begun;

    long IParallelFrameSink.FormattedFrameBytes => 8L * RecordLength;

    /// <summary>
    /// The doubles of one frame's record, what depends on that frame alone: its index and time, every node's world position
    /// (3 per node), the root's <see cref="RootMotion"/> sample before unwrapping (3), then, when the writer writes poses, the
    /// joints' rotation row (4 per joint) and translation row (3 per joint).
    /// </summary>
    private int RecordLength => 2 + (3 * _window[0].Positions.Length) + 3 + (7 * _joints.Length);

    IFrameFormatter IParallelFrameSink.CreateFormatter() => new Evaluator(this);

    /// <summary>Takes records made by <see cref="Evaluator"/> on the workers, in frame order, through <see cref="Step"/>, as <see cref="WriteFrame"/> does.</summary>
    void IParallelFrameSink.WriteFormatted(ReadOnlySpan<byte> bytes)
    {
        foreach (ReadOnlySpan<double> record in new FrameRecords(bytes, RecordLength))
        {
            Step(record);
        }
    }

    private Slot At(int received) => _window[received % 3];

    /// <summary>
    /// The sequential part of one frame, for both paths: its record (<see cref="RecordLength"/>) into the window, its pose to the
    /// writer, the heading unwrapped, and the frames whose neighbours are now known written.
    /// </summary>
    private void Step(ReadOnlySpan<double> record)
    {
        int n = _window[0].Positions.Length;
        Slot slot = _window[_received % 3];
        slot.Index = (int)record[0];
        slot.Time = record[1];
        ReadOnlySpan<double> positions = record.Slice(2, 3 * n);
        for (int i = 0; i < n; i++)
        {
            slot.Positions[i] = new Vector3d(positions[3 * i], positions[(3 * i) + 1], positions[(3 * i) + 2]);
        }

        ReadOnlySpan<double> root = record.Slice(2 + (3 * n), 3);
        slot.Root = _rootMotion!.Unwrap(new RootMotionSample(root[0], root[1], root[2]));
        ReadOnlySpan<double> pose = record[(5 + (3 * n))..];
        _writer!.WritePose(slot.Time, pose[..(4 * _joints.Length)], pose[(4 * _joints.Length)..]);
        _received++;
        if (_received >= 3)
        {
            // The frame before this one is interior: central differences; the first waits for the second's acceleration.
            Slot before = At(_received - 3);
            Slot middle = At(_received - 2);
            if (_received == 3)
            {
                Central(before, middle, slot); // the second frame's acceleration is the first's
                Emit(before, OneSided(before, middle), copyAcceleration: true);
            }

            Central(before, middle, slot);
            Emit(middle, null, copyAcceleration: false);
        }
    }

    /// <exception cref="ArgumentException">The options' feet are of another skeleton, or given twice.</exception>
    private NodeSelection ResolveFeet(BvhSkeleton skeleton)
    {
        if (_options.Feet is not null && _options.FeetPatterns is not null)
        {
            throw new ArgumentException("Give the feet as a NodeSelection or as patterns, not both.", nameof(skeleton));
        }

        if (_options.Feet is NodeSelection feet)
        {
            return ReferenceEquals(feet.Skeleton, skeleton) ? feet : throw new ArgumentException("The feet are nodes of another skeleton.", nameof(skeleton));
        }

        return _options.FeetPatterns is string patterns ? NodeSelection.Parse(skeleton, patterns) : DefaultFeet(skeleton, _options.Up);
    }

    /// <summary>The interior frame <paramref name="middle"/>'s velocities and accelerations into the frame buffer (and kept for the last frame), and its root's horizontal velocity.</summary>
    private void Central(Slot before, Slot middle, Slot after)
    {
        FeatureFrame frame = _frame!;
        double twoDt = 2.0 * _dt;
        double dt2 = _dt * _dt;
        for (int i = 0; i < frame.Velocities.Length; i++)
        {
            Vector3d p = before.Positions[i];
            Vector3d c = middle.Positions[i];
            Vector3d n = after.Positions[i];
            frame.Velocities[i] = (n - p) / twoDt;
            frame.Accelerations[i] = (n - (2.0 * c) + p) / dt2;
        }

        frame.Accelerations.CopyTo(_lastAcceleration, 0);
        _centralRoot = ((after.Root.First - before.Root.First) / twoDt, (after.Root.Second - before.Root.Second) / twoDt);
    }

    /// <summary>The one-sided velocities from <paramref name="from"/> to <paramref name="to"/> into the frame buffer; the root's horizontal velocity returned.</summary>
    private (double, double) OneSided(Slot from, Slot to)
    {
        FeatureFrame frame = _frame!;
        for (int i = 0; i < frame.Velocities.Length; i++)
        {
            frame.Velocities[i] = (to.Positions[i] - from.Positions[i]) / _dt;
        }

        return ((to.Root.First - from.Root.First) / _dt, (to.Root.Second - from.Root.Second) / _dt);
    }

    /// <summary>
    /// Writes <paramref name="slot"/>'s frame with the velocities in the frame buffer and the root's horizontal velocity
    /// <paramref name="rootVelocity"/> (null: the central one); with <paramref name="copyAcceleration"/>, the accelerations
    /// are the last interior frame's (zero when there is none).
    /// </summary>
    private void Emit(Slot slot, (double X, double Y)? rootVelocity, bool copyAcceleration)
    {
        FeatureFrame frame = _frame!;
        if (copyAcceleration)
        {
            _lastAcceleration.CopyTo(frame.Accelerations, 0);
        }

        (double vx, double vy) = rootVelocity ?? _centralRoot;
        frame.Index = slot.Index;
        frame.Time = slot.Time;
        frame.Positions = slot.Positions;
        frame.Root = slot.Positions[_skeleton!.Root.Index];
        for (int i = 0; i < frame.Velocities.Length; i++)
        {
            if (!double.IsFinite(frame.Velocities[i].LengthSquared) || !double.IsFinite(frame.Accelerations[i].LengthSquared))
            {
                throw new BvhOverflowException(null, slot.Index, _skeleton.Joints[i].UniqueName, "velocity or acceleration (is the frame time 0?)");
            }
        }

        for (int k = 0; k < _feet.Length; k++)
        {
            int foot = _feet[k];
            bool low = FootFinder.Height(slot.Positions[foot], _options.Up) < ContactHeight;
            bool slow = frame.Velocities[foot].Length < ContactSpeed;
            frame.Contacts[k] = low && slow ? (byte)1 : (byte)0;
        }

        frame.Trajectory[0] = slot.Root.First;
        frame.Trajectory[1] = slot.Root.Second;
        frame.Trajectory[2] = slot.Root.HeadingDegrees;
        frame.Trajectory[3] = Math.Sqrt((vx * vx) + (vy * vy));
        _writer!.WriteFeatures(frame);
        FramesWritten++;
    }

    /// <summary>
    /// What one frame needs of forward kinematics, into its record of doubles (<see cref="RecordLength"/>): the sink's own for
    /// <see cref="WriteFrame"/>, and one per worker of the block pipeline, each with its own kinematics and buffers.
    /// </summary>
    private sealed class Evaluator : IFrameFormatter
    {
        private readonly ForwardKinematics _kinematics;
        private readonly RootMotion _rootMotion;
        private readonly int[] _joints;
        private readonly bool _wxyz;
        private readonly Vector3d[] _positions;
        private readonly Quaterniond[] _rotations;
        private readonly Vector3d[] _translations;
        private readonly double[] _record;

        public Evaluator(FeaturesFrameSink sink)
        {
            BvhSkeleton skeleton = sink._skeleton!;
            int n = skeleton.Joints.Count;
            _kinematics = new ForwardKinematics(skeleton, sink._options.TranslationMode);
            _rootMotion = new RootMotion(skeleton, sink._options.Up, sink._options.TranslationMode);
            _joints = sink._joints;
            _wxyz = sink._options.QuaternionOrder == QuaternionOrder.Wxyz;
            _positions = new Vector3d[n];
            _rotations = new Quaterniond[_joints.Length > 0 ? n : 0];
            _translations = new Vector3d[_joints.Length > 0 ? n : 0];
            _record = new double[sink.RecordLength];
        }

        public void Format(int index, double time, ReadOnlySpan<double> values, Utf8Buffer output)
        {
            Evaluate(index, time, values, _record);
            output.Append(MemoryMarshal.AsBytes(_record.AsSpan()));
        }

        /// <summary>Evaluates one frame into <paramref name="record"/>.</summary>
        /// <exception cref="BvhOverflowException">The time or a position is not finite.</exception>
        public void Evaluate(int index, double time, ReadOnlySpan<double> values, Span<double> record)
        {
            BvhOverflowException.CheckTime(time, index);
            int n = _positions.Length;
            record[0] = index;
            record[1] = time;
            if (_joints.Length == 0)
            {
                _kinematics.ComputePositions(values, _positions);
            }
            else
            {
                _kinematics.ComputePositionsAndLocalRotations(values, _positions, _rotations);
            }

            Span<double> positions = record.Slice(2, 3 * n);
            for (int i = 0; i < n; i++)
            {
                Vector3d p = _positions[i];
                (positions[3 * i], positions[(3 * i) + 1], positions[(3 * i) + 2]) = (p.X, p.Y, p.Z);
            }

            RootMotionSample root = _rootMotion.Sample(values);
            Span<double> rest = record[(2 + (3 * n))..];
            (rest[0], rest[1], rest[2]) = (root.First, root.Second, root.HeadingDegrees);
            if (_joints.Length == 0)
            {
                return;
            }

            _kinematics.ComputeLocalTranslations(values, _translations);
            Span<double> rotations = rest.Slice(3, 4 * _joints.Length);
            Span<double> translations = rest[(3 + (4 * _joints.Length))..];
            for (int k = 0; k < _joints.Length; k++)
            {
                Quaterniond q = _rotations[_joints[k]];
                (rotations[4 * k], rotations[(4 * k) + 1], rotations[(4 * k) + 2], rotations[(4 * k) + 3]) = _wxyz ? (q.W, q.X, q.Y, q.Z) : (q.X, q.Y, q.Z, q.W);
                Vector3d t = _translations[_joints[k]];
                (translations[3 * k], translations[(3 * k) + 1], translations[(3 * k) + 2]) = (t.X, t.Y, t.Z);
            }
        }
    }

    /// <summary>One frame of the window.</summary>
    private sealed class Slot
    {
        public int Index { get; set; }

        public double Time { get; set; }

        public Vector3d[] Positions { get; set; } = [];

        public RootMotionSample Root { get; set; }
    }
}
