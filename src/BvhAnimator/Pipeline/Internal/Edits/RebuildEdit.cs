namespace BvhAnimator.Internal;

/// <summary>Every joint's channels rebuilt from its local transform: the rotation order change and the change of basis.</summary>
internal sealed class RebuildEdit : FrameEdit
{
    private readonly Matrix4d _basis;
    private readonly Matrix4d _inverse;
    private readonly bool _changeBasis;
    private readonly Dictionary<BvhJoint, EulerOrder> _orders;
    private readonly ForwardKinematics _kinematics;

    private RebuildEdit(BvhSkeleton input, Matrix4d basis, EulerOrder? newOrder, BvhTranslationMode mode, bool changeBasis, Dictionary<BvhJoint, EulerOrder> orders)
        : base(input, BvhEdit.Clone(input, (j, _) => changeBasis ? basis.TransformDirection(j.Offset) : j.Offset, j => RebuiltChannels(j, newOrder, changeBasis, orders)))
    {
        _basis = basis;
        _inverse = basis.Transpose();
        _changeBasis = changeBasis;
        _orders = orders;
        _kinematics = new ForwardKinematics(input, mode);
    }

    /// <summary>Every joint's rotation channels in <paramref name="order"/>, after its position channels.</summary>
    public static RebuildEdit ChangeRotationOrder(BvhSkeleton input, EulerOrder order)
    {
        Guard.Defined(order);
        return new(input, Matrix4d.Identity, order, BvhTranslationMode.Replace, changeBasis: false, []);
    }

    /// <summary>World positions become <c>basis * p</c>; the basis must be orthonormal, without translation.</summary>
    public static RebuildEdit ChangeBasis(BvhSkeleton input, in Matrix4d basis, BvhTranslationMode mode)
    {
        Matrix4d product = basis * basis.Transpose();
        if (!product.ApproximatelyEquals(Matrix4d.Identity, 1e-9) || !basis.IsAffine || basis.Translation != Vector3d.Zero)
        {
            throw new ArgumentException("The basis must be an orthonormal 3x3 matrix (a rotation or a mirror) without translation.", nameof(basis));
        }

        Guard.Defined(mode);
        return new(input, basis, null, mode, changeBasis: true, []);
    }

    public override void Apply(ReadOnlySpan<double> frame, Span<double> target)
    {
        for (int i = 0; i < Input.Joints.Count; i++)
        {
            BvhJoint rebuilt = Output.Joints[i];
            if (rebuilt.Channels.Count == 0)
            {
                continue;
            }

            Matrix4d local = _kinematics.ComputeLocalMatrix(frame, i);
            if (_changeBasis)
            {
                local = _basis * local * _inverse;
            }

            WriteRebuiltValues(Input.Joints[i], frame, local, target[rebuilt.ChannelOffset..]);
        }
    }

    /// <summary>The channels a rebuilt joint gets: its position channels (all three after a change of basis), then three rotations in its order.</summary>
    private static BvhChannel[] RebuiltChannels(BvhJoint j, EulerOrder? newOrder, bool changeBasis, Dictionary<BvhJoint, EulerOrder> orders)
    {
        var channels = new List<BvhChannel>();
        if (j.HasPositionChannels)
        {
            if (changeBasis)
            {
                channels.AddRange([BvhChannel.XPosition, BvhChannel.YPosition, BvhChannel.ZPosition]);
            }
            else
            {
                channels.AddRange(j.Channels.Where(c => c.IsPosition()));
            }
        }

        if (j.HasRotationChannels)
        {
            EulerOrder order = newOrder ?? j.RotationOrder ?? EulerOrder.XYZ;
            orders[j] = order;
            channels.AddRange(Enumerable.Range(0, 3).Select(p => (BvhChannel)(3 + order.Axis(p))));
        }

        return [.. channels];
    }

    /// <summary>Writes one rebuilt joint's values for one frame from its (changed) local transform.</summary>
    private void WriteRebuiltValues(BvhJoint source, ReadOnlySpan<double> frame, in Matrix4d local, Span<double> target)
    {
        int column = 0;
        if (_changeBasis && source.HasPositionChannels)
        {
            target[column++] = local.M14;
            target[column++] = local.M24;
            target[column++] = local.M34;
        }
        else
        {
            for (int k = 0; k < source.Channels.Count; k++)
            {
                if (source.Channels[k].IsPosition())
                {
                    target[column++] = frame[source.ChannelOffset + k];
                }
            }
        }

        if (_orders.TryGetValue(source, out EulerOrder order))
        {
            (double a, double b, double c) = EulerAngles.FromMatrix(local, order);
            target[column++] = a;
            target[column++] = b;
            target[column] = c;
        }
    }
}
