using System.Globalization;

namespace BvhAnimator;

/// <summary>A double-precision 3D vector or point.</summary>
/// <remarks>
/// Used both for points (joint positions, in the file's length unit) and for directions.
/// <see cref="Matrix4d.TransformPoint(Vector3d)"/> applies a matrix's translation to it;
/// <see cref="Matrix4d.TransformDirection(Vector3d)"/> does not.
/// </remarks>
/// <param name="x">The X component.</param>
/// <param name="y">The Y component.</param>
/// <param name="z">The Z component.</param>
public readonly struct Vector3d(double x, double y, double z) : IEquatable<Vector3d>, IFormattable
{
    /// <summary>The X component.</summary>
    public double X { get; } = x;

    /// <summary>The Y component.</summary>
    public double Y { get; } = y;

    /// <summary>The Z component.</summary>
    public double Z { get; } = z;

    /// <summary>The vector (0, 0, 0).</summary>
    public static Vector3d Zero => default;

    /// <summary>The unit vector along +X.</summary>
    public static Vector3d UnitX => new(1.0, 0.0, 0.0);

    /// <summary>The unit vector along +Y.</summary>
    public static Vector3d UnitY => new(0.0, 1.0, 0.0);

    /// <summary>The unit vector along +Z.</summary>
    public static Vector3d UnitZ => new(0.0, 0.0, 1.0);

    /// <summary>The Euclidean length, without overflow or underflow for very large or very small components.</summary>
    public double Length
    {
        get
        {
            double squared = LengthSquared;
            if (squared is > 1e-290 and < 1e290)
            {
                return Math.Sqrt(squared);
            }

            double scale = Math.Max(Math.Abs(X), Math.Max(Math.Abs(Y), Math.Abs(Z)));
            if (scale == 0.0 || !double.IsFinite(scale))
            {
                return double.IsNaN(X + Y + Z) ? double.NaN : scale;
            }

            double x = X / scale;
            double y = Y / scale;
            double z = Z / scale;
            return scale * Math.Sqrt((x * x) + (y * y) + (z * z));
        }
    }

    /// <summary>The squared Euclidean length.</summary>
    public double LengthSquared => (X * X) + (Y * Y) + (Z * Z);

    /// <summary>Gets a component by index: 0 is X, 1 is Y, 2 is Z.</summary>
    /// <param name="index">0, 1 or 2.</param>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="index"/> is not 0, 1 or 2.</exception>
    public double this[int index] => index switch
    {
        0 => X,
        1 => Y,
        2 => Z,
        _ => throw new ArgumentOutOfRangeException(nameof(index), index, "A Vector3d component index is 0, 1 or 2."),
    };

    /// <summary>Returns this vector scaled to length 1.</summary>
    /// <exception cref="InvalidOperationException">The vector has zero length.</exception>
    public Vector3d Normalized()
    {
        double length = Length;
        if (length == 0.0 || !double.IsFinite(length))
        {
            throw new InvalidOperationException("A zero or non-finite vector has no direction.");
        }

        return this / length;
    }

    /// <summary>The dot product.</summary>
    /// <param name="a">The first vector.</param>
    /// <param name="b">The second vector.</param>
    /// <returns><c>a · b</c>.</returns>
    public static double Dot(Vector3d a, Vector3d b) => (a.X * b.X) + (a.Y * b.Y) + (a.Z * b.Z);

    /// <summary>The right-handed cross product.</summary>
    /// <param name="a">The first vector.</param>
    /// <param name="b">The second vector.</param>
    /// <returns><c>a × b</c>.</returns>
    public static Vector3d Cross(Vector3d a, Vector3d b) =>
        new((a.Y * b.Z) - (a.Z * b.Y), (a.Z * b.X) - (a.X * b.Z), (a.X * b.Y) - (a.Y * b.X));

    /// <summary>The Euclidean distance between two points.</summary>
    /// <param name="a">The first point.</param>
    /// <param name="b">The second point.</param>
    /// <returns><c>|a - b|</c>.</returns>
    public static double Distance(Vector3d a, Vector3d b) => (a - b).Length;

    /// <summary>Linear interpolation <c>a + (b - a) * t</c>.</summary>
    /// <param name="a">The value at <paramref name="t"/> = 0.</param>
    /// <param name="b">The value at <paramref name="t"/> = 1.</param>
    /// <param name="t">The interpolation parameter.</param>
    /// <returns>The interpolated vector.</returns>
    public static Vector3d Lerp(Vector3d a, Vector3d b, double t) => a + ((b - a) * t);

    /// <summary>Whether every component differs from <paramref name="other"/>'s by at most <paramref name="tolerance"/>.</summary>
    /// <param name="other">The vector to compare with.</param>
    /// <param name="tolerance">The largest allowed absolute difference per component.</param>
    /// <returns><see langword="true"/> when the vectors are equal within the tolerance.</returns>
    public bool ApproximatelyEquals(Vector3d other, double tolerance = 1e-9) =>
        Math.Abs(X - other.X) <= tolerance && Math.Abs(Y - other.Y) <= tolerance && Math.Abs(Z - other.Z) <= tolerance;

    /// <summary>Converts to a single-precision <see cref="System.Numerics.Vector3"/> (rounds each component).</summary>
    /// <returns>The vector in single precision.</returns>
    /// <remarks>About 7 significant digits survive: 1e-8 added to 1 is lost. With <see cref="Matrix4d.ToMatrix4x4"/>,
    /// <c>Vector3.Transform(p.ToVector3(), m.ToMatrix4x4())</c> is <c>m * p</c> to single precision.</remarks>
    public System.Numerics.Vector3 ToVector3() => new((float)X, (float)Y, (float)Z);

    /// <summary>Converts from a single-precision <see cref="System.Numerics.Vector3"/>; exact.</summary>
    /// <param name="value">The vector to widen.</param>
    /// <returns>The vector in double precision.</returns>
    public static Vector3d FromVector3(System.Numerics.Vector3 value) => new(value.X, value.Y, value.Z);

    /// <summary>Adds two vectors.</summary>
    /// <param name="a">The first vector.</param>
    /// <param name="b">The second vector.</param>
    /// <returns>The component-wise sum.</returns>
    public static Vector3d operator +(Vector3d a, Vector3d b) => new(a.X + b.X, a.Y + b.Y, a.Z + b.Z);

    /// <summary>Subtracts two vectors.</summary>
    /// <param name="a">The first vector.</param>
    /// <param name="b">The vector to subtract.</param>
    /// <returns>The component-wise difference.</returns>
    public static Vector3d operator -(Vector3d a, Vector3d b) => new(a.X - b.X, a.Y - b.Y, a.Z - b.Z);

    /// <summary>Negates a vector.</summary>
    /// <param name="a">The vector.</param>
    /// <returns>The vector pointing the other way.</returns>
    public static Vector3d operator -(Vector3d a) => new(-a.X, -a.Y, -a.Z);

    /// <summary>Scales a vector.</summary>
    /// <param name="a">The vector.</param>
    /// <param name="s">The factor.</param>
    /// <returns>The scaled vector.</returns>
    public static Vector3d operator *(Vector3d a, double s) => new(a.X * s, a.Y * s, a.Z * s);

    /// <summary>Scales a vector.</summary>
    /// <param name="s">The factor.</param>
    /// <param name="a">The vector.</param>
    /// <returns>The scaled vector.</returns>
    public static Vector3d operator *(double s, Vector3d a) => new(a.X * s, a.Y * s, a.Z * s);

    /// <summary>Divides a vector by a scalar.</summary>
    /// <param name="a">The vector.</param>
    /// <param name="s">The divisor.</param>
    /// <returns>The scaled vector.</returns>
    public static Vector3d operator /(Vector3d a, double s) => new(a.X / s, a.Y / s, a.Z / s);

    /// <summary>Exact component-wise equality.</summary>
    /// <param name="a">The first vector.</param>
    /// <param name="b">The second vector.</param>
    /// <returns><see langword="true"/> when all components are equal.</returns>
    public static bool operator ==(Vector3d a, Vector3d b) => a.Equals(b);

    /// <summary>Exact component-wise inequality.</summary>
    /// <param name="a">The first vector.</param>
    /// <param name="b">The second vector.</param>
    /// <returns><see langword="true"/> when any component differs.</returns>
    public static bool operator !=(Vector3d a, Vector3d b) => !a.Equals(b);

    /// <inheritdoc/>
    public bool Equals(Vector3d other) => X.Equals(other.X) && Y.Equals(other.Y) && Z.Equals(other.Z);

    /// <inheritdoc/>
    public override bool Equals(object? obj) => obj is Vector3d other && Equals(other);

    /// <inheritdoc/>
    public override int GetHashCode() => HashCode.Combine(X, Y, Z);

    /// <summary>Formats as <c>(x, y, z)</c> with the invariant culture and round-trip precision.</summary>
    /// <returns>The formatted vector.</returns>
    public override string ToString() => ToString("R", CultureInfo.InvariantCulture);

    /// <summary>Formats as <c>(x, y, z)</c>, each component with <paramref name="format"/>.</summary>
    /// <param name="format">A numeric format string for each component, for example <c>F6</c>.</param>
    /// <param name="formatProvider">The culture; <see langword="null"/> means the invariant culture.</param>
    /// <returns>The formatted vector.</returns>
    public string ToString(string? format, IFormatProvider? formatProvider)
    {
        formatProvider ??= CultureInfo.InvariantCulture;
        return string.Create(
            formatProvider,
            $"({X.ToString(format, formatProvider)}, {Y.ToString(format, formatProvider)}, {Z.ToString(format, formatProvider)})");
    }
}
