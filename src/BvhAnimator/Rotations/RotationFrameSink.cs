using BvhAnimator.Internal;
using BvhAnimator.Numpy;

namespace BvhAnimator.Rotations;

/// <summary>The rotations sink: evaluates each frame's local and/or world rotations with <see cref="ForwardKinematics"/> and writes them as quaternions, Euler angles, 3x3 matrices, 6D or axis-angle, in text, CSV, JSON or a NumPy <c>.npz</c> (<see cref="RotationWriteOptions"/>).</summary>
/// <remarks>
/// <para>
/// Feed it with <see cref="FramePipeline.Run"/>, or let <see cref="FrameWriter"/> do it with a <see cref="RotationWriteOptions"/>.
/// Rotations do not depend on position channels, so there is no translation mode; each frame is written with its index and time
/// (<c>Index * FrameTime</c> seconds).
/// </para>
/// <para>
/// Joints only: End Sites have no rotation channels (an End Site's world rotation is its parent's), so they are left out
/// of any selection's rotations (the npz's skeleton keeps them). Rows follow HIERARCHY order; with <see cref="RotationSpace.Both"/> each joint's local row comes
/// before its world row. Frames are 0-based, times in seconds; the text formats' numbers use the invariant culture and
/// <see cref="RotationWriteOptions.Precision"/> decimals, and a value that rounds to zero has no minus sign.
/// </para>
/// <para>
/// Local is the <c>R</c> of <c>M = T * R</c>: the rotation channels composed in CHANNELS order, so
/// <c>Zrotation Xrotation Yrotation</c> is <c>R = Rz * Rx * Ry</c> for column vectors <c>p' = R * p</c>. World is
/// <c>parent world * local</c>, the rotation block of <c>M'</c>; neither depends on position channels or OFFSETs.
/// Quaternions are written with <c>w &gt;= 0</c>. Euler angles are in degrees, written by axis (<c>rx, ry, rz</c>: the
/// angles about X, Y and Z) with the order they compose in; the first and third are in (-180, 180], the middle one in
/// [-90, 90], and in gimbal lock (middle angle ±90) the third is 0 and the first carries the rest. Matrices are row by row.
/// 6D (<see cref="RotationRepresentation.SixD"/>) is the same matrix's first two columns, column by column. Axis-angle
/// (<see cref="RotationRepresentation.AxisAngle"/>) is the unit axis times the angle in radians, the angle in [0, π], from the
/// quaternion with <c>w &gt;= 0</c>; at π (within 2e-15 rad) the axis's largest component (the first of equals) is positive.
/// </para>
/// <para>
/// CSV: header <c>frame,time,joint,space,</c> then <c>qw,qx,qy,qz</c> (or <c>qx,qy,qz,qw</c>), <c>order,rx,ry,rz</c>,
/// <c>r11,...,r33</c>, <c>r00,r10,r20,r01,r11,r21</c> (6D) or <c>ax,ay,az</c> (axis-angle). JSON: <c>{"source", "frameTime", "joints", "parents", "representation", "components", "spaces",
/// ["eulerOrders",] "frames": [{"frame", "time", "local": [[...], ...], "world": [[...], ...]}]}</c>.
/// Text: a legend line, then per frame <c>Frame N (t = S s)</c> and one aligned line per joint and space.
/// </para>
/// <para>
/// <see cref="RotationFormat.Npz"/>: a NumPy archive (<see cref="NpzWriter"/>, entries stored) holding, in this order, the
/// complete skeleton of the selected nodes (every node by default), joints AND End Sites in HIERARCHY order, as every archive
/// carries it: <c>names</c> (<c>&lt;U<i>n</i></c> [N], <see cref="BvhJoint.UniqueName"/>), <c>parents</c> (int64 [N], the index in
/// <c>names</c> of the nearest selected ancestor, -1 for none), <c>offsets</c> (float64 [N, 3]), <c>is_end_site</c> (uint8 [N]);
/// over the J joints among them, <c>rotation_nodes</c> (int64 [J], each one's index in <c>names</c>: row <c>k</c> of every per-joint
/// array is node <c>rotation_nodes[k]</c>) and <c>rotation_orders</c> (<c>&lt;U3</c> [J], the rotation channels' axes in CHANNELS
/// order); <c>frame_time</c> (float64 scalar, the source's seconds per frame). Then <c>representation</c> (string scalar:
/// <c>quaternion</c>, <c>euler</c>, <c>matrix</c>, <c>6d</c> or <c>axis-angle</c>); <c>components</c> (strings: the CSV's column
/// names, such as <c>qw, qx, qy, qz</c>); <c>euler_orders</c> (<c>&lt;U3</c> [J], with Euler angles only); <c>quaternion_order</c>
/// (<c>&lt;U4</c> scalar, <c>wxyz</c> or <c>xyzw</c>, with quaternions only); <c>frames</c> (int64 [F], each row's 0-based frame
/// number, so a range that starts later starts there); then <c>local_rotations</c> and/or <c>world_rotations</c> (float64, as
/// <see cref="RotationWriteOptions.Space"/> says): quaternions <c>[F, J, 4]</c> in <see cref="RotationWriteOptions.QuaternionOrder"/>
/// with <c>w &gt;= 0</c>, Euler angles <c>[F, J, 3]</c> in degrees by axis (<c>rx, ry, rz</c>) in the orders of <c>euler_orders</c>,
/// matrices <c>[F, J, 3, 3]</c> with <c>[f, k, row, column]</c>, 6D <c>[F, J, 6]</c>, axis-angle <c>[F, J, 3]</c> in radians; then
/// <c>times</c> (float64 [F], each row's time in seconds) and <c>local_translations</c> (float64 [F, J, 3], each joint's translation
/// in its parent: its OFFSET, or its position channels as <see cref="BvhTranslationMode.Replace"/> applies them). Without a
/// selection, positions rebuild from <c>offsets</c>, <c>local_translations</c> and quaternion <c>local_rotations</c> alone: a
/// joint's world transform is its parent's times <c>T * R</c>, an End Site's its parent's times its OFFSET. The numbers are those
/// the CSV rounds, unrounded: <see cref="RotationWriteOptions.Precision"/> does not apply.
/// Memory stays bounded whatever the take's length: the growing arrays wait in temporary files (see <see cref="NpzStreamedArray"/>)
/// and are copied into the archive by <see cref="Complete"/>.
/// </para>
/// <para>
/// <see cref="Dispose"/> discards an unfinished <c>.npz</c>'s temporary files (the other formats hold none).
/// </para>
/// </remarks>
public sealed class RotationFrameSink : IFrameSink, IParallelFrameSink
{
    private readonly PoseSinkState<RotationWriter, Quaterniond> _state;
    private Vector3d[] _translations = [];
    private int? _frameCount;

