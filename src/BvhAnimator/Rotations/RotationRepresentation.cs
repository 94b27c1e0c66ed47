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
}
