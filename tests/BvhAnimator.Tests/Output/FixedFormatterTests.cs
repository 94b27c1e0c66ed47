using System.Collections.Concurrent;
using System.Globalization;
using System.Text;
using BvhAnimator.Internal;
using Xunit.Abstractions;

namespace BvhAnimator.Tests;

/// <summary>
/// <see cref="FixedFormatter"/> gives the bytes of the runtime's <c>"F" + decimals</c> (invariant culture),
/// except that a value that rounds to zero has no minus sign, on millions of values: random ones of
/// every magnitude, mocap-like ones, every kind of rounding tie and their neighbours, and the boundaries of
/// its fast path. <see cref="FixedFormatter.FormatInlined"/> is checked on every one of them too.
/// </summary>
/// <remarks>
/// The random tests (every magnitude, mocap-like, binary and decimal ties) and the small ties check
/// <c>BVHANIMATOR_FORMATTER_SCALE</c> times their default count (default 1); <c>.ci/run</c> sets 10, tens of millions
/// of values. Each value depends on its index alone (fixed seeds per chunk), so a default run checks the first values
/// of a CI run.
/// </remarks>
public sealed class FixedFormatterTests(ITestOutputHelper output)
{
    private const int ChunkSize = 1 << 16;
    private const int MaxReported = 20;

    private static readonly int s_scale =
        int.TryParse(Environment.GetEnvironmentVariable("BVHANIMATOR_FORMATTER_SCALE"), NumberStyles.None, CultureInfo.InvariantCulture, out int scale) && scale > 0 ? scale : 1;

    private static readonly string[] s_formats = [.. Enumerable.Range(0, 16).Select(d => "F" + d.ToString(CultureInfo.InvariantCulture))];

    /// <summary>Produces the <paramref name="index"/>th value of a test and its decimals.</summary>
    private delegate (double Value, int Decimals) Generator(Random random, long index);

    [Theory]
    [InlineData(0.0, 5, "0.00000")]
    [InlineData(-0.0, 2, "0.00")]
    [InlineData(-0.000001, 5, "0.00000")]
    [InlineData(-0.000004999, 5, "0.00000")]
    [InlineData(-0.000006, 5, "-0.00001")]
    [InlineData(-0.4, 0, "0")]
    [InlineData(9.999995, 5, "10.00000")]
    [InlineData(-99.9999996, 6, "-100.000000")]
    [InlineData(1234.5, 0, "1234")]
    [InlineData(1235.5, 0, "1236")]
    [InlineData(0.125, 2, "0.12")]
    [InlineData(0.375, 2, "0.38")]
    [InlineData(123.456789, 3, "123.457")]
    [InlineData(-5000.0, 9, "-5000.000000000")]
    [InlineData(12345678.9, 1, "12345678.9")]
    [InlineData(123456789.125, 7, "123456789.1250000")]
    [InlineData(3.0e-7, 15, "0.000000300000000")]
    public void Format_KnownValue_GivesRuntimeText(double value, int decimals, string text)
    {
        Assert.Equal(text, Formatted(value, decimals));
        Assert.Equal(Expected(value, decimals), text);
    }

    [Fact]
    public void Format_RandomDoublesOfEveryMagnitude_MatchRuntime()
    {
        // 10^-20 to 10^20, every decimals 0 to 15 equally often, both signs.
        Check(s_scale * 16 * 40_000L, static (random, index) =>
        {
            double magnitude = Math.Pow(10.0, (random.NextDouble() * 40.0) - 20.0);
            return (RandomSign(random, magnitude), (int)(index % 16));
        });
    }

    [Fact]
    public void Format_RandomBitPatterns_MatchRuntime()
    {
        // Any finite double at all, NaN and infinities included: nearly all take the runtime's path.
        Check(16 * 6_250, static (random, index) =>
        {
            double value = BitConverter.Int64BitsToDouble(random.NextInt64() ^ ((long)random.Next() << 33));
            return (value, (int)(index % 16));
        });
    }

    [Fact]
    public void Format_MocapLikeValues_MatchRuntime()
    {
        // Positions in cm or m, up to 5000 either way, with 0 to 9 decimals.
        Check(s_scale * 10 * 40_000L, static (random, index) =>
        {
            double scale = (index / 10 % 4) switch
            {
                0 => 5000.0,
                1 => 300.0,
                2 => 10.0,
                _ => 1.0,
            };
            return (RandomSign(random, random.NextDouble() * scale), (int)(index % 10));
        });
    }

