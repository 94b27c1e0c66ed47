using System.Runtime.CompilerServices;
using BvhAnimator.Internal;

namespace BvhAnimator;

/// <summary>Evaluates world transforms and positions of every node of a skeleton for one frame of motion.</summary>
/// <remarks>
/// <para>
/// Per node, the local transform is <c>M = T * R</c>: <c>R</c> is the product of the rotation channels
/// in the order the CHANNELS line lists them (<c>Zrotation Xrotation Yrotation</c> gives
/// <c>R = Rz * Rx * Ry</c>), angles in degrees; <c>T</c> translates by the OFFSET, with position channels
/// replacing or adding to their axes (<see cref="BvhTranslationMode"/>), and is applied after
/// <c>R</c> wherever the position channels sit on the line. The world transform is
/// <c>M' = parent M' * M</c>; a node's position is the translation of <c>M'</c>, so an End Site's
/// position is its parent's <c>M'</c> applied to its OFFSET.
/// </para>
/// <para>
/// Matrices follow <see cref="Matrix4d"/>'s column-vector convention. Buffers are indexed by
/// <see cref="BvhJoint.Index"/> (HIERARCHY order, End Sites included). The span overloads, which take one
/// frame's channel values and a buffer, allocate nothing; the overloads that take only the values return new arrays.
/// Every method takes the frame's values, so one instance serves a whole take (<c>fk.ComputePositions(data.GetFrame(10))</c>),
/// a streamed file (<see cref="BvhReader.ReadFrame"/>) and any frame source alike.
/// An instance keeps a scratch buffer of world transforms (3x4 affine rows), so use one instance per thread.
/// </para>
/// <para>
/// Rotations are also given as unit quaternions (<see cref="ComputeLocalRotations(ReadOnlySpan{double}, Span{Quaterniond})"/>,
/// <see cref="ComputeWorldRotations(ReadOnlySpan{double}, Span{Quaterniond})"/>), and the <c>T</c> of each local
/// transform as a vector (<see cref="ComputeLocalTranslations(ReadOnlySpan{double}, Span{Vector3d})"/>), so a local
/// pose needs no matrix inverse.
/// </para>
/// <para>
/// A world position that overflows a double (an OFFSET near 1e308, say) throws
/// <see cref="BvhOverflowException"/> naming the joint: every writer evaluates through here, so
/// nothing infinite or NaN is ever written. The check costs one addition per coordinate.
/// </para>
/// </remarks>
public sealed partial class ForwardKinematics
{
    private readonly int[] _parents;
    private readonly Vector3d[] _offsets;
    private readonly int[] _channelStart;
    private readonly BvhChannel[][] _channels;
    private const int AffineSize = 12;

    /// <summary>Node i's rotation channels are entries <c>_rotationStart[i]</c> to <c>_rotationStart[i + 1]</c> of <see cref="_rotationChannels"/>.</summary>
    private readonly int[] _rotationStart;

    /// <summary>Every node's rotation channels in listed order, each as its column in the frame times 4 plus its axis (0 to 2).</summary>
    private readonly int[] _rotationChannels;

    private readonly double[] _world;
    private readonly bool _add;

    /// <summary>Prepares evaluation of <paramref name="skeleton"/>.</summary>
    /// <param name="skeleton">The hierarchy.</param>
    /// <param name="translationMode">How position channels combine with OFFSETs; <see cref="BvhTranslationMode.Replace"/> by default.</param>
    public ForwardKinematics(BvhSkeleton skeleton, BvhTranslationMode translationMode = BvhTranslationMode.Replace)
    {
        ArgumentNullException.ThrowIfNull(skeleton);
        if (!Enum.IsDefined(translationMode))
        {
            throw new ArgumentOutOfRangeException(nameof(translationMode), translationMode, "Unknown translation mode.");
        }

        Skeleton = skeleton;
        TranslationMode = translationMode;
        _add = translationMode == BvhTranslationMode.Add;
        int count = skeleton.Joints.Count;
        _parents = skeleton.ParentIndices;
        _offsets = new Vector3d[count];
        _channelStart = new int[count];
        _channels = new BvhChannel[count][];
        for (int i = 0; i < count; i++)
        {
            BvhJoint joint = skeleton.Joints[i];
            _offsets[i] = joint.Offset;
            _channelStart[i] = joint.ChannelOffset;
            _channels[i] = joint.ChannelArray;
        }

        _world = new double[count * AffineSize];
        _rotationStart = new int[count + 1];
        var rotationChannels = new List<int>();
        for (int i = 0; i < count; i++)
        {
            BvhChannel[] channels = _channels[i];
            for (int k = 0; k < channels.Length; k++)
            {
                if (channels[k].IsRotation())
                {
                    rotationChannels.Add(((_channelStart[i] + k) * 4) + channels[k].Axis());
                }
            }

            _rotationStart[i + 1] = rotationChannels.Count;
        }

        _rotationChannels = [.. rotationChannels];
    }

