using System.Text;
using BvhAnimator.Internal;
using BvhAnimator.Positions;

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

    [Theory]
    [MemberData(nameof(RepositoryFiles))]
    public void ReadFrames_PiecesOfEverySize_AreTheWholeFilesFrames(string path)
    {
        BvhData whole = BvhParser.ParseFile(path);
        using var reader = BvhReader.Open(path);
        var values = new List<double>();
        int[] sizes = [0, 1, 7, 64, 1000];
        for (int i = 0; reader.FramesRead < whole.FrameCount; i++)
        {
            int before = reader.FramesRead;
            BvhData piece = reader.ReadFrames(sizes[i % sizes.Length]);
            Assert.Same(reader.Skeleton, piece.Skeleton);
            Assert.Equal(Math.Min(sizes[i % sizes.Length], whole.FrameCount - before), piece.FrameCount);
            values.AddRange(piece.Motion.ToArray());
        }

        Assert.Equal(0, reader.ReadFrames(5).FrameCount);
        Assert.Equal(whole.Motion.ToArray(), values);
    }

    [Fact]
    public void ReadFrames_LastDeclaredFrame_ChecksWhatFollowsAndLenientEndsEarly()
    {
        TestBvh take = TestBvh.Root("Hips", (0, 0, 0), "Zrotation", TestBvh.EndSite(0, 1, 0)).Frames([1], [2], [3]);
        using var reader = BvhReader.Create(new MemoryStream(Encoding.UTF8.GetBytes(take.Declaring(2).ToString())), "extra.bvh");
        using var lenient = BvhReader.Create(new MemoryStream(Encoding.UTF8.GetBytes(take.Declaring(5).ToString())), "short.bvh", new BvhParseOptions { Lenient = true });

        BvhData piece = reader.ReadFrames(2);
        BvhData salvaged = lenient.ReadFrames(10);

        Assert.Equal([1.0, 2.0], piece.Motion.ToArray());
        Assert.Contains("1 more line after the 2 frames", Assert.Single(reader.Warnings).ToString(), StringComparison.Ordinal);
        Assert.Empty(piece.Warnings);
        Assert.Equal([1.0, 2.0, 3.0], salvaged.Motion.ToArray());
        Assert.Contains("the file ends after 3 frames", Assert.Single(lenient.Warnings).ToString(), StringComparison.Ordinal);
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
        using var source = FrameSource.FromReader(reader, start, end);
        FrameWriter.Write(source, output, new PositionWriteOptions { Format = format, Precision = 5 }, threads);
        return output.ToArray();
    }
}