    /// <summary>Creates a sink that makes its writer when it begins, for the source's skeleton, frame time and name, and disposes it with itself.</summary>
    /// <param name="destination">The stream written to; flushed by <see cref="Complete"/>, never closed (the sink only borrows it).</param>
    /// <param name="options">What to write; text, local quaternions <c>wxyz</c>, 6 decimals, every joint when null.</param>
    /// <exception cref="ArgumentNullException"><paramref name="destination"/> is null.</exception>
    public RotationFrameSink(Stream destination, RotationWriteOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(destination);
        _state = new((skeleton, frameTime, sourceName) => new RotationWriter(destination, skeleton, frameTime, sourceName, options, rows: _frameCount), BvhTranslationMode.Replace);
    }

    /// <summary>The writer the rotations go to, made by <see cref="Begin"/>.</summary>
    internal RotationWriter Writer => _state.Writer;

    bool IParallelFrameSink.CanFormatFramesApart => Writer.CanFormatFramesApart;

    long IParallelFrameSink.FormattedFrameBytes => Writer.FormattedFrameBytes;

    /// <inheritdoc/>
    /// <exception cref="ArgumentNullException"><paramref name="skeleton"/> or <paramref name="sourceName"/> is null.</exception>
    public void Begin(BvhSkeleton skeleton, double frameTime, string sourceName, int? frameCount)
    {
        _frameCount = frameCount;
        _state.Begin(skeleton, frameTime, sourceName);
        _translations = Writer.NeedsTranslations ? new Vector3d[_state.Kinematics.NodeCount] : [];
    }

    /// <inheritdoc/>
    /// <exception cref="InvalidOperationException"><see cref="Begin"/> was not called.</exception>
    /// <exception cref="BvhOverflowException">The time is not finite.</exception>
    public void WriteFrame(int index, double time, ReadOnlySpan<double> values)
    {
        _state.Kinematics.ComputeLocalRotations(values, _state.Pose);
        if (_translations.Length != 0)
        {
            _state.Kinematics.ComputeLocalTranslations(values, _translations);
        }

        Writer.WriteFrame(index, time, _state.Pose, _translations);
    }

    /// <inheritdoc/>
    public void Complete() => Writer.Complete();

    /// <summary>Disposes the writer the sink made (an unfinished <see cref="RotationFormat.Npz"/>'s temporary files go at once); the stream belongs to the caller and stays open.</summary>
    public void Dispose() => _state.WriterOrNull?.Dispose();

    IFrameFormatter IParallelFrameSink.CreateFormatter() => new Formatter(Writer, _state.WorkerKinematics());

    void IParallelFrameSink.WriteFormatted(ReadOnlySpan<byte> bytes) => Writer.WriteFormatted(bytes);

    /// <summary>One worker's forward kinematics and rotation buffers.</summary>
    private sealed class Formatter(RotationWriter writer, ForwardKinematics kinematics) : IFrameFormatter
    {
        private readonly Quaterniond[] _local = new Quaterniond[kinematics.NodeCount];
        private readonly Vector3d[] _translations = writer.NeedsTranslations ? new Vector3d[kinematics.NodeCount] : [];
        private readonly (Quaterniond[] World, double[] Values) _buffers = writer.CreateFormatBuffers();

        public void Format(int index, double time, ReadOnlySpan<double> values, Utf8Buffer output)
        {
            kinematics.ComputeLocalRotations(values, _local);
            if (_translations.Length != 0)
            {
                kinematics.ComputeLocalTranslations(values, _translations);
            }

            writer.FormatFrame(index, time, _local, _translations, _buffers.World, _buffers.Values, output);
        }
    }
}
