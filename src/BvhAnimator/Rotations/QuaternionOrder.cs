namespace BvhAnimator.Rotations;

/// <summary>The order in which a quaternion's four components are written.</summary>
/// <remarks><see cref="Quaterniond"/> itself is <c>(x, y, z, w)</c> in memory, as <c>System.Numerics.Quaternion</c>; this only decides the written order.</remarks>
public enum QuaternionOrder
{
    /// <summary>Scalar first: <c>w, x, y, z</c> (as in Eigen's constructor, transforms3d, PyTorch3D).</summary>
    Wxyz,

    /// <summary>Scalar last: <c>x, y, z, w</c> (as in <c>System.Numerics</c>, SciPy, Unity).</summary>
    Xyzw,
}
