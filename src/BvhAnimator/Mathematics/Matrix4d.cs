using System.Globalization;
using System.Text;

namespace BvhAnimator;

/// <summary>A double-precision 4x4 matrix for affine and projective transforms.</summary>
/// <remarks>
/// <para>
/// Column-vector convention: a point transforms as <c>p' = M * p</c>, so in <c>A * B</c> the
/// transform <c>B</c> is applied first, and <c>T * R * S</c> scales, then rotates, then translates.
/// The translation sits in the last column (<see cref="M14"/>, <see cref="M24"/>, <see cref="M34"/>).
/// </para>
/// <para>
/// Element <c>Mrc</c> is row <c>r</c>, column <c>c</c>, both 1-based as in mathematics; the
/// indexer <c>this[row, column]</c> is 0-based. The constructor takes the 16 elements row by
/// row, as the matrix is written on paper.
/// </para>
/// <para>
/// <see cref="System.Numerics.Matrix4x4"/> uses row vectors (<c>p' = p * M</c>, translation in
/// the last row), so <see cref="ToMatrix4x4"/> and <see cref="FromMatrix4x4"/> transpose; the factories
/// (<see cref="CreateTranslation(Vector3d)"/>, <see cref="CreateRotationX(double)"/>, ...) take radians as
/// System.Numerics does, <see cref="MatrixUtils"/> the course's degrees.
/// </para>
/// </remarks>
public readonly partial struct Matrix4d : IEquatable<Matrix4d>, IFormattable
{
    /// <summary>Row 1, column 1.</summary>
    public readonly double M11;
    /// <summary>Row 1, column 2.</summary>
    public readonly double M12;
    /// <summary>Row 1, column 3.</summary>
    public readonly double M13;
    /// <summary>Row 1, column 4 (X translation).</summary>
    public readonly double M14;
    /// <summary>Row 2, column 1.</summary>
    public readonly double M21;
    /// <summary>Row 2, column 2.</summary>
    public readonly double M22;
    /// <summary>Row 2, column 3.</summary>
    public readonly double M23;
    /// <summary>Row 2, column 4 (Y translation).</summary>
    public readonly double M24;
    /// <summary>Row 3, column 1.</summary>
    public readonly double M31;
    /// <summary>Row 3, column 2.</summary>
    public readonly double M32;
    /// <summary>Row 3, column 3.</summary>
    public readonly double M33;
    /// <summary>Row 3, column 4 (Z translation).</summary>
    public readonly double M34;
    /// <summary>Row 4, column 1.</summary>
    public readonly double M41;
    /// <summary>Row 4, column 2.</summary>
    public readonly double M42;
    /// <summary>Row 4, column 3.</summary>
    public readonly double M43;
    /// <summary>Row 4, column 4.</summary>
    public readonly double M44;

    /// <summary>Creates a matrix from its 16 elements, given row by row.</summary>
    /// <param name="m11">Row 1, column 1.</param>
    /// <param name="m12">Row 1, column 2.</param>
    /// <param name="m13">Row 1, column 3.</param>
    /// <param name="m14">Row 1, column 4.</param>
    /// <param name="m21">Row 2, column 1.</param>
    /// <param name="m22">Row 2, column 2.</param>
    /// <param name="m23">Row 2, column 3.</param>
    /// <param name="m24">Row 2, column 4.</param>
    /// <param name="m31">Row 3, column 1.</param>
    /// <param name="m32">Row 3, column 2.</param>
    /// <param name="m33">Row 3, column 3.</param>
    /// <param name="m34">Row 3, column 4.</param>
    /// <param name="m41">Row 4, column 1.</param>
    /// <param name="m42">Row 4, column 2.</param>
    /// <param name="m43">Row 4, column 3.</param>
    /// <param name="m44">Row 4, column 4.</param>
    public Matrix4d(
        double m11, double m12, double m13, double m14,
        double m21, double m22, double m23, double m24,
        double m31, double m32, double m33, double m34,
        double m41, double m42, double m43, double m44)
    {
        M11 = m11; M12 = m12; M13 = m13; M14 = m14;
        M21 = m21; M22 = m22; M23 = m23; M24 = m24;
        M31 = m31; M32 = m32; M33 = m33; M34 = m34;
        M41 = m41; M42 = m42; M43 = m43; M44 = m44;
    }

    /// <summary>The identity matrix.</summary>
    public static Matrix4d Identity { get; } = new(
        1.0, 0.0, 0.0, 0.0,
        0.0, 1.0, 0.0, 0.0,
        0.0, 0.0, 1.0, 0.0,
        0.0, 0.0, 0.0, 1.0);

    /// <summary>The translation part: the last column's first three elements.</summary>
    public Vector3d Translation => new(M14, M24, M34);

    /// <summary>Whether the last row is (0, 0, 0, 1), that is the matrix is affine.</summary>
    public bool IsAffine => M41 == 0.0 && M42 == 0.0 && M43 == 0.0 && M44 == 1.0;

    /// <summary>Whether this is exactly the identity.</summary>
    public bool IsIdentity => Equals(Identity);

    /// <summary>Gets an element by 0-based row and column.</summary>
    /// <param name="row">The row, 0 to 3.</param>
    /// <param name="column">The column, 0 to 3.</param>
    /// <exception cref="ArgumentOutOfRangeException">The row or column is outside 0 to 3.</exception>
    public double this[int row, int column]
    {
        get
        {
            if ((uint)row > 3)
            {
                throw new ArgumentOutOfRangeException(nameof(row), row, "A Matrix4d row index is 0 to 3.");
            }

            if ((uint)column > 3)
            {
                throw new ArgumentOutOfRangeException(nameof(column), column, "A Matrix4d column index is 0 to 3.");
            }

            return (row * 4 + column) switch
            {
                0 => M11,
                1 => M12,
                2 => M13,
                3 => M14,
                4 => M21,
                5 => M22,
                6 => M23,
                7 => M24,
                8 => M31,
                9 => M32,
                10 => M33,
                11 => M34,
                12 => M41,
                13 => M42,
                14 => M43,
                _ => M44,
            };
        }
    }

    /// <summary>Multiplies two matrices: the result applies <paramref name="b"/> first, then <paramref name="a"/>.</summary>
    /// <param name="a">The left matrix (applied second).</param>
    /// <param name="b">The right matrix (applied first).</param>
    /// <returns>The product <c>a * b</c>.</returns>
    public static Matrix4d operator *(in Matrix4d a, in Matrix4d b) => new(
        (a.M11 * b.M11) + (a.M12 * b.M21) + (a.M13 * b.M31) + (a.M14 * b.M41),
        (a.M11 * b.M12) + (a.M12 * b.M22) + (a.M13 * b.M32) + (a.M14 * b.M42),
        (a.M11 * b.M13) + (a.M12 * b.M23) + (a.M13 * b.M33) + (a.M14 * b.M43),
        (a.M11 * b.M14) + (a.M12 * b.M24) + (a.M13 * b.M34) + (a.M14 * b.M44),
        (a.M21 * b.M11) + (a.M22 * b.M21) + (a.M23 * b.M31) + (a.M24 * b.M41),
        (a.M21 * b.M12) + (a.M22 * b.M22) + (a.M23 * b.M32) + (a.M24 * b.M42),
        (a.M21 * b.M13) + (a.M22 * b.M23) + (a.M23 * b.M33) + (a.M24 * b.M43),
        (a.M21 * b.M14) + (a.M22 * b.M24) + (a.M23 * b.M34) + (a.M24 * b.M44),
        (a.M31 * b.M11) + (a.M32 * b.M21) + (a.M33 * b.M31) + (a.M34 * b.M41),
        (a.M31 * b.M12) + (a.M32 * b.M22) + (a.M33 * b.M32) + (a.M34 * b.M42),
        (a.M31 * b.M13) + (a.M32 * b.M23) + (a.M33 * b.M33) + (a.M34 * b.M43),
        (a.M31 * b.M14) + (a.M32 * b.M24) + (a.M33 * b.M34) + (a.M34 * b.M44),
        (a.M41 * b.M11) + (a.M42 * b.M21) + (a.M43 * b.M31) + (a.M44 * b.M41),
        (a.M41 * b.M12) + (a.M42 * b.M22) + (a.M43 * b.M32) + (a.M44 * b.M42),
        (a.M41 * b.M13) + (a.M42 * b.M23) + (a.M43 * b.M33) + (a.M44 * b.M43),
        (a.M41 * b.M14) + (a.M42 * b.M24) + (a.M43 * b.M34) + (a.M44 * b.M44));

    /// <summary>Transforms a point: the operator form of <see cref="TransformPoint(Vector3d)"/>, with the same result.</summary>
    /// <param name="m">The transform.</param>
    /// <param name="p">The point.</param>
    /// <returns><c>M * (x, y, z, 1)</c>, divided by the resulting w when it is not 1.</returns>
    public static Vector3d operator *(in Matrix4d m, Vector3d p) => m.TransformPoint(p);

    /// <summary>Multiplies every element by a scalar.</summary>
    /// <param name="m">The matrix.</param>
    /// <param name="s">The factor.</param>
    /// <returns>The scaled matrix.</returns>
    public static Matrix4d operator *(in Matrix4d m, double s) => new(
        m.M11 * s, m.M12 * s, m.M13 * s, m.M14 * s,
        m.M21 * s, m.M22 * s, m.M23 * s, m.M24 * s,
        m.M31 * s, m.M32 * s, m.M33 * s, m.M34 * s,
        m.M41 * s, m.M42 * s, m.M43 * s, m.M44 * s);

    /// <summary>Exact element-wise equality.</summary>
    /// <param name="a">The first matrix.</param>
    /// <param name="b">The second matrix.</param>
    /// <returns><see langword="true"/> when all 16 elements are equal.</returns>
    public static bool operator ==(in Matrix4d a, in Matrix4d b) => a.Equals(b);

    /// <summary>Exact element-wise inequality.</summary>
    /// <param name="a">The first matrix.</param>
    /// <param name="b">The second matrix.</param>
    /// <returns><see langword="true"/> when any element differs.</returns>
    public static bool operator !=(in Matrix4d a, in Matrix4d b) => !a.Equals(b);

    /// <summary>Multiplies two matrices; the same as <c>a * b</c>.</summary>
    /// <param name="a">The left matrix (applied second).</param>
    /// <param name="b">The right matrix (applied first).</param>
    /// <returns>The product.</returns>
    public static Matrix4d Multiply(in Matrix4d a, in Matrix4d b) => a * b;

    /// <summary>Transforms a point: <c>M * (x, y, z, 1)</c>, divided by the resulting w when it is not 1.</summary>
    /// <param name="p">The point.</param>
    /// <returns>The transformed point.</returns>
    /// <remarks>The one way to transform a point, also written <c>m * p</c>; <see cref="TransformDirection(Vector3d)"/> leaves out the translation.</remarks>
    public Vector3d TransformPoint(Vector3d p)
    {
        double x = (M11 * p.X) + (M12 * p.Y) + (M13 * p.Z) + M14;
        double y = (M21 * p.X) + (M22 * p.Y) + (M23 * p.Z) + M24;
        double z = (M31 * p.X) + (M32 * p.Y) + (M33 * p.Z) + M34;
        double w = (M41 * p.X) + (M42 * p.Y) + (M43 * p.Z) + M44;
        return w == 1.0 ? new Vector3d(x, y, z) : new Vector3d(x / w, y / w, z / w);
    }

    /// <summary>Transforms a direction: <c>M * (x, y, z, 0)</c>; the translation does not apply.</summary>
    /// <param name="d">The direction.</param>
    /// <returns>The transformed direction.</returns>
    public Vector3d TransformDirection(Vector3d d) => new(
        (M11 * d.X) + (M12 * d.Y) + (M13 * d.Z),
        (M21 * d.X) + (M22 * d.Y) + (M23 * d.Z),
        (M31 * d.X) + (M32 * d.Y) + (M33 * d.Z));

    /// <summary>Returns the transpose.</summary>
    /// <returns>The matrix with rows and columns swapped.</returns>
    public Matrix4d Transpose() => new(
        M11, M21, M31, M41,
        M12, M22, M32, M42,
        M13, M23, M33, M43,
        M14, M24, M34, M44);

    /// <summary>The determinant.</summary>
    /// <returns>The determinant of the full 4x4 matrix.</returns>
    public double Determinant()
    {
        // Laplace expansion along the first row using 2x2 minors of the bottom two rows.
        double s0 = (M31 * M42) - (M32 * M41);
        double s1 = (M31 * M43) - (M33 * M41);
        double s2 = (M31 * M44) - (M34 * M41);
        double s3 = (M32 * M43) - (M33 * M42);
        double s4 = (M32 * M44) - (M34 * M42);
        double s5 = (M33 * M44) - (M34 * M43);
        return (M11 * ((M22 * s5) - (M23 * s4) + (M24 * s3)))
             - (M12 * ((M21 * s5) - (M23 * s2) + (M24 * s1)))
             + (M13 * ((M21 * s4) - (M22 * s2) + (M24 * s0)))
             - (M14 * ((M21 * s3) - (M22 * s1) + (M23 * s0)));
    }

    /// <summary>Tries to compute the general inverse.</summary>
    /// <param name="inverse">The inverse, or a matrix of NaN when the matrix is singular.</param>
    /// <returns><see langword="false"/> when the determinant is zero or not finite.</returns>
    public bool TryInvert(out Matrix4d inverse)
    {
        double s0 = (M11 * M22) - (M21 * M12);
        double s1 = (M11 * M23) - (M21 * M13);
        double s2 = (M11 * M24) - (M21 * M14);
        double s3 = (M12 * M23) - (M22 * M13);
        double s4 = (M12 * M24) - (M22 * M14);
        double s5 = (M13 * M24) - (M23 * M14);
        double c5 = (M33 * M44) - (M43 * M34);
        double c4 = (M32 * M44) - (M42 * M34);
        double c3 = (M32 * M43) - (M42 * M33);
        double c2 = (M31 * M44) - (M41 * M34);
        double c1 = (M31 * M43) - (M41 * M33);
        double c0 = (M31 * M42) - (M41 * M32);
        double det = (s0 * c5) - (s1 * c4) + (s2 * c3) + (s3 * c2) - (s4 * c1) + (s5 * c0);
        if (det == 0.0 || !double.IsFinite(det))
        {
            inverse = new Matrix4d(
                double.NaN, double.NaN, double.NaN, double.NaN,
                double.NaN, double.NaN, double.NaN, double.NaN,
                double.NaN, double.NaN, double.NaN, double.NaN,
                double.NaN, double.NaN, double.NaN, double.NaN);
            return false;
        }

        double k = 1.0 / det;
        inverse = new Matrix4d(
            ((M22 * c5) - (M23 * c4) + (M24 * c3)) * k,
            ((-M12 * c5) + (M13 * c4) - (M14 * c3)) * k,
            ((M42 * s5) - (M43 * s4) + (M44 * s3)) * k,
            ((-M32 * s5) + (M33 * s4) - (M34 * s3)) * k,
            ((-M21 * c5) + (M23 * c2) - (M24 * c1)) * k,
            ((M11 * c5) - (M13 * c2) + (M14 * c1)) * k,
            ((-M41 * s5) + (M43 * s2) - (M44 * s1)) * k,
            ((M31 * s5) - (M33 * s2) + (M34 * s1)) * k,
            ((M21 * c4) - (M22 * c2) + (M24 * c0)) * k,
            ((-M11 * c4) + (M12 * c2) - (M14 * c0)) * k,
            ((M41 * s4) - (M42 * s2) + (M44 * s0)) * k,
            ((-M31 * s4) + (M32 * s2) - (M34 * s0)) * k,
            ((-M21 * c3) + (M22 * c1) - (M23 * c0)) * k,
            ((M11 * c3) - (M12 * c1) + (M13 * c0)) * k,
            ((-M41 * s3) + (M42 * s1) - (M43 * s0)) * k,
            ((M31 * s3) - (M32 * s1) + (M33 * s0)) * k);
        return true;
    }

    /// <summary>Computes the general inverse.</summary>
    /// <returns>The matrix <c>M^-1</c> with <c>M * M^-1 = I</c>.</returns>
    /// <exception cref="InvalidOperationException">The matrix is singular.</exception>
    public Matrix4d Inverse() =>
        TryInvert(out Matrix4d inverse) ? inverse : throw new InvalidOperationException("The matrix is singular and has no inverse.");

    /// <summary>The inverse of a rigid transform (rotation and translation only), computed as <c>[Rᵀ | -Rᵀt]</c>.</summary>
    /// <returns>The inverse, valid only when the upper 3x3 block is orthonormal and the last row is (0, 0, 0, 1).</returns>
    /// <remarks>Cheaper and more accurate than <see cref="Inverse"/> for joint world matrices, which are rigid.
    /// The result is wrong for matrices with scale, shear or projection; use <see cref="Inverse"/> for those.</remarks>
    public Matrix4d RigidInverse()
    {
        double tx = -((M11 * M14) + (M21 * M24) + (M31 * M34));
        double ty = -((M12 * M14) + (M22 * M24) + (M32 * M34));
        double tz = -((M13 * M14) + (M23 * M24) + (M33 * M34));
        return new Matrix4d(
            M11, M21, M31, tx,
            M12, M22, M32, ty,
            M13, M23, M33, tz,
            0.0, 0.0, 0.0, 1.0);
    }

    /// <summary>Whether every element differs from <paramref name="other"/>'s by at most <paramref name="tolerance"/>.</summary>
    /// <param name="other">The matrix to compare with.</param>
    /// <param name="tolerance">The largest allowed absolute difference per element.</param>
    /// <returns><see langword="true"/> when the matrices are equal within the tolerance.</returns>
    public bool ApproximatelyEquals(in Matrix4d other, double tolerance = 1e-9)
    {
        for (int i = 0; i < 16; i++)
        {
            if (!(Math.Abs(this[i / 4, i % 4] - other[i / 4, i % 4]) <= tolerance))
            {
                return false;
            }
        }

        return true;
    }

    /// <inheritdoc/>
    public bool Equals(Matrix4d other) =>
        M11.Equals(other.M11) && M12.Equals(other.M12) && M13.Equals(other.M13) && M14.Equals(other.M14) &&
        M21.Equals(other.M21) && M22.Equals(other.M22) && M23.Equals(other.M23) && M24.Equals(other.M24) &&
        M31.Equals(other.M31) && M32.Equals(other.M32) && M33.Equals(other.M33) && M34.Equals(other.M34) &&
        M41.Equals(other.M41) && M42.Equals(other.M42) && M43.Equals(other.M43) && M44.Equals(other.M44);

    /// <inheritdoc/>
    public override bool Equals(object? obj) => obj is Matrix4d other && Equals(other);

    /// <inheritdoc/>
    public override int GetHashCode()
    {
        HashCode hash = default;
        for (int i = 0; i < 16; i++)
        {
            hash.Add(this[i / 4, i % 4]);
        }

        return hash.ToHashCode();
    }

    /// <summary>Formats as four bracketed rows with 6 decimals in the invariant culture, for example <c>[1.000000 0.000000 0.000000 3.000000]</c> per line.</summary>
    /// <returns>The formatted matrix, rows separated by newlines.</returns>
    public override string ToString() => ToString("F6", CultureInfo.InvariantCulture);

    /// <summary>Formats as four bracketed rows, columns aligned, each element with <paramref name="format"/>.</summary>
    /// <param name="format">A numeric format string for each element, for example <c>F3</c>.</param>
    /// <param name="formatProvider">The culture; <see langword="null"/> means the invariant culture.</param>
    /// <returns>The formatted matrix, rows separated by <c>\n</c>.</returns>
    public string ToString(string? format, IFormatProvider? formatProvider)
    {
        formatProvider ??= CultureInfo.InvariantCulture;
        string[] cells = new string[16];
        int width = 0;
        for (int i = 0; i < 16; i++)
        {
            double value = this[i / 4, i % 4];
            cells[i] = (value == 0.0 ? 0.0 : value).ToString(format, formatProvider);
            width = Math.Max(width, cells[i].Length);
        }

        var text = new StringBuilder();
        for (int row = 0; row < 4; row++)
        {
            text.Append('[');
            for (int column = 0; column < 4; column++)
            {
                text.Append(cells[(row * 4) + column].PadLeft(width));
                text.Append(column < 3 ? " " : "]");
            }

            if (row < 3)
            {
                text.Append('\n');
            }
        }

        return text.ToString();
    }
}
