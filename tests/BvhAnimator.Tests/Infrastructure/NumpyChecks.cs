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
        Assert.Equal(["names", "parents", "offsets", "is_end_site", "rotation_nodes", "rotation_orders", "frame_time", "quaternion_order", "positions", "local_rotations", "times", "local_translations"], npz.Keys);
        BvhJoint[] selected = [.. nodes.Indices.Select(i => data.Skeleton.Joints[i])];
        Assert.Equal(selected.Select(j => j.UniqueName), npz["names"].Strings());
        Assert.Equal(nodes.ParentIndices.Select(p => (long)p), npz["parents"].Int64s());
        Assert.Equal([selected.Length, 3], npz["offsets"].Shape);
        Assert.Equal(selected.SelectMany(j => new[] { j.Offset.X, j.Offset.Y, j.Offset.Z }), npz["offsets"].Doubles());
        Assert.Equal(selected.Select(j => j.IsEndSite ? (byte)1 : (byte)0), npz["is_end_site"].Bytes());
        BvhJoint[] joints = [.. selected.Where(j => !j.IsEndSite)];
        Assert.Equal(joints.Select(j => (long)Array.IndexOf(selected, j)), npz["rotation_nodes"].Int64s());
        Assert.Equal(joints.Select(j => string.Concat(j.Channels.Where(c => !c.IsPosition()).Select(c => c.ToString()[0]))), npz["rotation_orders"].Strings());
        Assert.Empty(npz["frame_time"].Shape);
        Assert.Equal(data.FrameTime, npz["frame_time"].Doubles().Single());
        Assert.Empty(npz["quaternion_order"].Shape);
        Assert.Equal(order == QuaternionOrder.Wxyz ? "wxyz" : "xyzw", npz["quaternion_order"].Strings().Single());
        Positions(data, npz["positions"], nodes, start, end, what);
        Rotations(data, npz["local_rotations"], joints, start, end, order, what);
        TakeRows(data, npz, joints, start, Math.Min(end, data.FrameCount) - start, what);
        if (nodes.IsAll)
        {
            Rebuild(npz, order, what);
        }
    }

    /// <summary><c>times</c> [F] and <c>local_translations</c> [F, J, 3] of any archive (<c>NpzTakeRows</c>): each frame's time and each joint's translation in its parent, as forward kinematics has them.</summary>
    public static void TakeRows(BvhData data, Dictionary<string, NpyArray> npz, BvhJoint[] joints, int start, int frames, string what)
    {
        Assert.Equal([frames], npz["times"].Shape);
        Assert.Equal([frames, joints.Length, 3], npz["local_translations"].Shape);
        double[] times = npz["times"].Doubles();
        double[] values = npz["local_translations"].Doubles();
        var kinematics = new ForwardKinematics(data.Skeleton);
        for (int f = 0; f < frames; f++)
        {
            Assert.Equal((start + f) * data.FrameTime, times[f], 1e-12);
            Vector3d[] expected = kinematics.ComputeLocalTranslations(data.GetFrame(start + f));
            for (int k = 0; k < joints.Length; k++)
            {
                for (int axis = 0; axis < 3; axis++)
                {
                    Approx.Equal(expected[joints[k].Index][axis], values[(((f * joints.Length) + k) * 3) + axis], 0.0, Where(what, "local_translations", f, k, axis, joints[k]));
                }
            }
        }
    }

    /// <summary>
    /// Rebuilds every position from the archive alone, in plain code: a joint's world transform is its parent's times
    /// <c>T(local_translations) * R(local_rotations)</c>, an End Site's its parent's times <c>T(offsets)</c>; to 1e-9 of the
    /// archive's <c>positions</c>, or of <paramref name="expected"/> ([F, N, 3] flattened) for an archive without them (rotations).
    /// </summary>
    public static void Rebuild(Dictionary<string, NpyArray> npz, QuaternionOrder order, string what, double[]? expected = null)
    {
        long[] parents = npz["parents"].Int64s();
        byte[] endSites = npz["is_end_site"].Bytes();
        double[] offsets = npz["offsets"].Doubles();
        long[] rotationNodes = npz["rotation_nodes"].Int64s();
        double[] rotations = npz["local_rotations"].Doubles();
        double[] translations = npz["local_translations"].Doubles();
        double[] positions = expected ?? npz["positions"].Doubles();
        int n = parents.Length;
        int j = rotationNodes.Length;
        int frames = (int)npz["local_translations"].Shape[0];
        Assert.Equal(frames * n * 3, positions.Length);
        int[] row = new int[n];
        Array.Fill(row, -1);
        for (int k = 0; k < j; k++)
        {
            row[rotationNodes[k]] = k;
        }

        var world = new Matrix4d[n];
        for (int f = 0; f < frames; f++)
        {
            for (int i = 0; i < n; i++)
            {
                Matrix4d local;
                if (endSites[i] == 1)
                {
                    local = Matrix4d.CreateTranslation(new Vector3d(offsets[3 * i], offsets[(3 * i) + 1], offsets[(3 * i) + 2]));
                }
                else
                {
                    int r = (f * j) + row[i];
                    ReadOnlySpan<double> q = rotations.AsSpan(4 * r, 4);
                    Quaterniond rotation = order == QuaternionOrder.Wxyz ? new Quaterniond(q[1], q[2], q[3], q[0]) : new Quaterniond(q[0], q[1], q[2], q[3]);
                    var t = new Vector3d(translations[3 * r], translations[(3 * r) + 1], translations[(3 * r) + 2]);
                    local = Matrix4d.CreateTranslation(t) * Matrix4d.CreateFromQuaternion(rotation);
                }

                world[i] = parents[i] < 0 ? local : world[parents[i]] * local;
                Vector3d p = world[i].TransformPoint(Vector3d.Zero);
                var stored = new Vector3d(positions[3 * ((f * n) + i)], positions[(3 * ((f * n) + i)) + 1], positions[(3 * ((f * n) + i)) + 2]);
                double tolerance = 1e-9 * Math.Max(1, stored.Length);
                if (!(Math.Abs(stored.X - p.X) <= tolerance && Math.Abs(stored.Y - p.Y) <= tolerance && Math.Abs(stored.Z - p.Z) <= tolerance))
                {
                    Approx.Equal(stored, p, tolerance, string.Create(CultureInfo.InvariantCulture, $"{what}: positions rebuilt from the archive, frame {f}, node {i}"));
                }
            }
        }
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
