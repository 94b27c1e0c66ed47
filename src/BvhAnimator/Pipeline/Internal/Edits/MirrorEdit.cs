namespace BvhAnimator.Internal;

/// <summary>
/// The mirror image of a take: every node's world transform becomes <c>S * W_partner * S</c>, <c>S</c> the reflection across the
/// plane through the origin normal to the axis, so each node stands at the reflection of its partner's world position with the
/// (proper) rotation <c>S * R_partner * S</c>. OFFSETs reflect the same way, so the rest pose is the mirror image too.
/// </summary>
/// <remarks>
/// Where a joint's partner hangs under its parent's partner (every symmetric rig), its local transform is its partner's,
/// conjugated by <c>S</c>: the angles are its partner's with a sign per axis when both list the same rotation axes (exact, and
/// the curves keep their form), else re-extracted in the joint's own order. Elsewhere the local transform comes from the world
/// transforms. Names, hierarchy and channels stay, except that a joint gains the position channels its partner has and it lacks.
/// </remarks>
internal sealed class MirrorEdit : FrameEdit
{
    private readonly int _axis;
    private readonly ForwardKinematics _kinematics;
    private readonly bool _add;
    private readonly Plan[] _plans;
    private readonly Matrix4d _reflection;
    private readonly Matrix4d[]? _world;

    private MirrorEdit(BvhSkeleton input, int[] partners, int axis, BvhTranslationMode mode, bool[] direct)
        : base(input, Mirrored(input, partners, axis, direct))
    {
        _axis = axis;
        _kinematics = new ForwardKinematics(input, mode);
        _add = mode == BvhTranslationMode.Add;
        _reflection = Matrix4d.CreateScale(axis == 0 ? -1.0 : 1.0, axis == 1 ? -1.0 : 1.0, axis == 2 ? -1.0 : 1.0);
        _plans = [.. input.Joints.Where(j => Output.Joints[j.Index].Channels.Count > 0).Select(j => new Plan(j, input.Joints[partners[j.Index]], Output.Joints[j.Index], direct[j.Index], partners))];
        _world = _plans.Any(p => !p.Direct) ? new Matrix4d[input.Joints.Count] : null;
    }

    /// <summary>The mirror edit of <paramref name="pairs"/>' skeleton across the plane normal to <paramref name="axis"/>.</summary>
    /// <param name="pairs">Each node's partner.</param>
    /// <param name="axis">The mirror's normal.</param>
    /// <param name="mode">The convention the input's position channels follow; the output keeps it.</param>
    public static MirrorEdit Create(MirrorPairs pairs, MirrorAxis axis, BvhTranslationMode mode)
    {
        Guard.Defined(axis);
        Guard.Defined(mode);
        BvhSkeleton input = pairs.Skeleton;
        int[] partners = pairs.Indices();
        bool[] direct = [.. input.Joints.Select(j => IsDirect(j, input.Joints[partners[j.Index]], partners))];
        return new MirrorEdit(input, partners, (int)axis, mode, direct);
    }

    public override void Apply(ReadOnlySpan<double> frame, Span<double> target)
    {
        if (_world is not null)
        {
            _kinematics.ComputeWorldMatrices(frame, _world);
        }

        Span<double> angles = stackalloc double[3];
        foreach (Plan plan in _plans)
        {
            Span<double> values = target.Slice(plan.Column, plan.Channels.Length);
            Vector3d t;
            Matrix4d local = default;
            bool haveLocal = false;
            if (plan.Direct)
            {
                t = Reflect(_kinematics.LocalTranslation(frame, plan.Partner));
            }
            else
            {
                Matrix4d parent = plan.ParentPartner < 0 ? Matrix4d.Identity : _world![plan.ParentPartner].RigidInverse();
                local = _reflection * (parent * _world![plan.Partner]) * _reflection;
                haveLocal = true;
                t = local.Translation;
            }

            if (plan.RotationCount > 0)
            {
                if (plan.Direct && plan.SameAxes)
                {
                    // S * R_a(v) * S is R_a(v) about the mirror's normal and R_a(-v) about the other two axes.
                    for (int k = 0; k < plan.RotationCount; k++)
                    {
                        angles[k] = Sign(plan.RotationAxes[k]) * frame[plan.PartnerRotationColumns[k]];
                    }
                }
                else if (plan.Order is EulerOrder order)
                {
                    if (!haveLocal)
                    {
                        local = _reflection * _kinematics.ComputeLocalMatrix(frame, plan.Partner) * _reflection;
                    }

                    (angles[0], angles[1], angles[2]) = EulerAngles.FromMatrix(local, order);
                }
                else
                {
                    // One or two rotation channels in another order than the partner's: its angle about each of the same axes.
                    for (int k = 0; k < plan.RotationCount; k++)
                    {
                        int column = plan.PartnerRotationColumns[k];
                        angles[k] = column < 0 ? 0.0 : Sign(plan.RotationAxes[k]) * frame[column];
                    }
                }
            }

            int rotation = 0;
            for (int k = 0; k < plan.Channels.Length; k++)
            {
                BvhChannel channel = plan.Channels[k];
                if (channel.IsPosition())
                {
                    int a = channel.Axis();
                    double value = a == 0 ? t.X : a == 1 ? t.Y : t.Z;
                    values[k] = _add ? value - plan.Offset[a] : value;
                }
                else
                {
                    values[k] = angles[rotation++];
                }
            }
        }
    }

