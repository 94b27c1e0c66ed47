using System.Text.Json;

namespace BvhAnimator.Tests;

/// <summary>info --format json, convert -o -, and the completion scripts.</summary>
public sealed class CliFormatTests
{
    private static string TwoJoints =>
        TestBvh.Arm("Chest", (0, 5.5, 0), (0, 3, 0)).FrameTime(0.04).Frames([0, 0, 0, 0, 0, 0, 0, 0, 0], [1, 0, 0, 0, 0, 90, 0, 0, 0]).ToString();

    private static readonly string s_kneel = TestPaths.DataFile("opencollar_kneel.bvh");

    [Fact]
    public void Info_FormatJson_FollowsTheSchema()
    {
        CliResult result = CliRunner.RunWithInput(System.Text.Encoding.UTF8.GetBytes(TwoJoints), "info", "-", "--format", "json");
        Assert.Equal(0, result.ExitCode);
        using var json = JsonDocument.Parse(result.StdoutBytes);
        JsonElement root = json.RootElement;
        Assert.Equal("<stdin>", root.GetProperty("source").GetString());
        Assert.Equal(2, root.GetProperty("frames").GetInt32());
        Assert.Equal(0.04, root.GetProperty("frameTime").GetDouble());
        JsonElement[] joints = [.. root.GetProperty("joints").EnumerateArray()];
        Assert.Equal(["Hips", "Chest", "Chest_End"], joints.Select(j => j.GetProperty("name").GetString()));
        Assert.Equal([-1, 0, 1], joints.Select(j => j.GetProperty("parent").GetInt32()));
        Assert.Equal([0.0, 5.5, 0.0], joints[1].GetProperty("offset").EnumerateArray().Select(v => v.GetDouble()));
        Assert.Equal(["Zrotation", "Xrotation", "Yrotation"], joints[1].GetProperty("channels").EnumerateArray().Select(c => c.GetString()));
        Assert.Equal([false, false, true], joints.Select(j => j.GetProperty("endSite").GetBoolean()));
        Assert.Equal(0, root.GetProperty("warnings").GetArrayLength());
    }

    [Fact]
    public void Convert_OutputDash_WritesTheBvhToStandardOutput()
    {
        string file = Path.Combine(Path.GetTempPath(), $"bvhanimator-convert-{Guid.NewGuid():N}.bvh");
        try
        {
            Assert.Equal(0, CliRunner.Run("convert", s_kneel, "--scale", "2", "-o", file).ExitCode);
            CliResult result = CliRunner.Run("convert", s_kneel, "--scale", "2", "-o", "-");
            Assert.Equal(0, result.ExitCode);
            Assert.Equal(File.ReadAllBytes(file), result.StdoutBytes);
        }
        finally
        {
            File.Delete(file);
        }
    }

    [Theory]
    [InlineData("positions")]
    [InlineData("info")]
    [InlineData("matrices")]
    [InlineData("sample", "--time", "0")]
    [InlineData("convert", "-o", "-")]
    [InlineData("render", "-o", "-", "-f", "svg")]
    public void Run_EndOfOptions_EveryCommandTakesTheNextArgumentAsAFile(string command, params string[] options)
    {
        CliResult result = CliRunner.Run([command, .. options, "--", "-missing.bvh"]);
        Assert.Equal(1, result.ExitCode);
        Assert.Equal("./-missing.bvh: error: no such file", result.Stderr.Trim());
    }

    [Fact]
    public void Run_ReportForOneInput_DescribesItAndTheOutput()
    {
        string report = Path.Combine(Path.GetTempPath(), $"bvhanimator-report-{Guid.NewGuid():N}.json");
        try
        {
            CliResult result = CliRunner.Run("matrices", s_kneel, "--frames", "0:2", "--report", report);
            Assert.Equal(0, result.ExitCode);
            using var json = JsonDocument.Parse(File.ReadAllBytes(report));
            JsonElement file = Assert.Single(json.RootElement.GetProperty("files").EnumerateArray());
            Assert.Equal(s_kneel, file.GetProperty("input").GetString());
            Assert.Equal("ok", file.GetProperty("status").GetString());
            Assert.Equal(JsonValueKind.Null, file.GetProperty("output").ValueKind);
            Assert.Equal(2, file.GetProperty("frames").GetInt32());
        }
        finally
        {
            File.Delete(report);
        }
    }

    [Theory]
    [InlineData("bash")]
    [InlineData("zsh")]
    [InlineData("pwsh")]
    public void Completion_EveryShell_MentionsEveryOptionAndCommand(string shell)
    {
        CliResult result = CliRunner.Run("completion", shell);
        Assert.Equal(0, result.ExitCode);
        foreach (BvhAnimator.Cli.OptionSpec option in BvhAnimator.Cli.OptionTable.All)
        {
            Assert.All(option.Names, n => Assert.Contains(n, result.Stdout, StringComparison.Ordinal));
        }

        Assert.All(BvhAnimator.Cli.CommandTable.All, c => Assert.Contains(c.Name, result.Stdout, StringComparison.Ordinal));
        Assert.Contains("three-quarter", result.Stdout, StringComparison.Ordinal);
    }

    [Fact]
    public void Completion_UnknownShell_IsAUsageError()
    {
        CliResult result = CliRunner.Run("completion", "fish");
        Assert.Equal(2, result.ExitCode);
        Assert.Contains("completion takes bash, zsh or pwsh, not 'fish'", result.Stderr, StringComparison.Ordinal);
    }

    [BashFact]
    public void Completion_Bash_IsValidBash()
    {
        string script = Path.Combine(Path.GetTempPath(), $"bvhanimator-completion-{Guid.NewGuid():N}.bash");
        try
        {
            File.WriteAllBytes(script, CliRunner.Run("completion", "bash").StdoutBytes);
            using System.Diagnostics.Process bash = System.Diagnostics.Process.Start(new System.Diagnostics.ProcessStartInfo("bash", ["-n", script]) { RedirectStandardError = true })!;
            string errors = bash.StandardError.ReadToEnd();
            bash.WaitForExit();
            Assert.True(bash.ExitCode == 0, errors);
        }
        finally
        {
            File.Delete(script);
        }
    }
}
