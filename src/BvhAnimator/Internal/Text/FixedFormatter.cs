using System.Buffers.Binary;
using System.Globalization;
using System.Numerics;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;

namespace BvhAnimator.Internal;

/// <summary>
/// Formats doubles with a fixed number of decimals as UTF-8, giving exactly what
/// <c>double.TryFormat(..., "F" + decimals, CultureInfo.InvariantCulture)</c> gives, except that a
/// value that rounds to zero has no minus sign.
/// </summary>
/// <remarks>
/// <para>
/// The fast path scales by a power of ten (exact as a double up to 10^15) and rounds the product to
/// an integer. The product's one rounding cannot carry it across a rounding tie: rounding is
/// monotonic and, below 2^52, every tie k + 0.5 is a double, so an exact product below a tie rounds
/// to at most that tie, and one above it to at least it. The rounded integer is therefore the
/// correctly rounded one whenever the rounded product is not itself exactly on a tie (adding 2^52
/// then rounds it to the nearest integer, the tie rule never coming into play). When it is (an exact
/// binary tie such as 0.125 at 2 decimals, or a product that rounds onto one), and for large values,
/// NaN and infinities, the runtime's formatter decides, so its rule for ties is the one used.
/// </para>
/// <para>
/// The digits are made 8 at a time in a 64-bit register (SWAR: three multiply-and-shift steps split
/// the number into 4, 2 and 1-digit lanes) and written with one unaligned store each, the leading
/// zeros counted with one trailing-zero count: no division by a variable, no digit loop, no
/// per-digit bounds check. With 1 to 8 decimals the integer is one block of 8 digits (below 10^8) or
/// two, the point falling in the last one; with 0 or 9 to 15 it is first split into whole part and
/// decimals by a multiply with a precomputed reciprocal. The stores may write up to 8 bytes past
/// the returned length, never past 32 bytes from the start, which the fast path
/// checks the destination has.
/// </para>
/// </remarks>
internal static class FixedFormatter
{
    /// <summary>The largest number of bytes a formatted value can take (the runtime's F15 of 1e308 is 325).</summary>
    public const int MaxLength = 350;

    /// <summary>The room the fast path needs: at most 18 bytes of text, and the 8-byte stores' overrun.</summary>
    private const int FastRoom = 32;

    /// <summary>Scaled values below this round to integers below 2^52 (the reciprocals' range), and their ties are doubles.</summary>
    private const double FastLimit = 4e15;

    /// <summary>Adding 2^52 to a double below 2^52 rounds it to an integer, found in the low 52 bits of the sum.</summary>
    private const double TwoTo52 = 4503599627370496.0;

    private const ulong LowBits52 = (1UL << 52) - 1;

    private const ulong AsciiZeros = 0x3030_3030_3030_3030;

    private const uint TenTo8 = 100_000_000;

    private static readonly string[] s_formats = [.. Enumerable.Range(0, 16).Select(d => "F" + d.ToString(CultureInfo.InvariantCulture))];

    /// <summary>10^d as doubles (all exact).</summary>
    private static ReadOnlySpan<double> Scales => [1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15];

    /// <summary>10^d.</summary>
    private static ReadOnlySpan<ulong> Powers =>
    [
        1, 10, 100, 1000, 10_000, 100_000, 1_000_000, 10_000_000, 100_000_000, 1_000_000_000, 10_000_000_000,
        100_000_000_000, 1_000_000_000_000, 10_000_000_000_000, 100_000_000_000_000, 1_000_000_000_000_000,
    ];

    /// <summary>
    /// M = ceil(2^(64 + s) / 10^d) with s = <see cref="ReciprocalShifts"/>[d] = max(0, ceil(log2 10^d) - 12),
    /// so that floor(n / 10^d) = (n * M) &gt;&gt; (64 + s) for every n &lt; 2^52 (Granlund and Montgomery:
    /// n * (M * 10^d - 2^(64 + s)) &lt; 2^52 * 10^d &lt;= 2^(64 + s)). Unused for d = 0.
    /// </summary>
    private static ReadOnlySpan<ulong> Reciprocals =>
    [
        0, 0x199999999999999a, 0x28f5c28f5c28f5d, 0x4189374bc6a7f0, 0x1a36e2eb1c432d, 0x14f8b588e368f1, 0x10c6f7a0b5ed8e, 0x1ad7f29abcaf49,
        0x15798ee2308c3a, 0x112e0be826d695, 0x1b7cdfd9d7bdbb, 0x15fd7fe1796496, 0x119799812dea12, 0x1c25c268497682, 0x16849b86a12b9c, 0x1203af9ee75616,
    ];

    private static ReadOnlySpan<byte> ReciprocalShifts => [0, 0, 0, 0, 2, 5, 8, 12, 15, 18, 22, 25, 28, 32, 35, 38];

