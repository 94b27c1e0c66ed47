using System.Globalization;
using System.Text.RegularExpressions;
using BvhAnimator.Cli;

namespace BvhAnimator.Tests;

/// <summary>The option table is the command line: what it lists is accepted, what it does not is refused, and help and the CLI guide (src/BvhAnimator.Cli/README.md) say the same.</summary>
public sealed class CliOptionTableTests
{
    private static readonly string s_kneel = TestPaths.DataFile("opencollar_kneel.bvh");

    private static readonly string[] s_commands = [.. OptionTable.FileCommands, OptionTable.Completion];

    [Fact]
    public void Parse_EveryOptionOfTheTable_AcceptedByItsCommandsOnly()
    {
        foreach (OptionSpec option in OptionTable.All)
        {
            foreach (string name in option.Names)
            {
                foreach (string command in s_commands)
                {
                    string[] args = option.TakesValue ? [name, ValidValue(option, command)] : [name];
                    if (option.Commands.Contains(command))
                    {
                        ParsedArgs parsed = OptionParser.Parse(command, args);
                        Assert.True(parsed.Has(option.Name), $"{command} {name}");
                    }
                    else
                    {
                        CliResult result = CliRunner.Run([command, .. args, s_kneel]);
                        Assert.Equal((int)ExitCode.BadUsage, result.ExitCode);
                        string takers = Suggest.JoinAnd(option.Commands);
                        Assert.Contains($"bvhanimator: error: '{name}' is an option of {takers}; {command} does not take it", result.Stderr, StringComparison.Ordinal);
                        Assert.All(option.Commands, c => Assert.Contains(c, takers, StringComparison.Ordinal));
                    }
                }
            }
        }
    }

    [Theory]
    [InlineData("matrices", "--scale", "2", "'--scale' is an option of convert; matrices does not take it")]
    [InlineData("matrices", "--speed", "2", "'--speed' is an option of sample; matrices does not take it")]
    [InlineData("channels", "--precision", "2", "'--precision' is an option of positions, sample, matrices, rotations, convert, concat, retarget and features; channels does not take it")]
    [InlineData("sample", "--frames", "80", "'--frames' is an option of positions, matrices, rotations, channels, convert and features; sample does not take it")]
    [InlineData("channels", "--interpolate", "nearest", "'--interpolate' is an option of positions, sample, matrices, rotations, features, convert and concat; channels does not take it")]
    public void Run_OptionOfAnotherCommand_IsAUsageErrorNamingTheCommandsThatTakeIt(string command, string option, string value, string message)
    {
        CliResult result = CliRunner.Run(command, s_kneel, option, value, "-o", "-");
        Assert.Equal(2, result.ExitCode);
        Assert.StartsWith($"bvhanimator: error: {message}", result.Stderr, StringComparison.Ordinal);
        Assert.Empty(result.StdoutBytes);
    }

    [Fact]
    public void Run_MistypedOption_SuggestsOnlyOptionsOfThatCommand()
    {
        CliResult result = CliRunner.Run("matrices", s_kneel, "--scal", "2");
        Assert.Equal(2, result.ExitCode);
        Assert.Contains("unknown option '--scal'", result.Stderr, StringComparison.Ordinal);
        Assert.DoesNotContain("'--scale'", result.Stderr, StringComparison.Ordinal);
    }

    [Theory]
    [InlineData("5:2")]
    [InlineData("3:3")]
    [InlineData("-2:-5")]
    [InlineData("-100000:-99999")]
    public void Run_EmptyFrameRange_IsAUsageError(string range)
    {
        CliResult result = CliRunner.Run(s_kneel, "--frames", range);
        Assert.Equal(2, result.ExitCode);
        Assert.Contains("selects", result.Stderr, StringComparison.Ordinal);
        Assert.Empty(result.StdoutBytes);
    }

