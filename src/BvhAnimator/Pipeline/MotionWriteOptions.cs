using BvhAnimator.Internal;
using BvhAnimator.Positions;
using BvhAnimator.Rotations;

namespace BvhAnimator;

/// <summary>What the whole-take writers of evaluated motion (<see cref="PositionWriteOptions"/>, <see cref="WorldMatrixWriteOptions"/>) share: the digits, the nodes written and how translations combine.</summary>
/// <remarks>Every property is checked when it is set, so an options object is always valid.</remarks>
public abstract class MotionWriteOptions
{
    /// <summary>The largest number of decimals <see cref="Precision"/> accepts.</summary>
    public static int MaxPrecision => Guard.MaxPrecision;

    private protected MotionWriteOptions()
    {
    }

    /// <summary>Decimals per number written (coordinates and matrix elements, in the file's length unit), 0 to <see cref="MaxPrecision"/>; 6 by default. Times, in seconds, get at least 6.</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is negative or above <see cref="MaxPrecision"/>.</exception>
    public int Precision { get; init => field = Guard.Precision(value); } = 6;

    /// <summary>The nodes written, of the skeleton the sink begins with, in HIERARCHY order; every joint and End Site when null (the default).</summary>
    /// <remarks>Checked when the sink begins: a selection made for another skeleton is an <see cref="ArgumentException"/> there.</remarks>
    public NodeSelection? Nodes { get; init; }

    /// <summary>How position channels combine with OFFSETs; <see cref="BvhTranslationMode.Replace"/> by default.</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is not a defined mode.</exception>
    public BvhTranslationMode TranslationMode { get; init => field = Guard.Defined(value); } = BvhTranslationMode.Replace;
}
