using System.Diagnostics;
using System.Globalization;
using System.Text;
using BvhAnimator.Internal;
using BvhAnimator.Positions;
using Xunit.Abstractions;

namespace BvhAnimator.Tests;

/// <summary>
/// Mutation fuzzing: inputs made from the files in <c>data/</c> by bit flips, byte insertions and
/// deletions, truncations, duplicated lines and digits swapped for letters must either parse or raise
/// <see cref="BvhFormatException"/>, never another exception, and never hang.
/// </summary>
/// <remarks>
/// Deterministic (fixed seed). 2,000 inputs by default (<c>.ci/run</c> sets 20,000); set <c>BVHANIMATOR_FUZZ_ITERATIONS</c>
/// (for example to 1000000) for a longer run, and <c>BVHANIMATOR_FUZZ_SEED</c> to vary the seed.
/// The time bound only catches a runaway input (a loop or a quadratic blow-up): it is far above what a
/// loaded 2-core machine takes on the slowest input (tens of milliseconds), and the slowest time is
/// printed, not asserted.
/// </remarks>
public sealed class FuzzTests(ITestOutputHelper output)
{
    private const int FramesPerSeed = 4;

    /// <summary>More than tenfold what the slowest input takes on a loaded 2-core machine in a Debug build.</summary>
    private const double RunawaySeconds = 10.0;

    private static readonly byte[][] s_tokens =
    [
        "ROOT"u8.ToArray(), "JOINT X"u8.ToArray(), "{"u8.ToArray(), "}"u8.ToArray(), "End Site"u8.ToArray(),
        "CHANNELS 6"u8.ToArray(), "CHANNELS 2000000000"u8.ToArray(), "OFFSET"u8.ToArray(), "MOTION"u8.ToArray(),
        "Frames: 2147483647"u8.ToArray(), "Frame Time:"u8.ToArray(), "1e999"u8.ToArray(), "nan"u8.ToArray(),
        "1,5"u8.ToArray(), "-"u8.ToArray(), "."u8.ToArray(), "\0"u8.ToArray(), [0xFF, 0xFE], [0xC3], "\r"u8.ToArray(),
        "\n"u8.ToArray(), "\t"u8.ToArray(), "Xrotation"u8.ToArray(), "Zposition"u8.ToArray(), [0xEF, 0xBB, 0xBF],
    ];

    [Fact]
    public void Parse_MutatedRealFiles_ParseOrRaiseFormatException()
    {
        int iterations = EnvInt("BVHANIMATOR_FUZZ_ITERATIONS", 2_000);
        int seed = EnvInt("BVHANIMATOR_FUZZ_SEED", 20261213);
        byte[][] seeds = [.. Seeds()];
        Assert.NotEmpty(seeds);
        var random = new Random(seed);
        var lenient = new BvhParseOptions { Lenient = true };
        int parsed = 0;
        int rejected = 0;
        double slowest = 0.0;
        var clock = new Stopwatch();
        for (int i = 0; i < iterations; i++)
        {
            byte[] input = Mutate(seeds[random.Next(seeds.Length)], random);
            foreach (BvhParseOptions options in new[] { BvhParseOptions.Default, lenient })
            {
                clock.Restart();
                try
                {
                    BvhData data = BvhParser.Parse(new MemoryStream(input), "fuzz.bvh", options);
                    Evaluate(data);
                    parsed++;
                }
                catch (BvhFormatException)
                {
                    rejected++;
                }
                catch (Exception e)
                {
                    string path = Path.Combine(Path.GetTempPath(), $"bvhanimator-fuzz-{seed}-{i}.bvh");
                    File.WriteAllBytes(path, input);
                    Assert.Fail($"input {i} (seed {seed}, lenient {options.Lenient}, saved to {path}) threw {e.GetType().Name}: {e}");
                }

                double seconds = clock.Elapsed.TotalSeconds;
                slowest = Math.Max(slowest, seconds);
                Assert.True(seconds < RunawaySeconds, $"input {i} (seed {seed}) took {seconds:F2} s: a runaway parse");
            }
        }

        output.WriteLine(string.Create(
            CultureInfo.InvariantCulture,
            $"{iterations} inputs, 2 modes: {parsed} parsed, {rejected} rejected with BvhFormatException, slowest {slowest * 1000:F1} ms"));
        Assert.True(parsed > 0 && rejected > 0, "the mutations should produce both valid and invalid files");
    }