    [Fact]
    public void Format_ExactBinaryTies_MatchRuntime()
    {
        // (k + 0.5) / 10^d is exactly representable only as m / 2^(d + 1) with m odd: x.5 at 0 decimals,
        // x.25 and x.75 at 1, x.125 at 2, x.0625 at 3, ... Each comes with its two neighbours. m has up to
        // about 55 - log2(5^d) bits, so that the scaled tie m * 5^d / 2 reaches a little past 2^52.
        Check(s_scale * 16 * 3 * 5_000L, static (random, index) =>
        {
            int decimals = (int)(index / 3 % 16);
            long odd = (RandomBits(random, Math.Min(52, 55 - (decimals * 7 / 3))) << 1) | 1;
            double tie = odd / Math.ScaleB(1.0, decimals + 1);
            return (RandomSign(random, Neighbour(tie, index % 3)), decimals);
        });
    }

    [Fact]
    public void Format_DecimalTies_MatchRuntime()
    {
        // The doubles nearest to decimal ties like 0.000005, 1.5, 2.5 or 1234.56785 (most of them not ties in
        // binary), and their neighbours up to 3 ulps away.
        Check(s_scale * 16 * 7 * 4_000L, static (random, index) =>
        {
            int decimals = (int)(index / 7 % 16);
            long k = RandomBits(random, 52);
            double tie = ((2 * k) + 1) / (2.0 * Math.Pow(10.0, decimals));
            return (RandomSign(random, Neighbour(tie, index % 7)), decimals);
        });
    }

    [Fact]
    public void Format_SmallDecimalTies_MatchRuntime()
    {
        // Ties with few digits, the ones mocap files and times meet: every k + 0.5 below 5 000 times the scale
        // (50 000 in CI) at 0 to 15 decimals, with neighbours up to 2 ulps away.
        Check(s_scale * 16 * 5 * 5_000L, static (_, index) =>
        {
            int decimals = (int)(index % 16);
            long k = index / 80;
            double tie = ((2 * k) + 1) / (2.0 * Math.Pow(10.0, decimals));
            double value = Neighbour(tie, index / 16 % 5);
            return (k % 2 == 0 ? value : -value, decimals);
        });
    }

    [Fact]
    public void Format_Integers_MatchRuntime()
    {
        // Every integer below 2^15 and random ones below 2^53 and 2^63, at 0 to 15 decimals.
        Check(16 * 3 * (1 << 15), static (random, index) =>
        {
            int decimals = (int)(index % 16);
            double value = (index / 16 % 3) switch
            {
                0 => index / 48,
                1 => RandomBits(random, 53),
                _ => random.NextInt64(),
            };
            return (RandomSign(random, value), decimals);
        });
    }

    [Fact]
    public void Format_Boundaries_MatchRuntime()
    {
        // Zero, subnormals, the largest doubles, powers of ten and one half-unit below them (9.99995 rolling
        // over into 10.0000), the fast path's limits (4e15 / 10^d, 10^8 / 10^d, 2^52, 2^53), each with its
        // neighbours up to 16 ulps away, at every decimals.
        var centres = new List<double>
        {
            0.0, double.Epsilon, 2 * double.Epsilon, 1e-320, 1e-310, double.MinValue, double.MaxValue, 1e308, 1.7e308,
            Math.ScaleB(1.0, -1022), Math.ScaleB(1.0, -1074) * 12345, long.MaxValue, long.MinValue, ulong.MaxValue,
            Math.ScaleB(1.0, 52), Math.ScaleB(1.0, 53), Math.ScaleB(1.0, 63), Math.ScaleB(1.0, 64), 4e15, 4.5e15, 9e15,
            double.NaN, double.PositiveInfinity, double.NegativeInfinity, 0.5, 1.0, 1.5,
        };
        for (int exponent = -20; exponent <= 25; exponent++)
        {
            double power = Math.Pow(10.0, exponent);
            centres.Add(power);
            centres.Add(4.0 * power);
            for (int decimals = 0; decimals <= 15; decimals++)
            {
                centres.Add(power - (0.5 * Math.Pow(10.0, -decimals)));
                centres.Add(power + (0.5 * Math.Pow(10.0, -decimals)));
            }
        }

        for (int decimals = 0; decimals <= 15; decimals++)
        {
            double scale = Math.Pow(10.0, decimals);
            foreach (double scaled in new[] { 4e15, 1e15, 1e16, 1e8, 1e8 - 0.5, 1e8 + 0.5, 99_999_999.49, 1e7, 4e15 - 0.5, 3.999_999_999_999_9e15 })
            {
                centres.Add(scaled / scale);
            }
        }

        double[] values = [.. centres.SelectMany(c => Enumerable.Range(-16, 33).Select(step => Step(c, step)))];
        Check(values.LongLength * 2 * 16, (_, index) =>
        {
            double value = values[index / 32];
            return (index / 16 % 2 == 0 ? value : -value, (int)(index % 16));
        });
    }

