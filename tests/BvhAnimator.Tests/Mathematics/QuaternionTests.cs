using System.Globalization;

namespace BvhAnimator.Tests;

public class QuaternionTests
{
    private const double Tol = 1e-12;

    private const int RandomCases = 2000;

    public static TheoryData<EulerOrder> AllOrders => new()
    {
        EulerOrder.XYZ,
        EulerOrder.XZY,
        EulerOrder.YXZ,
        EulerOrder.YZX,
        EulerOrder.ZXY,
        EulerOrder.ZYX,
    };

    public static TheoryData<EulerOrder, double> AllOrdersAtGimbalLock
    {
        get
        {
            var data = new TheoryData<EulerOrder, double>();
            foreach (EulerOrder order in Enum.GetValues<EulerOrder>())
            {
                data.Add(order, 90.0);
                data.Add(order, -90.0);
            }

            return data;
        }
    }

    // ---- Construction, norm, q and -q ----

    [Fact]
    public void CreateFromAxisAngle_RandomAxesAndAngles_HasUnitNorm()
    {
        var random = new Random(101);
        for (int n = 0; n < RandomCases; n++)
        {
            var q = Quaterniond.CreateFromAxisAngle(RandomVector(random, 10.0), double.DegreesToRadians(RandomAngle(random, 720.0)));
            Approx.Equal(1.0, q.Length, Tol, $"case {n}: |q| of {q}");
        }
    }

    [Fact]
    public void ToQuaternionAndFromMatrix_RandomAngles_HaveUnitNormAndNonNegativeW()
    {
        var random = new Random(102);
        for (int n = 0; n < RandomCases; n++)
        {
            var order = (EulerOrder)random.Next(6);
            (double a, double b, double c) = RandomEuler(random);
            Quaterniond fromEuler = EulerAngles.ToQuaternion(order, a, b, c);
            var fromMatrix = Quaterniond.CreateFromRotationMatrix(EulerAngles.ToMatrix(order, a, b, c));

            Approx.Equal(1.0, fromEuler.Length, Tol, $"case {n}: |FromEuler({order}, {a}, {b}, {c})|");
            Approx.Equal(1.0, fromMatrix.Length, Tol, $"case {n}: |FromMatrix({order}, {a}, {b}, {c})|");
            Assert.True(fromEuler.W >= 0.0, $"case {n}: FromEuler W = {fromEuler.W}");
            Assert.True(fromMatrix.W >= 0.0, $"case {n}: FromMatrix W = {fromMatrix.W}");
        }
    }

    [Fact]
    public void Normalized_ScaledQuaternion_HasUnitNormAndSameDirection()
    {
        var q = new Quaterniond(-4.0, 1.0, 2.0, 2.0);

        Quaterniond unit = q.Normalized();

        Approx.Equal(1.0, unit.Length, Tol, "|q / |q||");
        Assert.True(unit.ApproximatelyEquals(new Quaterniond(-0.8, 0.2, 0.4, 0.4), Tol), unit.ToString());
    }

    [Fact]
    public void Normalized_Zero_Throws()
    {
        Assert.Throws<InvalidOperationException>(() => new Quaterniond(0.0, 0.0, 0.0, 0.0).Normalized());
    }

    [Fact]
    public void CreateFromAxisAngle_ZeroAxis_Throws()
    {
        Assert.Throws<ArgumentException>(() => Quaterniond.CreateFromAxisAngle(Vector3d.Zero, double.DegreesToRadians(30.0)));
    }

    [Fact]
    public void ToMatrixAndRotate_NegatedQuaternion_GiveTheSameRotation()
    {
        var random = new Random(103);
        for (int n = 0; n < RandomCases; n++)
        {
            Quaterniond q = RandomRotation(random);
            Quaterniond negated = -q;
            Vector3d v = RandomVector(random, 5.0);

            Assert.NotEqual(q, negated);
            Assert.True(q.IsSameRotation(negated, 0.0), $"case {n}: {q} and {negated}");
            Approx.Equal(q.ToMatrix(), negated.ToMatrix(), Tol, $"case {n}: matrix of {q} and of its negation");
            Approx.Equal(q.Rotate(v), negated.Rotate(v), Tol, $"case {n}: rotating {v}");
        }
    }