    /// <summary>Formats <paramref name="value"/> with <paramref name="decimals"/> (0 to 15) decimals.</summary>
    /// <returns>The number of bytes written to <paramref name="destination"/> (at least <see cref="MaxLength"/> long).</returns>
    /// <remarks>Bytes after the returned length may be overwritten.</remarks>
    [MethodImpl(MethodImplOptions.AggressiveOptimization)]
    public static int Format(double value, int decimals, Span<byte> destination)
    {
        if ((uint)decimals > 15)
        {
            ThrowDecimals(decimals);
        }

        double scaled = Math.Abs(value) * Unsafe.Add(ref MemoryMarshal.GetReference(Scales), decimals);
        double shifted = scaled + TwoTo52;
        double distance = scaled - (shifted - TwoTo52);
        if (scaled < FastLimit
            && Math.Abs(distance) != 0.5
            && destination.Length >= FastRoom
            && BitConverter.IsLittleEndian)
        {
            ulong n = BitConverter.DoubleToUInt64Bits(shifted) & LowBits52;
            ref byte start = ref MemoryMarshal.GetReference(destination);

            // A minus sign unless the rounded magnitude is 0: n | -n has its top bit set exactly when n != 0.
            start = (byte)'-';
            int position = (int)((BitConverter.DoubleToUInt64Bits(value) & (n | (0 - n))) >> 63);
            if ((uint)(decimals - 1) < 8)
            {
                return n < TenTo8 && decimals < 8
                    ? WriteOneBlock((uint)n, decimals, ref start, position)
                    : WriteTwoBlocks(n, decimals, ref start, position);
            }

            return WriteScaled(n, decimals, ref start, position);
        }

        return Slow(value, decimals, destination);
    }

    /// <summary>
    /// <see cref="Format"/>, with its commonest case inlined where this is called: 1 to 7 decimals and a magnitude that rounds
    /// below 10^8 at them (every rotation component, most coordinates). Anything else is <see cref="Format"/> itself.
    /// </summary>
    /// <remarks>
    /// For loops that write many numbers (a CSV row's): the call, the check of <paramref name="decimals"/> and the argument
    /// passing go from the common case. The test and the digits are <see cref="Format"/>'s, so are the bytes.
    /// </remarks>
    /// <returns>The number of bytes written to <paramref name="destination"/> (at least <see cref="MaxLength"/> long).</returns>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static int FormatInlined(double value, int decimals, Span<byte> destination)
    {
        if ((uint)(decimals - 1) < 7 && destination.Length >= FastRoom && BitConverter.IsLittleEndian)
        {
            double scaled = Math.Abs(value) * Unsafe.Add(ref MemoryMarshal.GetReference(Scales), decimals);
            double shifted = scaled + TwoTo52;
            ulong n = BitConverter.DoubleToUInt64Bits(shifted) & LowBits52;
            if (scaled < FastLimit && n < TenTo8 && Math.Abs(scaled - (shifted - TwoTo52)) != 0.5)
            {
                ref byte start = ref MemoryMarshal.GetReference(destination);
                start = (byte)'-';
                int position = (int)((BitConverter.DoubleToUInt64Bits(value) & (n | (0 - n))) >> 63);
                return WriteOneBlock((uint)n, decimals, ref start, position);
            }
        }

        return Format(value, decimals, destination);
    }

    /// <summary>Writes <paramref name="n"/> (below 10^8) / 10^<paramref name="decimals"/> (1 to 7) at <paramref name="position"/>.</summary>
    /// <returns>The position after the last digit.</returns>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static int WriteOneBlock(uint n, int decimals, ref byte destination, int position)
    {
        // The block's first 8 - decimals digits are the whole part's: its leading zeros are skipped, its last digit kept.
        ulong digits = Digits8(n);
        int skip = BitOperations.TrailingZeroCount(digits | (1UL << (56 - (8 * decimals)))) & ~7;
        return WriteBlockWithPoint(digits | AsciiZeros, skip, decimals, ref destination, position);
    }

    /// <summary>
    /// Writes a block of 8 ASCII digits (the first in the lowest byte) whose last <paramref name="decimals"/> are the decimals:
    /// its whole digits but the <paramref name="skip"/> bits of leading zeros, the point, then the decimals.
    /// </summary>
    /// <returns>The position after the last digit.</returns>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static int WriteBlockWithPoint(ulong ascii, int skip, int decimals, ref byte destination, int position)
    {
        Store(ref destination, position, ascii >> skip);
        position += 8 - decimals - (skip >> 3);
        Unsafe.Add(ref destination, position) = (byte)'.';
        Store(ref destination, position + 1, ascii >> (64 - (8 * decimals)));
        return position + 1 + decimals;
    }

