using System.Globalization;

namespace BvhAnimator.Cli;

/// <summary>
/// The range of every numeric option, in one place: parsed and checked before any work, so that no
/// combination of valid options gives NaN, an empty result or a wrapped count.
/// </summary>
internal static class OptionRanges
{
    /// <summary>Decimals per number: <c>-p</c>, <c>--precision</c> and <c>--decimals</c>.</summary>
    public const int MaxPrecision = 15;

    /// <summary>The largest <c>-j</c> accepted; more than <see cref="MaxThreadsPerCore"/> per core acts as that many.</summary>
    public const int MaxThreadsOption = 1024;

    /// <summary>Threads per core beyond which <c>-j</c> gains nothing: the effective count is at most this times the cores.</summary>
    public const int MaxThreadsPerCore = 4;

    /// <summary>Resampling rates, frames per second.</summary>
    public const double MinFps = 0.001;

    /// <inheritdoc cref="MinFps"/>
    public const double MaxFps = 100_000;

    /// <summary>Playback speeds.</summary>
    public const double MinSpeed = 1e-6;

    /// <inheritdoc cref="MinSpeed"/>
    public const double MaxSpeed = 1e6;

    /// <summary>The size of a <c>--scale</c> factor (either sign).</summary>
    public const double MinScale = 1e-6;

    /// <inheritdoc cref="MinScale"/>
    public const double MaxScale = 1e6;

    /// <summary>The number of threads <c>-j N</c> uses: 0 (automatic) stays 0; at most <see cref="MaxThreadsPerCore"/> per core.</summary>
    public static int EffectiveThreads(int requested) => Math.Min(requested, MaxThreadsPerCore * Environment.ProcessorCount);

    /// <summary>A finite number in <c>[min, max]</c>, else a usage error naming the option, the value and the range.</summary>
    public static double Number(string option, string text, double min, double max)
    {
        if (!TryParse(text, out double value) || value < min || value > max)
        {
            throw new UsageException(string.Create(CultureInfo.InvariantCulture, $"{option} takes a number from {min:0.##########} to {max:0.##########}, not {BvhText.Quote(text)}"));
        }

        return value;
    }

    /// <summary>Any finite number (a time in seconds).</summary>
    public static double Finite(string option, string text) =>
        TryParse(text, out double value) ? value : throw new UsageException($"{option} takes a finite number, not {BvhText.Quote(text)}");

    /// <summary>A scale factor: non-zero, its size in <c>[MinScale, MaxScale]</c>.</summary>
    public static double Scale(string option, string text)
    {
        if (!TryParse(text, out double value) || !(Math.Abs(value) >= MinScale && Math.Abs(value) <= MaxScale))
        {
            throw new UsageException(string.Create(CultureInfo.InvariantCulture, $"{option} takes a factor from {MinScale:0.##########} to {MaxScale:0.##########} (or -{MaxScale:0.##########} to -{MinScale:0.##########}), not {BvhText.Quote(text)}"));
        }

        return value;
    }

    private static bool TryParse(string text, out double value) =>
        double.TryParse(text, NumberStyles.Float, CultureInfo.InvariantCulture, out value) && double.IsFinite(value);
}
