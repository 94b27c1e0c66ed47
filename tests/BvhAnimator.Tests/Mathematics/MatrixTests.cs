using System.Globalization;
using System.Numerics;

namespace BvhAnimator.Tests;

public class MatrixTests
{
    private const double Tol = 1e-12;

    private const double Cos30 = 0.86602540378443864676; // √3 / 2

    // ---- Course examples: composition order ----

    [Fact]
    public void Multiply_TranslateAndScale_OrderMattersAsHandComputed()
    {
        Matrix4d ts = MatrixUtils.Translate(1, 1, 1) * MatrixUtils.Scale(2);
        Matrix4d st = MatrixUtils.Scale(2) * MatrixUtils.Translate(1, 1, 1);

        Approx.Equal(new Matrix4d(2, 0, 0, 1, 0, 2, 0, 1, 0, 0, 2, 1, 0, 0, 0, 1), ts, 0.0, "T*S");
        Approx.Equal(new Matrix4d(2, 0, 0, 2, 0, 2, 0, 2, 0, 0, 2, 2, 0, 0, 0, 1), st, 0.0, "S*T");
        Assert.True(ts != st);
    }

    [Fact]
    public void Rotate_Ninety_MapsAxesRightHanded()
    {
        Approx.Equal(Vector3d.UnitZ, MatrixUtils.RotateX(90).TransformPoint(Vector3d.UnitY), 0.0, "Rx(90)*Y");
        Approx.Equal(Vector3d.UnitX, MatrixUtils.RotateY(90).TransformPoint(Vector3d.UnitZ), 0.0, "Ry(90)*Z");
        Approx.Equal(Vector3d.UnitY, MatrixUtils.RotateZ(90).TransformPoint(Vector3d.UnitX), 0.0, "Rz(90)*X");
    }

    [Theory]
    [InlineData(0.0, 0.0, 1.0)]
    [InlineData(90.0, 1.0, 0.0)]
    [InlineData(180.0, 0.0, -1.0)]
    [InlineData(270.0, -1.0, 0.0)]
    [InlineData(360.0, 0.0, 1.0)]
    [InlineData(450.0, 1.0, 0.0)]
    [InlineData(-90.0, -1.0, 0.0)]
    [InlineData(-180.0, 0.0, -1.0)]
    [InlineData(-630.0, 1.0, 0.0)]
    public void Rotate_MultipleOfNinety_EntriesAreExact(double degrees, double s, double c)
    {
        Approx.Equal(new Matrix4d(1, 0, 0, 0, 0, c, -s, 0, 0, s, c, 0, 0, 0, 0, 1), MatrixUtils.RotateX(degrees), 0.0, "RotateX");
        Approx.Equal(new Matrix4d(c, 0, s, 0, 0, 1, 0, 0, -s, 0, c, 0, 0, 0, 0, 1), MatrixUtils.RotateY(degrees), 0.0, "RotateY");
        Approx.Equal(new Matrix4d(c, -s, 0, 0, s, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1), MatrixUtils.RotateZ(degrees), 0.0, "RotateZ");
    }

    [Fact]
    public void Multiply_RxRyVersusRyRx_DifferAndMatchHandComputed()
    {
        Matrix4d rx = MatrixUtils.RotateX(90);
        Matrix4d ry = MatrixUtils.RotateY(90);

        // Rx(90) = [1 0 0; 0 0 -1; 0 1 0], Ry(90) = [0 0 1; 0 1 0; -1 0 0].
        var rxry = new Matrix4d(0, 0, 1, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1);
        var ryrx = new Matrix4d(0, 1, 0, 0, 0, 0, -1, 0, -1, 0, 0, 0, 0, 0, 0, 1);
        Approx.Equal(rxry, rx * ry, 0.0, "Rx*Ry");
        Approx.Equal(ryrx, ry * rx, 0.0, "Ry*Rx");
        Assert.NotEqual(rx * ry, ry * rx);
    }

    // ---- RotateAroundAxis and RotateTowardsVector ----