    /// <summary>Writes <paramref name="n"/> (below 10^16) / 10^<paramref name="decimals"/> (1 to 8) at <paramref name="position"/>.</summary>
    /// <returns>The position after the last digit.</returns>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static int WriteTwoBlocks(ulong n, int decimals, ref byte destination, int position)
    {
        // The 16 digits are a high block and a low one; the decimals are the low block's last ones.
        ulong highBlock = n / TenTo8;
        ulong high = Digits8((uint)highBlock);
        ulong low = Digits8((uint)(n - (highBlock * TenTo8)));

        // Leading zeros: all of a zero high block, then those of the low block's whole digits but the last.
        // A high block of zeros is still stored (a shift by 64 is one by 0) but not counted.
        int highSkip = BitOperations.TrailingZeroCount(high) >> 3;
        ulong lowGuard = (1UL << (56 - (8 * decimals))) | ((high | (0 - high)) >> 63);
        int lowSkip = BitOperations.TrailingZeroCount(low | lowGuard) & ~7;
        if (decimals == 8)
        {
            // No whole digits in the low block: the high block's last digit is the whole part's last one.
            highSkip = Math.Min(highSkip, 7);
            lowSkip = 0;
        }

        Store(ref destination, position, (high | AsciiZeros) >> (8 * highSkip));
        return WriteBlockWithPoint(low | AsciiZeros, lowSkip, decimals, ref destination, position + 8 - highSkip);
    }

    /// <summary>Writes <paramref name="n"/> / 10^<paramref name="decimals"/> at <paramref name="position"/> (any decimals; <see cref="Format"/> leaves it 0 and 9 to 15).</summary>
    /// <param name="n">The correctly rounded scaled magnitude, below 2^52.</param>
    /// <param name="decimals">0 to 15.</param>
    /// <param name="destination">At least <see cref="FastRoom"/> bytes.</param>
    /// <param name="position">Where the digits start.</param>
    /// <returns>The position after the last digit.</returns>
    [MethodImpl(MethodImplOptions.AggressiveOptimization)]
    private static int WriteScaled(ulong n, int decimals, ref byte destination, int position)
    {
        if (decimals == 0)
        {
            return WriteWhole(ref destination, position, n);
        }

        ulong whole = Math.BigMul(n, Unsafe.Add(ref MemoryMarshal.GetReference(Reciprocals), decimals), out _)
            >> Unsafe.Add(ref MemoryMarshal.GetReference(ReciprocalShifts), decimals);
        ulong fraction = n - (whole * Unsafe.Add(ref MemoryMarshal.GetReference(Powers), decimals));
        position = WriteWhole(ref destination, position, whole);
        Unsafe.Add(ref destination, position) = (byte)'.';
        position++;
        if (decimals <= 8)
        {
            Store(ref destination, position, (Digits8((uint)fraction) | AsciiZeros) >> (64 - (8 * decimals)));
            return position + decimals;
        }

        ulong high = fraction / TenTo8;
        Store(ref destination, position, (Digits8((uint)high) | AsciiZeros) >> (128 - (8 * decimals)));
        position += decimals - 8;
        Store(ref destination, position, Digits8((uint)(fraction - (high * TenTo8))) | AsciiZeros);
        return position + 8;
    }

    /// <summary>Writes <paramref name="whole"/> (below 2^52) at <paramref name="position"/>; returns the position after it.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static int WriteWhole(ref byte destination, int position, ulong whole)
    {
        if (whole < TenTo8)
        {
            return WriteUpTo8(ref destination, position, (uint)whole);
        }

        ulong high = whole / TenTo8;
        position = WriteUpTo8(ref destination, position, (uint)high);
        Store(ref destination, position, Digits8((uint)(whole - (high * TenTo8))) | AsciiZeros);
        return position + 8;
    }

    /// <summary>Writes <paramref name="value"/> (below 10^8) without leading zeros; returns the position after it.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static int WriteUpTo8(ref byte destination, int position, uint value)
    {
        ulong digits = Digits8(value);

        // The leading zero digits are the low zero bytes; the last digit is always written.
        int skip = BitOperations.TrailingZeroCount(digits | (1UL << 56)) & ~7;
        Store(ref destination, position, (digits | AsciiZeros) >> skip);
        return position + 8 - (skip >> 3);
    }

    /// <summary>The 8 decimal digits of <paramref name="value"/> (below 10^8), one a byte, the first in the lowest byte.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static ulong Digits8(uint value)
    {
        // Each step splits every lane of the register in two, the high half of the digits in the high half
        // of the lane: x + q * (2^k - 10^j) = (x - q * 10^j) + (q << k).
        // value / 10^4 = (value * 109951163) >> 40 for every value below 4.9e8.
        ulong x = value;
        ulong q = (x * 109_951_163) >> 40;
        x += q * ((1UL << 32) - 10_000);

        // In each 32-bit lane (below 10^4), lane / 100 = (lane * 5243) >> 19; the lanes' products stay apart.
        q = ((x * 5243) >> 19) & 0x0000_007F_0000_007F;
        x += q * ((1UL << 16) - 100);

        // In each 16-bit lane (below 100), lane / 10 = (lane * 103) >> 10.
        q = ((x * 103) >> 10) & 0x000F_000F_000F_000F;
        x += q * ((1UL << 8) - 10);

        // The first digit is now the highest byte; little-endian memory wants it lowest.
        return BinaryPrimitives.ReverseEndianness(x);
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static void Store(ref byte destination, int position, ulong bytes) =>
        Unsafe.WriteUnaligned(ref Unsafe.Add(ref destination, position), bytes);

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

    private static void ThrowDecimals(int decimals) =>
        throw new ArgumentOutOfRangeException(nameof(decimals), decimals, "Decimals must be 0 to 15.");
}
