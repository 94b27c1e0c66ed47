using System.Text;
using System.Text.Json;

namespace BvhAnimator.Tests;

/// <summary>--joints LIST: the nodes positions, sample and matrices write.</summary>
public sealed class CliJointsTests
{
    private static string Arm =>
        TestBvh.ThreeJointArm().FrameTime(0.5).Frames([0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [1, 2, 3, 0, 0, 0, 0, 0, 0, 0, 0, 0]).ToString();

    private static readonly string s_kneel = TestPaths.DataFile("opencollar_kneel.bvh");

    private static string[] Times(string command) => command == "sample" ? ["-T", "0.1,0.5"] : [];

    private static CliResult Run(params string[] args) => CliRunner.RunWithInput(Encoding.UTF8.GetBytes(Arm), args);

    [Fact]
    public void Positions_JointsCsv_OnlyTheMatchingRowsInHierarchyOrder()
    {
        CliResult result = Run("positions", "-", "--joints", "*_END,hips", "-f", "csv", "-p", "1");
        Assert.Equal(0, result.ExitCode);
        Assert.Equal(
            """
            frame,time,joint,x,y,z
            0,0.000000,Hips,0.0,0.0,0.0
            0,0.000000,LeftHand_End,1.5,1.0,0.0
            1,0.500000,Hips,1.0,2.0,3.0
            1,0.500000,LeftHand_End,2.5,3.0,3.0

            """,
            result.Stdout);
    }

    [Fact]
    public void Positions_JointsWideCsv_OnlyTheMatchingColumns()
    {
        CliResult result = Run("-", "--joints", "?pine", "-f", "csv", "--layout", "wide", "-p", "1");
        Assert.Equal(0, result.ExitCode);
        Assert.Equal("frame,time,Spine.x,Spine.y,Spine.z\n0,0.000000,0.0,1.0,0.0\n1,0.500000,1.0,3.0,3.0\n", result.Stdout);
    }

    [Fact]
    public void Positions_JointsText_OnlyTheMatchingLines()
    {
        CliResult result = Run("-", "--joints", "lefthand", "--frames", "1", "-p", "1");
        Assert.Equal(0, result.ExitCode);
        Assert.Equal("Frame 1 (t = 0.500000 s)\n  LeftHand      2.0      3.0      3.0\n\n", result.Stdout);
    }

    [Fact]
    public void Positions_JointsJson_ParentsIndexTheKeptNodes()
    {
        CliResult result = Run("-", "--joints", "LeftHand_End,Hips", "-f", "json");
        Assert.Equal(0, result.ExitCode);
        using var json = JsonDocument.Parse(result.StdoutBytes);
        Assert.Equal(["Hips", "LeftHand_End"], json.RootElement.GetProperty("joints").EnumerateArray().Select(j => j.GetString()));
        Assert.Equal([-1, 0], json.RootElement.GetProperty("parents").EnumerateArray().Select(p => p.GetInt32()));
        JsonElement positions = json.RootElement.GetProperty("frames")[1].GetProperty("positions");
        Assert.Equal([2.5, 3.0, 3.0], positions[1].EnumerateArray().Select(v => v.GetDouble()));
    }

    [Fact]
    public void Positions_JointsWithFps_ResampledSubset()
    {
        CliResult result = Run("-", "--joints", "Hips", "--fps", "4", "-f", "csv", "-p", "1");
        Assert.Equal(0, result.ExitCode);
        Assert.Equal("frame,time,joint,x,y,z\n0,0.000000,Hips,0.0,0.0,0.0\n1,0.250000,Hips,0.5,1.0,1.5\n2,0.500000,Hips,1.0,2.0,3.0\n", result.Stdout);
    }

    [Fact]
    public void Sample_Joints_OnlyTheMatchingRows()
    {
        CliResult result = Run("sample", "-", "-T", "0.25", "--joints", "Spine", "-f", "csv", "-p", "1");
        Assert.Equal(0, result.ExitCode);
        Assert.Equal("frame,time,joint,x,y,z\n0,0.250000,Spine,0.5,2.0,1.5\n", result.Stdout);
    }

    [Fact]
    public void Matrices_Joints_OnlyTheMatchingRows()
    {
        CliResult result = Run("matrices", "-", "--joints", "SPINE", "-p", "1", "--frames", "1");
        Assert.Equal(0, result.ExitCode);
        Assert.Equal(
            "frame,time,joint,m11,m12,m13,m14,m21,m22,m23,m24,m31,m32,m33,m34,m41,m42,m43,m44\n1,0.500000,Spine,1.0,0.0,0.0,1.0,0.0,1.0,0.0,3.0,0.0,0.0,1.0,3.0,0.0,0.0,0.0,1.0\n",
            result.Stdout);
    }

    [Theory]
    [InlineData("positions")]
    [InlineData("sample")]
    [InlineData("matrices")]
    public void Joints_NoMatch_UsageErrorWithSuggestion(string command)
    {
        CliResult result = Run([command, "-", "--joints", "Hips,LeftHnad", .. Times(command)]);
        Assert.Equal(2, result.ExitCode);
        Assert.Empty(result.StdoutBytes);
        Assert.Contains("--joints: no joint 'LeftHnad'; did you mean 'LeftHand'?", result.Stderr, StringComparison.Ordinal);
    }

    [Theory]
    [InlineData("Hips,")]
    [InlineData(",")]
    [InlineData("")]
    public void Joints_EmptyName_UsageError(string list)
    {
        CliResult result = Run("-", "--joints", list);
        Assert.Equal(2, result.ExitCode);
        Assert.Contains("empty name", result.Stderr, StringComparison.Ordinal);
    }

    [Theory]
    [InlineData("positions", "text")]
    [InlineData("positions", "csv")]
    [InlineData("positions", "json")]
    [InlineData("sample", "json")]
    [InlineData("matrices", "csv")]
    [InlineData("matrices", "json")]
    public void Joints_Star_BytesAsWithoutIt(string command, string format)
    {
        string[] common = [command, s_kneel, "-f", format, "-j", "4", .. Times(command)];
        CliResult all = CliRunner.Run(common);
        CliResult star = CliRunner.Run([.. common, "--joints", "*"]);
        Assert.Equal(0, all.ExitCode);
        Assert.Equal(all.StdoutBytes, star.StdoutBytes);
    }

    [Fact]
    public void Positions_JointsWideStar_BytesAsWithoutIt()
    {
        CliResult all = CliRunner.Run(s_kneel, "-f", "csv", "--layout", "wide");
        Assert.Equal(all.StdoutBytes, CliRunner.Run(s_kneel, "-f", "csv", "--layout", "wide", "--joints", "*").StdoutBytes);
    }
}
