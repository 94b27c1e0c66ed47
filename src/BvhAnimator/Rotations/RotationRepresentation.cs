namespace BvhAnimator.Rotations;

/// <summary>How <see cref="RotationFrameSink"/> writes a rotation.</summary>
public enum RotationRepresentation
{
    /// <summary>A unit quaternion, scalar <c>w</c> made non-negative, in <see cref="RotationWriteOptions.QuaternionOrder"/>.</summary>
    Quaternion,

    /// <summary>Euler (Tait-Bryan) angles in degrees, as <see cref="EulerAngles.FromMatrix(in Matrix4d, EulerOrder)"/> extracts them, written by axis (X, Y, Z) with the order beside them.</summary>
    Euler,

    /// <summary>The 3x3 rotation matrix, row by row (<c>r11, r12, ..., r33</c>), for column vectors <c>p' = R * p</c>.</summary>
    Matrix,

    /// <summary>
    /// The 6D representation of Zhou et al. 2019: the first two columns of the 3x3 rotation matrix (the one <see cref="Matrix"/>
    /// writes), column by column: <c>r00, r10, r20, r01, r11, r21</c> (<c>rRC</c> is row <c>R</c>, column <c>C</c>, 0-based).
    /// The third column is their cross product.
    /// </summary>
    SixD,

    /// <summary>
    /// The rotation vector <c>ax, ay, az</c>: the unit axis times the angle in radians, the angle in [0, π] (the quaternion with
    /// <c>w &gt;= 0</c>: angle <c>2 * atan2(|v|, w)</c>, axis <c>v / |v|</c>); the identity is <c>0, 0, 0</c>. At π, where the
    /// axis and its opposite are the same rotation (and within 2e-15 rad of it, <c>|w| &lt;= 1e-15</c>, where the sign of <c>w</c>
    /// is rounding), the axis's largest component is positive (of components equal in size, the first).
    /// </summary>
    AxisAngle,
}
