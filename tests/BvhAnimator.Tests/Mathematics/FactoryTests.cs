using System.Numerics;

namespace BvhAnimator.Tests;

/// <summary>Matrix4d's System.Numerics-style factories (radians), MatrixUtils' degree facade over them, and the conversions to and from System.Numerics.</summary>
public sealed class FactoryTests
{
    private const double Tol = 1e-15;
    private static readonly double s_half = Math.Sqrt(0.5);

    [Fact]
    public void CreateTranslation_PointAndVectorForms_MovePointByOffset()
    {
        var p = new Vector3d(4, 5, 6);

        Assert.Equal(new Vector3d(5, 7, 9), Matrix4d.CreateTranslation(1, 2, 3) * p);
        Assert.Equal(Matrix4d.CreateTranslation(1, 2, 3), Matrix4d.CreateTranslation(new Vector3d(1, 2, 3)));
        Assert.Equal(new Vector3d(1, 2, 3), Matrix4d.CreateTranslation(1, 2, 3).Translation);
    }

    [Fact]
    public void CreateScale_ThreeForms_ScaleEachAxis()
    {
        var p = new Vector3d(1, -1, 0.5);

        Assert.Equal(new Vector3d(2, -3, 2), Matrix4d.CreateScale(2, 3, 4) * p);
        Assert.Equal(Matrix4d.CreateScale(2, 3, 4), Matrix4d.CreateScale(new Vector3d(2, 3, 4)));
        Assert.Equal(new Vector3d(3, -3, 1.5), Matrix4d.CreateScale(3) * p);
    }

    [Fact]
    public void CreateRotationXYZ_QuarterTurnInRadians_TurnAxesRightHanded()
    {
        Approx.Equal(Vector3d.UnitZ, Matrix4d.CreateRotationX(Math.PI / 2) * Vector3d.UnitY, Tol, "Rx(π/2) Y");
        Approx.Equal(Vector3d.UnitX, Matrix4d.CreateRotationY(Math.PI / 2) * Vector3d.UnitZ, Tol, "Ry(π/2) Z");
        Approx.Equal(Vector3d.UnitY, Matrix4d.CreateRotationZ(Math.PI / 2) * Vector3d.UnitX, Tol, "Rz(π/2) X");
    }

    [Fact]
    public void CreateRotationZ_ThirtyDegreesInRadians_GivesCosAndSin()
    {
        Vector3d turned = Matrix4d.CreateRotationZ(Math.PI / 6) * new Vector3d(2, 0, 0);

        Approx.Equal(new Vector3d(Math.Sqrt(3), 1, 0), turned, 1e-15, "Rz(30°) (2, 0, 0)");
    }

    [Fact]
    public void MatrixUtilsRotate_MultiplesOf90Degrees_AreExact()
    {
        var rx90 = new Matrix4d(
            1, 0, 0, 0,
            0, 0, -1, 0,
            0, 1, 0, 0,
            0, 0, 0, 1);

        Assert.Equal(rx90, MatrixUtils.RotateX(90));
        Assert.Equal(rx90, MatrixUtils.RotateX(450));
        Assert.Equal(MatrixUtils.Scale(1, -1, -1), MatrixUtils.RotateX(180));
        Assert.Equal(MatrixUtils.Scale(-1, 1, -1), MatrixUtils.RotateY(-180));
        Assert.Equal(Vector3d.UnitY, MatrixUtils.RotateZ(90) * Vector3d.UnitX);
    }

    [Theory]
    [InlineData(0.0)]
    [InlineData(17.5)]
    [InlineData(-123.0)]
    [InlineData(300.0)]
    public void MatrixUtilsRotate_Degrees_MatchFactoriesInRadians(double degrees)
    {
        double radians = degrees * Math.PI / 180.0;

        Approx.Equal(Matrix4d.CreateRotationX(radians), MatrixUtils.RotateX(degrees), 1e-15, "X");
        Approx.Equal(Matrix4d.CreateRotationY(radians), MatrixUtils.RotateY(degrees), 1e-15, "Y");
        Approx.Equal(Matrix4d.CreateRotationZ(radians), MatrixUtils.RotateZ(degrees), 1e-15, "Z");
    }

    [Fact]
    public void MatrixUtilsTranslateAndScale_AreTheFactories()
    {
        Assert.Equal(Matrix4d.CreateTranslation(1, 2, 3), MatrixUtils.Translate(1, 2, 3));
        Assert.Equal(Matrix4d.CreateTranslation(1, 2, 3), MatrixUtils.Translate(new Vector3d(1, 2, 3)));
        Assert.Equal(Matrix4d.CreateScale(2, 3, 4), MatrixUtils.Scale(2, 3, 4));
        Assert.Equal(Matrix4d.CreateScale(2), MatrixUtils.Scale(2));
    }

    [Fact]
    public void CreateFromAxisAngle_Diagonal120Degrees_CyclesTheAxes()
    {
        // 120° about (1, 1, 1) takes X to Y, Y to Z and Z to X.
        var m = Matrix4d.CreateFromAxisAngle(new Vector3d(2, 2, 2), 2.0 * Math.PI / 3.0);

        Approx.Equal(Vector3d.UnitY, m * Vector3d.UnitX, 1e-15, "X");
        Approx.Equal(Vector3d.UnitZ, m * Vector3d.UnitY, 1e-15, "Y");
        Approx.Equal(Vector3d.UnitX, m * Vector3d.UnitZ, 1e-15, "Z");
        Approx.Equal(MatrixUtils.RotateAroundAxis(new Vector3d(1, 1, 1), 120), m, 1e-14, "five-step method");
    }

