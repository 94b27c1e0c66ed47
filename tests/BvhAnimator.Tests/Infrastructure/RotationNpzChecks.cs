using System.Globalization;
using BvhAnimator.Rotations;

namespace BvhAnimator.Tests;

/// <summary>What a <c>rotations</c> <c>.npz</c> should hold, worked out from the parsed take with forward kinematics.</summary>
internal sealed record RotationNpzExpectation(string Representation, string Space)
{
    public QuaternionOrder QuaternionOrder { get; init; } = QuaternionOrder.Wxyz;

    public EulerOrder? EulerOrder { get; init; }

    /// <summary>The selected nodes (End Sites among them are left out of the rotations, kept in the skeleton), or null for every node.</summary>
    public string? Joints { get; init; }

    public int Start { get; init; }

    public int End { get; init; } = int.MaxValue;

    public string[] Spaces => Space == "both" ? ["local", "world"] : [Space];

    public int ComponentCount => Representation switch { "quaternion" => 4, "euler" or "axis-angle" => 3, "6d" => 6, _ => 9 };

    /// <summary>The entries in archive order: the complete skeleton, what the rotations are, the frames, the rotations, the times and local translations.</summary>
    public string[] Keys =>
    [
        "names", "parents", "offsets", "is_end_site", "rotation_nodes", "rotation_orders", "frame_time", "representation", "components",
        .. Representation switch { "euler" => ["euler_orders"], "quaternion" => ["quaternion_order"], _ => Array.Empty<string>() },
        "frames", .. Spaces.Select(s => s + "_rotations"), "times", "local_translations",
    ];

    /// <summary>The word of a library representation in the archive and JSON: as the CLI's <c>--as</c> names it.</summary>
    public static string Word(RotationRepresentation representation) => representation switch
    {
        RotationRepresentation.SixD => "6d",
        RotationRepresentation.AxisAngle => "axis-angle",
        _ => representation.ToString().ToLowerInvariant(),
    };

    public string[] Components => Representation switch
    {
        "quaternion" => QuaternionOrder == QuaternionOrder.Wxyz ? ["qw", "qx", "qy", "qz"] : ["qx", "qy", "qz", "qw"],
        "euler" => ["rx", "ry", "rz"],
        "6d" => ["r00", "r10", "r20", "r01", "r11", "r21"],
        "axis-angle" => ["ax", "ay", "az"],
        _ => ["r11", "r12", "r13", "r21", "r22", "r23", "r31", "r32", "r33"],
    };
}

/// <summary>Checks every entry of a <c>rotations</c> <c>.npz</c>: the complete skeleton, dtypes, shapes, each rotation against forward kinematics, the times and local translations, and (every node, local quaternions) the positions rebuilt from the archive alone.</summary>
internal static class RotationNpzChecks
{
    private const double Tolerance = 1e-9;