    [Fact]
    public void IsSameRotation_DifferentRotations_IsFalse()
    {
        var a = Quaterniond.CreateFromAxisAngle(Vector3d.UnitX, double.DegreesToRadians(30.0));
        var b = Quaterniond.CreateFromAxisAngle(Vector3d.UnitX, double.DegreesToRadians(31.0));

        Assert.False(a.IsSameRotation(b));
        Assert.False(a.ApproximatelyEquals(-a));
        Assert.True(a.IsSameRotation(-a));
    }

    [Theory]
    [InlineData(0.0)]
    [InlineData(17.5)]
    [InlineData(45.0)]
    [InlineData(90.0)]
    [InlineData(-120.0)]
    [InlineData(180.0)]
    [InlineData(270.0)]
    [InlineData(333.0)]
    public void CreateFromAxisAngle_CoordinateAxes_EqualsMatrixUtilsRotations(double degrees)
    {
        Approx.Equal(MatrixUtils.RotateX(degrees), Quaterniond.CreateFromAxisAngle(Vector3d.UnitX, double.DegreesToRadians(degrees)).ToMatrix(), Tol, "about +X");
        Approx.Equal(MatrixUtils.RotateY(degrees), Quaterniond.CreateFromAxisAngle(Vector3d.UnitY, double.DegreesToRadians(degrees)).ToMatrix(), Tol, "about +Y");
        Approx.Equal(MatrixUtils.RotateZ(degrees), Quaterniond.CreateFromAxisAngle(Vector3d.UnitZ, double.DegreesToRadians(degrees)).ToMatrix(), Tol, "about +Z");
        Approx.Equal(MatrixUtils.RotateX(-degrees), Quaterniond.CreateFromAxisAngle(new Vector3d(-3.0, 0.0, 0.0), double.DegreesToRadians(degrees)).ToMatrix(), Tol, "about -X");
    }

    [Theory]
    [InlineData(1.0, 2.0, 3.0, 40.0)]
    [InlineData(-1.0, 0.5, 0.0, 180.0)]
    [InlineData(0.0, 0.0, 7.0, -75.0)]
    public void CreateFromAxisAngle_ArbitraryAxis_EqualsRotateAroundAxis(double x, double y, double z, double degrees)
    {
        var axis = new Vector3d(x, y, z);

        Approx.Equal(MatrixUtils.RotateAroundAxis(axis, degrees), Quaterniond.CreateFromAxisAngle(axis, double.DegreesToRadians(degrees)).ToMatrix(), Tol, "axis-angle");
    }

    [Fact]
    public void CreateFromAxisAngle_NinetyAboutZ_HasHandComputedComponents()
    {
        var q = Quaterniond.CreateFromAxisAngle(Vector3d.UnitZ, double.DegreesToRadians(90.0));
        double h = Math.Sqrt(0.5);

        Assert.True(q.ApproximatelyEquals(new Quaterniond(0.0, 0.0, h, h), 1e-15), q.ToString());
        Approx.Equal(Vector3d.UnitY, q.Rotate(Vector3d.UnitX), Tol, "Rz(90) * X");
    }

    // ---- Matrix conversions ----

    [Fact]
    public void FromMatrix_ToMatrixOfRandomQuaternion_IsSameRotation()
    {
        var random = new Random(104);
        for (int n = 0; n < RandomCases; n++)
        {
            Quaterniond q = RandomRotation(random);

            var back = Quaterniond.CreateFromRotationMatrix(q.ToMatrix());

            Assert.True(back.IsSameRotation(q, Tol), $"case {n}: {q} came back as {back}");
            Assert.True(back.W >= 0.0, $"case {n}: W = {back.W}");
        }
    }

    [Theory]
    [InlineData(1.0, 0.0, 0.0)]
    [InlineData(0.0, 1.0, 0.0)]
    [InlineData(0.0, 0.0, 1.0)]
    [InlineData(1.0, 1.0, 0.0)]
    [InlineData(1.0, -2.0, 3.0)]
    public void FromMatrix_HalfTurn_RecoversAxis(double x, double y, double z)
    {
        var axis = new Vector3d(x, y, z);
        Vector3d unit = axis.Normalized();

        var q = Quaterniond.CreateFromRotationMatrix(MatrixUtils.RotateAroundAxis(axis, 180.0));

        Assert.True(q.IsSameRotation(new Quaterniond(unit.X, unit.Y, unit.Z, 0.0), Tol), q.ToString());
        Approx.Equal(1.0, q.Length, Tol, "|q|");
    }

