using BvhAnimator.Internal;

namespace BvhAnimator;

/// <summary>
/// The course exercise's matrix helpers: translation, scale, rotations in degrees, rotation about an
/// arbitrary axis by the five-step method, and orienting +Y along a vector.
/// </summary>
/// <remarks>
/// All matrices follow <see cref="Matrix4d"/>'s column-vector convention (<c>p' = M * p</c>,
/// translation in the last column). Rotations are right-handed and counter-clockwise when looking
/// down the axis towards the origin; angles are in degrees. Multiples of 90 degrees give exact
/// 0 and ±1 entries. A thin facade with the exercise's names over the System.Numerics-style factories
/// of <see cref="Matrix4d"/> (<see cref="Matrix4d.CreateTranslation(double, double, double)"/>,
/// <see cref="Matrix4d.CreateScale(double, double, double)"/>, <see cref="Matrix4d.CreateRotationX(double)"/>, ...),
/// which take radians.
/// </remarks>
public static class MatrixUtils
{
    /// <summary>A translation by (<paramref name="x"/>, <paramref name="y"/>, <paramref name="z"/>).</summary>
    /// <param name="x">The X translation.</param>
    /// <param name="y">The Y translation.</param>
    /// <param name="z">The Z translation.</param>
    /// <returns>The identity with (x, y, z) in the last column.</returns>
    public static Matrix4d Translate(double x, double y, double z) => Matrix4d.CreateTranslation(x, y, z);

    /// <summary>A translation by <paramref name="t"/>.</summary>
    /// <param name="t">The translation.</param>
    /// <returns>The identity with <paramref name="t"/> in the last column.</returns>
    public static Matrix4d Translate(Vector3d t) => Matrix4d.CreateTranslation(t);

    /// <summary>A scale by (<paramref name="x"/>, <paramref name="y"/>, <paramref name="z"/>) about the origin.</summary>
    /// <param name="x">The X factor.</param>
    /// <param name="y">The Y factor.</param>
    /// <param name="z">The Z factor.</param>
    /// <returns>The diagonal matrix (x, y, z, 1).</returns>
    public static Matrix4d Scale(double x, double y, double z) => Matrix4d.CreateScale(x, y, z);

    /// <summary>A scale by <paramref name="s"/> per axis.</summary>
    /// <param name="s">The factors.</param>
    /// <returns>The diagonal matrix (s.X, s.Y, s.Z, 1).</returns>
    public static Matrix4d Scale(Vector3d s) => Matrix4d.CreateScale(s);

    /// <summary>A uniform scale by <paramref name="s"/>.</summary>
    /// <param name="s">The factor.</param>
    /// <returns>The diagonal matrix (s, s, s, 1).</returns>
    public static Matrix4d Scale(double s) => Matrix4d.CreateScale(s);

    /// <summary>A rotation about the X axis: <c>[1 0 0; 0 c -s; 0 s c]</c>.</summary>
    /// <param name="degrees">The angle in degrees, counter-clockwise (right-handed).</param>
    /// <returns>The rotation; for example <c>RotateX(90)</c> maps +Y to +Z.</returns>
    public static Matrix4d RotateX(double degrees) => Matrix4d.RotationX(Angles.SinCosDegrees(degrees));

    /// <summary>A rotation about the Y axis: <c>[c 0 s; 0 1 0; -s 0 c]</c>.</summary>
    /// <param name="degrees">The angle in degrees, counter-clockwise (right-handed).</param>
    /// <returns>The rotation; for example <c>RotateY(90)</c> maps +Z to +X.</returns>
    public static Matrix4d RotateY(double degrees) => Matrix4d.RotationY(Angles.SinCosDegrees(degrees));

    /// <summary>A rotation about the Z axis: <c>[c -s 0; s c 0; 0 0 1]</c>.</summary>
    /// <param name="degrees">The angle in degrees, counter-clockwise (right-handed).</param>
    /// <returns>The rotation; for example <c>RotateZ(90)</c> maps +X to +Y.</returns>
    public static Matrix4d RotateZ(double degrees) => Matrix4d.RotationZ(Angles.SinCosDegrees(degrees));

    /// <summary>
    /// A rotation by <paramref name="degrees"/> about <paramref name="axis"/> through the origin, built with
    /// the course's five-step method <c>R = Rx^-1 * Rz^-1 * Ry(θ) * Rz * Rx</c>.
    /// </summary>
    /// <param name="axis">The axis direction; any non-zero length.</param>
    /// <param name="degrees">The angle in degrees, counter-clockwise when the axis points at the viewer.</param>
    /// <returns>The rotation, equal to Rodrigues' formula for the same axis and angle.</returns>
    /// <remarks>
    /// Step 1, <c>Rx(α)</c> with <c>α = atan2(-z, y)</c>, turns the axis into the XY plane; step 2,
    /// <c>Rz(β)</c> with <c>β = atan2(x, √(y² + z²))</c>, turns it onto +Y; step 3 rotates about Y by the
    /// angle; steps 4 and 5 undo steps 2 and 1.
    /// </remarks>
    /// <exception cref="ArgumentException"><paramref name="axis"/> is zero or not finite.</exception>
    public static Matrix4d RotateAroundAxis(Vector3d axis, double degrees)
    {
        (double alpha, double beta) = AlignToYAngles(axis, nameof(axis));
        Matrix4d align = RotateZ(beta) * RotateX(alpha);
        Matrix4d unalign = RotateX(-alpha) * RotateZ(-beta);
        return unalign * RotateY(degrees) * align;
    }

    /// <summary>A rotation that takes +Y onto the direction of <paramref name="direction"/>, as used to orient a bone from a joint towards its child.</summary>
    /// <param name="direction">The target direction; any non-zero length.</param>
    /// <returns><c>Rx(-α) * Rz(-β)</c>, the inverse of the five-step method's alignment of <paramref name="direction"/> with +Y.</returns>
    /// <exception cref="ArgumentException"><paramref name="direction"/> is zero or not finite.</exception>
    public static Matrix4d RotateTowardsVector(Vector3d direction)
    {
        (double alpha, double beta) = AlignToYAngles(direction, nameof(direction));
        return RotateX(-alpha) * RotateZ(-beta);
    }

    /// <summary>Applies <paramref name="transform"/> to every point of <paramref name="points"/> in place.</summary>
    /// <param name="transform">The transform.</param>
    /// <param name="points">The points to transform.</param>
    public static void ApplyTransform(in Matrix4d transform, Span<Vector3d> points)
    {
        for (int i = 0; i < points.Length; i++)
        {
            points[i] = transform * points[i];
        }
    }

    private static (double Alpha, double Beta) AlignToYAngles(Vector3d axis, string parameterName)
    {
        double length = axis.Length;
        if (length == 0.0 || !double.IsFinite(length))
        {
            throw new ArgumentException("The axis must be a non-zero, finite vector.", parameterName);
        }

        Vector3d u = axis / length;
        double alpha = Math.Atan2(-u.Z, u.Y) * Angles.DegreesPerRadian;
        double beta = Math.Atan2(u.X, Math.Sqrt((u.Y * u.Y) + (u.Z * u.Z))) * Angles.DegreesPerRadian;
        return (alpha, beta);
    }
}
