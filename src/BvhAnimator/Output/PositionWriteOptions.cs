using BvhAnimator.Internal;

namespace BvhAnimator.Output;

/// <summary>What <see cref="PositionExport"/>'s whole-take methods write: the format, the decimals and how translations combine.</summary>
/// <remarks>Every property is checked when it is set, so an options object is always valid.</remarks>
public sealed class PositionWriteOptions
{
    /// <summary>The largest number of decimals <see cref="Precision"/> accepts.</summary>
    public const int MaxPrecision = 15;

    private readonly PositionFormat _format = PositionFormat.Text;
    private readonly int _precision = 6;
    private readonly BvhTranslationMode _translationMode = BvhTranslationMode.Replace;

    /// <summary>The layout: <see cref="PositionFormat.Text"/> by default; <see cref="PositionFormat.Csv"/> (a row per node per frame), <see cref="PositionFormat.WideCsv"/> (a row per frame) or <see cref="PositionFormat.Json"/>.</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is not a defined format.</exception>
    public PositionFormat Format
    {
        get => _format;
        init => _format = Guard.Defined(value);
    }

    /// <summary>Decimals per coordinate (in the file's length unit), 0 to <see cref="MaxPrecision"/>; 6 by default. Times, in seconds, get at least 6.</summary>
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
