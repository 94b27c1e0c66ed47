using System.Globalization;
using BvhAnimator.Internal;

namespace BvhAnimator;

/// <summary>A double-precision quaternion <c>w + xi + yj + zk</c>, used for rotations.</summary>
/// <remarks>
/// <para>
/// Components are listed in the order <c>(x, y, z, w)</c>, <c>w</c> the scalar part last, in the constructor and in
/// <see cref="ToString()"/>, as <see cref="System.Numerics.Quaternion"/> lists them. A unit quaternion <c>(cos(θ/2), sin(θ/2) * u)</c> is the right-handed rotation by
/// <c>θ</c> about the unit axis <c>u</c>, the same rotation as <see cref="MatrixUtils.RotateAroundAxis(Vector3d, double)"/>;
/// <c>q</c> and <c>-q</c> are the same rotation.
/// </para>
/// <para>
/// Rotations follow <see cref="Matrix4d"/>'s column-vector convention: <c>a * b</c> (the Hamilton product)
/// applies <c>b</c> first, exactly as the matrix product <c>a.ToMatrix() * b.ToMatrix()</c> does.
/// Units follow the library's one rule: the <c>Create*</c> factories take radians, as <see cref="System.Numerics"/> does;
/// Euler angles (<see cref="EulerAngles"/>) and <see cref="MatrixUtils"/> take degrees, as BVH does.
/// </para>
/// </remarks>
/// <param name="x">The <c>i</c> component.</param>
/// <param name="y">The <c>j</c> component.</param>
/// <param name="z">The <c>k</c> component.</param>
/// <param name="w">The scalar part.</param>
public readonly struct Quaterniond(double x, double y, double z, double w) : IEquatable<Quaterniond>, IFormattable
{
    /// <summary>Below this angle (in radians, between the two quaternions in 4D) <see cref="Slerp"/> interpolates linearly.</summary>
    private const double SlerpLinearThreshold = 1e-6;

    /// <summary>The scalar part.</summary>
    public double W { get; } = w;

    /// <summary>The <c>i</c> component (X of the vector part).</summary>
    public double X { get; } = x;

    /// <summary>The <c>j</c> component (Y of the vector part).</summary>
    public double Y { get; } = y;

    /// <summary>The <c>k</c> component (Z of the vector part).</summary>
    public double Z { get; } = z;

    /// <summary>The identity rotation <c>(0, 0, 0, 1)</c>: X, Y and Z zero, W one.</summary>
    public static Quaterniond Identity { get; } = new(0.0, 0.0, 0.0, 1.0);

    /// <summary>The Euclidean norm <c>√(w² + x² + y² + z²)</c>; 1 for a rotation.</summary>
    public double Length => Math.Sqrt(Dot(this, this));

    /// <summary>The rotation by <paramref name="radians"/> about <paramref name="axis"/>, as <see cref="System.Numerics.Quaternion.CreateFromAxisAngle"/>.</summary>
    /// <param name="axis">The axis direction; any non-zero, finite length.</param>
    /// <param name="radians">The angle in radians, counter-clockwise when the axis points at the viewer (right-handed).
    /// For degrees, pass <c>double.DegreesToRadians(degrees)</c>, or use <see cref="MatrixUtils.RotateAroundAxis(Vector3d, double)"/>.</param>
    /// <returns>The unit quaternion <c>(sin(θ/2) * axis / |axis|, cos(θ/2))</c>: the same rotation as
    /// <see cref="Matrix4d.CreateFromAxisAngle(Vector3d, double)"/>.</returns>
    /// <exception cref="ArgumentException"><paramref name="axis"/> is zero or not finite.</exception>
    public static Quaterniond CreateFromAxisAngle(Vector3d axis, double radians)
    {
        double length = axis.Length;
        if (length == 0.0 || !double.IsFinite(length))
        {
            throw new ArgumentException("The axis must be a non-zero, finite vector.", nameof(axis));
        }

        (double s, double c) = Math.SinCos(radians * 0.5);
        double k = s / length;
        return new Quaterniond(axis.X * k, axis.Y * k, axis.Z * k, c);
    }

    /// <summary>The rotation of Euler angles in degrees: the one implementation behind <see cref="EulerAngles.ToQuaternion"/>.</summary>
    internal static Quaterniond FromEulerDegrees(EulerOrder order, double firstDegrees, double secondDegrees, double thirdDegrees)
    {
        Quaterniond q = AboutAxis(order.Axis(0), firstDegrees) * AboutAxis(order.Axis(1), secondDegrees) * AboutAxis(order.Axis(2), thirdDegrees);
        return Canonical(q.NormalizedOrIdentity());
    }

    /// <summary>The rotation of the upper 3x3 block of a matrix, by Shepperd's method (as <see cref="System.Numerics.Quaternion.CreateFromRotationMatrix"/>, in double precision).</summary>
    /// <param name="rotation">A matrix whose upper 3x3 block is a rotation; the rest is ignored.</param>
    /// <returns>The unit quaternion of the rotation, with <see cref="W"/> ≥ 0.</returns>
    /// <remarks>
    /// Shepperd's method takes the square root of the largest of <c>4w²</c>, <c>4x²</c>, <c>4y²</c> and <c>4z²</c>
    /// (read off the diagonal) and the other three components from the off-diagonal sums and differences, so it
    /// never divides by a small number, even for rotations by 180 degrees. The result is normalized, which absorbs
    /// small departures of the block from orthonormality.
    /// </remarks>
    public static Quaterniond CreateFromRotationMatrix(in Matrix4d rotation)
    {
        double m00 = rotation.M11;
        double m11 = rotation.M22;
        double m22 = rotation.M33;
        double trace = m00 + m11 + m22;
        Quaterniond q;
        if (trace >= m00 && trace >= m11 && trace >= m22)
        {
            double w = 0.5 * Math.Sqrt(1.0 + trace);
            double k = 0.25 / w;
            q = new Quaterniond((rotation.M32 - rotation.M23) * k, (rotation.M13 - rotation.M31) * k, (rotation.M21 - rotation.M12) * k, w);
        }
        else if (m00 >= m11 && m00 >= m22)
        {
            double x = 0.5 * Math.Sqrt(1.0 + m00 - m11 - m22);
            double k = 0.25 / x;
            q = new Quaterniond(x, (rotation.M12 + rotation.M21) * k, (rotation.M13 + rotation.M31) * k, (rotation.M32 - rotation.M23) * k);
        }
        else if (m11 >= m22)
        {
            double y = 0.5 * Math.Sqrt(1.0 - m00 + m11 - m22);
            double k = 0.25 / y;
            q = new Quaterniond((rotation.M12 + rotation.M21) * k, y, (rotation.M23 + rotation.M32) * k, (rotation.M13 - rotation.M31) * k);
        }
        else
        {
            double z = 0.5 * Math.Sqrt(1.0 - m00 - m11 + m22);
            double k = 0.25 / z;
            q = new Quaterniond((rotation.M13 + rotation.M31) * k, (rotation.M23 + rotation.M32) * k, z, (rotation.M21 - rotation.M12) * k);
        }

        return Canonical(q.NormalizedOrIdentity());
    }

    /// <summary>The rotation matrix of this quaternion.</summary>
    /// <returns>The rotation in the upper 3x3 block, the last row and column those of the identity. A quaternion that is
    /// not of unit length gives the rotation of <c>q / |q|</c>; the zero quaternion gives the identity.</returns>
    public Matrix4d ToMatrix() => Matrix4d.CreateFromQuaternion(this);

    /// <summary>Converts to a single-precision <see cref="System.Numerics.Quaternion"/>, each component rounded.</summary>
    /// <returns>The same rotation: <c>Vector3.Transform(v, q.ToQuaternion())</c> equals <see cref="Rotate(Vector3d)"/> to single precision.</returns>
    /// <remarks>Both types list <c>(x, y, z, w)</c> and compose the same way (<c>a * b</c> applies <c>b</c> first in both
    /// <see cref="op_Multiply"/> and <c>Quaternion.Concatenate(b, a)</c>); only the precision differs, about 7 significant digits.</remarks>
    public System.Numerics.Quaternion ToQuaternion() => new((float)X, (float)Y, (float)Z, (float)W);

    /// <summary>Converts from a single-precision <see cref="System.Numerics.Quaternion"/>; exact.</summary>
    /// <param name="value">The quaternion to widen.</param>
    /// <returns>The same components in double precision.</returns>
    public static Quaterniond FromQuaternion(System.Numerics.Quaternion value) => new(value.X, value.Y, value.Z, value.W);

    /// <summary>The Hamilton product: the composition that applies <paramref name="b"/> first, then <paramref name="a"/>.</summary>
    /// <param name="a">The rotation applied second.</param>
    /// <param name="b">The rotation applied first.</param>
    /// <returns><c>a * b</c>, with <c>(a * b).Rotate(v) == a.Rotate(b.Rotate(v))</c>.</returns>
    public static Quaterniond operator *(Quaterniond a, Quaterniond b) => new(
        (a.W * b.X) + (a.X * b.W) + (a.Y * b.Z) - (a.Z * b.Y),
        (a.W * b.Y) - (a.X * b.Z) + (a.Y * b.W) + (a.Z * b.X),
        (a.W * b.Z) + (a.X * b.Y) - (a.Y * b.X) + (a.Z * b.W),
        (a.W * b.W) - (a.X * b.X) - (a.Y * b.Y) - (a.Z * b.Z));

    /// <summary>Negates every component; the result is the same rotation.</summary>
    /// <param name="q">The quaternion.</param>
    /// <returns><c>(-x, -y, -z, -w)</c>.</returns>
    public static Quaterniond operator -(Quaterniond q) => new(-q.X, -q.Y, -q.Z, -q.W);

    /// <summary>Exact component-wise equality.</summary>
    /// <param name="a">The first quaternion.</param>
    /// <param name="b">The second quaternion.</param>
    /// <returns><see langword="true"/> when all four components are equal; <c>q</c> and <c>-q</c> are not.</returns>
    public static bool operator ==(Quaterniond a, Quaterniond b) => a.Equals(b);

    /// <summary>Exact component-wise inequality.</summary>
    /// <param name="a">The first quaternion.</param>
    /// <param name="b">The second quaternion.</param>
    /// <returns><see langword="true"/> when any component differs.</returns>
    public static bool operator !=(Quaterniond a, Quaterniond b) => !a.Equals(b);

    /// <summary>The conjugate <c>(-x, -y, -z, w)</c>; for a unit quaternion, the inverse rotation.</summary>
    /// <returns>The conjugate.</returns>
    public Quaterniond Conjugate() => new(-X, -Y, -Z, W);

    /// <summary>Returns this quaternion scaled to length 1.</summary>
    /// <returns>The unit quaternion in the same direction, the same rotation.</returns>
    /// <exception cref="InvalidOperationException">The quaternion is zero or not finite.</exception>
    public Quaterniond Normalized()
    {
        double length = Length;
        if (length == 0.0 || !double.IsFinite(length))
        {
            throw new InvalidOperationException("A zero or non-finite quaternion cannot be normalized.");
        }

        return Scale(this, 1.0 / length);
    }

    /// <summary>The 4D dot product <c>a.w b.w + a.x b.x + a.y b.y + a.z b.z</c>.</summary>
    /// <param name="a">The first quaternion.</param>
    /// <param name="b">The second quaternion.</param>
    /// <returns>The dot product; for unit quaternions the cosine of half the angle between the rotations, up to sign.</returns>
    public static double Dot(Quaterniond a, Quaterniond b) => (a.W * b.W) + (a.X * b.X) + (a.Y * b.Y) + (a.Z * b.Z);

    /// <summary>Rotates a vector: <c>q v q*</c>.</summary>
    /// <param name="v">The vector (or point; the rotation is about the origin).</param>
    /// <returns>The rotated vector, equal to <c>ToMatrix().TransformDirection(v)</c>. A quaternion that is not of unit length
    /// rotates as <c>q / |q|</c>; the zero quaternion leaves the vector unchanged.</returns>
    public Vector3d Rotate(Vector3d v)
    {
        double n = Dot(this, this);
        double s = n > 0.0 ? 2.0 / n : 0.0;
        var u = new Vector3d(X, Y, Z);

        // v' = v + w t + u × t with t = (2 / |q|²) (u × v).
        Vector3d t = Vector3d.Cross(u, v) * s;
        return v + (t * W) + Vector3d.Cross(u, t);
    }

    /// <summary>Spherical linear interpolation along the shorter arc, at constant angular speed.</summary>
    /// <param name="a">The rotation at <paramref name="t"/> = 0; a unit quaternion.</param>
    /// <param name="b">The rotation at <paramref name="t"/> = 1; a unit quaternion.</param>
    /// <param name="t">The interpolation parameter, usually 0 to 1.</param>
    /// <returns>
    /// <paramref name="a"/> itself at <paramref name="t"/> = 0; at <paramref name="t"/> = 1, <paramref name="b"/> itself, or
    /// <c>-b</c> when <c>Dot(a, b) &lt; 0</c> (the same rotation); otherwise a unit quaternion.
    /// </returns>
    /// <remarks>
    /// When <c>Dot(a, b) &lt; 0</c>, <c>-b</c> is used so that the interpolation takes the short way (at most 180 degrees of
    /// rotation). The angle between the quaternions is computed as <c>2 atan2(|a - b|, |a + b|)</c>, which stays accurate
    /// for nearly equal inputs, and below 1e-6 radians the result is the normalized linear interpolation, so equal or
    /// nearly equal inputs never give NaN.
    /// </remarks>
    public static Quaterniond Slerp(Quaterniond a, Quaterniond b, double t)
    {
        bool flip = Dot(a, b) < 0.0;
        Quaterniond target = flip ? -b : b;
        if (t == 0.0)
        {
            return a;
        }

        if (t == 1.0)
        {
            return target;
        }

        Quaterniond difference = Add(a, Scale(target, -1.0));
        Quaterniond sum = Add(a, target);
        double angle = 2.0 * Math.Atan2(difference.Length, sum.Length);
        double wa;
        double wb;
        if (angle < SlerpLinearThreshold)
        {
            wa = 1.0 - t;
            wb = t;
        }
        else
        {
            double sinAngle = Math.Sin(angle);
            wa = Math.Sin((1.0 - t) * angle) / sinAngle;
            wb = Math.Sin(t * angle) / sinAngle;
        }

        return Add(Scale(a, wa), Scale(target, wb)).NormalizedOrIdentity();
    }

    /// <summary>Whether every component differs from <paramref name="other"/>'s by at most <paramref name="tolerance"/>.</summary>
    /// <param name="other">The quaternion to compare with.</param>
    /// <param name="tolerance">The largest allowed absolute difference per component.</param>
    /// <returns><see langword="true"/> when the quaternions are equal within the tolerance; <c>q</c> and <c>-q</c> are not,
    /// see <see cref="IsSameRotation"/>.</returns>
    public bool ApproximatelyEquals(Quaterniond other, double tolerance = 1e-9) =>
        Math.Abs(W - other.W) <= tolerance && Math.Abs(X - other.X) <= tolerance &&
        Math.Abs(Y - other.Y) <= tolerance && Math.Abs(Z - other.Z) <= tolerance;

    /// <summary>Whether this and <paramref name="other"/> are the same rotation within a tolerance, <c>q</c> and <c>-q</c> included.</summary>
    /// <param name="other">The quaternion to compare with.</param>
    /// <param name="tolerance">The largest allowed absolute difference per component, after negating one side if needed.</param>
    /// <returns><see langword="true"/> when <see cref="ApproximatelyEquals"/> holds for <paramref name="other"/> or for <c>-other</c>.</returns>
    public bool IsSameRotation(Quaterniond other, double tolerance = 1e-9) =>
        ApproximatelyEquals(other, tolerance) || ApproximatelyEquals(-other, tolerance);

    /// <inheritdoc/>
    public bool Equals(Quaterniond other) => W.Equals(other.W) && X.Equals(other.X) && Y.Equals(other.Y) && Z.Equals(other.Z);

    /// <inheritdoc/>
    public override bool Equals(object? obj) => obj is Quaterniond other && Equals(other);

    /// <inheritdoc/>
    public override int GetHashCode() => HashCode.Combine(W, X, Y, Z);

    /// <summary>Formats as <c>(x, y, z, w)</c> with the invariant culture and round-trip precision.</summary>
    /// <returns>The formatted quaternion, scalar part last.</returns>
    public override string ToString() => ToString("R", CultureInfo.InvariantCulture);

    /// <summary>Formats as <c>(x, y, z, w)</c>, each component with <paramref name="format"/>.</summary>
    /// <param name="format">A numeric format string for each component, for example <c>F6</c>.</param>
    /// <param name="formatProvider">The culture; <see langword="null"/> means the invariant culture.</param>
    /// <returns>The formatted quaternion, scalar part last.</returns>
    public string ToString(string? format, IFormatProvider? formatProvider)
    {
        formatProvider ??= CultureInfo.InvariantCulture;
        return string.Create(
            formatProvider,
            $"({X.ToString(format, formatProvider)}, {Y.ToString(format, formatProvider)}, {Z.ToString(format, formatProvider)}, {W.ToString(format, formatProvider)})");
    }

    /// <summary>The rotation by <paramref name="degrees"/> about coordinate axis <paramref name="axis"/> (0 X, 1 Y, 2 Z), exact at multiples of 90 degrees.</summary>
    internal static Quaterniond AboutAxis(int axis, double degrees)
    {
        (double s, double c) = Angles.SinCosHalfDegrees(degrees);
        return axis switch
        {
            0 => new Quaterniond(s, 0.0, 0.0, c),
            1 => new Quaterniond(0.0, s, 0.0, c),
            _ => new Quaterniond(0.0, 0.0, s, c),
        };
    }

    private static Quaterniond Add(Quaterniond a, Quaterniond b) => new(a.X + b.X, a.Y + b.Y, a.Z + b.Z, a.W + b.W);

    private static Quaterniond Scale(Quaterniond q, double s) => new(q.X * s, q.Y * s, q.Z * s, q.W * s);

    /// <summary>The same rotation with W ≥ 0 and no negative zeros.</summary>
    private static Quaterniond Canonical(Quaterniond q) =>
        q.W < 0.0 ? new Quaterniond(-q.X + 0.0, -q.Y + 0.0, -q.Z + 0.0, -q.W + 0.0) : new Quaterniond(q.X + 0.0, q.Y + 0.0, q.Z + 0.0, q.W + 0.0);

    private Quaterniond NormalizedOrIdentity()
    {
        double length = Length;
        return length == 0.0 ? Identity : Scale(this, 1.0 / length);
    }
}
