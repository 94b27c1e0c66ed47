using System.Globalization;
using System.Runtime.CompilerServices;

namespace BvhAnimator.Internal;

/// <summary>Parses BVH numbers from UTF-8: invariant culture, '.' as the decimal point, no thousands separators.</summary>
/// <remarks>
/// Plain decimals with at most 15 significant digits and a small exponent take an exact fast path
/// (one correctly rounded multiplication or division by a power of ten, Clinger's method); anything
/// else goes to <see cref="double.TryParse(ReadOnlySpan{byte}, NumberStyles, IFormatProvider?, out double)"/>.
/// Both give the correctly rounded double, so results do not depend on the path.
/// </remarks>
internal static class BvhNumber
{
    private const NumberStyles Style = NumberStyles.AllowLeadingSign | NumberStyles.AllowDecimalPoint | NumberStyles.AllowExponent;

    private static readonly double[] s_powersOfTen =
    [
        1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
        1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
    ];

    /// <summary>Parses a whole token as a finite or non-finite double.</summary>
    /// <returns><see langword="false"/> when the token is not a number.</returns>
    [MethodImpl(MethodImplOptions.AggressiveOptimization)]
    public static bool TryParse(ReadOnlySpan<byte> s, out double value)
    {
        int i = 0;
        bool negative = false;
        if (i < s.Length && (s[i] == '-' || s[i] == '+'))
        {
            negative = s[i] == '-';
            i++;
        }

        ulong mantissa = 0;
        int digits = 0;
        int significant = 0;
        int exponent = 0;
        while (i < s.Length && (uint)(s[i] - '0') <= 9)
        {
            mantissa = (mantissa * 10) + (uint)(s[i] - '0');
            significant += mantissa != 0 ? 1 : 0;
            digits++;
            i++;
        }

        if (i < s.Length && s[i] == '.')
        {
            i++;
            while (i < s.Length && (uint)(s[i] - '0') <= 9)
            {
                mantissa = (mantissa * 10) + (uint)(s[i] - '0');
                significant += mantissa != 0 ? 1 : 0;
                digits++;
                exponent--;
                i++;
            }
        }

        if (digits == 0 || significant > 15)
        {
            return Fallback(s, out value);
        }

        if (i < s.Length && (s[i] == 'e' || s[i] == 'E') && !TryReadExponent(s, ref i, ref exponent))
        {
            value = 0.0;
            return false;
        }

        if (i != s.Length || exponent < -22 || exponent > 22)
        {
            return Fallback(s, out value);
        }

        double result = mantissa;
        result = exponent < 0 ? result / s_powersOfTen[-exponent] : result * s_powersOfTen[exponent];
        value = negative ? -result : result;
        return true;
    }

    /// <summary>
    /// Parses the whitespace-separated numbers of one line (spaces and tabs between them) into
    /// <paramref name="values"/>; the fast path of frame reading.
    /// </summary>
    /// <returns>The number of values stored, or -1 when the line is not exactly that many finite numbers.</returns>
    [MethodImpl(MethodImplOptions.AggressiveOptimization)]
    public static int ParseLine(ReadOnlySpan<byte> line, Span<double> values)
    {
        int count = 0;
        int i = 0;
        while (true)
        {
            while (i < line.Length && (line[i] == ' ' || line[i] == '\t'))
            {
                i++;
            }

            if (i == line.Length)
            {
                return count;
            }

            if (count == values.Length)
            {
                return -1;
            }

            int end = i;
            while (end < line.Length && line[end] != ' ' && line[end] != '\t')
            {
                end++;
            }

            if (!TryParse(line[i..end], out double value) || !double.IsFinite(value))
            {
                return -1;
            }

            values[count++] = value;
            i = end;
        }
    }

    /// <summary>Reads the exponent after the <c>e</c> at <paramref name="i"/> and adds it to <paramref name="exponent"/>.</summary>
    /// <returns><see langword="false"/> when no digit follows the <c>e</c> and its sign.</returns>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static bool TryReadExponent(ReadOnlySpan<byte> s, ref int i, ref int exponent)
    {
        i++;
        bool negativeExponent = false;
        if (i < s.Length && (s[i] == '-' || s[i] == '+'))
        {
            negativeExponent = s[i] == '-';
            i++;
        }

        int e = 0;
        int exponentDigits = 0;
        while (i < s.Length && (uint)(s[i] - '0') <= 9 && e < 10000)
        {
            e = (e * 10) + (s[i] - '0');
            exponentDigits++;
            i++;
        }

        exponent += negativeExponent ? -e : e;
        return exponentDigits > 0;
    }

    private static bool Fallback(ReadOnlySpan<byte> s, out double value)
    {
        // double.TryParse ignores trailing NUL characters; in a BVH file they are garbage.
        if (s.Contains((byte)0))
        {
            value = 0.0;
            return false;
        }

        return double.TryParse(s, Style, CultureInfo.InvariantCulture, out value);
    }
}
