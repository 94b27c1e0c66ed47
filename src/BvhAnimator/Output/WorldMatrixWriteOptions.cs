using BvhAnimator.Internal;

namespace BvhAnimator.Output;

/// <summary>What <see cref="WorldMatrixWriter"/>'s whole-take methods write: the format, the decimals and how translations combine.</summary>
/// <remarks>Every property is checked when it is set, so an options object is always valid.</remarks>
public sealed class WorldMatrixWriteOptions
{
    /// <summary>The largest number of decimals <see cref="Precision"/> accepts.</summary>
    public const int MaxPrecision = 15;

    private readonly MatrixFormat _format = MatrixFormat.Csv;
    private readonly int _precision = 6;
    private readonly BvhTranslationMode _translationMode = BvhTranslationMode.Replace;

    /// <summary>The layout: <see cref="MatrixFormat.Csv"/> (a row per node per frame, the default) or <see cref="MatrixFormat.Json"/>.</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is not a defined format.</exception>
    public MatrixFormat Format
    {
        get => _format;
        init => _format = Guard.Defined(value);
    }

    /// <summary>Decimals per matrix element, 0 to <see cref="MaxPrecision"/>; 6 by default. Times, in seconds, get at least 6.</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is negative or above <see cref="MaxPrecision"/>.</exception>
    public int Precision
    {
        get => _precision;
        init
        {
            ArgumentOutOfRangeException.ThrowIfNegative(value);
            ArgumentOutOfRangeException.ThrowIfGreaterThan(value, MaxPrecision);
            _precision = value;
        }
    }

    /// <summary>How position channels combine with OFFSETs; <see cref="BvhTranslationMode.Replace"/> by default.</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is not a defined mode.</exception>
    public BvhTranslationMode TranslationMode
    {
        get => _translationMode;
        init => _translationMode = Guard.Defined(value);
    }
}
