using System.Globalization;
using BvhAnimator.Rotations;

namespace BvhAnimator.Tests;

/// <summary>6D and axis-angle rotations (the library's npz, unrounded): 6D against the matrix output, axis-angle against the quaternions by the exp map, on every file; hand-worked axis-angles, the sign at π.</summary>
public sealed class RotationRepresentationTests
{
    public static TheoryData<string> Files => ConcatenateTests.Files;

    [Theory]
    [MemberData(nameof(Files))]
    public void Write_SixDOnEveryFile_IsTheMatrixOutputsFirstTwoColumns(string path)
    {
        BvhData data = BvhParser.ParseFile(path);
        double[] sixD = Rotations(data, RotationRepresentation.SixD, out long[] shape);
        double[] matrix = Rotations(data, RotationRepresentation.Matrix, out long[] matrixShape);
        Assert.Equal([.. matrixShape[..3], 6], shape);
        long rows = shape[0] * shape[1] * shape[2];
        for (long r = 0; r < rows; r++)
        {
            // sixD[..., 3c + i] is element [i, c] of the row-by-row matrix, for columns c = 0, 1.
            for (int c = 0; c < 2; c++)
            {
                for (int i = 0; i < 3; i++)
                {
                    double expected = matrix[(9 * r) + (3 * i) + c];
                    if (sixD[(6 * r) + (3 * c) + i] != expected)
                    {
                        Assert.Fail(string.Create(CultureInfo.InvariantCulture, $"{path}: rotation row {r}: 6d element {(3 * c) + i} is {sixD[(6 * r) + (3 * c) + i]:R}, matrix [{i}, {c}] is {expected:R}"));
                    }
                }
            }
        }
    }

    [Theory]
    [MemberData(nameof(Files))]
    public void Write_AxisAngleOnEveryFile_AngleInZeroToPiAndExpMapGivesTheQuaternionBack(string path)
    {
        BvhData data = BvhParser.ParseFile(path);
        double[] axisAngle = Rotations(data, RotationRepresentation.AxisAngle, out long[] shape);
        double[] quaternions = Rotations(data, RotationRepresentation.Quaternion, out long[] quaternionShape);
        Assert.Equal([.. quaternionShape[..3], 3], shape);
        long rows = shape[0] * shape[1] * shape[2];
        double worst = 0.0;
        long worstRow = -1;
        for (long r = 0; r < rows; r++)
        {
            (double x, double y, double z) = (axisAngle[3 * r], axisAngle[(3 * r) + 1], axisAngle[(3 * r) + 2]);
            double angle = Math.Sqrt((x * x) + (y * y) + (z * z));
            Assert.True(angle <= Math.PI, string.Create(CultureInfo.InvariantCulture, $"{path}: rotation row {r}: angle {angle:R} above pi"));

            // The exp map: (cos(angle / 2), sin(angle / 2) * axis), compared with q or -q (the same rotation).
            double sinc = angle == 0.0 ? 0.5 : Math.Sin(angle / 2) / angle;
            (double w, double qx, double qy, double qz) = (quaternions[4 * r], quaternions[(4 * r) + 1], quaternions[(4 * r) + 2], quaternions[(4 * r) + 3]);
            double[] back = [Math.Cos(angle / 2), x * sinc, y * sinc, z * sinc];
            double sign = (back[0] * w) + (back[1] * qx) + (back[2] * qy) + (back[3] * qz) < 0.0 ? -1.0 : 1.0;
            double error = Math.Max(Math.Max(Math.Abs(back[0] - (sign * w)), Math.Abs(back[1] - (sign * qx))), Math.Max(Math.Abs(back[2] - (sign * qy)), Math.Abs(back[3] - (sign * qz))));
            if (error > worst)
            {
                (worst, worstRow) = (error, r);
            }
        }

        Assert.True(worst <= 1e-12, string.Create(CultureInfo.InvariantCulture, $"{path}: the exp map of rotation row {worstRow} is {worst:R} from its quaternion"));
    }