    [Fact]
    public void ToMatrix_RandomQuaternion_IsOrthonormalWithIdentityBorder()
    {
        var random = new Random(105);
        for (int n = 0; n < 200; n++)
        {
            Matrix4d m = RandomRotation(random).ToMatrix();

            Approx.Equal(Matrix4d.Identity, m * m.Transpose(), Tol, $"case {n}: M * Mᵀ");
            Approx.Equal(1.0, m.Determinant(), Tol, $"case {n}: det");
            Assert.True(m.IsAffine, $"case {n}: last row");
            Assert.Equal(Vector3d.Zero, m.Translation);
        }
    }

    // ---- Composition and rotation of vectors ----

    [Fact]
    public void Multiply_RandomPairs_MatchesMatrixProduct()
    {
        var random = new Random(106);
        for (int n = 0; n < RandomCases; n++)
        {
            Quaterniond a = RandomRotation(random);
            Quaterniond b = RandomRotation(random);

            Approx.Equal(a.ToMatrix() * b.ToMatrix(), (a * b).ToMatrix(), Tol, $"case {n}: a * b");
        }
    }

    [Fact]
    public void Multiply_AboutXThenY_IsNotCommutative()
    {
        var x = Quaterniond.CreateFromAxisAngle(Vector3d.UnitX, double.DegreesToRadians(90.0));
        var y = Quaterniond.CreateFromAxisAngle(Vector3d.UnitY, double.DegreesToRadians(90.0));

        Approx.Equal(MatrixUtils.RotateX(90.0) * MatrixUtils.RotateY(90.0), (x * y).ToMatrix(), Tol, "Rx * Ry");
        Approx.Equal(MatrixUtils.RotateY(90.0) * MatrixUtils.RotateX(90.0), (y * x).ToMatrix(), Tol, "Ry * Rx");
        Assert.False((x * y).IsSameRotation(y * x, 1e-6));
    }

    [Fact]
    public void Rotate_RandomVectors_MatchesTransformDirectionAndComposition()
    {
        var random = new Random(107);
        for (int n = 0; n < RandomCases; n++)
        {
            Quaterniond a = RandomRotation(random);
            Quaterniond b = RandomRotation(random);
            Vector3d v = RandomVector(random, 10.0);

            Approx.Equal(a.ToMatrix().TransformDirection(v), a.Rotate(v), 1e-11, $"case {n}: rotate {v} by {a}");
            Approx.Equal(a.Rotate(b.Rotate(v)), (a * b).Rotate(v), 1e-11, $"case {n}: composition");
        }
    }

    [Fact]
    public void Conjugate_RandomRotation_IsTheInverse()
    {
        var random = new Random(108);
        for (int n = 0; n < 200; n++)
        {
            Quaterniond q = RandomRotation(random);
            Vector3d v = RandomVector(random, 3.0);

            Assert.True((q * q.Conjugate()).ApproximatelyEquals(Quaterniond.Identity, Tol), $"case {n}");
            Approx.Equal(v, q.Conjugate().Rotate(q.Rotate(v)), Tol, $"case {n}: q* q v");
        }
    }

    // ---- Slerp ----

    [Fact]
    public void Slerp_AtZeroAndOne_ReturnsTheInputsExactly()
    {
        var random = new Random(109);
        for (int n = 0; n < 500; n++)
        {
            Quaterniond a = RandomRotation(random);
            Quaterniond b = RandomRotation(random);
            Quaterniond expectedEnd = Quaterniond.Dot(a, b) < 0.0 ? -b : b;

            Assert.Equal(a, Quaterniond.Slerp(a, b, 0.0));
            Assert.Equal(expectedEnd, Quaterniond.Slerp(a, b, 1.0));
            Assert.True(Quaterniond.Slerp(a, b, 1.0).IsSameRotation(b, 0.0), $"case {n}");
        }
    }

    [Fact]
    public void Slerp_OneWithNegativeDot_ReturnsNegatedEndExactly()
    {
        var a = Quaterniond.CreateFromAxisAngle(Vector3d.UnitY, double.DegreesToRadians(10.0));
        Quaterniond b = -Quaterniond.CreateFromAxisAngle(Vector3d.UnitY, double.DegreesToRadians(30.0));

        var end = Quaterniond.Slerp(a, b, 1.0);

        Assert.Equal(-b, end);
        Assert.Equal(b.W, -end.W);
    }

