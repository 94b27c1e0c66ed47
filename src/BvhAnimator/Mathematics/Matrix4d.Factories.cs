namespace BvhAnimator;

/// <content>Factories in the style of <see cref="System.Numerics.Matrix4x4"/> (angles in radians) and conversions to and from System.Numerics.</content>
public readonly partial struct Matrix4d
{
    /// <summary>A translation by <paramref name="position"/>.</summary>
    /// <param name="position">The translation.</param>
    /// <returns>The identity with <paramref name="position"/> in the last column.</returns>
    public static Matrix4d CreateTranslation(Vector3d position) => CreateTranslation(position.X, position.Y, position.Z);

    /// <summary>A translation by (<paramref name="x"/>, <paramref name="y"/>, <paramref name="z"/>).</summary>
    /// <param name="x">The X translation.</param>
    /// <param name="y">The Y translation.</param>
    /// <param name="z">The Z translation.</param>
    /// <returns>The identity with (x, y, z) in the last column (<see cref="M14"/>, <see cref="M24"/>, <see cref="M34"/>).</returns>
    public static Matrix4d CreateTranslation(double x, double y, double z) => new(
        1.0, 0.0, 0.0, x,
        0.0, 1.0, 0.0, y,
        0.0, 0.0, 1.0, z,
        0.0, 0.0, 0.0, 1.0);

    /// <summary>A scale about the origin by <paramref name="scales"/> per axis.</summary>
    /// <param name="scales">The factors.</param>
    /// <returns>The diagonal matrix (scales.X, scales.Y, scales.Z, 1).</returns>
    public static Matrix4d CreateScale(Vector3d scales) => CreateScale(scales.X, scales.Y, scales.Z);

    /// <summary>A scale about the origin by (<paramref name="x"/>, <paramref name="y"/>, <paramref name="z"/>).</summary>
    /// <param name="x">The X factor.</param>
    /// <param name="y">The Y factor.</param>
    /// <param name="z">The Z factor.</param>
    /// <returns>The diagonal matrix (x, y, z, 1).</returns>
    public static Matrix4d CreateScale(double x, double y, double z) => new(
        x, 0.0, 0.0, 0.0,
        0.0, y, 0.0, 0.0,
        0.0, 0.0, z, 0.0,
        0.0, 0.0, 0.0, 1.0);

    /// <summary>A uniform scale about the origin by <paramref name="scale"/>.</summary>
    /// <param name="scale">The factor.</param>
    /// <returns>The diagonal matrix (s, s, s, 1).</returns>
    public static Matrix4d CreateScale(double scale) => CreateScale(scale, scale, scale);

    /// <summary>A rotation about the X axis by <paramref name="radians"/>: <c>[1 0 0; 0 c -s; 0 s c]</c>.</summary>
    /// <param name="radians">The angle in radians, counter-clockwise looking down +X towards the origin (right-handed).</param>
    /// <returns>The rotation; <c>CreateRotationX(π/2)</c> maps +Y to +Z (to rounding: cos(π/2) is 6e-17, not 0).</returns>
    /// <remarks>Radians, as in System.Numerics; <see cref="MatrixUtils.RotateX(double)"/> takes degrees and is exact at multiples of 90.</remarks>
    public static Matrix4d CreateRotationX(double radians) => RotationX(Math.SinCos(radians));

    /// <summary>A rotation about the Y axis by <paramref name="radians"/>: <c>[c 0 s; 0 1 0; -s 0 c]</c>.</summary>
    /// <param name="radians">The angle in radians, counter-clockwise looking down +Y towards the origin (right-handed).</param>
    /// <returns>The rotation; <c>CreateRotationY(π/2)</c> maps +Z to +X.</returns>
    /// <remarks>Radians, as in System.Numerics; <see cref="MatrixUtils.RotateY(double)"/> takes degrees.</remarks>
    public static Matrix4d CreateRotationY(double radians) => RotationY(Math.SinCos(radians));

    /// <summary>A rotation about the Z axis by <paramref name="radians"/>: <c>[c -s 0; s c 0; 0 0 1]</c>.</summary>
    /// <param name="radians">The angle in radians, counter-clockwise looking down +Z towards the origin (right-handed).</param>
    /// <returns>The rotation; <c>CreateRotationZ(π/2)</c> maps +X to +Y.</returns>
    /// <remarks>Radians, as in System.Numerics; <see cref="MatrixUtils.RotateZ(double)"/> takes degrees.</remarks>
    public static Matrix4d CreateRotationZ(double radians) => RotationZ(Math.SinCos(radians));

    /// <summary>A rotation by <paramref name="radians"/> about <paramref name="axis"/> through the origin, by Rodrigues' formula.</summary>
    /// <param name="axis">The axis direction; any non-zero, finite length (it is normalized).</param>
    /// <param name="radians">The angle in radians, counter-clockwise when the axis points at the viewer (right-handed).</param>
    /// <returns><c>R = c I + s [u]× + (1 - c) u uᵀ</c> with <c>u = axis / |axis|</c>; the same rotation as
    /// <see cref="MatrixUtils.RotateAroundAxis(Vector3d, double)"/> in degrees and as <see cref="CreateFromQuaternion"/>
    /// of <see cref="Quaterniond.CreateFromAxisAngle(Vector3d, double)"/>.</returns>
    /// <exception cref="ArgumentException"><paramref name="axis"/> is zero or not finite.</exception>
    public static Matrix4d CreateFromAxisAngle(Vector3d axis, double radians)
    {
        double length = axis.Length;
        if (length == 0.0 || !double.IsFinite(length))
        {
            throw new ArgumentException("The axis must be a non-zero, finite vector.", nameof(axis));
        }

        Vector3d u = axis / length;
        (double s, double c) = Math.SinCos(radians);
        double k = 1.0 - c;
        return new Matrix4d(
            c + (k * u.X * u.X), (k * u.X * u.Y) - (s * u.Z), (k * u.X * u.Z) + (s * u.Y), 0.0,
            (k * u.Y * u.X) + (s * u.Z), c + (k * u.Y * u.Y), (k * u.Y * u.Z) - (s * u.X), 0.0,
            (k * u.Z * u.X) - (s * u.Y), (k * u.Z * u.Y) + (s * u.X), c + (k * u.Z * u.Z), 0.0,
            0.0, 0.0, 0.0, 1.0);
    }

    /// <summary>The rotation matrix of a quaternion.</summary>
    /// <param name="quaternion">The rotation; one not of unit length gives the rotation of <c>q / |q|</c>, the zero quaternion the identity.</param>
    /// <returns>The rotation in the upper 3x3 block, the last row and column those of the identity.</returns>
    /// <remarks>The column-vector matrix: <c>CreateFromQuaternion(q) * v</c> equals <see cref="Quaterniond.Rotate(Vector3d)"/>.</remarks>
    public static Matrix4d CreateFromQuaternion(Quaterniond quaternion)
    {
        double n = Quaterniond.Dot(quaternion, quaternion);
        double s = n > 0.0 ? 2.0 / n : 0.0;
        (double x, double y, double z, double w) = (quaternion.X, quaternion.Y, quaternion.Z, quaternion.W);
        double xs = x * s;
        double ys = y * s;
        double zs = z * s;
        double wx = w * xs;
        double wy = w * ys;
        double wz = w * zs;
        double xx = x * xs;
        double xy = x * ys;
        double xz = x * zs;
        double yy = y * ys;
        double yz = y * zs;
        double zz = z * zs;
        return new Matrix4d(
            1.0 - (yy + zz), xy - wz, xz + wy, 0.0,
            xy + wz, 1.0 - (xx + zz), yz - wx, 0.0,
            xz - wy, yz + wx, 1.0 - (xx + yy), 0.0,
            0.0, 0.0, 0.0, 1.0);
    }

    /// <summary>Converts to <see cref="System.Numerics.Matrix4x4"/>: the transpose, each element rounded to single precision.</summary>
    /// <returns>A matrix that transforms <see cref="System.Numerics.Vector3"/> the same way.</returns>
    /// <remarks>
    /// System.Numerics uses row vectors (<c>p' = p * M</c>, translation in <c>M41</c>, <c>M42</c>, <c>M43</c>), this type
    /// column vectors (<c>p' = M * p</c>, translation in the last column), so the result is the transpose:
    /// <c>Vector3.Transform(p.ToVector3(), m.ToMatrix4x4())</c> equals <c>m * p</c> to single precision (about 7 significant
    /// digits; an element below 1.4e-45 becomes 0, one above 3.4e38 infinity).
    /// </remarks>
    public System.Numerics.Matrix4x4 ToMatrix4x4() => new(
        (float)M11, (float)M21, (float)M31, (float)M41,
        (float)M12, (float)M22, (float)M32, (float)M42,
        (float)M13, (float)M23, (float)M33, (float)M43,
        (float)M14, (float)M24, (float)M34, (float)M44);

    /// <summary>Converts from <see cref="System.Numerics.Matrix4x4"/> (row vectors) by transposing; exact.</summary>
    /// <param name="matrix">A System.Numerics matrix.</param>
    /// <returns>The same transform in this type's column-vector convention: <c>FromMatrix4x4(m) * p</c> equals <c>Vector3.Transform(p, m)</c>.</returns>
    public static Matrix4d FromMatrix4x4(System.Numerics.Matrix4x4 matrix) => new(
        matrix.M11, matrix.M21, matrix.M31, matrix.M41,
        matrix.M12, matrix.M22, matrix.M32, matrix.M42,
        matrix.M13, matrix.M23, matrix.M33, matrix.M43,
        matrix.M14, matrix.M24, matrix.M34, matrix.M44);

    /// <summary>The rotation about X with the given sine and cosine.</summary>
    internal static Matrix4d RotationX((double Sin, double Cos) angle) => new(
        1.0, 0.0, 0.0, 0.0,
        0.0, angle.Cos, -angle.Sin, 0.0,
        0.0, angle.Sin, angle.Cos, 0.0,
        0.0, 0.0, 0.0, 1.0);

    /// <summary>The rotation about Y with the given sine and cosine.</summary>
    internal static Matrix4d RotationY((double Sin, double Cos) angle) => new(
        angle.Cos, 0.0, angle.Sin, 0.0,
        0.0, 1.0, 0.0, 0.0,
        -angle.Sin, 0.0, angle.Cos, 0.0,
        0.0, 0.0, 0.0, 1.0);

    /// <summary>The rotation about Z with the given sine and cosine.</summary>
    internal static Matrix4d RotationZ((double Sin, double Cos) angle) => new(
        angle.Cos, -angle.Sin, 0.0, 0.0,
        angle.Sin, angle.Cos, 0.0, 0.0,
        0.0, 0.0, 1.0, 0.0,
        0.0, 0.0, 0.0, 1.0);
}