    [Theory]
    [InlineData(0.0)]
    [InlineData(17.5)]
    [InlineData(45.0)]
    [InlineData(90.0)]
    [InlineData(-120.0)]
    [InlineData(180.0)]
    [InlineData(333.0)]
    public void RotateAroundAxis_UnitAxes_EqualsAxisRotations(double degrees)
    {
        Approx.Equal(MatrixUtils.RotateX(degrees), MatrixUtils.RotateAroundAxis(Vector3d.UnitX, degrees), Tol, "about +X");
        Approx.Equal(MatrixUtils.RotateY(degrees), MatrixUtils.RotateAroundAxis(Vector3d.UnitY, degrees), Tol, "about +Y");
        Approx.Equal(MatrixUtils.RotateZ(degrees), MatrixUtils.RotateAroundAxis(Vector3d.UnitZ, degrees), Tol, "about +Z");
        Approx.Equal(MatrixUtils.RotateX(-degrees), MatrixUtils.RotateAroundAxis(new Vector3d(-3, 0, 0), degrees), Tol, "about -X");
        Approx.Equal(MatrixUtils.RotateY(-degrees), MatrixUtils.RotateAroundAxis(new Vector3d(0, -0.5, 0), degrees), Tol, "about -Y");
        Approx.Equal(MatrixUtils.RotateZ(-degrees), MatrixUtils.RotateAroundAxis(new Vector3d(0, 0, -7), degrees), Tol, "about -Z");
    }

    [Fact]
    public void RotateAroundAxis_ArbitraryAxes_EqualsRodriguesAndFixesAxis()
    {
        var random = new Random(20240611);
        List<Vector3d> axes =
        [
            new Vector3d(1, 1, 1), new Vector3d(-1, 2, -3), new Vector3d(1e-9, 1, 0), new Vector3d(0, 1e-9, -1),
            new Vector3d(1, 0, 1e-12), new Vector3d(0, -1, 1), new Vector3d(5, 0, -5),
        ];
        while (axes.Count < 200)
        {
            axes.Add(RandomVector(random) * (0.01 + (10.0 * random.NextDouble())));
        }

        for (int i = 0; i < axes.Count; i++)
        {
            double degrees = (random.NextDouble() * 720.0) - 360.0;
            Matrix4d actual = MatrixUtils.RotateAroundAxis(axes[i], degrees);
            string what = string.Create(CultureInfo.InvariantCulture, $"axis {axes[i]}, {degrees:R} degrees");

            Approx.Equal(Rodrigues(axes[i], degrees), actual, Tol, what);
            Approx.Equal(axes[i], actual.TransformPoint(axes[i]), Tol * axes[i].Length, what + ", axis image");
        }
    }

    [Theory]
    [InlineData(0.0, 0.0, 0.0)]
    [InlineData(double.NaN, 1.0, 0.0)]
    [InlineData(0.0, double.PositiveInfinity, 0.0)]
    public void RotateAroundAxisAndTowardsVector_ZeroOrNonFinite_ThrowArgumentException(double x, double y, double z)
    {
        var v = new Vector3d(x, y, z);

        Assert.Equal("axis", Assert.Throws<ArgumentException>(() => MatrixUtils.RotateAroundAxis(v, 30)).ParamName);
        Assert.Equal("direction", Assert.Throws<ArgumentException>(() => MatrixUtils.RotateTowardsVector(v)).ParamName);
    }

    [Fact]
    public void RotateTowardsVector_ManyDirections_MapsYOntoDirectionAndIsProperRotation()
    {
        var random = new Random(7);
        List<Vector3d> targets =
        [
            Vector3d.UnitY, -Vector3d.UnitY, Vector3d.UnitX, -Vector3d.UnitX, Vector3d.UnitZ, -Vector3d.UnitZ,
            new Vector3d(0, 42, 0), new Vector3d(0, -0.001, 0), new Vector3d(-5, 0, 0), new Vector3d(0, 0, 1e-6),
            new Vector3d(3, 4, 12), new Vector3d(1e-10, -1, 0),
        ];
        while (targets.Count < 200)
        {
            targets.Add(RandomVector(random) * (0.001 + (100.0 * random.NextDouble())));
        }

        foreach (Vector3d v in targets)
        {
            Matrix4d m = MatrixUtils.RotateTowardsVector(v);
            string what = string.Create(CultureInfo.InvariantCulture, $"towards {v}");

            Vector3d unit = v / Math.Sqrt((v.X * v.X) + (v.Y * v.Y) + (v.Z * v.Z));
            Approx.Equal(unit, m.TransformPoint(Vector3d.UnitY), Tol, what);
            AssertProperRotation(m, what);
        }
    }