    [Theory]
    [InlineData(1.0, 0.0, 0.0)]
    [InlineData(0.0, 1.0, 0.0)]
    [InlineData(0.0, 0.0, 1.0)]
    [InlineData(1.0, 2.0, -3.0)]
    public void Slerp_HalfwayFromIdentityToNinety_EqualsFortyFive(double x, double y, double z)
    {
        var axis = new Vector3d(x, y, z);

        var half = Quaterniond.Slerp(Quaterniond.Identity, Quaterniond.CreateFromAxisAngle(axis, double.DegreesToRadians(90.0)), 0.5);

        Assert.True(half.ApproximatelyEquals(Quaterniond.CreateFromAxisAngle(axis, double.DegreesToRadians(45.0)), Tol), half.ToString());
        Approx.Equal(1.0, half.Length, Tol, "|half|");
    }

    [Theory]
    [InlineData(20.0, 100.0, 0.5, 60.0)]
    [InlineData(-170.0, 170.0, 0.5, 180.0)] // 20 degrees apart the short way, through 180
    [InlineData(30.0, 90.0, 0.25, 45.0)]
    [InlineData(0.0, 120.0, 0.75, 90.0)]
    public void Slerp_SameAxis_InterpolatesTheAngleLinearly(double from, double to, double t, double expected)
    {
        var axis = new Vector3d(0.3, -1.0, 2.0);
        var a = Quaterniond.CreateFromAxisAngle(axis, double.DegreesToRadians(from));
        var b = Quaterniond.CreateFromAxisAngle(axis, double.DegreesToRadians(to));

        var result = Quaterniond.Slerp(a, b, t);

        Assert.True(result.IsSameRotation(Quaterniond.CreateFromAxisAngle(axis, double.DegreesToRadians(expected)), Tol), result.ToString());
        Approx.Equal(1.0, result.Length, Tol, "|result|");
    }

    [Fact]
    public void Slerp_TowardsNearlyNegatedQuaternion_TakesTheShortPath()
    {
        // 10 and 30 degrees about one axis; b is stored negated, so Dot(a, b) < 0 and a naive slerp would turn
        // the long way round, through 190 degrees, instead of through 20.
        var axis = new Vector3d(1.0, 1.0, 0.0);
        var a = Quaterniond.CreateFromAxisAngle(axis, double.DegreesToRadians(10.0));
        Quaterniond b = -Quaterniond.CreateFromAxisAngle(axis, double.DegreesToRadians(30.0));
        Assert.True(Quaterniond.Dot(a, b) < 0.0);

        var half = Quaterniond.Slerp(a, b, 0.5);

        Assert.True(half.IsSameRotation(Quaterniond.CreateFromAxisAngle(axis, double.DegreesToRadians(20.0)), Tol), half.ToString());
        Assert.True(Quaterniond.Dot(a, half) > 0.99, $"Dot(a, half) = {Quaterniond.Dot(a, half)}");
    }

    [Fact]
    public void Slerp_RandomPairs_StaysOnTheShortArcAtConstantSpeed()
    {
        var random = new Random(110);
        for (int n = 0; n < 500; n++)
        {
            Quaterniond a = RandomRotation(random);
            Quaterniond b = RandomRotation(random);
            double t = random.NextDouble();

            var result = Quaterniond.Slerp(a, b, t);

            double total = RotationAngle(a.Conjugate() * b);
            Assert.True(total <= 180.0 + 1e-9, $"case {n}: total {total}");
            Approx.Equal(t * total, RotationAngle(a.Conjugate() * result), 1e-8, $"case {n}: angle from a at t = {t}");
            Approx.Equal((1.0 - t) * total, RotationAngle(result.Conjugate() * b), 1e-8, $"case {n}: angle to b at t = {t}");
            Approx.Equal(1.0, result.Length, Tol, $"case {n}: |result|");
        }
    }

