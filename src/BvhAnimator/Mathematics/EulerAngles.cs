using BvhAnimator.Internal;

namespace BvhAnimator;

/// <summary>Conversions between Euler (Tait-Bryan) angles in degrees and rotation matrices or quaternions: the one place for
/// Euler angles in the library.</summary>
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
    /// <param name="firstDegrees">The first angle in degrees, about <c>order.Axis(0)</c>.</param>
    /// <param name="secondDegrees">The second angle in degrees, about <c>order.Axis(1)</c>.</param>
    /// <param name="thirdDegrees">The third angle in degrees, about <c>order.Axis(2)</c>.</param>
    /// <returns><c>R_first(first) * R_second(second) * R_third(third)</c>, built from <see cref="MatrixUtils.RotateX(double)"/>,
    /// <see cref="MatrixUtils.RotateY(double)"/> and <see cref="MatrixUtils.RotateZ(double)"/>.</returns>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="order"/> is not defined.</exception>
    public static Matrix4d ToMatrix(EulerOrder order, double firstDegrees, double secondDegrees, double thirdDegrees) =>
        Rotate(order.Axis(0), firstDegrees) * Rotate(order.Axis(1), secondDegrees) * Rotate(order.Axis(2), thirdDegrees);

    /// <summary>The rotation of Euler angles in degrees, as a quaternion.</summary>
    /// <param name="order">The order of the angles.</param>
    /// <param name="firstDegrees">The first angle in degrees, about <c>order.Axis(0)</c>.</param>
    /// <param name="secondDegrees">The second angle in degrees, about <c>order.Axis(1)</c>.</param>
    /// <param name="thirdDegrees">The third angle in degrees, about <c>order.Axis(2)</c>.</param>
    /// <returns>The unit quaternion of <c>R_first(first) * R_second(second) * R_third(third)</c>, with <see cref="Quaterniond.W"/> ≥ 0;
    /// equal (to rounding) to <see cref="Quaterniond.CreateFromRotationMatrix"/> of <see cref="ToMatrix"/>, and exact at
    /// multiples of 90 degrees.</returns>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="order"/> is not defined.</exception>
    public static Quaterniond ToQuaternion(EulerOrder order, double firstDegrees, double secondDegrees, double thirdDegrees) =>
        Quaterniond.FromEulerDegrees(order, firstDegrees, secondDegrees, thirdDegrees);

    /// <summary>Extracts Euler angles in degrees from a rotation quaternion.</summary>
    /// <param name="rotation">The rotation; a quaternion not of unit length stands for <c>q / |q|</c>.</param>
    /// <param name="order">The order of the angles.</param>
    /// <returns>The angles as <see cref="FromMatrix(in Matrix4d, EulerOrder)"/> returns them for the quaternion's matrix: the
    /// inverse of <see cref="ToQuaternion"/> up to the choice of equivalent angles.</returns>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="order"/> is not defined.</exception>
    public static (double First, double Second, double Third) FromQuaternion(Quaterniond rotation, EulerOrder order) =>
        FromMatrix(rotation.ToMatrix(), order);

    private static Matrix4d Rotate(int axis, double degrees) => axis switch
    {
        0 => MatrixUtils.RotateX(degrees),
        1 => MatrixUtils.RotateY(degrees),
        _ => MatrixUtils.RotateZ(degrees),
    };

    /// <summary>Radians to degrees in (-180, 180], with exact results at multiples of 90 degrees and no negative zero.</summary>
    private static double ToDegrees(double radians)
    {
        double degrees = radians * Angles.DegreesPerRadian;
        if (degrees <= -180.0)
        {
            return 180.0;
        }

        return Math.Clamp(degrees, -180.0, 180.0) + 0.0;
    }
}
