using System.Globalization;
using System.Runtime.CompilerServices;

namespace BvhAnimator.Internal;

/// <summary>
/// Formats doubles with a fixed number of decimals as UTF-8, giving exactly what
/// <c>double.TryFormat(..., "F" + decimals, CultureInfo.InvariantCulture)</c> gives, except that a
/// value that rounds to zero has no minus sign.
/// </summary>
/// <remarks>
/// The fast path scales by a power of ten and rounds to an integer; it is taken only when that
/// integer is certainly the correctly rounded one (the scaled value is far enough from a rounding
/// tie for the one rounding error of the multiplication not to matter, and small enough to be an
/// exact integer). Everything else goes to the runtime's formatter.
/// </remarks>
internal static class FixedFormatter
{
    /// <summary>The largest number of bytes a formatted value can take (the runtime's F15 of 1e308 is 325).</summary>
    public const int MaxLength = 350;

    private static readonly double[] s_scales = [1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15];
    private static readonly long[] s_powers = [1, 10, 100, 1000, 10_000, 100_000, 1_000_000, 10_000_000, 100_000_000, 1_000_000_000, 10_000_000_000, 100_000_000_000, 1_000_000_000_000, 10_000_000_000_000, 100_000_000_000_000, 1_000_000_000_000_000];
    private static readonly string[] s_formats = [.. Enumerable.Range(0, 16).Select(d => "F" + d.ToString(CultureInfo.InvariantCulture))];

    /// <summary>Formats <paramref name="value"/> with <paramref name="decimals"/> (0 to 15) decimals.</summary>
    /// <returns>The number of bytes written to <paramref name="destination"/> (at least <see cref="MaxLength"/> long).</returns>
    [MethodImpl(MethodImplOptions.AggressiveOptimization)]
    public static int Format(double value, int decimals, Span<byte> destination)
    {
        double scaled = Math.Abs(value) * s_scales[decimals];
        if (scaled < 4e15)
        {
            double floor = Math.Floor(scaled);
            double fraction = scaled - floor;
            double margin = (scaled * 4.5e-16) + 1e-300;
            if (Math.Abs(fraction - 0.5) > margin)
            {
                long n = (long)floor + (fraction > 0.5 ? 1 : 0);
                return WriteScaled(n, value < 0.0 && n != 0, decimals, destination);
            }
        }

        return Slow(value, decimals, destination);
    }

    [MethodImpl(MethodImplOptions.AggressiveOptimization)]
    private static int WriteScaled(long n, bool negative, int decimals, Span<byte> destination)
    {
        long power = s_powers[decimals];
        long whole = n / power;
        long fraction = n - (whole * power);
        int i = 0;
        if (negative)
        {
            destination[i++] = (byte)'-';
        }

        whole.TryFormat(destination[i..], out int written, default, CultureInfo.InvariantCulture);
        i += written;
        if (decimals > 0)
        {
            destination[i++] = (byte)'.';
            for (int d = i + decimals - 1; d >= i; d--)
            {
                destination[d] = (byte)('0' + (fraction % 10));
                fraction /= 10;
            }

            i += decimals;
        }

        return i;
    }

    private static int Slow(double value, int decimals, Span<byte> destination)
    {
        if (!value.TryFormat(destination, out int written, s_formats[decimals], CultureInfo.InvariantCulture))
        {
            throw new ArgumentException("The destination is too small.", nameof(destination));
        }

        if (destination[0] == '-' && destination[1..written].IndexOfAnyExcept("0."u8) < 0)
        {
            destination[1..written].CopyTo(destination);
            written--;
        }

        return written;
    }
}