    [Theory]
    [InlineData(0.0)]
    [InlineData(1e-15)]
    [InlineData(1e-12)]
    [InlineData(1e-9)]
    [InlineData(1e-7)]
    [InlineData(1e-5)]
    public void Slerp_NearlyEqualQuaternions_IsFiniteAndUnit(double degreesApart)
    {
        var axis = new Vector3d(2.0, -1.0, 0.5);
        var a = Quaterniond.CreateFromAxisAngle(axis, double.DegreesToRadians(33.0));
        var b = Quaterniond.CreateFromAxisAngle(axis, double.DegreesToRadians(33.0 + degreesApart));
        var expected = Quaterniond.CreateFromAxisAngle(axis, double.DegreesToRadians(33.0 + (degreesApart * 0.25)));

        foreach (double t in new[] { 0.25, 0.5, 0.999 })
        {
            var result = Quaterniond.Slerp(a, b, t);

            Assert.True(
                double.IsFinite(result.W) && double.IsFinite(result.X) && double.IsFinite(result.Y) && double.IsFinite(result.Z),
                $"t = {t}: {result}");
            Approx.Equal(1.0, result.Length, 1e-15, $"t = {t}: |result|");
            Assert.True(result.ApproximatelyEquals(a, 1e-6), $"t = {t}: {result} is not near {a}");
        }

        Assert.True(Quaterniond.Slerp(a, b, 0.25).ApproximatelyEquals(expected, Tol), Quaterniond.Slerp(a, b, 0.25).ToString());
    }

    [Fact]
    public void Slerp_SlightlyNonUnitInputs_ResultIsNormalized()
    {
        // Quaternions drift off unit length under repeated products; the interpolated result is renormalized.
        var random = new Random(112);
        for (int n = 0; n < 200; n++)
        {
            Quaterniond a = Scaled(RandomRotation(random), 1.0 + (1e-3 * random.NextDouble()));
            Quaterniond b = Scaled(RandomRotation(random), 1.0 - (1e-3 * random.NextDouble()));
            double t = 0.05 + (0.9 * random.NextDouble());

            var result = Quaterniond.Slerp(a, b, t);

            Approx.Equal(1.0, result.Length, 1e-15, $"case {n}: |Slerp({a}, {b}, {t})|");
        }
    }

    [Fact]
    public void Slerp_IdenticalInputs_ReturnsTheSameRotationWithoutNaN()
    {
        var random = new Random(111);
        for (int n = 0; n < 200; n++)
        {
            Quaterniond q = RandomRotation(random);
            double t = random.NextDouble();

            var result = Quaterniond.Slerp(q, q, t);

            Assert.False(double.IsNaN(result.W + result.X + result.Y + result.Z), $"case {n}: {result}");
            Assert.True(result.ApproximatelyEquals(q, 1e-15), $"case {n}: {q} became {result}");
            Approx.Equal(1.0, result.Length, 1e-15, $"case {n}: |result|");
        }

        var identity = Quaterniond.Slerp(Quaterniond.Identity, Quaterniond.Identity, 0.5);
        Assert.Equal(Quaterniond.Identity, identity);
    }

    // ---- Euler angles ----

    [Theory]
    [MemberData(nameof(AllOrders))]
    public void EulerFromMatrix_RandomAngles_RoundTripsThroughMatrixAndAngles(EulerOrder order)
    {
        var random = new Random(200 + (int)order);
        for (int n = 0; n < RandomCases; n++)
        {
            (double a, double b, double c) = RandomEuler(random);
            Matrix4d m = EulerAngles.ToMatrix(order, a, b, c);

            (double first, double second, double third) = EulerAngles.FromMatrix(m, order);

            string what = $"{order} case {n} ({a:R}, {b:R}, {c:R}) -> ({first:R}, {second:R}, {third:R})";
            Approx.Equal(m, EulerAngles.ToMatrix(order, first, second, third), 1e-9, what);
            AssertInRange(first, second, third, what);
            if (Math.Abs(b) < 89.0)
            {
                Approx.Equal(0.0, AngleDifference(a, first), 1e-9, what + " first");
                Approx.Equal(b, second, 1e-9, what + " second");
                Approx.Equal(0.0, AngleDifference(c, third), 1e-9, what + " third");
            }
        }
    }

    [Theory]
    [MemberData(nameof(AllOrders))]
    public void FromQuaternion_RandomQuaternion_RoundTripsThroughFromEuler(EulerOrder order)
    {
        var random = new Random(300 + (int)order);
        for (int n = 0; n < RandomCases; n++)
        {
            Quaterniond q = RandomRotation(random);

            (double first, double second, double third) = EulerAngles.FromQuaternion(q, order);

            string what = $"{order} case {n} {q} -> ({first:R}, {second:R}, {third:R})";
            AssertInRange(first, second, third, what);
            Assert.True(EulerAngles.ToQuaternion(order, first, second, third).IsSameRotation(q, 1e-9), what);
            Approx.Equal(q.ToMatrix(), EulerAngles.ToMatrix(order, first, second, third), 1e-9, what);
        }
    }

