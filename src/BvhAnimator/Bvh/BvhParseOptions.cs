namespace BvhAnimator;

/// <summary>Options for <see cref="BvhParser"/>.</summary>
public sealed class BvhParseOptions
{
    /// <summary>The options used when none are given: strict, at most 100 warnings kept.</summary>
    public static BvhParseOptions Default { get; } = new();

    /// <summary>
    /// Salvage damaged motion data instead of failing: each problem becomes a warning with its
    /// position. Off by default.
    /// </summary>
    /// <remarks>
    /// When on: a value that is not a finite number, and values missing from a short frame line,
    /// take the previous frame's value for that channel (0 in the first frame); values beyond the
    /// channel count are ignored; a file with fewer frames than <c>Frames:</c> declares keeps the
    /// frames it has. The HIERARCHY must still be valid: without it there is nothing to salvage.
    /// </remarks>
    public bool Lenient { get; init; }

    /// <summary>How many warnings to keep; later ones are counted in one last warning. 100 by default.</summary>
    public int MaxWarnings { get; init; } = 100;
}
