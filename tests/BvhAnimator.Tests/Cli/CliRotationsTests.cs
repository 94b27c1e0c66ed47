using System.Text;
using System.Text.Json;
using BvhAnimator.Rotations;

namespace BvhAnimator.Tests;

/// <summary>The rotations command: its options, its output (the library's), its usage errors and bad input.</summary>
public sealed class CliRotationsTests
{
    private static string Arm =>
        TestBvh.Arm("LeftHand", (1, 0, 0), (0.5, 0, 0)).FrameTime(0.5).Frames([0, 0, 0, 90, 0, 0, 0, 0, 0], [1, 2, 3, 0, 0, 0, 0, 90, 0]).ToString();

    private static readonly byte[] s_arm = Encoding.UTF8.GetBytes(Arm);
    private static readonly string s_kneel = TestPaths.DataFile("opencollar_kneel.bvh");

    [Fact]
    public void Rotations_CsvQuaternions_OneRowPerJointPerFrameWithoutEndSites()
    {
        CliResult result = CliRunner.RunWithInput(s_arm, "rotations", "-", "-f", "csv");
        Assert.True(result.ExitCode == 0, result.Stderr);
        Assert.Equal(
            """
            frame,time,joint,space,qw,qx,qy,qz
            0,0.000000,Hips,local,0.707107,0.000000,0.000000,0.707107
            0,0.000000,LeftHand,local,1.000000,0.000000,0.000000,0.000000
            1,0.500000,Hips,local,1.000000,0.000000,0.000000,0.000000
            1,0.500000,LeftHand,local,0.707107,0.707107,0.000000,0.000000

            """.ReplaceLineEndings("\n"),
            result.Stdout);
    }

    [Fact]
    public void Rotations_WorldEulerWithJointsAndFrames_WritesTheSelection()
    {
        CliResult result = CliRunner.RunWithInput(s_arm, "rotations", "-", "-f", "csv", "--space", "world", "--as", "euler", "--euler-order", "XYZ", "--joints", "lefthand*", "--frames", "0", "-p", "1");
        Assert.True(result.ExitCode == 0, result.Stderr);
        Assert.Equal("frame,time,joint,space,order,rx,ry,rz\n0,0.000000,LeftHand,world,XYZ,0.0,0.0,90.0\n", result.Stdout);
    }

    [Theory]
    [InlineData("text")]
    [InlineData("csv")]
    [InlineData("json")]
    public void Rotations_RealFile_IsWhatTheLibraryWrites(string format)
    {
        CliResult result = CliRunner.Run("rotations", s_kneel, "-f", format, "--space", "both", "--as", "matrix", "-p", "4");
        Assert.True(result.ExitCode == 0, result.Stderr);
        BvhData data = BvhParser.ParseFile(s_kneel);
        var options = new RotationWriteOptions
        {
            Format = format == "json" ? RotationFormat.Json : format == "csv" ? RotationFormat.Csv : RotationFormat.Text,
            Space = RotationSpace.Both,
            Representation = RotationRepresentation.Matrix,
            Precision = 4,
        };
        Assert.Equal(FrameWriter.WriteToString(FrameSource.FromData(data), options), result.Stdout);
    }

    [Fact]
    public void Rotations_Json_ParsesWithEveryJointAndFrame()
    {
        CliResult result = CliRunner.Run("rotations", s_kneel, "-f", "json", "--as", "euler", "--space", "world");
        Assert.True(result.ExitCode == 0, result.Stderr);
        using var json = JsonDocument.Parse(result.StdoutBytes);
        BvhData data = BvhParser.ParseFile(s_kneel);
        int joints = data.Skeleton.Joints.Count(j => !j.IsEndSite);
        Assert.Equal(joints, json.RootElement.GetProperty("eulerOrders").GetArrayLength());
        Assert.Equal(data.FrameCount, json.RootElement.GetProperty("frames").GetArrayLength());
        Assert.All(json.RootElement.GetProperty("frames").EnumerateArray(), f => Assert.Equal(joints, f.GetProperty("world").GetArrayLength()));
    }

    [Fact]
    public void Rotations_OutputFile_WrittenAndTheInputRefused()
    {
        string folder = Directory.CreateTempSubdirectory("bvh-rot-").FullName;
        try
        {
            string output = Path.Combine(folder, "kneel.csv");
            CliResult result = CliRunner.Run("rotations", s_kneel, "-f", "csv", "-o", output);
            Assert.True(result.ExitCode == 0, result.Stderr);
            Assert.Equal(CliRunner.Run("rotations", s_kneel, "-f", "csv").Stdout, File.ReadAllText(output));

            string input = Path.Combine(folder, "in.bvh");
            File.Copy(s_kneel, input);
            CliResult same = CliRunner.Run("rotations", input, "-o", input);
            Assert.NotEqual(0, same.ExitCode);
            Assert.Equal(File.ReadAllBytes(s_kneel), File.ReadAllBytes(input));
        }
        finally
        {
            Directory.Delete(folder, recursive: true);
        }
    }

    [Theory]
    [InlineData("--euler-order goes with --as euler", "--euler-order", "ZXY")]
    [InlineData("--quaternion-order goes with --as quaternion", "--as", "matrix", "--quaternion-order", "xyzw")]
    [InlineData("selects only End Sites, which have no rotation", "--joints", "*_End")]
    [InlineData("--joints: no joint 'Hipz'", "--joints", "Hipz")]
    [InlineData("'-t' is an option of", "-t", "add")]
    [InlineData("--as", "--as", "rodrigues")]
    [InlineData("--space", "--space", "global")]
    [InlineData("--euler-order", "--as", "euler", "--euler-order", "ABC")]
    public void Rotations_BadUsage_ExitsTwoNamingTheProblem(string message, params string[] options)
    {
        CliResult result = CliRunner.RunWithInput(s_arm, ["rotations", "-", .. options]);
        Assert.Equal(2, result.ExitCode);
        Assert.Contains(message, result.Stderr, StringComparison.Ordinal);
        Assert.DoesNotContain("   at ", result.Stderr, StringComparison.Ordinal);
        Assert.Empty(result.StdoutBytes);
    }

    [Fact]
    public void Rotations_MalformedFile_ExitsOneWithLineAndColumn()
    {
        CliResult result = CliRunner.RunWithInput(Encoding.UTF8.GetBytes(Arm.Replace("CHANNELS 3 Zrotation", "CHANNELS 4 Zrotation", StringComparison.Ordinal)), "rotations", "-");
        Assert.Equal(1, result.ExitCode);
        Assert.Matches(@"^<stdin>\(\d+,\d+\): error: CHANNELS declares 4 channels but lists 3\n$", result.Stderr.ReplaceLineEndings("\n"));
        Assert.Empty(result.StdoutBytes);
    }
}