    [Theory]
    [MemberData(nameof(AllOrdersAtGimbalLock))]
    public void EulerFromMatrix_GimbalLock_ReproducesMatrixWithThirdZero(EulerOrder order, double middle)
    {
        double[] angles = [0.0, 25.0, -60.0, 90.0, 135.0, 180.0, -179.5];
        foreach (double a in angles)
        {
            foreach (double c in angles)
            {
                Matrix4d m = EulerAngles.ToMatrix(order, a, middle, c);

                (double first, double second, double third) = EulerAngles.FromMatrix(m, order);

                string what = $"{order} ({a}, {middle}, {c}) -> ({first:R}, {second:R}, {third:R})";
                Assert.True(third == 0.0, what + ": third is not 0");
                Approx.Equal(middle, second, 1e-12, what + " second");
                AssertInRange(first, second, third, what);
                Approx.Equal(m, EulerAngles.ToMatrix(order, first, second, third), 1e-9, what);

                // Through a quaternion the lock is only reached to rounding, and must still be detected.
                Quaterniond q = EulerAngles.ToQuaternion(order, a, middle, c);
                (double qFirst, double qSecond, double qThird) = EulerAngles.FromQuaternion(q, order);
                string qWhat = $"{order} quaternion ({a}, {middle}, {c}) -> ({qFirst:R}, {qSecond:R}, {qThird:R})";
                Assert.True(qThird == 0.0, qWhat + ": third is not 0");
                Approx.Equal(middle, qSecond, 1e-6, qWhat + " second");
                Approx.Equal(q.ToMatrix(), EulerAngles.ToMatrix(order, qFirst, qSecond, qThird), 1e-9, qWhat);
            }
        }
    }

    [Theory]
    [MemberData(nameof(AllOrders))]
    public void EulerFromMatrix_NearGimbalLock_ReproducesMatrix(EulerOrder order)
    {
        double[] offsets = [1e-13, 1e-11, 1e-9, 1e-7, 1e-5, 1e-3];
        foreach (double offset in offsets)
        {
            foreach (double middle in new[] { 90.0 - offset, -90.0 + offset })
            {
                Matrix4d m = EulerAngles.ToMatrix(order, 37.0, middle, -112.0);

                (double first, double second, double third) = EulerAngles.FromMatrix(m, order);

                string what = $"{order} middle {middle:R} -> ({first:R}, {second:R}, {third:R})";
                AssertInRange(first, second, third, what);
                Approx.Equal(m, EulerAngles.ToMatrix(order, first, second, third), 1e-9, what);
            }
        }
    }

    [Fact]
    public void EulerFromMatrix_BvhZxy_RecoversChannelAngles()
    {
        Matrix4d m = MatrixUtils.RotateZ(30.0) * MatrixUtils.RotateX(40.0) * MatrixUtils.RotateY(50.0);

        (double z, double x, double y) = EulerAngles.FromMatrix(m, EulerOrder.ZXY);

        Approx.Equal(30.0, z, Tol, "Zrotation");
        Approx.Equal(40.0, x, Tol, "Xrotation");
        Approx.Equal(50.0, y, Tol, "Yrotation");
    }

    [Theory]
    [MemberData(nameof(AllOrders))]
    public void EulerToMatrix_AnyOrder_IsTheProductOfAxisRotationsInListedOrder(EulerOrder order)
    {
        var rotations = new Matrix4d[3];
        double[] angles = [12.0, -34.0, 56.0];
        for (int position = 0; position < 3; position++)
        {
            rotations[position] = order.Axis(position) switch
            {
                0 => MatrixUtils.RotateX(angles[position]),
                1 => MatrixUtils.RotateY(angles[position]),
                _ => MatrixUtils.RotateZ(angles[position]),
            };
        }

        Approx.Equal(rotations[0] * rotations[1] * rotations[2], EulerAngles.ToMatrix(order, angles[0], angles[1], angles[2]), 0.0, order.ToString());
    }

