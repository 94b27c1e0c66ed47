using System.Globalization;
using BvhAnimator.Rotations;

namespace BvhAnimator.Tests;

/// <summary>Checks NumPy outputs element by element against forward kinematics on the parsed take.</summary>
internal static class NumpyChecks
{
    /// <summary>Positions <c>[frames, nodes, 3]</c>: frame k is frame <paramref name="start"/> + k of the take, node j the j-th of the selection.</summary>
    public static void Positions(BvhData data, NpyArray array, NodeSelection nodes, int start, int end, string what)
    {
        int frames = Math.Min(end, data.FrameCount) - start;
        Assert.Equal([frames, nodes.Indices.Count, 3], array.Shape);
        Assert.False(array.FortranOrder);
        double[] values = array.Doubles();
        var kinematics = new ForwardKinematics(data.Skeleton);
        for (int f = 0; f < frames; f++)
        {
            Vector3d[] expected = kinematics.ComputePositions(data.GetFrame(start + f));
            for (int k = 0; k < nodes.Indices.Count; k++)
            {
                BvhJoint joint = data.Skeleton.Joints[nodes.Indices[k]];
                for (int axis = 0; axis < 3; axis++)
                {
                    Approx.Equal(expected[joint.Index][axis], values[(((f * nodes.Indices.Count) + k) * 3) + axis], 0.0, Where(what, "positions", f, k, axis, joint));
                }
            }
        }
    }

    /// <summary>Every array of the archive.</summary>
    public static void Archive(BvhData data, Dictionary<string, NpyArray> npz, NodeSelection nodes, int start, int end, QuaternionOrder order, string what)
    {
        Assert.Equal(["names", "parents", "offsets", "rotation_nodes", "frame_time", "quaternion_order", "positions", "local_rotations"], npz.Keys);
        BvhJoint[] selected = [.. nodes.Indices.Select(i => data.Skeleton.Joints[i])];
        Assert.Equal(selected.Select(j => j.UniqueName), npz["names"].Strings());
        Assert.Equal(nodes.ParentIndices.Select(p => (long)p), npz["parents"].Int64s());
        Assert.Equal([selected.Length, 3], npz["offsets"].Shape);
        Assert.Equal(selected.SelectMany(j => new[] { j.Offset.X, j.Offset.Y, j.Offset.Z }), npz["offsets"].Doubles());
        BvhJoint[] joints = [.. selected.Where(j => !j.IsEndSite)];
        Assert.Equal(joints.Select(j => (long)Array.IndexOf(selected, j)), npz["rotation_nodes"].Int64s());
        Assert.Empty(npz["frame_time"].Shape);
        Assert.Equal(data.FrameTime, npz["frame_time"].Doubles().Single());
        Assert.Empty(npz["quaternion_order"].Shape);
        Assert.Equal(order == QuaternionOrder.Wxyz ? "wxyz" : "xyzw", npz["quaternion_order"].Strings().Single());
        Positions(data, npz["positions"], nodes, start, end, what);
        Rotations(data, npz["local_rotations"], joints, start, end, order, what);
    }

    private static void Rotations(BvhData data, NpyArray array, BvhJoint[] joints, int start, int end, QuaternionOrder order, string what)
    {
        int frames = Math.Min(end, data.FrameCount) - start;
        Assert.Equal([frames, joints.Length, 4], array.Shape);
        double[] values = array.Doubles();
        var kinematics = new ForwardKinematics(data.Skeleton);
        for (int f = 0; f < frames; f++)
        {
            Quaterniond[] expected = kinematics.ComputeLocalRotations(data.GetFrame(start + f));
            for (int k = 0; k < joints.Length; k++)
            {
                Quaterniond q = expected[joints[k].Index];
                double[] components = order == QuaternionOrder.Wxyz ? [q.W, q.X, q.Y, q.Z] : [q.X, q.Y, q.Z, q.W];
                for (int c = 0; c < 4; c++)
                {
                    Approx.Equal(components[c], values[(((f * joints.Length) + k) * 4) + c], 0.0, Where(what, "local_rotations", f, k, c, joints[k]));
                }
            }
        }
    }

    private static string Where(string what, string array, int frame, int node, int component, BvhJoint joint) =>
        string.Create(CultureInfo.InvariantCulture, $"{what}: {array}[{frame}, {node}, {component}] ('{joint.UniqueName}')");
}
