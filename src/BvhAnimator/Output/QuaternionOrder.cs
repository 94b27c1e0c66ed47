namespace BvhAnimator.Output;

/// <summary>The order of a quaternion's four components in an array row.</summary>
/// <remarks>
/// <see cref="QuaternionD"/> keeps <c>x, y, z</c> (the vector part, <c>sin(θ/2) axis</c>) and <c>w</c> (the scalar, <c>cos(θ/2)</c>);
/// this says which comes first when they are written out.
/// </remarks>
public enum QuaternionOrder
{
    /// <summary><c>x, y, z, w</c>: scalar last, as <see cref="QuaternionD"/>, <c>System.Numerics</c>, SciPy's <c>Rotation.from_quat</c>, Unity and three.js.</summary>
    Xyzw,

    /// <summary><c>w, x, y, z</c>: scalar first, as many machine-learning code bases, PyTorch3D, Eigen's constructor and the course's notation.</summary>
    Wxyz,
}
