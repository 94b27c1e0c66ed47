using System.Xml.Linq;
using BvhAnimator.Rendering;

namespace BvhAnimator.Tests;

/// <summary>The render command and the console polish: suggestions for typos, help with examples.</summary>
public sealed class CliRenderTests
{
    private static readonly string s_kneel = TestPaths.DataFile("opencollar_kneel.bvh");

    [Theory]
    [InlineData("--fromat", "--format")]
    [InlineData("--precison", "--precision")]
    [InlineData("--lenent", "--lenient")]
    public void Run_MistypedOption_SuggestsTheClosest(string typo, string suggestion)
    {
        CliResult result = CliRunner.Run(s_kneel, typo, "1");
        Assert.Equal(2, result.ExitCode);
        Assert.Contains($"unknown option '{typo}'; did you mean '{suggestion}'?", result.Stderr, StringComparison.Ordinal);
    }

    [Fact]
    public void Run_OptionOfAnotherCommand_NamesThatCommandAndSuggestsTheClosest()
    {
        CliResult result = CliRunner.Run(s_kneel, "--frame", "1");
        Assert.Equal(2, result.ExitCode);
        Assert.Contains("'--frame' is an option of render; positions does not take it; did you mean '--frames'?", result.Stderr, StringComparison.Ordinal);
    }

    [Fact]
    public void Convert_OldDecimalsOption_IsUnknownAndSuggestsPrecision()
    {
        CliResult result = CliRunner.Run("convert", s_kneel, "-o", "-", "--decimals", "3");
        Assert.Equal(2, result.ExitCode);
        Assert.Contains("unknown option '--decimals'; did you mean '--precision'?", result.Stderr, StringComparison.Ordinal);
        Assert.Empty(result.StdoutBytes);
    }

    [Theory]
    [InlineData("--precision")]
    [InlineData("-p")]
    public void Convert_PrecisionOption_SetsTheDigitsOfEveryMotionValue(string option)
    {
        CliResult result = CliRunner.Run("convert", s_kneel, "-o", "-", option, "2");
        Assert.True(result.ExitCode == 0, result.Stderr);
        string[] lines = result.Stdout.Split('\n');
        string firstFrame = lines[Array.FindIndex(lines, l => l.StartsWith("Frame Time:", StringComparison.Ordinal)) + 1];
        Assert.All(firstFrame.Split(' ', StringSplitOptions.RemoveEmptyEntries), v => Assert.Matches(@"^-?\d+\.\d\d$", v));
    }

    [Fact]
    public void Run_UnrelatedOption_SuggestsNothing()
    {
        CliResult result = CliRunner.Run(s_kneel, "--zzzzzzzz");
        Assert.Equal(2, result.ExitCode);
        Assert.DoesNotContain("did you mean", result.Stderr, StringComparison.Ordinal);
    }

    [Theory]
    [InlineData("infp", "info")]
    [InlineData("rendr", "render")]
    [InlineData("sampel", "sample")]
    public void Run_MistypedCommand_SuggestsTheCommand(string typo, string command)
    {
        CliResult result = CliRunner.Run(typo, s_kneel);
        Assert.Equal(2, result.ExitCode);
        Assert.Contains($"unknown command '{typo}'; did you mean '{command}'?", result.Stderr, StringComparison.Ordinal);
    }

    [Theory]
    [InlineData("positions")]
    [InlineData("info")]
    [InlineData("sample")]
    [InlineData("matrices")]
    [InlineData("convert")]
    [InlineData("render")]
    public void Help_EveryCommand_HasUsageAndAnExample(string command)
    {
        CliResult result = CliRunner.Run(command, "--help");
        Assert.Equal(0, result.ExitCode);
        Assert.Contains("Usage: bvhanimator", result.Stdout, StringComparison.Ordinal);
        Assert.Contains("Example", result.Stdout, StringComparison.Ordinal);
        Assert.Equal(result.Stdout, CliRunner.Run("help", command).Stdout);
    }

    [Fact]
    public void Render_Svg_WritesAnSvgOfTheFrame()
    {
        string path = Path.Combine(Path.GetTempPath(), $"bvhanimator-render-{Guid.NewGuid():N}.svg");
        try
        {
            CliResult result = CliRunner.Run("render", s_kneel, "--frame", "40", "--view", "side", "--width", "640", "--height", "480", "-o", path);
            Assert.True(result.ExitCode == 0, result.Stderr);
            var svg = XDocument.Load(path);
            Assert.Equal("svg", svg.Root!.Name.LocalName);
            Assert.Equal(640.0, double.Parse(svg.Root.Attribute("width")!.Value, System.Globalization.CultureInfo.InvariantCulture));
            Assert.Equal(
                svg.ToString(),
                XDocument.Parse(SvgRenderer.WriteToString(BvhParser.ParseFile(s_kneel), 40, new SvgRenderOptions { Width = 640, Height = 480, View = SkeletonView.FromPreset(SkeletonViewPreset.Side) })).ToString());
        }
        finally
        {
            File.Delete(path);
        }
    }

    [Theory]
    [InlineData("svg")]
    [InlineData("html")]
    public void Render_SmallestSize_NarrowsTheMarginAndSucceeds(string format)
    {
        string path = Path.Combine(Path.GetTempPath(), $"bvhanimator-render-{Guid.NewGuid():N}.{format}");
        try
        {
            CliResult result = CliRunner.Run("render", s_kneel, "--width", "64", "--height", "64", "-o", path);
            Assert.True(result.ExitCode == 0, result.Stderr);
            Assert.True(new FileInfo(path).Length > 0);
        }
        finally
        {
            File.Delete(path);
        }
    }

    [Fact]
    public void Render_Html_WritesOneSelfContainedPage()
    {
        string path = Path.Combine(Path.GetTempPath(), $"bvhanimator-render-{Guid.NewGuid():N}.html");
        try
        {
            CliResult result = CliRunner.Run("render", s_kneel, "-o", path);
            Assert.True(result.ExitCode == 0, result.Stderr);
            string html = File.ReadAllText(path);
            Assert.Contains("<canvas", html, StringComparison.Ordinal);
            Assert.DoesNotContain("https://", html, StringComparison.Ordinal);
        }
        finally
        {
            File.Delete(path);
        }
    }

    [Theory]
    [InlineData("-o", "pose.png")]
    [InlineData("--frame", "500", "-o", "pose.svg")]
    [InlineData("--view", "under", "-o", "pose.svg")]
    [InlineData("--frame", "3", "-o", "take.html")]
    public void Render_BadUsage_ExitsTwo(params string[] options)
    {
        CliResult result = CliRunner.Run(["render", s_kneel, .. options]);
        Assert.Equal(2, result.ExitCode);
        Assert.StartsWith("bvhanimator: error: ", result.Stderr, StringComparison.Ordinal);
    }
}
