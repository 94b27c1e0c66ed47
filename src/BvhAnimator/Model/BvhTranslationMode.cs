namespace BvhAnimator;

/// <summary>How a joint's position channels combine with its <c>OFFSET</c>.</summary>
/// <remarks>
/// A joint without position channels is always translated by its OFFSET. The rule applies the same
/// to the root and to other joints.
/// </remarks>
public enum BvhTranslationMode
{
    /// <summary>
    /// Each position channel replaces that axis of the OFFSET; an axis without a channel keeps its
    /// OFFSET value. The default: files that carry position channels (LAFAN1, Bandai-Namco, Blender
    /// exports, Brekel) store absolute local positions in them.
    /// </summary>
    Replace,

    /// <summary>
    /// Each position channel is added to that axis of the OFFSET, the literal wording of the old
    /// Biovision text (three.js and fairmotion do this). On files that store absolute positions this
    /// doubles bone lengths.
    /// </summary>
    Add,
}
