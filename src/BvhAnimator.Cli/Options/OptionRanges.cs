using System.Globalization;

namespace BvhAnimator.Cli;

/// <summary>
/// The range of every numeric option, in one place: parsed and checked before any work, so that no
/// combination of valid options gives NaN, an empty result or a wrapped count.
/// </summary>
internal static class OptionRanges
{
    /// <summary>Decimals per number: <c>-p</c>, <c>--precision</c>.</summary>
    public static readonly NumberRange Precision = new(0, 15);

    /// <summary>The <c>-j</c> values accepted; more than <see cref="MaxThreadsPerCore"/> per core acts as that many.</summary>
    public static readonly NumberRange Threads = new(0, 1024);

    /// <summary>Resampling rates, frames per second.</summary>
    public static readonly NumberRange Fps = new(0.001, 100_000);

    /// <summary>Playback speeds.</summary>
    public static readonly NumberRange Speed = new(1e-6, 1e6);

    /// <summary>Contact thresholds of features: <c>--contact-height</c> (file units) and <c>--contact-speed</c> (file units per second).</summary>
    public static readonly NumberRange Threshold = new(0, 1e12);

    /// <summary>The size of a <c>--scale</c> factor (either sign).</summary>
    public static readonly NumberRange ScaleSize = new(1e-6, 1e6);

    /// <summary>Threads per core beyond which <c>-j</c> gains nothing: the effective count is at most this times the cores.</summary>
    private const int MaxThreadsPerCore = 4;

    /// <summary>The number of threads <c>-j N</c> uses: 0 (automatic) stays 0; at most <see cref="MaxThreadsPerCore"/> per core.</summary>
    public static int EffectiveThreads(int requested) => Math.Min(requested, MaxThreadsPerCore * Environment.ProcessorCount);

    /// <summary>A finite number in <c>[min, max]</c>, else a usage error naming the option, the value and the range.</summary>
    public static double Number(string option, string text, NumberRange range)
    {
        if (!TryParse(text, out double value) || !range.Contains(value))
        {
            throw new UsageException(string.Create(CultureInfo.InvariantCulture, $"{option} takes a number from {range.Min:0.##########} to {range.Max:0.##########}, not {BvhText.Quote(text)}"));
        }

        return value;
    }

    /// <summary>Any finite number (a time in seconds).</summary>
    public static double Finite(string option, string text) =>
        TryParse(text, out double value) ? value : throw new UsageException($"{option} takes a finite number, not {BvhText.Quote(text)}");

    /// <summary>A scale factor: non-zero, its size in <see cref="ScaleSize"/>.</summary>
    public static double Scale(string option, string text)
    {
        if (!TryParse(text, out double value) || !ScaleSize.Contains(Math.Abs(value)))
        {
            throw new UsageException(string.Create(CultureInfo.InvariantCulture, $"{option} takes a factor from {ScaleSize.Min:0.##########} to {ScaleSize.Max:0.##########} (or -{ScaleSize.Max:0.##########} to -{ScaleSize.Min:0.##########}), not {BvhText.Quote(text)}"));
        }

        return value;
    }

    private static bool TryParse(string text, out double value) =>
        double.TryParse(text, NumberStyles.Float, CultureInfo.InvariantCulture, out value) && double.IsFinite(value);
}