    [Fact]
    public void Run_InterpolateWithoutFps_IsAUsageError()
    {
        CliResult result = CliRunner.Run(s_kneel, "--interpolate", "nearest");
        Assert.Equal(2, result.ExitCode);
        Assert.Contains("--interpolate goes with --fps", result.Stderr, StringComparison.Ordinal);
    }

    [Fact]
    public void Help_EveryCommand_SynopsisEveryOptionAndTwoExamples()
    {
        foreach (CommandSpec command in CommandTable.All)
        {
            string help = CliRunner.Run(command.Name, "--help").Stdout;
            Assert.Equal(help, CliRunner.Run("help", command.Name).Stdout);
            Assert.StartsWith("Usage: " + command.Help.Synopsis[0], help, StringComparison.Ordinal);
            foreach (OptionSpec option in OptionTable.For(command.Name))
            {
                Assert.Contains(option.Synopsis(command.Name), help, StringComparison.Ordinal);
            }

            foreach (OptionSpec option in OptionTable.All.Where(o => !o.Commands.Contains(command.Name)))
            {
                // The whole synopsis, up to the padding or the line's end: --mirror is not --mirror-pairs.
                Assert.All(option.Commands, c => Assert.DoesNotMatch("\n  " + Regex.Escape(option.Synopsis(c)) + "[ \n]", help));
            }

            string examples = help[help.IndexOf("Examples:\n", StringComparison.Ordinal)..];
            Assert.Equal(2, examples.Split('\n').Count(l => l.StartsWith("  ", StringComparison.Ordinal)));
        }
    }

    [Fact]
    public void Help_Main_ListsEveryCommandWithOneLine()
    {
        string help = CliRunner.Run("--help").Stdout;
        foreach (CommandSpec command in CommandTable.All)
        {
            Assert.Contains($"\n  {command.Name.PadRight(12)}{command.Summary}\n", help, StringComparison.Ordinal);
        }
    }

    [Fact]
    public void Help_Positions_ListsFps()
    {
        Assert.Contains("--fps N", CliRunner.Run("help", "positions").Stdout, StringComparison.Ordinal);
        Assert.Contains("--fps N", CliRunner.Run("positions", "--help").Stdout, StringComparison.Ordinal);
    }

    [Fact]
    public void Readme_OptionsTable_IsTheOptionTable()
    {
        string readme = Readmes.Text(Readmes.CliGuide);
        const string Begin = "<!-- options-table -->\n";
        const string End = "<!-- /options-table -->";
        int start = readme.IndexOf(Begin, StringComparison.Ordinal);
        int end = readme.IndexOf(End, StringComparison.Ordinal);
        Assert.True(start >= 0 && end > start, $"{Readmes.CliGuide} has no <!-- options-table --> block");
        string expected = CliRunner.Run("help", CliApp.OptionsTableArgument).Stdout;
        Assert.Equal(HelpText.MarkdownTable(), expected);
        Assert.Equal(expected, readme[(start + Begin.Length)..end]);
    }

    [Theory]
    [InlineData("0/3")]
    [InlineData("4/3")]
    [InlineData("1/0")]
    [InlineData("a/b")]
    [InlineData("1")]
    [InlineData("-1/3")]
    [InlineData("1/3/5")]
    public void Run_BadShard_IsAUsageError(string shard)
    {
        CliResult result = CliRunner.Run(s_kneel, "--shard", shard, "-o", Path.GetTempPath());
        Assert.Equal(2, result.ExitCode);
        Assert.Contains($"--shard takes K/N", result.Stderr, StringComparison.Ordinal);
    }

    private static string ValidValue(OptionSpec option, string command) => option.Kind switch
    {
        OptionKind.Choice => option.ChoicesFor(command)[0],
        OptionKind.Int or OptionKind.Number => Math.Max(option.Range.Min, Math.Min(option.Range.Max, 1)).ToString(CultureInfo.InvariantCulture),
        OptionKind.Scale => "2",
        OptionKind.Times => "0.5",
        OptionKind.Frames => "0:1",
        OptionKind.Shard => "1/2",
        _ => "x",
    };
}