    /// <summary>The skeleton evaluated.</summary>
    public BvhSkeleton Skeleton { get; }

    /// <summary>How position channels combine with OFFSETs.</summary>
    public BvhTranslationMode TranslationMode { get; }

    /// <summary>The number of nodes, End Sites included: the length of every output buffer.</summary>
    public int NodeCount => _parents.Length;

    /// <summary>Computes the local transform <c>M = T * R</c> of one node.</summary>
    /// <param name="frame">One frame's values (<see cref="BvhSkeleton.ChannelCount"/> of them).</param>
    /// <param name="index">The node's <see cref="BvhJoint.Index"/>.</param>
    /// <returns>The node's transform relative to its parent.</returns>
    public Matrix4d ComputeLocalMatrix(ReadOnlySpan<double> frame, int index)
    {
        CheckFrame(frame);
        ArgumentOutOfRangeException.ThrowIfNegative(index);
        ArgumentOutOfRangeException.ThrowIfGreaterThanOrEqual(index, NodeCount);
        Span<double> local = stackalloc double[AffineSize];
        Local<MatrixOnly>(frame, index, local, default);
        return ToMatrix(local);
    }

    /// <summary>Computes every node's world transform <c>M'</c> for one frame.</summary>
    /// <param name="frame">One frame's values (<see cref="BvhSkeleton.ChannelCount"/> of them).</param>
    /// <param name="worldMatrices">Receives <see cref="NodeCount"/> matrices, by <see cref="BvhJoint.Index"/>.</param>
    /// <exception cref="ArgumentException">A buffer is too short.</exception>
    public void ComputeWorldMatrices(ReadOnlySpan<double> frame, Span<Matrix4d> worldMatrices)
    {
        CheckBuffer(worldMatrices.Length, nameof(worldMatrices));

        Evaluate(frame);
        for (int i = 0; i < NodeCount; i++)
        {
            worldMatrices[i] = ToMatrix(_world.AsSpan(i * AffineSize, AffineSize));
        }
    }

    /// <summary>
    /// The world-to-object transform of one node for one frame: the inverse of its world transform
    /// <c>M'</c>, mapping world coordinates into the joint's own frame of reference (the course's
    /// object space).
    /// </summary>
    /// <param name="frame">One frame's values (<see cref="BvhSkeleton.ChannelCount"/> of them), such as <see cref="BvhData.GetFrame(int)"/> of a 0-based frame number.</param>
    /// <param name="index">The node's <see cref="BvhJoint.Index"/>.</param>
    /// <returns><c>M'^-1</c>; <c>ComputeWorldToObject(frame, i).TransformPoint(position of i)</c> is the origin.</returns>
    public Matrix4d ComputeWorldToObject(ReadOnlySpan<double> frame, int index)
    {
        ArgumentOutOfRangeException.ThrowIfNegative(index);
        ArgumentOutOfRangeException.ThrowIfGreaterThanOrEqual(index, NodeCount);
        Evaluate(frame);
        return ToMatrix(_world.AsSpan(index * AffineSize, AffineSize)).RigidInverse();
    }

    /// <summary>Computes every node's world position for one frame.</summary>
    /// <param name="frame">One frame's values (<see cref="BvhSkeleton.ChannelCount"/> of them).</param>
    /// <param name="positions">Receives <see cref="NodeCount"/> positions, by <see cref="BvhJoint.Index"/>.</param>
    /// <exception cref="ArgumentException">A buffer is too short.</exception>
    [MethodImpl(MethodImplOptions.AggressiveOptimization)]
    public void ComputePositions(ReadOnlySpan<double> frame, Span<Vector3d> positions)
    {
        CheckBuffer(positions.Length, nameof(positions));

        Evaluate(frame);
        double[] world = _world;
        for (int i = 0, w = 0; i < positions.Length && i < NodeCount; i++, w += AffineSize)
        {
            positions[i] = new Vector3d(world[w + 3], world[w + 7], world[w + 11]);
        }
    }

