namespace BvhAnimator;

/// <summary>Which world axis points up, for edits that work on the ground plane (in place, root motion, heading).</summary>
public enum UpAxis
{
    /// <summary>+Y is up, the ground is the XZ plane, and a root faces +Z at rest (BVH's usual frame).</summary>
    Y,

    /// <summary>+Z is up, the ground is the XY plane, and a root faces +Y at rest.</summary>
    Z,
}