    [Theory]
    [MemberData(nameof(AllOrders))]
    public void EulerFromMatrix_HalfTurnAboutFirstAxis_ReturnsPositive180(EulerOrder order)
    {
        // A half turn about the first axis, with every sign of zero in the off-diagonal entries: atan2 returns
        // -180 for some of them, and the result must still be +180.
        int axis = order.Axis(0);
        foreach (double zero in new[] { 0.0, -0.0 })
        {
            foreach (double otherZero in new[] { 0.0, -0.0 })
            {
                double[] m = [-1.0, zero, 0.0, otherZero, -1.0, 0.0, 0.0, 0.0, 1.0];
                int[] index = [(axis + 1) % 3, (axis + 2) % 3, axis];
                double At(int r, int c)
                {
                    return m[(Array.IndexOf(index, r) * 3) + Array.IndexOf(index, c)];
                }

                var rotation = new Matrix4d(
                    At(0, 0), At(0, 1), At(0, 2), 0.0,
                    At(1, 0), At(1, 1), At(1, 2), 0.0,
                    At(2, 0), At(2, 1), At(2, 2), 0.0,
                    0.0, 0.0, 0.0, 1.0);
                Approx.Equal(EulerAngles.ToMatrix(order, 180.0, 0.0, 0.0), rotation, 0.0, "the half turn");

                (double first, double second, double third) = EulerAngles.FromMatrix(rotation, order);

                string what = $"{order} zeros ({zero}, {otherZero}) -> ({first:R}, {second:R}, {third:R})";
                Assert.True(first == 180.0, what);
                Assert.True(second == 0.0 && third == 0.0, what);
            }
        }
    }

    [Theory]
    [MemberData(nameof(AllOrders))]
    public void ToQuaternion_RandomAngles_EqualsFromMatrixOfEulerMatrix(EulerOrder order)
    {
        var random = new Random(400 + (int)order);
        for (int n = 0; n < RandomCases; n++)
        {
            (double a, double b, double c) = RandomEuler(random);

            Quaterniond fromEuler = EulerAngles.ToQuaternion(order, a, b, c);
            var fromMatrix = Quaterniond.CreateFromRotationMatrix(EulerAngles.ToMatrix(order, a, b, c));

            string what = $"{order} case {n} ({a:R}, {b:R}, {c:R}): {fromEuler} vs {fromMatrix}";
            if (Math.Abs(fromMatrix.W) > 1e-6)
            {
                Assert.True(fromEuler.ApproximatelyEquals(fromMatrix, Tol), what);
            }
            else
            {
                Assert.True(fromEuler.IsSameRotation(fromMatrix, Tol), what);
            }
        }
    }

    [Fact]
    public void ToQuaternion_BvhZxy_ComposesAxisQuaternionsInListedOrder()
    {
        Quaterniond expected = Quaterniond.CreateFromAxisAngle(Vector3d.UnitZ, double.DegreesToRadians(30.0))
            * Quaterniond.CreateFromAxisAngle(Vector3d.UnitX, double.DegreesToRadians(40.0))
            * Quaterniond.CreateFromAxisAngle(Vector3d.UnitY, double.DegreesToRadians(50.0));

        Assert.True(EulerAngles.ToQuaternion(EulerOrder.ZXY, 30.0, 40.0, 50.0).ApproximatelyEquals(expected, Tol));
    }

    // ---- EulerOrders ----

    [Theory]
    [InlineData("zxy", EulerOrder.ZXY)]
    [InlineData("ZXY", EulerOrder.ZXY)]
    [InlineData("xYz", EulerOrder.XYZ)]
    [InlineData("XZY", EulerOrder.XZY)]
    [InlineData("yxz", EulerOrder.YXZ)]
    [InlineData("YZX", EulerOrder.YZX)]
    [InlineData("ZyX", EulerOrder.ZYX)]
    public void EulerOrdersParse_AxisLetters_AcceptsAnyCase(string text, EulerOrder expected)
    {
        Assert.Equal(expected, EulerOrders.Parse(text));
        Assert.True(EulerOrders.TryParse(text, out EulerOrder parsed));
        Assert.Equal(expected, parsed);
    }

    [Theory]
    [InlineData("XXY")]
    [InlineData("XY")]
    [InlineData("")]
    [InlineData("XYZX")]
    [InlineData("ABC")]
    [InlineData(" XYZ")]
    [InlineData("0")]
    [InlineData("ZXW")]
    public void EulerOrdersParse_NotThreeDistinctAxes_Rejects(string text)
    {
        Assert.Throws<ArgumentException>(() => EulerOrders.Parse(text));
        Assert.False(EulerOrders.TryParse(text, out _));
    }

    [Fact]
    public void EulerOrdersTryParse_Null_ReturnsFalse()
    {
        Assert.False(EulerOrders.TryParse(null, out _));
        Assert.ThrowsAny<ArgumentException>(() => EulerOrders.Parse(null!));
    }

