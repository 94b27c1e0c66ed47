using System.Globalization;
using BvhAnimator.Internal;
using BvhAnimator.Output;

namespace BvhAnimator.Tests;

/// <summary>The fast streaming path gives byte for byte what the straightforward whole-file path gives.</summary>
public sealed class StreamingTests
{
    public static TheoryData<string> RepositoryFiles => [.. Directory.EnumerateFiles(Path.Combine(TestPaths.DataDir, "bvh"), "*.bvh").Order(StringComparer.Ordinal)];

    public static TheoryData<string> SharedFiles =>
        TestPaths.HasSharedData ? [.. Directory.EnumerateFiles(Path.Combine(TestPaths.SharedDataDir, "bvh"), "*.bvh").Order(StringComparer.Ordinal)] : [];

    [Theory]
    [MemberData(nameof(RepositoryFiles))]
    public void Write_RepositoryFile_StreamingParallelAndSequentialEqualWholeFilePath(string path) => CheckAllFormats(path);

    [SharedDataTheory]
    [MemberData(nameof(SharedFiles))]
    public void Write_SharedFile_StreamingParallelAndSequentialEqualWholeFilePath(string path) => CheckAllFormats(path);

    [Fact]
    public void Write_FrameRangeAcrossBlocks_EqualsWholeFilePath()
    {
        string path = TestPaths.DataFile("perfume_A_test.bvh");
        byte[] expected = WholeFile(path, PositionFormat.Csv, 250, 1000);
        Assert.Equal(expected, Streamed(path, PositionFormat.Csv, 250, 1000, threads: 2));
        Assert.Equal(expected, Streamed(path, PositionFormat.Csv, 250, 1000, threads: 1));
    }

    [Fact]
    public void Format_RandomAndTieValues_EqualsRuntimeFixedFormat()
    {
        var random = new Random(42);
        Span<byte> ours = stackalloc byte[400];
        Span<byte> runtime = stackalloc byte[400];
        var values = new List<double> { 0.0, -0.0, 0.5, 1.5, 2.5, -2.5, 0.125, 0.375, 1e-7, -1e-7, 999999.9999995, 4e15, -4e15, 1e300, double.NaN, double.PositiveInfinity, 0.000005, -0.000005, 1.0000005, 2.675 };
        for (int i = 0; i < 200_000; i++)
        {
            double magnitude = Math.Pow(10, random.Next(-8, 9));
            values.Add((random.NextDouble() - 0.5) * magnitude);

            // Exact decimal ties at 1 to 6 decimals, and their neighbours.
            int decimals = random.Next(1, 7);
            double tie = (random.Next(-1_000_000, 1_000_000) + 0.5) / Math.Pow(10, decimals);
            values.Add(tie);
            values.Add(Math.BitIncrement(tie));
            values.Add(Math.BitDecrement(tie));
        }

        foreach (double value in values)
        {
            for (int decimals = 0; decimals <= 15; decimals += random.Next(1, 4))
            {
                int n = FixedFormatter.Format(value, decimals, ours);
                value.TryFormat(runtime, out int m, "F" + decimals.ToString(CultureInfo.InvariantCulture), CultureInfo.InvariantCulture);
                string expected = System.Text.Encoding.ASCII.GetString(runtime[..m]);
                if (expected.StartsWith('-') && expected.AsSpan(1).IndexOfAnyExcept("0.") < 0)
                {
                    expected = expected[1..];
                }

                string actual = System.Text.Encoding.ASCII.GetString(ours[..n]);
                Assert.True(expected == actual, string.Create(CultureInfo.InvariantCulture, $"{value:R} at {decimals} decimals: runtime '{expected}', ours '{actual}'"));
            }
        }
    }

    [Fact]
    public void ReadFrame_LongFile_KeepsMemoryFlat()
    {
        // 20,000 frames (about 12 MB) read frame by frame: allocation stays far below the file size.
        string source = TestPaths.DataFile("pymo_AV_8Walk_Meredith_HVHA_Rep1.bvh");
        string[] lines = File.ReadAllLines(source);
        int motion = Array.FindIndex(lines, l => l.StartsWith("Frame Time", StringComparison.OrdinalIgnoreCase)) + 1;
        string path = Path.Combine(Path.GetTempPath(), $"bvhanimator-long-{Guid.NewGuid():N}.bvh");
        try
        {
            using (var writer = new StreamWriter(path))
            {
                for (int i = 0; i < motion; i++)
                {
                    writer.Write(lines[i].StartsWith("Frames", StringComparison.OrdinalIgnoreCase) ? "Frames: 20000" : lines[i]);
                    writer.Write('\n');
                }

                for (int f = 0; f < 20_000; f++)
                {
                    writer.Write(lines[motion + (f % (lines.Length - motion))]);
                    writer.Write('\n');
                }
            }

            long before = GC.GetAllocatedBytesForCurrentThread();
            using var reader = BvhReader.Open(path);
            var fk = new ForwardKinematics(reader.Skeleton);
            double[] values = new double[reader.ChannelCount];
            var positions = new Vector3d[fk.NodeCount];
            while (reader.ReadFrame(values))
            {
                fk.ComputePositions(values, positions);
            }

            long allocated = GC.GetAllocatedBytesForCurrentThread() - before;
            Assert.Equal(20_000, reader.FramesRead);
            Assert.True(allocated < 1 << 20, $"allocated {allocated} bytes for {new FileInfo(path).Length} bytes of input");
        }
        finally
        {
            File.Delete(path);
        }
    }

    private static void CheckAllFormats(string path)
    {
        foreach (PositionFormat format in Enum.GetValues<PositionFormat>())
        {
            byte[] expected = WholeFile(path, format, 0, int.MaxValue);
            byte[] parallel = Streamed(path, format, 0, int.MaxValue, threads: 2);
            byte[] sequential = Streamed(path, format, 0, int.MaxValue, threads: 1);
            Assert.True(expected.AsSpan().SequenceEqual(parallel), $"{Path.GetFileName(path)} {format}: parallel streaming differs");
            Assert.True(expected.AsSpan().SequenceEqual(sequential), $"{Path.GetFileName(path)} {format}: sequential streaming differs");
        }
    }

    /// <summary>The straightforward path: parse everything, evaluate with matrices, write with the public API.</summary>
    private static byte[] WholeFile(string path, PositionFormat format, int start, int end)
    {
        BvhData data = BvhParser.ParseFile(path);
        var fk = new ForwardKinematics(data.Skeleton);
        var world = new Matrix4d[fk.NodeCount];
        var positions = new Vector3d[fk.NodeCount];
        using var output = new MemoryStream();
        var writer = BvhPositionWriter.Create(format, output, data, 5);
        for (int f = start; f < Math.Min(end, data.FrameCount); f++)
        {
            fk.ComputeWorldMatrices(data.GetFrame(f), world);
            for (int i = 0; i < world.Length; i++)
            {
                positions[i] = world[i].TransformPoint(Vector3d.Zero);
            }

            writer.WriteFrame(f, positions);
        }

        writer.Complete();
        return output.ToArray();
    }

    private static byte[] Streamed(string path, PositionFormat format, int start, int end, int threads)
    {
        using var reader = BvhReader.Open(path);
        using var output = new MemoryStream();
        var writer = BvhPositionWriter.Create(format, output, reader.Skeleton, reader.FrameTime, reader.SourceName, 5);
        PositionExport.Write(reader, writer, BvhTranslationMode.Replace, start, end, threads);
        return output.ToArray();
    }
}