    public static void Check(BvhData data, Dictionary<string, NpyArray> npz, RotationNpzExpectation expected, string what)
    {
        Assert.Equal(expected.Keys, npz.Keys);
        BvhJoint[] nodes = [.. expected.Joints is string list ? NodeSelection.Parse(data.Skeleton, list).Indices.Select(i => data.Skeleton.Joints[i]) : data.Skeleton.Joints];
        BvhJoint[] joints = [.. nodes.Where(j => !j.IsEndSite)];
        int frames = Math.Min(expected.End, data.FrameCount) - expected.Start;

        // The complete skeleton over every selected node, End Sites too; the per-joint rows name their nodes.
        Assert.Equal([nodes.Length], npz["names"].Shape);
        Assert.Equal(nodes.Select(j => j.UniqueName), npz["names"].Strings());
        Assert.Equal("<i8", npz["parents"].Descr);
        Assert.Equal([nodes.Length], npz["parents"].Shape);
        Assert.Equal(nodes.Select(j => (long)NearestWrittenAncestor(j, nodes)), npz["parents"].Int64s());
        Assert.Equal([nodes.Length, 3], npz["offsets"].Shape);
        Assert.Equal(nodes.SelectMany(j => new[] { j.Offset.X, j.Offset.Y, j.Offset.Z }), npz["offsets"].Doubles());
        Assert.Equal([nodes.Length], npz["is_end_site"].Shape);
        Assert.Equal(nodes.Select(j => j.IsEndSite ? (byte)1 : (byte)0), npz["is_end_site"].Bytes());
        Assert.Equal([joints.Length], npz["rotation_nodes"].Shape);
        Assert.Equal(joints.Select(j => (long)Array.IndexOf(nodes, j)), npz["rotation_nodes"].Int64s());
        Assert.Equal("<U3", npz["rotation_orders"].Descr);
        Assert.Equal(joints.Select(j => string.Concat(j.Channels.Select(c => c.ToString()).Where(c => c.EndsWith("Rotation", StringComparison.Ordinal)).Select(c => c[0]))), npz["rotation_orders"].Strings());
        Assert.Equal("<f8", npz["frame_time"].Descr);
        Assert.Empty(npz["frame_time"].Shape);
        Assert.Equal(data.FrameTime, npz["frame_time"].Doubles().Single());
        Assert.Empty(npz["representation"].Shape);
        Assert.Equal(expected.Representation, npz["representation"].Strings().Single());
        Assert.Equal([expected.ComponentCount], npz["components"].Shape);
        Assert.Equal(expected.Components, npz["components"].Strings());
        EulerOrder[] orders = [.. joints.Select(j => expected.EulerOrder ?? OwnOrder(j))];
        if (expected.Representation == "euler")
        {
            Assert.Equal("<U3", npz["euler_orders"].Descr);
            Assert.Equal([joints.Length], npz["euler_orders"].Shape);
            Assert.Equal(orders.Select(o => o.ToString()), npz["euler_orders"].Strings());
        }
        else if (expected.Representation == "quaternion")
        {
            Assert.Equal("<U4", npz["quaternion_order"].Descr);
            Assert.Empty(npz["quaternion_order"].Shape);
            Assert.Equal(expected.QuaternionOrder == QuaternionOrder.Wxyz ? "wxyz" : "xyzw", npz["quaternion_order"].Strings().Single());
        }

        Assert.Equal([frames], npz["frames"].Shape);
        Assert.Equal(Enumerable.Range(expected.Start, frames).Select(f => (long)f), npz["frames"].Int64s());

        var kinematics = new ForwardKinematics(data.Skeleton);
        foreach (string space in expected.Spaces)
        {
            NpyArray array = npz[space + "_rotations"];
            long[] shape = expected.Representation == "matrix" ? [frames, joints.Length, 3, 3] : [frames, joints.Length, expected.ComponentCount];
            Assert.Equal("<f8", array.Descr);
            Assert.Equal(shape, array.Shape);
            Assert.False(array.FortranOrder);
            double[] values = array.Doubles();
            for (int f = 0; f < frames; f++)
            {
                int frame = expected.Start + f;
                Quaterniond[] rotations = space == "world" ? kinematics.ComputeWorldRotations(data.GetFrame(frame)) : kinematics.ComputeLocalRotations(data.GetFrame(frame));
                Matrix4d[] world = kinematics.ComputeWorldMatrices(data.GetFrame(frame));
                for (int k = 0; k < joints.Length; k++)
                {
                    BvhJoint joint = joints[k];
                    string at = string.Create(CultureInfo.InvariantCulture, $"{what}: {space}_rotations[{f}, {k}] ('{joint.UniqueName}', frame {frame})");
                    ReadOnlySpan<double> row = values.AsSpan(((f * joints.Length) + k) * expected.ComponentCount, expected.ComponentCount);

                    // The matrices come from the matrix chain (ComputeLocalMatrix, ComputeWorldMatrices), not from the quaternions.
                    Matrix4d matrix = RotationBlock(space == "world" ? world[joint.Index] : kinematics.ComputeLocalMatrix(data.GetFrame(frame), joint.Index));
                    switch (expected.Representation)
                    {
                        case "quaternion":
                            CheckQuaternion(rotations[joint.Index], row, expected.QuaternionOrder, at);
                            break;
                        case "euler":
                            CheckEuler(matrix, row, orders[k], at);
                            break;
                        case "6d":
                            for (int e = 0; e < 6; e++)
                            {
                                Approx.Equal(matrix[e % 3, e / 3], row[e], Tolerance, $"{at} 6d element {e}: matrix [{e % 3}, {e / 3}]");
                            }

                            break;
                        case "axis-angle":
                            CheckAxisAngle(rotations[joint.Index], row, at);
                            break;
                        default:
                            for (int e = 0; e < 9; e++)
                            {
                                Approx.Equal(matrix[e / 3, e % 3], row[e], Tolerance, $"{at} element [{e / 3}, {e % 3}]");
                            }

                            break;
                    }
                }
            }
        }

        NumpyChecks.TakeRows(data, npz, joints, expected.Start, frames, what);
        if (expected.Joints is null && expected.Representation == "quaternion" && expected.Spaces.Contains("local"))
        {
            NumpyChecks.Rebuild(npz, expected.QuaternionOrder, what + " (rotations archive)", Positions(data, nodes, expected.Start, frames));
        }
    }

