namespace BvhAnimator;

/// <summary>A BVH motion channel, as named on a <c>CHANNELS</c> line.</summary>
/// <remarks>Position channels are in the file's length unit; rotation channels in degrees.</remarks>
public enum BvhChannel
{
    /// <summary><c>Xposition</c>: translation along X.</summary>
    XPosition,

    /// <summary><c>Yposition</c>: translation along Y.</summary>
    YPosition,

    /// <summary><c>Zposition</c>: translation along Z.</summary>
    ZPosition,

    /// <summary><c>Xrotation</c>: rotation about X, in degrees.</summary>
    XRotation,

    /// <summary><c>Yrotation</c>: rotation about Y, in degrees.</summary>
    YRotation,

    /// <summary><c>Zrotation</c>: rotation about Z, in degrees.</summary>
    ZRotation,
}