    /// <summary>
    /// Every node's world position and local rotation for one frame, from one sine and cosine per rotation channel: the positions
    /// are <see cref="ComputePositions(ReadOnlySpan{double}, Span{Vector3d})"/>'s and the rotations
    /// <see cref="ComputeLocalRotations(ReadOnlySpan{double}, Span{Quaterniond})"/>'s, bit for bit.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveOptimization)]
    internal void ComputePositionsAndLocalRotations(ReadOnlySpan<double> frame, Span<Vector3d> positions, Span<Quaterniond> rotations)
    {
        CheckBuffer(positions.Length, nameof(positions));
        CheckBuffer(rotations.Length, nameof(rotations));

        Evaluate<WithRotations>(frame, rotations);
        double[] world = _world;
        for (int i = 0, w = 0; i < NodeCount; i++, w += AffineSize)
        {
            positions[i] = new Vector3d(world[w + 3], world[w + 7], world[w + 11]);
        }
    }

    private static Matrix4d ToMatrix(ReadOnlySpan<double> a) => new(
        a[0], a[1], a[2], a[3],
        a[4], a[5], a[6], a[7],
        a[8], a[9], a[10], a[11],
        0.0, 0.0, 0.0, 1.0);

    private void CheckFrame(ReadOnlySpan<double> frame)
    {
        if (frame.Length < Skeleton.ChannelCount)
        {
            throw new ArgumentException($"A frame has {Skeleton.ChannelCount} values; {frame.Length} were given.", nameof(frame));
        }
    }

    /// <summary>World transforms of every node into <see cref="_world"/>, as 3x4 affine rows.</summary>
    private void Evaluate(ReadOnlySpan<double> frame) => Evaluate<MatrixOnly>(frame, default);

