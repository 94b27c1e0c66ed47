namespace BvhAnimator.Internal;

/// <summary>
/// A source skeleton's frames on a target skeleton (<see cref="BvhRetargeter"/>): each matched target joint takes its source
/// joint's world rotation, corrected for the difference of rest poses, and unmatched ones keep their rest pose; the roots'
/// translation is scaled by the ratio of the rest hip heights.
/// </summary>
internal sealed class RetargetEdit : FrameEdit
{
    private readonly int[] _match;
    private readonly Matrix4d[] _correction;
    private readonly bool[] _corrected;
    private readonly bool[] _sameRotations;
    private readonly bool[] _parentsMatch;
    private readonly double _scale;
    private readonly ForwardKinematics _source;
    private readonly Matrix4d[] _sourceWorld;
    private readonly Vector3d[] _sourceLocal;
    private readonly Matrix4d[] _targetWorld;
    private readonly EulerOrder[] _orders;

    /// <param name="source">The skeleton of the frames retargeted.</param>
    /// <param name="target">The skeleton of the result.</param>
    /// <param name="match">Per target node (by index), the matched source joint's index, or -1.</param>
    /// <param name="scale">The factor of the roots' translation.</param>
    public RetargetEdit(BvhSkeleton source, BvhSkeleton target, int[] match, double scale)
        : base(source, target)
    {
        _match = match;
        _scale = scale;
        _source = new ForwardKinematics(source);
        _sourceWorld = new Matrix4d[source.Joints.Count];
        _sourceLocal = new Vector3d[source.Joints.Count];
        _targetWorld = new Matrix4d[target.Joints.Count];
        _correction = new Matrix4d[target.Joints.Count];
        _corrected = new bool[target.Joints.Count];
        _sameRotations = new bool[target.Joints.Count];
        _parentsMatch = new bool[target.Joints.Count];
        _orders = new EulerOrder[target.Joints.Count];
        foreach (BvhJoint t in target.Joints)
        {
            _correction[t.Index] = Matrix4d.Identity;
            _orders[t.Index] = FullOrder(t);
            if (match[t.Index] < 0)
            {
                continue;
            }

            BvhJoint s = source.Joints[match[t.Index]];
            if (t.Children.Count > 0 && s.Children.Count > 0 && Correction(t.Children[0].Offset, s.Children[0].Offset) is Matrix4d c)
            {
                _correction[t.Index] = c;
                _corrected[t.Index] = true;
            }

            _sameRotations[t.Index] = t.Channels.Where(x => x.IsRotation()).SequenceEqual(s.Channels.Where(x => x.IsRotation()));
            _parentsMatch[t.Index] = t.Parent is null ? s.Parent is null : s.Parent is not null && match[t.Parent.Index] == s.Parent.Index;
        }
    }

    public override void Apply(ReadOnlySpan<double> frame, Span<double> target)
    {
        _source.ComputeWorldMatrices(frame, _sourceWorld);
        _source.ComputeLocalTranslations(frame, _sourceLocal);
        foreach (BvhJoint t in Output.Joints)
        {
            if (t.IsEndSite)
            {
                continue;
            }

            Matrix4d parent = t.Parent is null ? Matrix4d.Identity : _targetWorld[t.Parent.Index];
            int m = _match[t.Index];
            Matrix4d world = m < 0 ? parent : Rotation(_sourceWorld[m]) * _correction[t.Index];
            _targetWorld[t.Index] = world;
            Span<double> values = target.Slice(t.ChannelOffset, t.Channels.Count);
            if (t.Channels.Count == 0)
            {
                continue;
            }

            // The local rotation: where the parents match and no rest pose needs correcting, the source's own angles.
            bool copy = m >= 0 && _sameRotations[t.Index] && _parentsMatch[t.Index] && !_corrected[t.Index] && (t.Parent is null || !_corrected[t.Parent.Index]);
            Matrix4d local = parent.Transpose() * world;
            (double a, double b, double c) = copy ? default : EulerAngles.FromMatrix(local, _orders[t.Index]);
            Vector3d translation = Translation(t, m, parent);
            int rotation = 0;
            BvhJoint? s = m >= 0 ? Input.Joints[m] : null;
            int sourceRotation = 0;
            for (int k = 0; k < t.Channels.Count; k++)
            {
                BvhChannel channel = t.Channels[k];
                if (channel.IsPosition())
                {
                    values[k] = translation[channel.Axis()];
                    continue;
                }

                if (copy)
                {
                    while (!s!.Channels[sourceRotation].IsRotation())
                    {
                        sourceRotation++;
                    }

                    values[k] = frame[s.ChannelOffset + sourceRotation++];
                }
                else
                {
                    values[k] = rotation++ switch { 0 => a, 1 => b, _ => c };
                }
            }
        }
    }