    [Theory]
    [MemberData(nameof(AllOrders))]
    public void EulerOrdersAxis_EveryOrder_MatchesItsName(EulerOrder order)
    {
        string name = order.ToString();
        for (int position = 0; position < 3; position++)
        {
            Assert.Equal(name[position] - 'X', order.Axis(position));
        }

        Assert.Equal(order, EulerOrders.Parse(name));
        Assert.Throws<ArgumentOutOfRangeException>(() => order.Axis(3));
        Assert.Throws<ArgumentOutOfRangeException>(() => order.Axis(-1));
    }

    // ---- Equality and formatting ----

    [Fact]
    public void Equality_ExactComponents_AgreeWithOperatorsAndHash()
    {
        var a = new Quaterniond(-0.5, 0.5, 0.5, 0.5);
        var b = new Quaterniond(-0.5, 0.5, 0.5, 0.5);
        var c = new Quaterniond(-0.5, 0.5, 0.5 + 1e-16, 0.5);

        Assert.True(a == b);
        Assert.False(a != b);
        Assert.Equal(a.GetHashCode(), b.GetHashCode());
        Assert.True(a != c);
        Assert.False(a.Equals(c));
        Assert.True(a.Equals((object)b));
        Assert.True(a.ApproximatelyEquals(c));
    }

    [Fact]
    public void ToString_GermanCulture_IsInvariantWithScalarLast()
    {
        using var scope = new CultureScope("de-DE");
        var q = new Quaterniond(-1.25, 2.0, 0.0, 0.5);

        Assert.Equal("(-1.25, 2, 0, 0.5)", q.ToString());
        Assert.Equal("(-1.25, 2.00, 0.00, 0.50)", q.ToString("F2", null));
        Assert.Equal("(-1,25, 2,00, 0,00, 0,50)", q.ToString("F2", CultureInfo.CurrentCulture));
        Assert.Equal("(0, 0, 0, 1)", Quaterniond.Identity.ToString());
    }

    // ---- Helpers ----

    private static double RandomAngle(Random random, double range) => (random.NextDouble() - 0.5) * range;

    private static (double A, double B, double C) RandomEuler(Random random) =>
        (RandomAngle(random, 360.0), RandomAngle(random, 180.0), RandomAngle(random, 360.0));

    private static Vector3d RandomVector(Random random, double range)
    {
        while (true)
        {
            var v = new Vector3d(RandomAngle(random, range), RandomAngle(random, range), RandomAngle(random, range));
            if (v.Length > 1e-3)
            {
                return v;
            }
        }
    }

    /// <summary>A uniformly distributed unit quaternion (Shoemake's subgroup algorithm), either sign of W.</summary>
    private static Quaterniond RandomRotation(Random random)
    {
        double u1 = random.NextDouble();
        double u2 = random.NextDouble() * 2.0 * Math.PI;
        double u3 = random.NextDouble() * 2.0 * Math.PI;
        double r1 = Math.Sqrt(1.0 - u1);
        double r2 = Math.Sqrt(u1);
        return new Quaterniond(r1 * Math.Sin(u2), r1 * Math.Cos(u2), r2 * Math.Sin(u3), r2 * Math.Cos(u3));
    }

    private static Quaterniond Scaled(Quaterniond q, double s) => new(q.X * s, q.Y * s, q.Z * s, q.W * s);

    /// <summary>The rotation angle of a unit quaternion in degrees, 0 to 180.</summary>
    private static double RotationAngle(Quaterniond q)
    {
        double vector = Math.Sqrt((q.X * q.X) + (q.Y * q.Y) + (q.Z * q.Z));
        return 2.0 * Math.Atan2(vector, Math.Abs(q.W)) * (180.0 / Math.PI);
    }

    /// <summary>The difference of two angles in degrees, wrapped to [-180, 180].</summary>
    private static double AngleDifference(double expected, double actual) => Math.IEEERemainder(actual - expected, 360.0);

    private static void AssertInRange(double first, double second, double third, string what)
    {
        Assert.True(first > -180.0 && first <= 180.0, what + ": first out of (-180, 180]");
        Assert.True(second >= -90.0 && second <= 90.0, what + ": second out of [-90, 90]");
        Assert.True(third > -180.0 && third <= 180.0, what + ": third out of (-180, 180]");
    }
}
