using System.Globalization;
using BvhAnimator.Rotations;

namespace BvhAnimator.Tests;

/// <summary>What a <c>rotations</c> <c>.npz</c> should hold, worked out from the parsed take with forward kinematics.</summary>
internal sealed record RotationNpzExpectation(string Representation, string Space)
{
    public QuaternionOrder QuaternionOrder { get; init; } = QuaternionOrder.Wxyz;

    public EulerOrder? EulerOrder { get; init; }

    /// <summary>The selected nodes (End Sites among them are left out), or null for every joint.</summary>
    public string? Joints { get; init; }

    public int Start { get; init; }

    public int End { get; init; } = int.MaxValue;

    public string[] Spaces => Space == "both" ? ["local", "world"] : [Space];

    public int ComponentCount => Representation switch { "quaternion" => 4, "euler" => 3, _ => 9 };

    /// <summary>The entries in archive order.</summary>
    public string[] Keys =>
    [
        "names", "parents", "frame_time", "representation", "components",
        .. Representation switch { "euler" => ["euler_orders"], "quaternion" => ["quaternion_order"], _ => Array.Empty<string>() },
        "frames", .. Spaces.Select(s => s + "_rotations"),
    ];

    public string[] Components => Representation switch
    {
        "quaternion" => QuaternionOrder == QuaternionOrder.Wxyz ? ["qw", "qx", "qy", "qz"] : ["qx", "qy", "qz", "qw"],
        "euler" => ["rx", "ry", "rz"],
        _ => ["r11", "r12", "r13", "r21", "r22", "r23", "r31", "r32", "r33"],
    };
}

/// <summary>Checks every entry of a <c>rotations</c> <c>.npz</c>: names, dtypes, shapes, and each rotation against forward kinematics.</summary>
internal static class RotationNpzChecks
{
    private const double Tolerance = 1e-9;

    public static void Check(BvhData data, Dictionary<string, NpyArray> npz, RotationNpzExpectation expected, string what)
    {
        Assert.Equal(expected.Keys, npz.Keys);
        BvhJoint[] joints = [.. (expected.Joints is string list ? NodeSelection.Parse(data.Skeleton, list).Indices.Select(i => data.Skeleton.Joints[i]) : data.Skeleton.Joints).Where(j => !j.IsEndSite)];
        int frames = Math.Min(expected.End, data.FrameCount) - expected.Start;

        Assert.Equal([joints.Length], npz["names"].Shape);
        Assert.Equal(joints.Select(j => j.UniqueName), npz["names"].Strings());
        Assert.Equal("<i8", npz["parents"].Descr);
        Assert.Equal([joints.Length], npz["parents"].Shape);
        Assert.Equal(joints.Select(j => (long)NearestWrittenAncestor(j, joints)), npz["parents"].Int64s());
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
