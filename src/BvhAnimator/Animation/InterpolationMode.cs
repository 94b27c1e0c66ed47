namespace BvhAnimator;

/// <summary>How <see cref="PoseSampler"/> fills the time between two frames.</summary>
public enum InterpolationMode
{
    /// <summary>The nearest frame (a time halfway between two frames takes the later one).</summary>
    Nearest,

    /// <summary>Per joint, local translations linearly and local rotations by quaternion SLERP (shortest path).</summary>
    Slerp,
}
