namespace BvhAnimator.Cli;

/// <summary>The kind of value an option takes, which decides how it is parsed and checked.</summary>
internal enum OptionKind
{
    /// <summary>A switch: no value.</summary>
    Flag,

    /// <summary>A path or other free text.</summary>
    Text,

    /// <summary>One word of a fixed list, any case.</summary>
    Choice,

    /// <summary>A whole number in <c>[Min, Max]</c>.</summary>
    Int,

    /// <summary>A finite number in <c>[Min, Max]</c>.</summary>
    Number,

    /// <summary>A non-zero factor whose size is in the scale range (<see cref="OptionRanges.ScaleSize"/>).</summary>
    Scale,

    /// <summary>Finite numbers, comma-separated, the option repeatable.</summary>
    Times,

    /// <summary>A <see cref="FrameRange"/>.</summary>
    Frames,

    /// <summary>A <see cref="Shard"/>: <c>K/N</c>.</summary>
    Shard,
}
