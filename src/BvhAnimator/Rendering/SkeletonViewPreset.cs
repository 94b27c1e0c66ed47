namespace BvhAnimator.Rendering;

/// <summary>The named camera directions of <see cref="SkeletonView.FromPreset(SkeletonViewPreset)"/>.</summary>
/// <remarks>
/// Angles are in degrees (see <see cref="SkeletonView"/>). The command line's <c>--view</c> names them
/// <c>front</c>, <c>side</c>, <c>top</c> and <c>three-quarter</c>
/// (<see cref="SkeletonView.TryParse(string, out SkeletonView)"/>).
/// </remarks>
public enum SkeletonViewPreset
{
    /// <summary>Yaw 0, pitch 0: looking along -Z, +X to the right and +Y up.</summary>
    Front,

    /// <summary>Yaw 90, pitch 0: looking from +X.</summary>
    Side,

    /// <summary>Yaw 0, pitch 90: looking straight down, -Z up in the image.</summary>
    Top,

    /// <summary>Yaw 35, pitch 20: from the front, turned and raised a little.</summary>
    ThreeQuarter,
}