    /// <summary>Each data file cut to its HIERARCHY and first frames, with <c>Frames:</c> set to match.</summary>
    private static IEnumerable<byte[]> Seeds()
    {
        foreach (string path in Directory.EnumerateFiles(Path.Combine(TestPaths.DataDir, "bvh"), "*.bvh").Order(StringComparer.Ordinal))
        {
            string[] lines = File.ReadAllText(path).Split('\n');
            int frameTime = Array.FindIndex(lines, l => l.TrimStart().StartsWith("Frame Time", StringComparison.OrdinalIgnoreCase));
            int frames = Array.FindIndex(lines, l => l.TrimStart().StartsWith("Frames", StringComparison.OrdinalIgnoreCase));
            int keep = Math.Min(FramesPerSeed, lines.Length - frameTime - 1);
            lines[frames] = $"Frames: {keep}";
            yield return Encoding.UTF8.GetBytes(string.Join('\n', lines.Take(frameTime + 1 + keep)) + "\n");
        }
    }

    private static byte[] Mutate(byte[] source, Random random)
    {
        var bytes = new List<byte>(source);
        int rounds = 1 + random.Next(3);
        for (int r = 0; r < rounds && bytes.Count > 0; r++)
        {
            int at = random.Next(bytes.Count);
            switch (random.Next(8))
            {
                case 0: // bit flips
                    for (int k = 0; k < 1 + random.Next(4); k++)
                    {
                        int p = random.Next(bytes.Count);
                        bytes[p] ^= (byte)(1 << random.Next(8));
                    }

                    break;
                case 1: // random bytes inserted
                    for (int k = 0; k < 1 + random.Next(8); k++)
                    {
                        bytes.Insert(at, (byte)random.Next(256));
                    }

                    break;
                case 2: // a range deleted
                    bytes.RemoveRange(at, Math.Min(bytes.Count - at, 1 + random.Next(32)));
                    break;
                case 3: // truncated
                    bytes.RemoveRange(at, bytes.Count - at);
                    break;
                case 4: // a line duplicated
                {
                    (int start, int end) = LineAround(bytes, at);
                    bytes.InsertRange(end, bytes.GetRange(start, end - start));
                    break;
                }

                case 5: // digits swapped for letters in a stretch
                    for (int p = at; p < Math.Min(bytes.Count, at + 1 + random.Next(40)); p++)
                    {
                        if (bytes[p] is >= (byte)'0' and <= (byte)'9')
                        {
                            bytes[p] = (byte)('a' + random.Next(26));
                        }
                    }

                    break;
                case 6: // a line removed
                {
                    (int start, int end) = LineAround(bytes, at);
                    bytes.RemoveRange(start, end - start);
                    break;
                }

                default: // a BVH-ish token inserted
                    bytes.InsertRange(at, s_tokens[random.Next(s_tokens.Length)]);
                    break;
            }
        }

        return [.. bytes];
    }

    private static (int Start, int End) LineAround(List<byte> bytes, int at)
    {
        int start = at;
        while (start > 0 && bytes[start - 1] != '\n')
        {
            start--;
        }

        int end = at;
        while (end < bytes.Count && bytes[end] != '\n')
        {
            end++;
        }

        return (start, Math.Min(bytes.Count, end + 1));
    }

    private static void Evaluate(BvhData data)
    {
        var fk = new ForwardKinematics(data.Skeleton);
        var positions = new Vector3d[fk.NodeCount];
        for (int f = 0; f < Math.Min(data.FrameCount, FramesPerSeed * 2); f++)
        {
            fk.ComputePositions(data.GetFrame(f), positions);
        }

        var writer = BvhPositionWriter.Create(PositionFormat.Csv, Stream.Null, data);
        if (data.FrameCount > 0)
        {
            writer.WriteFrame(0, positions);
        }

        writer.Complete();
    }

    private static int EnvInt(string name, int fallback) =>
        int.TryParse(Environment.GetEnvironmentVariable(name), NumberStyles.None, CultureInfo.InvariantCulture, out int value) ? value : fallback;
}