    // ---- Frames of reference ----

    [Fact]
    public void FrameOfReference_CubeRotatedAndTranslated_MapsBetweenObjectAndWorld()
    {
        Matrix4d m = MatrixUtils.Translate(3, 2, 0) * MatrixUtils.RotateZ(30);
        Matrix4d inverse = m.Inverse();

        Approx.Equal(new Matrix4d(Cos30, -0.5, 0, 3, 0.5, Cos30, 0, 2, 0, 0, 1, 0, 0, 0, 0, 1), m, Tol, "M");
        Approx.Equal(Vector3d.Zero, inverse.TransformPoint(new Vector3d(3, 2, 0)), Tol, "world origin of cube");
        Approx.Equal(new Vector3d(3, 2, 0), m.TransformPoint(Vector3d.Zero), Tol, "object origin");
        Approx.Equal(new Vector3d(3 + Cos30, 2.5, 0), m.TransformPoint(Vector3d.UnitX), Tol, "object (1,0,0)");
        Approx.Equal(Vector3d.UnitX, inverse.TransformPoint(new Vector3d(3 + Cos30, 2.5, 0)), Tol, "world back to object");

        // [Rᵀ | -Rᵀt] with t = (3, 2, 0).
        var expectedInverse = new Matrix4d(
            Cos30, 0.5, 0, -((3 * Cos30) + 1),
            -0.5, Cos30, 0, 1.5 - (2 * Cos30),
            0, 0, 1, 0,
            0, 0, 0, 1);
        Approx.Equal(expectedInverse, inverse, Tol, "M^-1");
        Approx.Equal(expectedInverse, m.RigidInverse(), Tol, "rigid M^-1");
    }

    [Fact]
    public void RigidInverse_RandomRigidTransforms_EqualsInverse()
    {
        var random = new Random(11);
        for (int i = 0; i < 50; i++)
        {
            Vector3d t = RandomVector(random) * 10.0;
            Matrix4d m = MatrixUtils.Translate(t) * MatrixUtils.RotateAroundAxis(RandomVector(random), random.NextDouble() * 360.0);

            Approx.Equal(m.Inverse(), m.RigidInverse(), 1e-11, $"rigid #{i}");
            Approx.Equal(Matrix4d.Identity, m * m.RigidInverse(), 1e-11, $"M*rigid #{i}");
        }
    }

    // ---- Matrix4d basics ----

    [Fact]
    public void Indexer_RowByRowConstructor_ReadsRowThenColumnAndRejectsOutOfRange()
    {
        Matrix4d m = Sequential();
        for (int i = 0; i < 16; i++)
        {
            Assert.Equal(i + 1.0, m[i / 4, i % 4]);
            Assert.Equal(i % 5 == 0 ? 1.0 : 0.0, Matrix4d.Identity[i / 4, i % 4]);
        }

        Assert.Equal(12.0, m.M34);
        Assert.Equal(new Vector3d(4, 8, 12), m.Translation);
        Assert.False(m.IsAffine);
        Assert.True(Matrix4d.Identity.IsIdentity && Matrix4d.Identity.IsAffine);
        Assert.False(MatrixUtils.Translate(0, 0, 1e-300).IsIdentity);
        Assert.Throws<ArgumentOutOfRangeException>(() => m[-1, 0]);
        Assert.Throws<ArgumentOutOfRangeException>(() => m[4, 0]);
        Assert.Throws<ArgumentOutOfRangeException>(() => m[0, -1]);
        Assert.Throws<ArgumentOutOfRangeException>(() => m[0, 4]);
    }

