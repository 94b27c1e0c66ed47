using System.Globalization;
using System.Text.RegularExpressions;

namespace BvhAnimator.Tests;

/// <summary>Keeps the READMEs' examples true: their commands print what they show, and the library code is the code the tests run.</summary>
public sealed partial class ReadmeTests
{
    private const string CommandPrefix = "$ dotnet run --project src/BvhAnimator.Cli -- ";

    private static readonly string[] s_commandBlocks = ["text", "csv", "info", "sample", "matrices", "rotations", "rotations-euler", "rotations-6d", "rotations-axis-angle", "channels", "root-relative", "remove-joints", "rotations-fps"];

    /// <summary>The blocks whose command <see cref="Readme_CommandExample_PrintsWhatTheReadmeShows"/> runs.</summary>
    public static TheoryData<string> CommandBlocks => [.. s_commandBlocks];

    /// <summary>Every block a test of this class reads: the READMEs hold these and no other (<c>DocsTests</c>).</summary>
    public static readonly string[] TestedBlocks =
    [
        .. s_commandBlocks,
        "library", "library-output", "numpy-python", "numpy-output", "rotations-numpy-python", "rotations-numpy-output",
        "ml-python", "ml-output",
    ];

    [Theory]
    [MemberData(nameof(CommandBlocks))]
    public void Readme_CommandExample_PrintsWhatTheReadmeShows(string name)
    {
        string[] block = Block(name);
        Assert.StartsWith(CommandPrefix, block[0], StringComparison.Ordinal);
        string command = block[0][CommandPrefix.Length..];
        int? head = null;
        Match pipe = HeadPipe().Match(command);
        if (pipe.Success)
        {
            head = int.Parse(pipe.Groups[1].Value, CultureInfo.InvariantCulture);
            command = command[..pipe.Index];
        }

        // The README's paths are relative to the clone: run there as a process, leaving this process's
        // current folder alone (other tests run beside this one).
        string[] args = command.Split(' ', StringSplitOptions.RemoveEmptyEntries);
        (int exitCode, string stdout, string stderr) = CliProcess.Run(TestPaths.RepoRoot, args);

        Assert.True(exitCode == 0, stderr);
        string[] lines = stdout.ReplaceLineEndings("\n").Split('\n');
        string[] expected = block[1..];
        Assert.Equal(expected, head is int n ? lines[..n] : lines[..expected.Length]);
    }

    [Fact]
    public void Readme_LibraryExample_IsTheCodeTheTestsRun()
    {
        string source = File.ReadAllText(Path.Combine(TestPaths.RepoRoot, "tests", "BvhAnimator.Tests", "Docs", "ReadmeExample.cs")).ReplaceLineEndings("\n");
        int begin = source.IndexOf("// README begin\n", StringComparison.Ordinal) + "// README begin\n".Length;
        int end = source.IndexOf("    // README end", StringComparison.Ordinal);
        string[] code = [.. source[begin..end].TrimEnd('\n').Split('\n').Select(l => l.Length >= 4 ? l[4..] : l.TrimStart())];
        Assert.Equal(code, Block("library"));
    }

    [Fact]
    public void Readme_LibraryExample_PrintsWhatTheReadmeShows()
    {
        using var output = new StringWriter(CultureInfo.InvariantCulture) { NewLine = "\n" };
        ReadmeExample.PrintHeadPath(TestPaths.DataFile("opencollar_kneel.bvh"), output);
        Assert.Equal(Block("library-output"), output.ToString().TrimEnd('\n').Split('\n'));
    }

    [NumpyFact]
    public void Readme_NumpySnippet_PrintsWhatTheReadmeShows() =>
        RunNumpySnippet("$ dotnet run --project src/BvhAnimator.Cli -- data/bvh/opencollar_kneel.bvh -f npz -o kneel.npz", "numpy");

    [NumpyFact]
    public void Readme_RotationsNumpySnippet_PrintsWhatTheReadmeShows() =>
        RunNumpySnippet("$ dotnet run --project src/BvhAnimator.Cli -- rotations data/bvh/opencollar_kneel.bvh --as euler --space both --frames 10: -f npz -o kneel-rotations.npz", "rotations-numpy");

    [NumpyFact]
    public void Readme_MachineLearningSnippet_PrintsWhatTheReadmeShows() =>
        RunNumpySnippet("$ dotnet run --project src/BvhAnimator.Cli -- features data/bvh/opencollar_kneel.bvh data/bvh/opencollar_foot-top.bvh --fps 30 -o feats", "ml");

    [Fact]
    public void Readme_TestCommand_IsWhatCiRuns()
    {
        Assert.Contains("$ dotnet test BvhAnimator.sln", Readmes.Text("README.md"), StringComparison.Ordinal);
        string ci = File.ReadAllText(Path.Combine(TestPaths.RepoRoot, ".ci", "run"));
        Assert.Contains("dotnet test BvhAnimator.sln", ci, StringComparison.Ordinal);
    }

    /// <summary>
    /// Runs the README's <paramref name="command"/> (its last argument, the .npz, in a temporary folder), then the
    /// Python of block <c>NAME-python</c> there; it must print block <c>NAME-output</c>.
    /// </summary>
    private static void RunNumpySnippet(string command, string name)
    {
        Assert.Contains(command, Readmes.Text(Readmes.Holding(name + "-python")), StringComparison.Ordinal);
        string folder = Directory.CreateTempSubdirectory("bvhanimator-readme-").FullName;
        try
        {
            string[] words = command[CommandPrefix.Length..].Split(' ');
            string[] args = [.. words[..^1], Path.Combine(folder, words[^1])];
            (int exitCode, _, string stderr) = CliProcess.Run(TestPaths.RepoRoot, args);
            Assert.True(exitCode == 0, stderr);
            string output = Numpy.RunIn(folder, string.Join('\n', Block(name + "-python")));
            Assert.Equal(Block(name + "-output"), output.ReplaceLineEndings("\n").TrimEnd('\n').Split('\n'));
        }
        finally
        {
            Directory.Delete(folder, recursive: true);
        }
    }

    private static string[] Block(string name) => Readmes.Block(name);

    [GeneratedRegex(@"\s*\|\s*head\s+-(\d+)\s*$")]
    private static partial Regex HeadPipe();
}
