namespace BvhAnimator.Rendering;

/// <summary>How <see cref="HtmlAnimationWriter"/> lays out its page.</summary>
/// <remarks>Sizes are in pixels. The initial camera is framed on the whole take, so it does not move while the take plays.</remarks>
public sealed class HtmlRenderOptions : SkeletonRenderOptions
{
    /// <summary>The page title; the file name of <see cref="BvhData.SourceName"/> when <see langword="null"/>.</summary>
    public string? Title { get; init; }
}