    [Theory]
    [InlineData(0, 0, 0, 0, 0, 0)]
    [InlineData(90, 0, 0, 0, 0, Math.PI / 2)]
    [InlineData(0, -90, 0, -Math.PI / 2, 0, 0)]
    [InlineData(0, 0, 1e-7, 0, 1e-7 * Math.PI / 180, 0)]
    [InlineData(0, 0, 180, 0, Math.PI, 0)]
    [InlineData(0, 0, -180, 0, Math.PI, 0)] // cos(-90°) > 0 puts the quaternion's y below 0: the rule near pi makes it +pi
    [InlineData(0, 180, 180, 0, 0, Math.PI)] // Rx(180) * Ry(180) = Rz(180)
    [InlineData(0, -180, 0, Math.PI, 0, 0)]
    [InlineData(-120, 0, 0, 0, 0, -2 * Math.PI / 3)]
    public void Write_AxisAngleOfKnownRotations_IsTheAxisTimesRadiansWithThePositiveAxisAtPi(double z, double x, double y, double ax, double ay, double az)
    {
        // One joint, channels Zrotation Xrotation Yrotation: R = Rz(z) * Rx(x) * Ry(y).
        BvhData data = BvhParser.ParseText(TestBvh.OneBone(TestBvh.Zxy).Frame(z, x, y).ToString());
        double[] written = Rotations(data, RotationRepresentation.AxisAngle, out long[] shape);
        Assert.Equal([2, 1, 1, 3], shape); // local, then world: the same for a root
        double[] expected = [ax, ay, az];
        for (int c = 0; c < 6; c++)
        {
            Approx.Equal(expected[c % 3], written[c], 1e-15 + (1e-12 * Math.Abs(expected[c % 3])), $"Rz({z}) Rx({x}) Ry({y}): {(c < 3 ? "local" : "world")} component {"xyz"[c % 3]}");
        }
    }

    [Theory]
    [InlineData(0, 0, 180)]
    [InlineData(0, 0, -180)]
    [InlineData(0, -180, 0)]
    [InlineData(-165, 15, -90)] // w = 1.1e-16 and z the largest and negative: the sign of w is rounding
    [InlineData(-165, -15, 90)]
    [InlineData(-165, -90, 15)] // y and z equal in size but for rounding: the first of them is positive
    [InlineData(-150, -90, 30)]
    public void Write_AxisAngleOfTurnsByPi_IsPiTimesTheAxisWhoseLargestComponentIsPositive(double z, double x, double y)
    {
        // A turn by pi about n is R = 2 n n^T - I: n n^T = (R + I) / 2, from the matrix of the channels, not from a quaternion.
        Matrix4d r = EulerAngles.ToMatrix(EulerOrder.ZXY, z, x, y);
        int j = Enumerable.Range(0, 3).MaxBy(i => r[i, i]);
        double[] n = [.. Enumerable.Range(0, 3).Select(i => (r[i, j] + (i == j ? 1 : 0)) / 2 / Math.Sqrt((r[j, j] + 1) / 2))];
        double largest = n.Max(Math.Abs);
        double pick = n.First(c => Math.Abs(c) >= largest - 1e-9);
        double[] expected = [.. n.Select(c => Math.Sign(pick) * c * Math.PI)];

        BvhData data = BvhParser.ParseText(TestBvh.OneBone(TestBvh.Zxy).Frame(z, x, y).ToString());
        double[] written = Rotations(data, RotationRepresentation.AxisAngle, out _);
        for (int c = 0; c < 6; c++)
        {
            Approx.Equal(expected[c % 3], written[c], 1e-12, $"Rz({z}) Rx({x}) Ry({y}): {(c < 3 ? "local" : "world")} component {"xyz"[c % 3]}");
        }
    }

    /// <summary>The local and world rotations of every joint, every frame, as the npz holds them: <c>[2, F, J, ...]</c> flattened, and that shape with the components last (a matrix's 9 as one).</summary>
    private static double[] Rotations(BvhData data, RotationRepresentation representation, out long[] shape)
    {
        using var output = new MemoryStream();
        FrameWriter.Write(FrameSource.FromData(data), output, new RotationWriteOptions { Format = RotationFormat.Npz, Representation = representation, Space = RotationSpace.Both });
        Dictionary<string, NpyArray> npz = NpyReader.ReadArchive(output.ToArray());
        long[] one = npz["local_rotations"].Shape;
        Assert.Equal(one, npz["world_rotations"].Shape);
        long[] perRotation = representation switch
        {
            RotationRepresentation.Quaternion => [4],
            RotationRepresentation.Matrix => [3, 3],
            RotationRepresentation.SixD => [6],
            _ => [3],
        };
        Assert.Equal([data.FrameCount, npz["rotation_nodes"].Shape[0], .. perRotation], one);
        shape = [2, one[0], one[1], one[2..].Aggregate(1L, (a, b) => a * b)];
        return [.. npz["local_rotations"].Doubles(), .. npz["world_rotations"].Doubles()];
    }
}
