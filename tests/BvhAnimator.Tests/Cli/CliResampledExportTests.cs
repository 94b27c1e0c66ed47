using System.Globalization;

namespace BvhAnimator.Tests;

/// <summary>
/// <c>--fps</c> on the streamed commands (features, rotations, matrices): the frames resampled as they stream, checked against
/// <see cref="PoseSampler"/>'s poses at the new times (an independent path), the differences by hand, a lenient file's salvaged
/// frames, and <c>--interpolate</c>'s one rule.
/// </summary>
public sealed class CliResampledExportTests : IDisposable
{
    /// <summary>A 120 fps walk with position channels on the root only: 1,064 frames.</summary>
    private const string Walk = "pymo_AV_8Walk_Meredith_HVHA_Rep1.bvh";

    private readonly string _root = Directory.CreateTempSubdirectory("bvhanimator-fps-").FullName;

    public void Dispose() => Directory.Delete(_root, recursive: true);

    [Fact]
    public void Features_Fps_PositionsArePoseSamplersAtTheNewTimes()
    {
        string input = TestPaths.DataFile(Walk);
        BvhData data = BvhParser.ParseFile(input);
        CliResult result = CliRunner.Run("features", input, "--fps", "30");
        Assert.True(result.ExitCode == 0, result.Stderr);
        Dictionary<string, NpyArray> npz = NpyReader.ReadArchive(result.StdoutBytes);

        int frames = (int)BvhEdit.ResampledFrameCount(data, 30);
        int nodes = data.Skeleton.Joints.Count;
        Assert.Equal(266, frames);
        Assert.Equal([frames, nodes, 3], npz["positions"].Shape);
        Assert.Equal(1.0 / 30, npz["frame_time"].Doubles()[0]);
        Assert.Equal([.. Enumerable.Range(0, frames).Select(f => f / 30.0)], npz["times"].Doubles(), (a, b) => Math.Abs(a - b) < 1e-12);

        var sampler = new PoseSampler(data);
        double[] positions = npz["positions"].Doubles();
        var expected = new Vector3d[nodes];
        for (int f = 0; f < frames; f++)
        {
            sampler.SamplePositions(f / 30.0, expected);
            for (int n = 0; n < nodes; n++)
            {
                Vector3d actual = new(positions[(((f * nodes) + n) * 3) + 0], positions[(((f * nodes) + n) * 3) + 1], positions[(((f * nodes) + n) * 3) + 2]);
                Assert.True((actual - expected[n]).Length < 1e-6, $"frame {f}, node {n}: {actual} against {expected[n]}");
            }
        }

        // Velocities by hand at the new rate: central inside, one-sided at the ends.
        double[] velocities = npz["velocities"].Doubles();
        int row = nodes * 3;
        for (int f = 0; f < frames; f++)
        {
            for (int k = 0; k < row; k++)
            {
                double v = f == 0 ? (positions[row + k] - positions[k]) * 30
                    : f == frames - 1 ? (positions[(f * row) + k] - positions[((f - 1) * row) + k]) * 30
                    : (positions[((f + 1) * row) + k] - positions[((f - 1) * row) + k]) / (2.0 / 30);
                Assert.Equal(v, velocities[(f * row) + k], 1e-9);
            }
        }
    }

    [Theory]
    [InlineData("matrices", "csv")]
    [InlineData("rotations", "csv")]
    [InlineData("features", "csv")]
    public void StreamedCommand_FpsAndFrames_RowsAtTheNewTimes(string command, string format)
    {
        string input = TestPaths.DataFile(Walk);
        BvhData data = BvhParser.ParseFile(input);
        CliResult result = CliRunner.Run(command, input, "-f", format, "--frames", "100:400", "--fps", "24");
        Assert.True(result.ExitCode == 0, result.Stderr);

        // The range's 300 frames (2.4917 s) at 24 fps: frames 0 to 59, at times i / 24 from the range's start.
        int frames = (int)BvhEdit.ResampledFrameCount(300, data.FrameTime, 24);
        Assert.Equal(60, frames);
        string[] lines = result.Stdout.Split('\n', StringSplitOptions.RemoveEmptyEntries);
        string[][] rows = [.. lines.Skip(1).Select(l => l.Split(','))];
        int perFrame = CliRunner.Run(command, input, "-f", format, "--frames", "100:101").Stdout.Split('\n', StringSplitOptions.RemoveEmptyEntries).Length - 1;
        Assert.True(perFrame > 0);
        Assert.Equal(frames * perFrame, rows.Length);
        for (int f = 0; f < frames; f++)
        {
            Assert.All(rows.Skip(f * perFrame).Take(perFrame), r => Assert.Equal(f.ToString(CultureInfo.InvariantCulture), r[0]));
            Assert.Equal(f / 24.0, double.Parse(rows[f * perFrame][1], CultureInfo.InvariantCulture), 1e-6);
        }
    }

