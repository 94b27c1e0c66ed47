namespace BvhAnimator;

/// <summary>The axis a mirror image is taken along: the mirror is the plane through the origin normal to it.</summary>
public enum MirrorAxis
{
    /// <summary>Across the YZ plane: <c>x' = -x</c> (left and right in a Y-up, Z-forward take).</summary>
    X,

    /// <summary>Across the XZ plane: <c>y' = -y</c>.</summary>
    Y,

    /// <summary>Across the XY plane: <c>z' = -z</c>.</summary>
    Z,
}
