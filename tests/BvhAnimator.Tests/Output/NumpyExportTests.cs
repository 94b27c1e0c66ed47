using System.IO.Compression;
using BvhAnimator.Numpy;
using BvhAnimator.Rotations;

namespace BvhAnimator.Tests;

/// <summary>The NumPy outputs (<see cref="NumpyWriteOptions"/>, <see cref="NumpyFrameSink"/>): every element of the .npy and .npz outputs against forward kinematics, on every file.</summary>
public sealed class NumpyExportTests
{
    private static string ShortFile => Short(TestBvh.Arm());

    public static TheoryData<string> RepositoryFiles => [.. Directory.EnumerateFiles(Path.Combine(TestPaths.DataDir, "bvh"), "*.bvh").Order(StringComparer.Ordinal)];

    public static TheoryData<string> SharedFiles =>
        TestPaths.HasSharedData ? [.. Directory.EnumerateFiles(Path.Combine(TestPaths.SharedDataDir, "bvh"), "*.bvh").Order(StringComparer.Ordinal)] : [];

    [Theory]
    [MemberData(nameof(RepositoryFiles))]
    public void Write_RepositoryFile_EveryElementEqualsForwardKinematics(string path) => CheckFile(path);

    [SharedDataTheory]
    [MemberData(nameof(SharedFiles))]
    public void Write_SharedFile_EveryElementEqualsForwardKinematics(string path) => CheckFile(path);

    [Fact]
    public void WriteArchive_RangeAndSelection_WritesThoseFramesAndNodes()
    {
        string path = TestPaths.DataFile("perfume_A_test.bvh");
        BvhData data = BvhParser.ParseFile(path);
        using var reader = BvhReader.Open(path);
        var nodes = NodeSelection.Parse(reader.Skeleton, "Hips,Chest3,*Wrist*,Head_End"); // of the reader's skeleton; the same indices as data's
        Assert.Equal(7, nodes.Indices.Count); // Hips, Chest3, both wrists and their End Sites, Head_End
        var options = new NumpyWriteOptions { Nodes = nodes, QuaternionOrder = QuaternionOrder.Wxyz };
        var output = new MemoryStream();
        using var source = FrameSource.FromReader(reader, 100, 350);
        Assert.Equal(250, NumpyWrites.Write(source, output, options, archive: true));
        NumpyChecks.Archive(data, NpyReader.ReadArchive(output.ToArray()), nodes, 100, 350, QuaternionOrder.Wxyz, path);
    }

    [Fact]
    public void Write_LenientFileEndingEarly_HeaderHasTheFramesRead()
    {
        var options = new NumpyWriteOptions();
        using var npy = new MemoryStream();
        using (var reader = BvhReader.Create(new MemoryStream(System.Text.Encoding.UTF8.GetBytes(ShortFile)), "short.bvh", new BvhParseOptions { Lenient = true }))
        {
            Assert.Equal(3, NumpyWrites.Npy(reader, npy, options));
        }

        using var npz = new MemoryStream();
        using (var reader = BvhReader.Create(new MemoryStream(System.Text.Encoding.UTF8.GetBytes(ShortFile)), "short.bvh", new BvhParseOptions { Lenient = true }))
        {
            Assert.Equal(3, NumpyWrites.Npz(reader, npz, options));
        }

        BvhData data = BvhParser.ParseText(ShortFile, "short.bvh", new BvhParseOptions { Lenient = true });
        Assert.Equal(3, data.FrameCount);
        NumpyChecks.Positions(data, NpyReader.Read(npy.ToArray()), NodeSelection.All(data.Skeleton), 0, 3, "npy");
        NumpyChecks.Archive(data, NpyReader.ReadArchive(npz.ToArray()), NodeSelection.All(data.Skeleton), 0, 3, QuaternionOrder.Wxyz, "npz");
    }

    [Fact]
    public void Write_StrictFileEndingEarly_ThrowsBvhFormatException()
    {
        using var reader = BvhReader.Create(new MemoryStream(System.Text.Encoding.UTF8.GetBytes(ShortFile)), "short.bvh");
        BvhFormatException e = Assert.Throws<BvhFormatException>(() => NumpyWrites.Npy(reader, new MemoryStream()));
        Assert.Contains("declares 5", e.Message, StringComparison.Ordinal);
    }