    /// <summary>Whether a node's partner hangs under its parent's partner (or both are roots): then its local transform is its partner's, reflected.</summary>
    private static bool IsDirect(BvhJoint joint, BvhJoint partner, int[] partners) =>
        joint.Parent is null ? partner.Parent is null : partner.Parent is not null && partners[joint.Parent.Index] == partner.Parent.Index;

    /// <summary>The mirrored skeleton: the same names and hierarchy, reflected OFFSETs, each joint with the position channels its partner has and it lacks.</summary>
    private static BvhSkeleton Mirrored(BvhSkeleton input, int[] partners, int axis, bool[] direct)
    {
        // Rest-pose world positions: where a partner hangs elsewhere, the OFFSET puts the node at its partner's reflected rest position.
        var rest = new Vector3d[input.Joints.Count];
        foreach (BvhJoint joint in input.Joints)
        {
            rest[joint.Index] = joint.Parent is null ? joint.Offset : rest[joint.Parent.Index] + joint.Offset;
        }

        return BvhEdit.Clone(
            input,
            (j, i) =>
            {
                BvhJoint partner = input.Joints[partners[i]];
                Vector3d offset = direct[i] ? partner.Offset : rest[partner.Index] - (j.Parent is null ? Vector3d.Zero : rest[partners[j.Parent.Index]]);
                return Reflect(offset, axis);
            },
            j =>
            {
                BvhJoint partner = input.Joints[partners[j.Index]];
                BvhChannel[] gained = [.. partner.Channels.Where(c => c.IsPosition() && !j.Channels.Contains(c))];
                return [.. gained, .. j.Channels];
            });
    }

    private static Vector3d Reflect(Vector3d v, int axis) => axis switch
    {
        0 => new(-v.X, v.Y, v.Z),
        1 => new(v.X, -v.Y, v.Z),
        _ => new(v.X, v.Y, -v.Z),
    };

    private Vector3d Reflect(Vector3d v) => Reflect(v, _axis);

    /// <summary>The sign a rotation angle about <paramref name="axis"/> takes in the mirror: kept about the mirror's normal, negated about the others.</summary>
    private double Sign(int axis) => axis == _axis ? 1.0 : -1.0;

    /// <summary>What one joint's mirrored channels are made from.</summary>
    private sealed class Plan
    {
        public Plan(BvhJoint joint, BvhJoint partner, BvhJoint output, bool direct, int[] partners)
        {
            Partner = partner.Index;
            ParentPartner = joint.Parent is null ? -1 : partners[joint.Parent.Index];
            Direct = direct;
            Column = output.ChannelOffset;
            Channels = [.. output.Channels];
            Offset = [output.Offset.X, output.Offset.Y, output.Offset.Z];
            RotationAxes = [.. joint.Channels.Where(c => c.IsRotation()).Select(c => c.Axis())];
            int[] partnerAxes = [.. partner.Channels.Where(c => c.IsRotation()).Select(c => c.Axis())];
            SameAxes = RotationAxes.SequenceEqual(partnerAxes);
            Order = joint.RotationOrder;
            int[] partnerColumns = [.. Enumerable.Range(0, partner.Channels.Count).Where(k => partner.Channels[k].IsRotation()).Select(k => partner.ChannelOffset + k)];
            PartnerRotationColumns = SameAxes
                ? partnerColumns
                : [.. RotationAxes.Select(a => Array.IndexOf(partnerAxes, a) is int k && k >= 0 ? partnerColumns[k] : -1)];
        }

        /// <summary>The partner's index in the input.</summary>
        public int Partner { get; }

        /// <summary>The index of the partner of the joint's parent; -1 for a root.</summary>
        public int ParentPartner { get; }

        /// <summary>Whether the partner hangs under the parent's partner.</summary>
        public bool Direct { get; }

        /// <summary>The joint's first column in the output.</summary>
        public int Column { get; }

        /// <summary>The output joint's channels.</summary>
        public BvhChannel[] Channels { get; }

        /// <summary>The output joint's OFFSET, by axis (for the add convention).</summary>
        public double[] Offset { get; }

        /// <summary>The axes of the joint's rotation channels, in listed order.</summary>
        public int[] RotationAxes { get; }

        public int RotationCount => RotationAxes.Length;

        /// <summary>Whether the partner lists the same rotation axes in the same order.</summary>
        public bool SameAxes { get; }

        /// <summary>The joint's Euler order when it has three rotation channels.</summary>
        public EulerOrder? Order { get; }

        /// <summary>The input columns of the partner's rotation channels matching the joint's (in order, or by axis; -1 for none).</summary>
        public int[] PartnerRotationColumns { get; }
    }
}