    [Fact]
    public void Multiply_IntegerMatrices_EqualsHandComputedProduct()
    {
        var a = new Matrix4d(2, 0, 1, 3, 1, 1, 0, 2, 0, 3, 1, 1, 4, 1, 2, 0);
        var b = new Matrix4d(1, 2, 0, -1, 0, 1, 3, 2, -2, 0, 1, 1, 1, -1, 2, 0);

        var expected = new Matrix4d(3, 1, 7, -1, 3, 1, 7, 1, -1, 2, 12, 7, 0, 9, 5, 0);
        Approx.Equal(expected, a * b, 0.0, "A*B");
        Approx.Equal(expected, Matrix4d.Multiply(a, b), 0.0, "Multiply(A, B)");
        Approx.Equal(Sequential(), Matrix4d.Identity * Sequential(), 0.0, "I*M");
        Approx.Equal(Sequential(), Sequential() * Matrix4d.Identity, 0.0, "M*I");
        Approx.Equal(new Matrix4d(4, 0, 2, 6, 2, 2, 0, 4, 0, 6, 2, 2, 8, 2, 4, 0), a * 2.0, 0.0, "A*2");
    }

    [Fact]
    public void Transpose_Sequential_SwapsRowsAndColumns()
    {
        var expected = new Matrix4d(1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15, 4, 8, 12, 16);

        Approx.Equal(expected, Sequential().Transpose(), 0.0, "Mᵀ");
    }

    [Fact]
    public void Determinant_KnownMatrices_EqualsHandComputed()
    {
        Assert.Equal(-32.0, new Matrix4d(2, 0, 1, 3, 1, 1, 0, 2, 0, 3, 1, 1, 4, 1, 2, 0).Determinant());
        Assert.Equal(22.0, new Matrix4d(1, 2, 0, -1, 0, 1, 3, 2, -2, 0, 1, 1, 1, -1, 2, 0).Determinant());
        Assert.Equal(0.0, Sequential().Determinant());
        Assert.Equal(24.0, MatrixUtils.Scale(2, 3, 4).Determinant());
        Assert.Equal(-1.0, MatrixUtils.Scale(1, -1, 1).Determinant());
        Approx.Equal(1.0, (MatrixUtils.Translate(5, -2, 7) * MatrixUtils.RotateAroundAxis(new Vector3d(1, 2, 3), 40)).Determinant(), Tol, "det(T*R)");
    }

    [Fact]
    public void Inverse_KnownMatrices_EqualsHandComputed()
    {
        var unitTriangular = new Matrix4d(1, 2, 0, 0, 0, 1, 3, 0, 0, 0, 1, 4, 0, 0, 0, 1);
        var expected = new Matrix4d(1, -2, 6, -24, 0, 1, -3, 12, 0, 0, 1, -4, 0, 0, 0, 1);

        Approx.Equal(expected, unitTriangular.Inverse(), 0.0, "triangular^-1");
        Approx.Equal(MatrixUtils.Translate(-1, -2, -3), MatrixUtils.Translate(1, 2, 3).Inverse(), 0.0, "T^-1");
        Approx.Equal(MatrixUtils.Scale(0.5, 0.25, -0.125), MatrixUtils.Scale(2, 4, -8).Inverse(), 0.0, "S^-1");
    }

    [Fact]
    public void Inverse_RandomWellConditioned_TimesMatrixIsIdentity()
    {
        var random = new Random(3);
        for (int n = 0; n < 100; n++)
        {
            double[] e = new double[16];
            for (int i = 0; i < 16; i++)
            {
                e[i] = (2.0 * random.NextDouble()) - 1.0 + (i % 5 == 0 ? 4.0 : 0.0);
            }

            Matrix4d m = FromRows(e);
            Assert.True(m.TryInvert(out Matrix4d inverse));
            Approx.Equal(Matrix4d.Identity, m * inverse, Tol, $"M*M^-1 #{n}");
            Approx.Equal(Matrix4d.Identity, inverse * m, Tol, $"M^-1*M #{n}");
        }
    }

    [Fact]
    public void Inverse_SingularMatrix_TryInvertFalseAndInverseThrows()
    {
        // Row 3 is row 1 plus row 2.
        var singular = new Matrix4d(1, 2, 3, 4, 0, 1, -1, 2, 1, 3, 2, 6, 5, 0, 1, 1);

        Assert.False(singular.TryInvert(out Matrix4d inverse));
        Assert.True(double.IsNaN(inverse.M11));
        Assert.Throws<InvalidOperationException>(() => singular.Inverse());
        Assert.Throws<InvalidOperationException>(() => MatrixUtils.Scale(1, 0, 1).Inverse());
    }

