namespace BvhAnimator;

/// <summary>What <see cref="PoseSampler"/> does with a time outside the take.</summary>
public enum PlaybackEnd
{
    /// <summary>Before the first frame, the first frame; after the last, the last.</summary>
    Clamp,

    /// <summary>The take repeats with period <see cref="BvhData.Duration"/>, the last frame blending into the first.</summary>
    Loop,

    /// <summary>An <see cref="ArgumentOutOfRangeException"/>.</summary>
    Error,
}