    /// <summary>
    /// The rotation that turns the target's rest bone <paramref name="target"/> onto the source's <paramref name="source"/> by
    /// the shortest arc (no twist about the bone); null when they already point the same way or one has no length.
    /// </summary>
    internal static Matrix4d? Correction(Vector3d target, Vector3d source)
    {
        if (target.LengthSquared == 0.0 || source.LengthSquared == 0.0)
        {
            return null;
        }

        Vector3d a = target.Normalized();
        Vector3d b = source.Normalized();
        var axis = Vector3d.Cross(a, b);
        double angle = Math.Atan2(axis.Length, Vector3d.Dot(a, b));
        if (angle < 1e-12)
        {
            return null;
        }

        if (axis.Length < 1e-12)
        {
            // Opposite bones: half a turn about any axis across the bone.
            axis = Vector3d.Cross(a, Math.Abs(a.X) < 0.9 ? Vector3d.UnitX : Vector3d.UnitY);
        }

        return Matrix4d.CreateFromAxisAngle(axis, angle);
    }

    /// <summary>The order the joint's rotation channels are written in: its own, or (with fewer than three) its axes then the missing ones.</summary>
    private static EulerOrder FullOrder(BvhJoint joint)
    {
        if (joint.RotationOrder is EulerOrder order)
        {
            return order;
        }

        int[] axes = [.. joint.Channels.Where(c => c.IsRotation()).Select(c => c.Axis()).Distinct()];
        int[] all = [.. axes, .. new[] { 0, 1, 2 }.Except(axes)];
        return Enum.GetValues<EulerOrder>().First(o => o.Axis(0) == all[0] && o.Axis(1) == all[1] && o.Axis(2) == all[2]);
    }

    private static Matrix4d Rotation(in Matrix4d m) => new(
        m.M11, m.M12, m.M13, 0.0,
        m.M21, m.M22, m.M23, 0.0,
        m.M31, m.M32, m.M33, 0.0,
        0.0, 0.0, 0.0, 1.0);

    /// <summary>
    /// A target joint's local translation: a root's is the scaled world position of its source joint; another joint's is its
    /// OFFSET plus its source joint's displacement from its own OFFSET (scaled, turned into the target parent's frame);
    /// an unmatched joint's is its OFFSET.
    /// </summary>
    private Vector3d Translation(BvhJoint t, int m, in Matrix4d parent)
    {
        if (m < 0)
        {
            return t.Offset;
        }

        if (t.Parent is null)
        {
            return _sourceWorld[m].Translation * _scale;
        }

        BvhJoint s = Input.Joints[m];
        Vector3d displacement = _sourceLocal[m] - s.Offset;
        if (displacement == Vector3d.Zero)
        {
            return t.Offset;
        }

        Vector3d world = s.Parent is null ? displacement : _sourceWorld[s.Parent.Index].TransformDirection(displacement);
        return t.Offset + parent.Transpose().TransformDirection(world * _scale);
    }
}