    [Fact]
    public void TransformPointAndDirection_Translation_AffectsOnlyPoints()
    {
        Matrix4d m = MatrixUtils.Translate(10, 20, 30) * MatrixUtils.Scale(2, 3, 4);
        var p = new Vector3d(1, -1, 0.5);

        Approx.Equal(new Vector3d(12, 17, 32), m.TransformPoint(p), 0.0, "point");
        Approx.Equal(new Vector3d(12, 17, 32), m * p, 0.0, "M * point");
        Vector3d[] points = [p];
        MatrixUtils.ApplyTransform(m, points);
        Approx.Equal(new Vector3d(12, 17, 32), points[0], 0.0, "ApplyTransform");
        Approx.Equal(new Vector3d(2, -3, 2), m.TransformDirection(p), 0.0, "direction");
    }

    [Fact]
    public void TransformPoint_ProjectiveMatrix_DividesByW()
    {
        // A pinhole projection onto z = 1: w = z.
        var perspective = new Matrix4d(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0);
        var homogeneousScale = new Matrix4d(1, 0, 0, 2, 0, 1, 0, 4, 0, 0, 1, 6, 0, 0, 0, 2);

        Approx.Equal(new Vector3d(0.25, 0.5, 1), perspective.TransformPoint(new Vector3d(2, 4, 8)), 0.0, "perspective");
        Approx.Equal(new Vector3d(1.5, 2.5, 3.5), homogeneousScale.TransformPoint(new Vector3d(1, 1, 1)), 0.0, "w = 2");
    }

    [Fact]
    public void ApproximatelyEquals_Tolerance_TrueWithinFalseBeyond()
    {
        var nudged = new Matrix4d(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 5e-10, 0, 0, 0, 1);

        Assert.True(Matrix4d.Identity.ApproximatelyEquals(nudged));
        Assert.True(Matrix4d.Identity.ApproximatelyEquals(nudged, 1e-9));
        Assert.False(Matrix4d.Identity.ApproximatelyEquals(nudged, 1e-10));
        Assert.False(Matrix4d.Identity.ApproximatelyEquals(MatrixUtils.Translate(0, 0, 2e-9)));
        Assert.False(Matrix4d.Identity.ApproximatelyEquals(MatrixUtils.Scale(double.NaN), 1.0));
    }

    [Fact]
    public void Equality_EqualAndDifferentMatrices_ComparesAllElementsAndHashes()
    {
        Matrix4d a = Sequential();
        Matrix4d b = Sequential();
        var negativeZero = new Matrix4d(1, -0.0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);

        Assert.True(a == b);
        Assert.False(a != b);
        Assert.True(a.Equals((object)b));
        Assert.Equal(a.GetHashCode(), b.GetHashCode());
        Assert.True(negativeZero == Matrix4d.Identity);
        Assert.Equal(Matrix4d.Identity.GetHashCode(), negativeZero.GetHashCode());
        Assert.False(a.Equals(null));
        for (int i = 0; i < 16; i++)
        {
            double[] e = [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16];
            e[i] += 0.5;
            Assert.True(a != FromRows(e), $"element {i}");
        }
    }

    [Fact]
    public void ToString_GermanCurrentCulture_UsesInvariantDecimalPoint()
    {
        using var scope = new CultureScope(new CultureInfo("de-DE"));
        Assert.Equal("1,5", 1.5.ToString(CultureInfo.CurrentCulture)); // the swap took effect

        string text = MatrixUtils.Translate(1.5, -2, 3).ToString();

        string expected =
            "[ 1.000000  0.000000  0.000000  1.500000]\n" +
            "[ 0.000000  1.000000  0.000000 -2.000000]\n" +
            "[ 0.000000  0.000000  1.000000  3.000000]\n" +
            "[ 0.000000  0.000000  0.000000  1.000000]";
        Assert.Equal(expected, text);
        Assert.DoesNotContain(',', text);
        Assert.Equal("[1.25    0    0    0]", MatrixUtils.Scale(1.25).ToString("0.##", null).Split('\n')[0]);
    }

    // ---- System.Numerics interop ----

