namespace BvhAnimator.Rendering;

/// <summary>What <see cref="SvgRenderer"/> draws, and how large.</summary>
/// <remarks>Sizes are in pixels. The image is framed on the whole take, so every frame of a take uses the same camera.</remarks>
public sealed class SvgRenderOptions : SkeletonRenderOptions
{
    /// <summary>Whether to draw a ground grid on the floor (the lowest height over the take); on by default.</summary>
    public bool Grid { get; init; } = true;

    /// <summary>Whether to write each joint's name as small text beside it; off by default.</summary>
    public bool Labels { get; init; }
}