    [Fact]
    public void Write_Resampled_EqualsPoseSampler()
    {
        BvhData data = BvhParser.ParseFile(TestPaths.DataFile("opencollar_kneel.bvh"));
        var output = new MemoryStream();
        int frames = NumpyWrites.Write(SampledFrameSource.AtRate(new PoseSampler(data) { Interpolation = InterpolationMode.Slerp }, 25), output, null, archive: true);
        Assert.Equal(BvhEdit.ResampledFrameCount(data, 25), frames);
        Dictionary<string, NpyArray> npz = NpyReader.ReadArchive(output.ToArray());
        Assert.Equal(1.0 / 25, npz["frame_time"].Doubles().Single());
        double[] positions = npz["positions"].Doubles();
        double[] rotations = npz["local_rotations"].Doubles();
        var sampler = new PoseSampler(data);
        var expected = new Vector3d[sampler.NodeCount];
        var expectedRotations = new Quaterniond[sampler.NodeCount];
        int[] joints = [.. data.Skeleton.Joints.Where(j => !j.IsEndSite).Select(j => j.Index)];
        foreach (int k in new[] { 0, 1, 7, frames - 1 })
        {
            sampler.SamplePositions(k / 25.0, expected);
            sampler.SampleLocalRotations(k / 25.0, expectedRotations);
            for (int n = 0; n < data.Skeleton.Joints.Count; n++)
            {
                Approx.Equal(expected[n], new Vector3d(positions[(((k * data.Skeleton.Joints.Count) + n) * 3) + 0], positions[(((k * data.Skeleton.Joints.Count) + n) * 3) + 1], positions[(((k * data.Skeleton.Joints.Count) + n) * 3) + 2]), 0.0, $"sample {k}, node {n}");
            }

            for (int j = 0; j < joints.Length; j++)
            {
                Quaterniond q = expectedRotations[joints[j]];
                double[] wxyz = [q.W, q.X, q.Y, q.Z];
                for (int c = 0; c < 4; c++)
                {
                    Approx.Equal(wxyz[c], rotations[(((k * joints.Length) + j) * 4) + c], 0.0, $"sample {k}, joint {j}, component {"wxyz"[c]}");
                }
            }
        }
    }

    [Fact]
    public void WriteArchive_Deflated_ReadsBackTheSame()
    {
        BvhData data = BvhParser.ParseFile(TestPaths.DataFile("opencollar_kneel.bvh"));
        var stored = new MemoryStream();
        var deflated = new MemoryStream();
        NumpyWrites.Npz(data, stored);
        NumpyWrites.Npz(data, deflated, new NumpyWriteOptions { Compression = CompressionLevel.Optimal });
        Assert.True(deflated.Length < stored.Length, $"deflated {deflated.Length} bytes, stored {stored.Length}");
        NumpyChecks.Archive(data, NpyReader.ReadArchive(deflated.ToArray()), NodeSelection.All(data.Skeleton), 0, data.FrameCount, QuaternionOrder.Wxyz, "deflated");
    }

    [Fact]
    public void WriteArchive_Run_LeavesNoTemporaryFile()
    {
        string[] before = SpillFiles();
        BvhData data = BvhParser.ParseFile(TestPaths.DataFile("opencollar_kneel.bvh"));
        NumpyWrites.Npz(data, new MemoryStream());
        Assert.Throws<BvhOverflowException>(() => NumpyWrites.Npz(BvhParser.ParseText(Short(TestBvh.Arm("Chest", (0, 1e308, 0), (0, 1e308, 0))), "huge.bvh", new BvhParseOptions { Lenient = true }), new MemoryStream()));
        Assert.Equal(before, SpillFiles());
    }

    private static string[] SpillFiles() => [.. Directory.EnumerateFiles(Path.GetTempPath(), $".bvhanimator.{Environment.ProcessId}.*.spill").Order(StringComparer.Ordinal)];

    private static void CheckFile(string path)
    {
        BvhData data = BvhParser.ParseFile(path);
        var all = NodeSelection.All(data.Skeleton);
        using (var reader = BvhReader.Open(path))
        {
            var npy = new MemoryStream();
            Assert.Equal(data.FrameCount, NumpyWrites.Npy(reader, npy));
            NumpyChecks.Positions(data, NpyReader.Read(npy.ToArray()), all, 0, data.FrameCount, path);
        }

        foreach (QuaternionOrder order in new[] { QuaternionOrder.Xyzw, QuaternionOrder.Wxyz })
        {
            using var reader = BvhReader.Open(path);
            var npz = new MemoryStream();
            Assert.Equal(data.FrameCount, NumpyWrites.Npz(reader, npz, new NumpyWriteOptions { QuaternionOrder = order }));
            NumpyChecks.Archive(data, NpyReader.ReadArchive(npz.ToArray()), all, 0, data.FrameCount, order, $"{path} ({order})");
        }
    }

    /// <summary>Declares 5 frames and holds 3.</summary>
    private static string Short(TestBvh arm) =>
        arm.FrameTime(0.04).Frames([0, 10, 0, 0, 0, 0, 0, 0, 0], [1, 10, 0, 90, 0, 0, 0, 45, 0], [2, 10, 0, 0, 30, 0, 10, 20, 30]).Declaring(5).ToString();
}