    /// <summary>Every node's world position per frame, <c>[F, N, 3]</c> flattened, by forward kinematics.</summary>
    private static double[] Positions(BvhData data, BvhJoint[] nodes, int start, int frames)
    {
        var kinematics = new ForwardKinematics(data.Skeleton);
        var positions = new List<double>(frames * nodes.Length * 3);
        for (int f = 0; f < frames; f++)
        {
            Vector3d[] p = kinematics.ComputePositions(data.GetFrame(start + f));
            positions.AddRange(nodes.SelectMany(n => new[] { p[n.Index].X, p[n.Index].Y, p[n.Index].Z }));
        }

        return [.. positions];
    }

    /// <summary>
    /// An axis-angle row: the angle (its length) in [0, π], and the exp map back to a quaternion,
    /// <c>(cos(θ/2), sin(θ/2) * axis)</c>, is the rotation (up to the sign of <c>q</c>) to 1e-12.
    /// </summary>
    public static void CheckAxisAngle(Quaterniond q, ReadOnlySpan<double> row, string at)
    {
        double angle = Math.Sqrt((row[0] * row[0]) + (row[1] * row[1]) + (row[2] * row[2]));
        Assert.True(angle is >= 0.0 and <= Math.PI, $"{at}: angle {angle} outside [0, pi]");
        double half = Math.Sin(angle / 2) / (angle == 0.0 ? 1.0 : angle);
        var back = new Quaterniond(row[0] * half, row[1] * half, row[2] * half, Math.Cos(angle / 2));
        double sign = Quaterniond.Dot(q, back) < 0.0 ? -1.0 : 1.0;
        double length = Math.Sqrt(Quaterniond.Dot(q, q));
        Approx.Equal(sign * q.W / length, back.W, 1e-12, at + " exp map w");
        Approx.Equal(sign * q.X / length, back.X, 1e-12, at + " exp map x");
        Approx.Equal(sign * q.Y / length, back.Y, 1e-12, at + " exp map y");
        Approx.Equal(sign * q.Z / length, back.Z, 1e-12, at + " exp map z");
    }

    /// <summary>The index among <paramref name="written"/> of the joint's nearest ancestor in it, or -1.</summary>
    public static int NearestWrittenAncestor(BvhJoint joint, BvhJoint[] written)
    {
        for (BvhJoint? parent = joint.Parent; parent is not null; parent = parent.Parent)
        {
            int index = Array.IndexOf(written, parent);
            if (index >= 0)
            {
                return index;
            }
        }

        return -1;
    }

    /// <summary>A joint's own order: its rotation channels' axes in CHANNELS order, then the missing ones in X, Y, Z order.</summary>
    private static EulerOrder OwnOrder(BvhJoint joint)
    {
        string listed = string.Concat(joint.Channels.Select(c => c.ToString()).Where(c => c.EndsWith("Rotation", StringComparison.Ordinal)).Select(c => c[0]).Distinct());
        return Enum.Parse<EulerOrder>(listed + string.Concat("XYZ".Where(a => !listed.Contains(a, StringComparison.Ordinal))));
    }

    private static void CheckQuaternion(Quaterniond q, ReadOnlySpan<double> row, QuaternionOrder order, string at)
    {
        (double w, double x, double y, double z) = order == QuaternionOrder.Wxyz ? (row[0], row[1], row[2], row[3]) : (row[3], row[0], row[1], row[2]);
        Assert.True(w >= 0.0, $"{at}: w = {w}");

        // w >= 0 picks q or -q; where w is about 0 either may come out, so match the sign the row chose.
        double sign = Math.Abs(q.W) > Tolerance ? Math.Sign(q.W) : Math.Sign(Quaterniond.Dot(q, new Quaterniond(x, y, z, w)));
        Approx.Equal(sign * q.W, w, Tolerance, at + " w");
        Approx.Equal(sign * q.X, x, Tolerance, at + " x");
        Approx.Equal(sign * q.Y, y, Tolerance, at + " y");
        Approx.Equal(sign * q.Z, z, Tolerance, at + " z");
    }

    /// <summary>Angles by axis, composing in <paramref name="order"/> to the expected rotation, within the documented ranges.</summary>
    private static void CheckEuler(Matrix4d expected, ReadOnlySpan<double> byAxis, EulerOrder order, string at)
    {
        double first = byAxis[order.Axis(0)];
        double second = byAxis[order.Axis(1)];
        double third = byAxis[order.Axis(2)];
        Assert.True(first is > -180.0 and <= 180.0 && third is > -180.0 and <= 180.0 && second is >= -90.0 and <= 90.0, $"{at}: {order} angles {first}, {second}, {third} out of range");
        Approx.Equal(expected, EulerAngles.ToMatrix(order, first, second, third), Tolerance, $"{at} ({order})");
    }

    private static Matrix4d RotationBlock(Matrix4d m) =>
        new(m[0, 0], m[0, 1], m[0, 2], 0, m[1, 0], m[1, 1], m[1, 2], 0, m[2, 0], m[2, 1], m[2, 2], 0, 0, 0, 0, 1);
}