    [Fact]
    public void CreateFromAxisAngle_ZeroAxis_Throws()
    {
        Assert.Throws<ArgumentException>(() => Matrix4d.CreateFromAxisAngle(Vector3d.Zero, 1.0));
        Assert.Throws<ArgumentException>(() => Matrix4d.CreateFromAxisAngle(new Vector3d(double.NaN, 0, 0), 1.0));
    }

    [Fact]
    public void CreateFromQuaternion_QuarterTurnAboutZ_MapsXToY()
    {
        var q = new Quaterniond(0, 0, s_half, s_half);

        var m = Matrix4d.CreateFromQuaternion(q);

        Approx.Equal(MatrixUtils.RotateZ(90), m, 1e-15, "matrix");
        Assert.Equal(q.ToMatrix(), m);
        Approx.Equal(q.Rotate(new Vector3d(1, 2, 3)), m * new Vector3d(1, 2, 3), 1e-15, "Rotate");
    }

    [Fact]
    public void QuaternionDConstructor_ComponentsInSystemNumericsOrder_ScalarLast()
    {
        var q = new Quaterniond(1, 2, 3, 4);
        var numerics = new Quaternion(1, 2, 3, 4);

        Assert.Equal((1.0, 2.0, 3.0, 4.0), (q.X, q.Y, q.Z, q.W));
        Assert.Equal(q, Quaterniond.FromQuaternion(numerics));
        Assert.Equal(numerics, q.ToQuaternion());
        Assert.Equal(new Quaterniond(0, 0, 0, 1), Quaterniond.Identity);
    }

    [Fact]
    public void ToQuaternion_QuarterTurnAboutZ_RotatesPointLikeSystemNumerics()
    {
        // 90° about +Z: (1, 2, 3) goes to (-2, 1, 3).
        var q = Quaterniond.CreateFromAxisAngle(Vector3d.UnitZ, double.DegreesToRadians(90));
        var p = new Vector3d(1, 2, 3);

        var viaNumerics = Vector3.Transform(p.ToVector3(), q.ToQuaternion());

        Approx.Equal(new Vector3d(-2, 1, 3), q.Rotate(p), 1e-15, "Quaterniond.Rotate");
        Approx.Equal(new Vector3d(-2, 1, 3), Vector3d.FromVector3(viaNumerics), 1e-6, "Vector3.Transform");
    }

    [Fact]
    public void Multiply_QuaternionD_ComposesAsSystemNumericsConcatenate()
    {
        var a = Quaterniond.CreateFromAxisAngle(Vector3d.UnitX, double.DegreesToRadians(90));
        var b = Quaterniond.CreateFromAxisAngle(Vector3d.UnitY, double.DegreesToRadians(90));

        var numerics = Quaternion.Concatenate(b.ToQuaternion(), a.ToQuaternion());

        Assert.True(Quaterniond.FromQuaternion(numerics).ApproximatelyEquals(a * b, 1e-7), (a * b).ToString());
        Assert.True((a * b).ApproximatelyEquals(new Quaterniond(0.5, 0.5, 0.5, 0.5), 1e-15), (a * b).ToString());
    }

    [Fact]
    public void ToMatrix4x4_RotateThenTranslate_TransposedAndSamePointAsColumnVectors()
    {
        // Rz(90) takes (1, 0, 0) to (0, 1, 0); the translation adds (1, 2, 3): (1, 3, 3).
        Matrix4d m = MatrixUtils.Translate(1, 2, 3) * MatrixUtils.RotateZ(90);
        var p = new Vector3d(1, 0, 0);

        var numerics = m.ToMatrix4x4();

        Assert.Equal(new Vector3d(1, 3, 3), m * p);
        Assert.Equal(new Vector3(1, 3, 3), Vector3.Transform(p.ToVector3(), numerics));
        Assert.Equal((1f, 2f, 3f), (numerics.M41, numerics.M42, numerics.M43));
        Assert.Equal(0f, numerics.M14);
        Assert.Equal(Matrix4x4.CreateRotationZ(MathF.PI / 2) * Matrix4x4.CreateTranslation(1, 2, 3), numerics, new MatrixComparer(1e-6f));
    }

    [Fact]
    public void FromMatrix4x4_NumericsTranslation_IsColumnTranslationExactly()
    {
        Assert.Equal(MatrixUtils.Translate(1, 2, 3), Matrix4d.FromMatrix4x4(Matrix4x4.CreateTranslation(1, 2, 3)));
        Assert.Equal(MatrixUtils.Scale(2, 4, 8), Matrix4d.FromMatrix4x4(Matrix4x4.CreateScale(2, 4, 8)));
    }

    [Fact]
    public void ToVector3_DoubleBeyondSinglePrecision_RoundsAndWidensBackExactly()
    {
        var precise = new Vector3d(1 + 1e-8, 0.5, -2);

        Assert.Equal(new Vector3(1, 0.5f, -2), precise.ToVector3());
        Assert.Equal(new Vector3d(0.5, -2, 8), Vector3d.FromVector3(new Vector3(0.5f, -2, 8)));
    }

    private sealed class MatrixComparer(float tolerance) : IEqualityComparer<Matrix4x4>
    {
        public bool Equals(Matrix4x4 x, Matrix4x4 y)
        {
            for (int r = 0; r < 4; r++)
            {
                for (int c = 0; c < 4; c++)
                {
                    if (Math.Abs(x[r, c] - y[r, c]) > tolerance)
                    {
                        return false;
                    }
                }
            }

            return true;
        }

        public int GetHashCode(Matrix4x4 obj) => 0;
    }
}