    [Fact]
    public void ToMatrix4x4_Transform_TransposesForRowVectors()
    {
        Matrix4d m = MatrixUtils.Translate(3, -2, 5) * MatrixUtils.RotateAroundAxis(new Vector3d(1, 2, 2), 37) * MatrixUtils.Scale(1, 2, 0.5);
        var p = new Vector3d(0.5, -1.25, 2);

        var translation = MatrixUtils.Translate(1, 2, 3).ToMatrix4x4();
        var viaNumerics = Vector3.Transform(p.ToVector3(), m.ToMatrix4x4());

        Assert.Equal(new Vector3(1, 2, 3), translation.Translation);
        Assert.Equal(0f, translation.M14);
        Approx.Equal(m.TransformPoint(p), Vector3d.FromVector3(viaNumerics), 1e-5, "Vector3.Transform");
    }

    [Fact]
    public void FromMatrix4x4_NumericsMatrices_MatchColumnConventionAndRoundTrip()
    {
        Matrix4x4 numerics = Matrix4x4.CreateRotationZ(MathF.PI / 6f) * Matrix4x4.CreateTranslation(3, 2, 0);
        Matrix4d m = MatrixUtils.Translate(-4, 0.25, 9) * MatrixUtils.RotateAroundAxis(new Vector3d(-1, 3, 0.5), 123) * MatrixUtils.Scale(1.5);

        var roundTrip = Matrix4d.FromMatrix4x4(m.ToMatrix4x4());

        Approx.Equal(MatrixUtils.Translate(3, 2, 0) * MatrixUtils.RotateZ(30), Matrix4d.FromMatrix4x4(numerics), 1e-6, "from numerics");
        Approx.Equal(m, roundTrip, 1e-6, "round trip");
        Assert.NotEqual(m, roundTrip); // float rounding is real, so the tolerance is doing work
    }

    // ---- Helpers ----

    private static Matrix4d Sequential() => new(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16);

    private static Matrix4d FromRows(double[] e) =>
        new(e[0], e[1], e[2], e[3], e[4], e[5], e[6], e[7], e[8], e[9], e[10], e[11], e[12], e[13], e[14], e[15]);

    /// <summary>A random unit vector (not uniformly distributed, which does not matter here).</summary>
    private static Vector3d RandomVector(Random random)
    {
        var v = new Vector3d(random.NextDouble() - 0.5, random.NextDouble() - 0.5, random.NextDouble() - 0.5);
        return v.LengthSquared > 1e-4 ? v / v.Length : Vector3d.UnitX;
    }

    /// <summary>Rodrigues: R = I cosθ + (1 - cosθ) u uᵀ + sinθ [u]×, written out independently of the library.</summary>
    private static Matrix4d Rodrigues(Vector3d axis, double degrees)
    {
        double length = Math.Sqrt((axis.X * axis.X) + (axis.Y * axis.Y) + (axis.Z * axis.Z));
        double x = axis.X / length;
        double y = axis.Y / length;
        double z = axis.Z / length;
        double theta = degrees * Math.PI / 180.0;
        double c = Math.Cos(theta);
        double s = Math.Sin(theta);
        double k = 1.0 - c;
        return new Matrix4d(
            c + (k * x * x), (k * x * y) - (s * z), (k * x * z) + (s * y), 0,
            (k * y * x) + (s * z), c + (k * y * y), (k * y * z) - (s * x), 0,
            (k * z * x) - (s * y), (k * z * y) + (s * x), c + (k * z * z), 0,
            0, 0, 0, 1);
    }

    private static void AssertProperRotation(in Matrix4d m, string what)
    {
        Vector3d[] columns = [new(m.M11, m.M21, m.M31), new(m.M12, m.M22, m.M32), new(m.M13, m.M23, m.M33)];
        for (int i = 0; i < 9; i++)
        {
            Approx.Equal(i / 3 == i % 3 ? 1.0 : 0.0, Vector3d.Dot(columns[i / 3], columns[i % 3]), Tol, $"{what}: column {i / 3} . column {i % 3}");
        }

        Approx.Equal(1.0, Vector3d.Dot(Vector3d.Cross(columns[0], columns[1]), columns[2]), Tol, what + ": det");
        Assert.True(m.IsAffine && m.Translation == Vector3d.Zero, what + ": not a pure rotation");
    }
}
