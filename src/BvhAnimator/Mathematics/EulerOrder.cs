namespace BvhAnimator;

/// <summary>The order of three rotations about distinct axes (Tait-Bryan angles), as BVH rotation channels list them.</summary>
/// <remarks>
/// <para>
/// An order names the axes of the first, second and third angle. The rotation is
/// <c>R = R_first(a) * R_second(b) * R_third(c)</c> in <see cref="Matrix4d"/>'s column-vector convention,
/// the product of the BVH channels in the order they are listed: <see cref="ZXY"/> with angles
/// <c>(z, x, y)</c> is <c>Rz(z) * Rx(x) * Ry(y)</c>, so the third rotation is applied to a point first.
/// </para>
/// <para>Angles are in degrees; each elementary rotation is <see cref="MatrixUtils.RotateX(double)"/>,
/// <see cref="MatrixUtils.RotateY(double)"/> or <see cref="MatrixUtils.RotateZ(double)"/> (right-handed).</para>
/// </remarks>
public enum EulerOrder
{
    /// <summary><c>Rx(first) * Ry(second) * Rz(third)</c>.</summary>
    XYZ,

    /// <summary><c>Rx(first) * Rz(second) * Ry(third)</c>.</summary>
    XZY,

    /// <summary><c>Ry(first) * Rx(second) * Rz(third)</c>.</summary>
    YXZ,

    /// <summary><c>Ry(first) * Rz(second) * Rx(third)</c>.</summary>
    YZX,

    /// <summary><c>Rz(first) * Rx(second) * Ry(third)</c>, the usual BVH order <c>Zrotation Xrotation Yrotation</c>.</summary>
    ZXY,

    /// <summary><c>Rz(first) * Ry(second) * Rx(third)</c>.</summary>
    ZYX,
}

/// <summary>Parsing and axis look-up for <see cref="EulerOrder"/>.</summary>
public static class EulerOrders
{
    /// <summary>Parses an order written as its three axis letters, for example <c>ZXY</c> or <c>zxy</c>.</summary>
    /// <param name="order">Three distinct letters from X, Y and Z, in any case, with no other characters.</param>
    /// <returns>The order.</returns>
    /// <exception cref="ArgumentNullException"><paramref name="order"/> is <see langword="null"/>.</exception>
    /// <exception cref="ArgumentException"><paramref name="order"/> is not three distinct axis letters.</exception>
    public static EulerOrder Parse(string order)
    {
        ArgumentNullException.ThrowIfNull(order);
        if (!TryParse(order, out EulerOrder result))
        {
            throw new ArgumentException(
                $"'{order}' is not a rotation order; expected three distinct axis letters such as ZXY.", nameof(order));
        }

        return result;
    }

    /// <summary>Tries to parse an order written as its three axis letters, for example <c>ZXY</c> or <c>zxy</c>.</summary>
    /// <param name="order">The text; three distinct letters from X, Y and Z, in any case.</param>
    /// <param name="result">The order, or <see cref="EulerOrder.XYZ"/> when parsing fails.</param>
    /// <returns><see langword="true"/> when <paramref name="order"/> is three distinct axis letters.</returns>
    public static bool TryParse(string? order, out EulerOrder result)
    {
        result = EulerOrder.XYZ;
        if (order is null || order.Length != 3)
        {
            return false;
        }

        int first = AxisOfLetter(order[0]);
        int second = AxisOfLetter(order[1]);
        int third = AxisOfLetter(order[2]);
        if (first < 0 || second < 0 || third < 0 || first == second || first == third || second == third)
        {
            return false;
        }

        result = (first, second) switch
        {
            (0, 1) => EulerOrder.XYZ,
            (0, _) => EulerOrder.XZY,
            (1, 0) => EulerOrder.YXZ,
            (1, _) => EulerOrder.YZX,
            (2, 0) => EulerOrder.ZXY,
            _ => EulerOrder.ZYX,
        };
        return true;
    }

    /// <summary>The axis of the angle at <paramref name="position"/>: 0 for X, 1 for Y, 2 for Z.</summary>
    /// <param name="order">The order.</param>
    /// <param name="position">0 for the first angle, 1 for the second, 2 for the third.</param>
    /// <returns>The 0-based axis index, as <see cref="BvhChannelExtensions.Axis(BvhChannel)"/> numbers axes.</returns>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="order"/> is not defined, or <paramref name="position"/> is not 0, 1 or 2.</exception>
    public static int Axis(this EulerOrder order, int position)
    {
        if ((uint)position > 2)
        {
            throw new ArgumentOutOfRangeException(nameof(position), position, "An Euler angle position is 0, 1 or 2.");
        }

        int axes = order switch
        {
            EulerOrder.XYZ => 0x012,
            EulerOrder.XZY => 0x021,
            EulerOrder.YXZ => 0x102,
            EulerOrder.YZX => 0x120,
            EulerOrder.ZXY => 0x201,
            EulerOrder.ZYX => 0x210,
            _ => throw new ArgumentOutOfRangeException(nameof(order), order, "Not a defined Euler order."),
        };
        return (axes >> (4 * (2 - position))) & 0xF;
    }

    private static int AxisOfLetter(char letter) => letter switch
    {
        'X' or 'x' => 0,
        'Y' or 'y' => 1,
        'Z' or 'z' => 2,
        _ => -1,
    };
}