    [Fact]
    public void FormatInlined_RotationComponentsAndRoundingEdges_MatchRuntime()
    {
        // What rotation outputs write: components in [-1, 1] (random ones, and every k / 10^5 at 5 decimals), the decimal
        // ties that round away from or onto zero and roll over (0.000005, 0.999995, 9.999995, 99999.995, ...) at 1 to 7
        // decimals, where the inlined path applies, and at 0, 8 and 15 decimals, where it gives way to Format; each with
        // its neighbours up to 4 ulps away, both signs (a value that rounds to zero has no minus sign).
        var centres = new List<(double Value, int Decimals)>();
        for (int decimals = 0; decimals <= 15; decimals++)
        {
            double unit = Math.Pow(10.0, -decimals);
            foreach (double centre in new[] { 0.0, unit, 0.5 * unit, 1.5 * unit, 1.0 - (0.5 * unit), 1.0, 1.0 + (0.5 * unit), 10.0 - (0.5 * unit), 0.25, 0.125, 0.75 })
            {
                centres.Add((centre, decimals));
            }

            // The one-block limit: a magnitude that rounds to 10^8 at these decimals, and the largest that does not.
            centres.Add(((1e8 - 0.5) * unit, decimals));
            centres.Add((99_999_999.0 * unit, decimals));
        }

        for (int k = 0; k <= 100_000; k++)
        {
            centres.Add((k / 1e5, 5));
        }

        var random = new Random(24);
        for (int i = 0; i < 20_000; i++)
        {
            centres.Add(((2.0 * random.NextDouble()) - 1.0, 1 + (i % 7)));
        }

        (double Value, int Decimals)[] values = [.. centres.SelectMany(c => Enumerable.Range(-4, 9).Select(step => (Step(c.Value, step), c.Decimals)))];
        Check(values.LongLength * 2, (_, index) =>
        {
            (double value, int decimals) = values[index / 2];
            return (index % 2 == 0 ? value : -value, decimals);
        });
    }

    [Fact]
    public void Format_DestinationShorterThanFastPathRoom_GivesSameText()
    {
        var random = new Random(7);
        for (int i = 0; i < 100_000; i++)
        {
            double value = RandomSign(random, random.NextDouble() * 5000.0);
            int decimals = i % 16;
            string expected = Expected(value, decimals);

            // Room for the text and the minus sign the runtime writes before a negative zero is tidied.
            byte[] tight = new byte[expected.Length + 1];
            int length = FixedFormatter.Format(value, decimals, tight);
            Assert.Equal(expected, Encoding.ASCII.GetString(tight, 0, length));
            length = FixedFormatter.FormatInlined(value, decimals, tight);
            Assert.Equal(expected, Encoding.ASCII.GetString(tight, 0, length));
        }
    }

    [Fact]
    public void Format_DestinationTooShort_Throws()
    {
        byte[] destination = new byte[4];
        Assert.Throws<ArgumentException>(() => FixedFormatter.Format(123.456, 3, destination));
    }

    [Theory]
    [InlineData(-1)]
    [InlineData(16)]
    [InlineData(int.MaxValue)]
    public void Format_DecimalsOutOfRange_Throws(int decimals)
    {
        byte[] destination = new byte[FixedFormatter.MaxLength];
        Assert.Throws<ArgumentOutOfRangeException>(() => FixedFormatter.Format(1.0, decimals, destination));
        Assert.Throws<ArgumentOutOfRangeException>(() => FixedFormatter.FormatInlined(1.0, decimals, destination));
    }

