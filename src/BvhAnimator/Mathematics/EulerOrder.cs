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
