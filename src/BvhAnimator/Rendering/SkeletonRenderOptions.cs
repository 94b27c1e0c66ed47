namespace BvhAnimator.Rendering;

/// <summary>What every skeleton picture shares: its size, margin, camera direction and translation convention.</summary>
/// <remarks>
/// Sizes are in pixels. The picture is framed on the whole take with
/// <see cref="SkeletonView.FitTake(BvhData, SkeletonView, double, double, double, BvhTranslationMode)"/>,
/// so only <see cref="View"/>'s direction (yaw and pitch, degrees) is used.
/// </remarks>
public abstract class SkeletonRenderOptions
{
    private readonly double? _margin;

    private protected SkeletonRenderOptions()
    {
    }

    /// <summary>The picture width in pixels; 800 by default.</summary>
    public double Width { get; init; } = 800;

    /// <summary>The picture height in pixels; 800 by default.</summary>
    public double Height { get; init; } = 800;

    /// <summary>
    /// Pixels left free on every side of the take's bounding box. By default 40, narrowed to an eighth of
    /// the smaller side on pictures under 320 pixels, so that any size has room for the take.
    /// </summary>
    public double Margin
    {
        get => _margin ?? Math.Min(40.0, Math.Min(Width, Height) / 8.0);
        init => _margin = value;
    }

    /// <summary>The camera direction (see <see cref="SkeletonView"/>); the front view by default.</summary>
    public SkeletonView View { get; init; } = SkeletonView.FromPreset(SkeletonViewPreset.Front);

    /// <summary>How position channels combine with OFFSETs; <see cref="BvhTranslationMode.Replace"/> by default.</summary>
    public BvhTranslationMode TranslationMode { get; init; } = BvhTranslationMode.Replace;

    /// <summary>Checks the size and margin: finite, at least 1 pixel, and margins that leave room.</summary>
    /// <exception cref="ArgumentOutOfRangeException">They are not.</exception>
    internal void Validate()
    {
        if (!double.IsFinite(Width) || Width < 1.0 || !double.IsFinite(Height) || Height < 1.0)
        {
            throw new ArgumentOutOfRangeException("options", $"The size must be finite and at least 1 pixel, not {Width} x {Height}.");
        }

        if (!double.IsFinite(Margin) || Margin < 0.0 || 2.0 * Margin >= Math.Min(Width, Height))
        {
            throw new ArgumentOutOfRangeException("options", Margin, "The margin must be finite, non-negative and less than half the size.");
        }
    }
}