    [Fact]
    public void Format_LargestOutputs_FitMaxLength()
    {
        byte[] destination = new byte[FixedFormatter.MaxLength];
        foreach (double value in new[] { double.MaxValue, double.MinValue, double.Epsilon, -double.Epsilon })
        {
            int length = FixedFormatter.Format(value, 15, destination);
            Assert.Equal(Expected(value, 15), Encoding.ASCII.GetString(destination, 0, length));
        }
    }

    /// <summary>Checks <paramref name="count"/> generated values against the runtime, in parallel chunks of fixed seeds.</summary>
    private void Check(long count, Generator generate)
    {
        var failures = new ConcurrentQueue<string>();
        long failed = 0;
        long chunks = (count + ChunkSize - 1) / ChunkSize;
        Parallel.For(0L, chunks, chunk =>
        {
            var random = new Random((int)chunk + 1);
            byte[] actual = new byte[FixedFormatter.MaxLength];
            byte[] inlined = new byte[FixedFormatter.MaxLength];
            byte[] expected = new byte[FixedFormatter.MaxLength];
            long end = Math.Min(count, (chunk + 1) * ChunkSize);
            for (long index = chunk * ChunkSize; index < end; index++)
            {
                (double value, int decimals) = generate(random, index);
                int actualLength = FixedFormatter.Format(value, decimals, actual);
                int inlinedLength = FixedFormatter.FormatInlined(value, decimals, inlined);
                int expectedLength = ExpectedBytes(value, decimals, expected);
                ReadOnlySpan<byte> text = expected.AsSpan(0, expectedLength);
                if ((!actual.AsSpan(0, actualLength).SequenceEqual(text) || !inlined.AsSpan(0, inlinedLength).SequenceEqual(text))
                    && Interlocked.Increment(ref failed) <= MaxReported)
                {
                    failures.Enqueue(
                        $"{value.ToString("R", CultureInfo.InvariantCulture)} (bits 0x{BitConverter.DoubleToUInt64Bits(value):X16}) at {decimals} decimals: "
                        + $"expected \"{Encoding.ASCII.GetString(expected, 0, expectedLength)}\", Format gave \"{Encoding.ASCII.GetString(actual, 0, actualLength)}\", "
                        + $"FormatInlined \"{Encoding.ASCII.GetString(inlined, 0, inlinedLength)}\"");
                }
            }
        });

        output.WriteLine($"{count:N0} values checked, {failed} wrong.");
        Assert.True(failed == 0, $"{failed} of {count} values differ from the runtime; the first ones:\n{string.Join('\n', failures)}");
    }

    /// <summary>The runtime's text with the negative-zero rule applied.</summary>
    private static int ExpectedBytes(double value, int decimals, byte[] destination)
    {
        Assert.True(value.TryFormat(destination, out int length, s_formats[decimals], CultureInfo.InvariantCulture));
        if (destination[0] == (byte)'-' && destination.AsSpan(1, length - 1).IndexOfAnyExcept("0."u8) < 0)
        {
            destination.AsSpan(1, length - 1).CopyTo(destination);
            length--;
        }

        return length;
    }

    private static string Expected(double value, int decimals)
    {
        byte[] bytes = new byte[FixedFormatter.MaxLength];
        return Encoding.ASCII.GetString(bytes, 0, ExpectedBytes(value, decimals, bytes));
    }

    private static string Formatted(double value, int decimals)
    {
        byte[] bytes = new byte[FixedFormatter.MaxLength];
        return Encoding.ASCII.GetString(bytes, 0, FixedFormatter.Format(value, decimals, bytes));
    }

    private static double RandomSign(Random random, double magnitude) => random.Next(2) == 0 ? magnitude : -magnitude;

    /// <summary>A random non-negative integer of a random bit length up to <paramref name="maxBits"/> (so of every magnitude).</summary>
    private static long RandomBits(Random random, int maxBits) => random.NextInt64() >>> (63 - random.Next(1, maxBits + 1));

    /// <summary>0: the value, 1: one ulp up, 2: one down, 3: two up, 4: two down, ...</summary>
    private static double Neighbour(double value, long which) => Step(value, (int)((which + 1) / 2 * (which % 2 == 1 ? 1 : -1)));

    /// <summary><paramref name="value"/> moved by <paramref name="steps"/> ulps.</summary>
    private static double Step(double value, int steps)
    {
        for (; steps > 0; steps--)
        {
            value = Math.BitIncrement(value);
        }

        for (; steps < 0; steps++)
        {
            value = Math.BitDecrement(value);
        }

        return value;
    }
}