/// <summary>Conversions between rotation matrices and Euler (Tait-Bryan) angles in degrees.</summary>
/// <remarks>
/// <para>
/// For an <see cref="EulerOrder"/> with axes <c>(i, j, k)</c> the rotation is
/// <c>R = R_i(first) * R_j(second) * R_k(third)</c> with column vectors, so the third angle is applied to a
/// point first; this is how BVH channels compose in the order they are listed.
/// </para>
/// <para>
/// <see cref="FromMatrix(in Matrix4d, EulerOrder)"/> returns the first and third angles in (-180, 180] and the
/// middle angle in [-90, 90]. Extraction reduces every order to <see cref="EulerOrder.XYZ"/> by permuting the
/// matrix's rows and columns; an odd permutation of the axes (<see cref="EulerOrder.XZY"/>,
/// <see cref="EulerOrder.YXZ"/>, <see cref="EulerOrder.ZYX"/>) mirrors the frame, which negates all three angles.
/// </para>
/// </remarks>
public static class EulerAngles
{
    /// <summary>
    /// The cosine of the middle angle at or below which the angles are in gimbal lock: the middle angle is ±90
    /// degrees to within a sine of 1e-9 of the angle between it and ±90.
    /// </summary>
    private const double GimbalLockCosine = 1e-9;

    /// <summary>Extracts Euler angles in degrees from the upper 3x3 block of a rotation matrix.</summary>
    /// <param name="rotation">A matrix whose upper 3x3 block is a rotation; the rest is ignored.</param>
    /// <param name="order">The order of the angles.</param>
    /// <returns>
    /// The angles in degrees with <c>R = R_first(First) * R_second(Second) * R_third(Third)</c>: <c>First</c> and
    /// <c>Third</c> in (-180, 180], <c>Second</c> in [-90, 90].
    /// </returns>
    /// <remarks>
    /// <para>
    /// In gimbal lock (the middle angle ±90 degrees, detected when its cosine is at most 1e-9) only the sum or
    /// difference of the first and third angles is determined; the third angle is then 0 and the first angle carries
    /// the whole remaining rotation, so <see cref="ToMatrix(EulerOrder, double, double, double)"/> still reproduces
    /// the matrix.
    /// </para>
    /// <para>
    /// The third angle is read first and the other two from the matrix with that rotation undone, which keeps the
    /// three angles consistent with one another near gimbal lock.
    /// </para>
    /// </remarks>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="order"/> is not defined.</exception>
    public static (double First, double Second, double Third) FromMatrix(in Matrix4d rotation, EulerOrder order)
    {
        int i = order.Axis(0);
        int j = order.Axis(1);
        int k = order.Axis(2);

        // m[r, c] = rotation[axis r, axis c] turns R_i(a) R_j(b) R_k(c) into Rx(sa) Ry(sb) Rz(sc), s = ±1 the parity.
        double sign = j == (i + 1) % 3 ? 1.0 : -1.0;
        double m00 = rotation[i, i];
        double m01 = rotation[i, j];
        double m02 = rotation[i, k];
        double m10 = rotation[j, i];
        double m11 = rotation[j, j];
        double m20 = rotation[k, i];
        double m21 = rotation[k, j];

        // Rx(a) Ry(b) Rz(c) has first row (cos b cos c, -cos b sin c, sin b).
        double cosSecond = Math.Sqrt((m00 * m00) + (m01 * m01));
        double third = 0.0;
        double sinThird = 0.0;
        double cosThird = 1.0;
        if (cosSecond > GimbalLockCosine)
        {
            third = Math.Atan2(-m01, m00);
            sinThird = -m01 / cosSecond;
            cosThird = m00 / cosSecond;
        }

        // A = M * Rz(-c) = Rx(a) Ry(b): first row (cos b, 0, sin b), second column (0, cos a, sin a).
        double a00 = (m00 * cosThird) - (m01 * sinThird);
        double a11 = (m10 * sinThird) + (m11 * cosThird);
        double a21 = (m20 * sinThird) + (m21 * cosThird);
        double first = Math.Atan2(a21, a11);
        double second = Math.Atan2(m02, Math.Max(a00, 0.0));

        return (ToDegrees(sign * first), ToDegrees(sign * second), ToDegrees(sign * third));
    }

    /// <summary>The rotation matrix of Euler angles in degrees.</summary>
    /// <param name="order">The order of the angles.</param>
    /// <param name="first">The first angle in degrees, about <c>order.Axis(0)</c>.</param>
    /// <param name="second">The second angle in degrees, about <c>order.Axis(1)</c>.</param>
    /// <param name="third">The third angle in degrees, about <c>order.Axis(2)</c>.</param>
    /// <returns><c>R_first(first) * R_second(second) * R_third(third)</c>, built from <see cref="MatrixUtils.RotateX(double)"/>,
    /// <see cref="MatrixUtils.RotateY(double)"/> and <see cref="MatrixUtils.RotateZ(double)"/>.</returns>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="order"/> is not defined.</exception>
    public static Matrix4d ToMatrix(EulerOrder order, double first, double second, double third) =>
        Rotate(order.Axis(0), first) * Rotate(order.Axis(1), second) * Rotate(order.Axis(2), third);

    private static Matrix4d Rotate(int axis, double degrees) => axis switch
    {
        0 => MatrixUtils.RotateX(degrees),
        1 => MatrixUtils.RotateY(degrees),
        _ => MatrixUtils.RotateZ(degrees),
    };

    /// <summary>Radians to degrees in (-180, 180], with exact results at multiples of 90 degrees and no negative zero.</summary>
    private static double ToDegrees(double radians)
    {
        double degrees = radians * (180.0 / Math.PI);
        if (degrees <= -180.0)
        {
            return 180.0;
        }

        return Math.Clamp(degrees, -180.0, 180.0) + 0.0;
    }
}
