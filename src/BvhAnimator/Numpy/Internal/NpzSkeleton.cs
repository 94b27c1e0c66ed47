using BvhAnimator.Numpy;

namespace BvhAnimator.Internal;

/// <summary>
/// The skeleton every archive carries, written in one place (positions, rotations and features archives): over the selected
/// nodes, joints and End Sites in HIERARCHY order, <c>names</c>, <c>parents</c>, <c>offsets</c> and <c>is_end_site</c>; over
/// their joints, <c>rotation_nodes</c> and <c>rotation_orders</c>; and <c>frame_time</c>.
/// </summary>
internal static class NpzSkeleton
{
    /// <summary>The selected nodes that are joints (not End Sites), as indices into the skeleton: the rows of the per-joint arrays.</summary>
    public static int[] Joints(BvhSkeleton skeleton, NodeSelection selection) => [.. selection.Indices.Where(i => !skeleton.Joints[i].IsEndSite)];

    /// <summary>
    /// Writes <c>names</c> (<c>&lt;U<i>n</i></c> [N], <see cref="BvhJoint.UniqueName"/>), <c>parents</c> (int64 [N], the index in
    /// <c>names</c> of the nearest selected ancestor, -1 for none), <c>offsets</c> (float64 [N, 3]), <c>is_end_site</c> (uint8 [N]),
    /// <c>rotation_nodes</c> (int64 [J], each joint's index in <c>names</c>), <c>rotation_orders</c> (<c>&lt;U3</c> [J], the axes of its
    /// rotation channels in CHANNELS order, such as <c>ZXY</c>; empty without) and <c>frame_time</c> (float64 scalar, seconds).
    /// </summary>
    public static void Write(NpzWriter npz, BvhSkeleton skeleton, NodeSelection selection, double frameTime)
    {
        IReadOnlyList<BvhJoint> all = skeleton.Joints;
        int[] nodes = [.. selection.Indices];
        int[] joints = Joints(skeleton, selection);
        npz.WriteStrings("names", [.. nodes.Select(i => all[i].UniqueName)]);
        npz.WriteInt64("parents", [.. selection.ParentIndices.Select(p => (long)p)], [nodes.Length]);
        npz.WriteFloat64("offsets", [.. nodes.SelectMany(i => new[] { all[i].Offset.X, all[i].Offset.Y, all[i].Offset.Z })], [nodes.Length, 3]);
        npz.WriteUInt8("is_end_site", [.. nodes.Select(i => all[i].IsEndSite ? (byte)1 : (byte)0)], [nodes.Length]);
        npz.WriteInt64("rotation_nodes", [.. joints.Select(j => (long)Array.IndexOf(nodes, j))], [joints.Length]);
        npz.WriteArray("rotation_orders", NpyDataType.Unicode(3), [joints.Length], writer =>
        {
            foreach (int j in joints)
            {
                writer.Write(new string([.. all[j].Channels.Where(c => !c.IsPosition()).Select(c => (char)('X' + c.Axis()))]));
            }
        });
        npz.WriteScalar("frame_time", frameTime);
    }
}