    /// <summary>
    /// World transforms of every node into <see cref="_world"/>, as 3x4 affine rows, and with <typeparamref name="T"/>
    /// <see cref="WithRotations"/> every node's local rotation into <paramref name="rotations"/>, the bits of
    /// <see cref="LocalRotation"/>'s, from the same sines and cosines (<see cref="Angles.FromHalf"/>).
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveOptimization)]
    private void Evaluate<T>(ReadOnlySpan<double> frame, Span<Quaterniond> rotations)
        where T : struct
    {
        CheckFrame(frame);
        int[] parents = _parents;
        Span<double> world = _world;
        Span<double> local = stackalloc double[AffineSize];
        double sum = 0.0; // of every translation: infinite or NaN when any is (rotations stay within [-1, 1])
        for (int i = 0; i < parents.Length; i++)
        {
            Span<double> w = world.Slice(i * AffineSize, AffineSize);
            int parent = parents[i];
            if (parent < 0)
            {
                Local<T>(frame, i, w, rotations);
                sum += w[3] + w[7] + w[11];
                continue;
            }

            Local<T>(frame, i, local, rotations);
            ReadOnlySpan<double> p = world.Slice(parent * AffineSize, AffineSize);
            for (int row = 0; row < 12; row += 4)
            {
                double a = p[row];
                double b = p[row + 1];
                double c = p[row + 2];
                w[row] = (a * local[0]) + (b * local[4]) + (c * local[8]);
                w[row + 1] = (a * local[1]) + (b * local[5]) + (c * local[9]);
                w[row + 2] = (a * local[2]) + (b * local[6]) + (c * local[10]);
                w[row + 3] = (a * local[3]) + (b * local[7]) + (c * local[11]) + p[row + 3];
            }

            sum += w[3] + w[7] + w[11];
        }

        if (!double.IsFinite(sum))
        {
            ThrowIfNotFinite(world);
        }
    }

    /// <summary>Throws <see cref="BvhOverflowException"/> for the first node whose world transform is not finite.</summary>
    private void ThrowIfNotFinite(ReadOnlySpan<double> world)
    {
        for (int i = 0; i < NodeCount; i++)
        {
            foreach (double v in world.Slice(i * AffineSize, AffineSize))
            {
                if (!double.IsFinite(v))
                {
                    throw new BvhOverflowException(null, -1, Skeleton.Joints[i].Name, "world position");
                }
            }
        }

        // Only the sum overflowed: every value is finite.
    }

    /// <summary>
    /// The check <see cref="ComputePositions(ReadOnlySpan{double}, Span{Vector3d})"/> makes, for world matrices composed elsewhere (the
    /// sampler's interpolated poses): throws <see cref="BvhOverflowException"/> for the first node whose translation is not finite.
    /// </summary>
    internal void CheckFinite(ReadOnlySpan<Matrix4d> world)
    {
        double sum = 0.0;
        for (int i = 0; i < NodeCount; i++)
        {
            sum += world[i].M14 + world[i].M24 + world[i].M34;
        }

        if (double.IsFinite(sum))
        {
            return;
        }

        for (int i = 0; i < NodeCount; i++)
        {
            if (!double.IsFinite(world[i].M14) || !double.IsFinite(world[i].M24) || !double.IsFinite(world[i].M34))
            {
                throw new BvhOverflowException(null, -1, Skeleton.Joints[i].Name, "world position");
            }
        }
    }

    /// <summary>
    /// The local transform <c>[R | t]</c> of node <paramref name="index"/> as 3x4 affine rows, and with <typeparamref name="T"/>
    /// <see cref="WithRotations"/> its rotation as <see cref="LocalRotation"/> gives it into <c>rotations[index]</c>.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveOptimization)]
    private void Local<T>(ReadOnlySpan<double> frame, int index, Span<double> m, Span<Quaterniond> rotations)
        where T : struct
    {
        // R accumulates as R = R * R_axis in listed order; starts as the identity. So does q, with the half angles.
        double r11 = 1.0, r12 = 0.0, r13 = 0.0;
        double r21 = 0.0, r22 = 1.0, r23 = 0.0;
        double r31 = 0.0, r32 = 0.0, r33 = 1.0;
        Quaterniond q = new(0.0, 0.0, 0.0, 1.0);

        BvhChannel[] channels = _channels[index];
        int column = _channelStart[index];
        for (int k = 0; k < channels.Length; k++)
        {
            double v = frame[column + k];
            switch (channels[k])
            {
                case BvhChannel.XPosition or BvhChannel.YPosition or BvhChannel.ZPosition:
                    break;
                case BvhChannel.XRotation:
                {
                    // R * Rx: columns 2 and 3 mix.
                    (double s, double c) = SinCos<T>(v, ref q, 0);
                    (r12, r13) = ((r12 * c) + (r13 * s), (r13 * c) - (r12 * s));
                    (r22, r23) = ((r22 * c) + (r23 * s), (r23 * c) - (r22 * s));
                    (r32, r33) = ((r32 * c) + (r33 * s), (r33 * c) - (r32 * s));
                    break;
                }

                case BvhChannel.YRotation:
                {
                    // R * Ry: columns 1 and 3 mix.
                    (double s, double c) = SinCos<T>(v, ref q, 1);
                    (r11, r13) = ((r11 * c) - (r13 * s), (r11 * s) + (r13 * c));
                    (r21, r23) = ((r21 * c) - (r23 * s), (r21 * s) + (r23 * c));
                    (r31, r33) = ((r31 * c) - (r33 * s), (r31 * s) + (r33 * c));
                    break;
                }

                default:
                {
                    // R * Rz: columns 1 and 2 mix.
                    (double s, double c) = SinCos<T>(v, ref q, 2);
                    (r11, r12) = ((r11 * c) + (r12 * s), (r12 * c) - (r11 * s));
                    (r21, r22) = ((r21 * c) + (r22 * s), (r22 * c) - (r21 * s));
                    (r31, r32) = ((r31 * c) + (r32 * s), (r32 * c) - (r31 * s));
                    break;
                }
            }
        }

        Vector3d t = LocalTranslation(frame, index);
        m[0] = r11; m[1] = r12; m[2] = r13; m[3] = t.X;
        m[4] = r21; m[5] = r22; m[6] = r23; m[7] = t.Y;
        m[8] = r31; m[9] = r32; m[10] = r33; m[11] = t.Z;
        if (typeof(T) == typeof(WithRotations))
        {
            rotations[index] = q;
        }
    }

    /// <summary>
    /// The sine and cosine of a rotation channel's angle for the matrix; with <see cref="WithRotations"/> from its half angle's,
    /// which also turn <paramref name="q"/> by the channel (<c>q * q_axis</c>, as <see cref="LocalRotation"/> does).
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static (double Sin, double Cos) SinCos<T>(double degrees, ref Quaterniond q, int axis)
        where T : struct
    {
        if (typeof(T) != typeof(WithRotations))
        {
            return Angles.SinCosDegrees(degrees);
        }

        (double sh, double ch) = Angles.SinCosHalfDegrees(degrees);
        q = Turn(q, axis, sh, ch);
        return Angles.FromHalf(degrees, sh, ch);
    }

    /// <summary>Evaluates world transforms only.</summary>
    private struct MatrixOnly;

    /// <summary>Evaluates world transforms and local rotations together.</summary>
    private struct WithRotations;

    /// <summary>The <c>T</c> of node <paramref name="index"/>'s <c>M = T * R</c>: the OFFSET with position channels replacing or adding to their axes.</summary>
    [MethodImpl(MethodImplOptions.AggressiveOptimization)]
    internal Vector3d LocalTranslation(ReadOnlySpan<double> frame, int index)
    {
        Vector3d offset = _offsets[index];
        double tx = offset.X;
        double ty = offset.Y;
        double tz = offset.Z;
        bool add = _add;
        BvhChannel[] channels = _channels[index];
        int column = _channelStart[index];
        for (int k = 0; k < channels.Length; k++)
        {
            double v = frame[column + k];
            switch (channels[k])
            {
                case BvhChannel.XPosition:
                    tx = add ? tx + v : v;
                    break;
                case BvhChannel.YPosition:
                    ty = add ? ty + v : v;
                    break;
                case BvhChannel.ZPosition:
                    tz = add ? tz + v : v;
                    break;
            }
        }

        return new Vector3d(tx, ty, tz);
    }

    /// <summary>The <c>R</c> of node <paramref name="index"/>'s <c>M = T * R</c> as the product of its rotation channels' quaternions in listed order.</summary>
    /// <remarks>
    /// Each step is <c>q * Quaterniond.AboutAxis(axis, angle)</c> written out for the axis: the same operations in the same order as
    /// <see cref="Quaterniond"/>'s product, the products with the axis quaternion's zero components included (they decide the sign
    /// of a zero result), so the bits are the product's.
    /// </remarks>
    [MethodImpl(MethodImplOptions.AggressiveOptimization)]
    internal Quaterniond LocalRotation(ReadOnlySpan<double> frame, int index)
    {
        Quaterniond q = new(0.0, 0.0, 0.0, 1.0);
        int[] rotationChannels = _rotationChannels;
        int end = _rotationStart[index + 1];
        for (int k = _rotationStart[index]; k < end; k++)
        {
            int channel = rotationChannels[k];
            (double s, double c) = Angles.SinCosHalfDegrees(frame[channel >> 2]);
            q = Turn(q, channel & 3, s, c);
        }

        return q;
    }

    /// <summary>
    /// <c>q * (axis quaternion)</c> for the half angle's sine <paramref name="s"/> and cosine <paramref name="c"/> about axis
    /// <paramref name="axis"/> (0 X, 1 Y, 2 Z): <see cref="Quaterniond"/>'s product written out for the axis, the products with the axis
    /// quaternion's zero components included (they decide the sign of a zero result), so the bits are the product's.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static Quaterniond Turn(Quaterniond q, int axis, double s, double c)
    {
        (double x, double y, double z, double w) = (q.X, q.Y, q.Z, q.W);
        return axis switch
        {
            0 => new Quaterniond( // q * (s, 0, 0, c)
                (w * s) + (x * c) + (y * 0.0) - (z * 0.0),
                (w * 0.0) - (x * 0.0) + (y * c) + (z * s),
                (w * 0.0) + (x * 0.0) - (y * s) + (z * c),
                (w * c) - (x * s) - (y * 0.0) - (z * 0.0)),
            1 => new Quaterniond( // q * (0, s, 0, c)
                (w * 0.0) + (x * c) + (y * 0.0) - (z * s),
                (w * s) - (x * 0.0) + (y * c) + (z * 0.0),
                (w * 0.0) + (x * s) - (y * 0.0) + (z * c),
                (w * c) - (x * 0.0) - (y * s) - (z * 0.0)),
            _ => new Quaterniond( // q * (0, 0, s, c)
                (w * 0.0) + (x * c) + (y * s) - (z * 0.0),
                (w * 0.0) - (x * s) + (y * c) + (z * 0.0),
                (w * s) + (x * 0.0) - (y * 0.0) + (z * c),
                (w * c) - (x * 0.0) - (y * 0.0) - (z * s)),
        };
    }
}