    [Fact]
    public void Features_FpsOnALenientFile_ResamplesTheSalvagedFrames()
    {
        // The walk cut inside frame 526: strict, an error; lenient, the 527 frames it salvages, at 30 fps.
        string cut = Path.Combine(_root, "cut.bvh");
        File.WriteAllBytes(cut, File.ReadAllBytes(TestPaths.DataFile(Walk))[..300_000]);
        CliResult strict = CliRunner.Run("features", cut, "--fps", "30");
        Assert.Equal(1, strict.ExitCode);
        Assert.Contains("cut.bvh(674,102): error:", strict.Stderr, StringComparison.Ordinal);

        CliResult lenient = CliRunner.Run("features", cut, "--fps", "30", "--lenient");
        Assert.True(lenient.ExitCode == 0, lenient.Stderr);
        Assert.Contains("warning: the file ends after 527 frames", lenient.Stderr, StringComparison.Ordinal);
        BvhData salvaged = BvhParser.ParseFile(cut, new BvhParseOptions { Lenient = true });
        Assert.Equal(527, salvaged.FrameCount);
        Dictionary<string, NpyArray> npz = NpyReader.ReadArchive(lenient.StdoutBytes);
        Assert.Equal((int)BvhEdit.ResampledFrameCount(salvaged, 30), npz["positions"].Shape[0]);

        using var library = new MemoryStream();
        FrameWriter.Write(FrameSource.FromData(salvaged).Resample(30), library, new Features.FeaturesWriteOptions());
        Assert.Equal(NpyReader.ReadArchive(library.ToArray())["positions"].Doubles(), npz["positions"].Doubles());
    }

    [Fact]
    public void Features_FpsNearest_EveryPoseIsAnInputFrames()
    {
        string input = TestPaths.DataFile(Walk);
        BvhData data = BvhParser.ParseFile(input);
        CliResult result = CliRunner.Run("features", input, "--fps", "30", "--interpolate", "nearest");
        Assert.True(result.ExitCode == 0, result.Stderr);
        double[] positions = NpyReader.ReadArchive(result.StdoutBytes)["positions"].Doubles();

        // 120 fps to 30: new frame f is input frame 4 f exactly.
        var kinematics = new ForwardKinematics(data.Skeleton);
        int row = data.Skeleton.Joints.Count * 3;
        for (int f = 0; f < positions.Length / row; f += 37)
        {
            Vector3d[] expected = kinematics.ComputePositions(data.GetFrame(4 * f));
            Assert.Equal([.. expected.SelectMany(p => new[] { p.X, p.Y, p.Z })], positions.AsSpan(f * row, row).ToArray());
        }
    }

    [Theory]
    [InlineData("positions")]
    [InlineData("features")]
    [InlineData("rotations")]
    [InlineData("matrices")]
    public void Command_FpsBeyondWhatASourceCounts_IsAUsageErrorBeforeAnyOutput(string command)
    {
        // Two frames 30,000 s apart at 100,000 fps: 3,000,000,001 frames, more than int.MaxValue.
        string input = TestBvh.OneBone().FrameTime(30_000).Frames([0, 0, 0], [1, 0, 0]).WriteTo(Path.Combine(_root, "long.bvh"));
        string output = Path.Combine(_root, "out.txt");
        CliResult result = CliRunner.Run(command, input, "--fps", "100000", "-o", output);
        Assert.Equal(2, result.ExitCode);
        Assert.Contains($"--fps 100000 would make 3000000001 frames of '{input}', more than 2147483647", result.Stderr, StringComparison.Ordinal);
        Assert.False(File.Exists(output));
    }

    [Theory]
    [InlineData("features")]
    [InlineData("rotations")]
    [InlineData("matrices")]
    [InlineData("convert")]
    [InlineData("concat")]
    public void Command_InterpolateWithoutFps_IsAUsageError(string command)
    {
        CliResult result = CliRunner.Run(command, TestPaths.DataFile(Walk), "--interpolate", "nearest", "-o", Path.Combine(_root, "out.bvh"));
        Assert.Equal(2, result.ExitCode);
        Assert.Contains($"--interpolate goes with --fps: {command} interpolates only when it resamples", result.Stderr, StringComparison.Ordinal);
        Assert.False(File.Exists(Path.Combine(_root, "out.bvh")));
    }
}
