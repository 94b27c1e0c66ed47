using System.Runtime.Versioning;
using System.Text.Json;

namespace BvhAnimator.Tests;

/// <summary>
/// <c>-r</c> over real trees: each real folder walked once (links that loop or repeat skipped with a warning),
/// FIFOs never opened, unreadable folders reported, the run's own outputs never read. What hung or ran away
/// runs the CLI as a child process under a timeout.
/// </summary>
[UnsupportedOSPlatform("windows")]
public sealed class CliFolderWalkTests : IDisposable
{
    private readonly string _root = Directory.CreateTempSubdirectory("bvhanimator-walk-").FullName;

    public CliFolderWalkTests()
    {
        Directory.CreateDirectory(Path.Combine(In, "a"));
        File.Copy(TestPaths.DataFile("opencollar_kneel.bvh"), Path.Combine(In, "walk.bvh"));
        File.Copy(TestPaths.DataFile("dme_cmu_rest_1frame.bvh"), Path.Combine(In, "a", "x.bvh"));
    }

    private string In => Path.Combine(_root, "in");

    private string Out => Path.Combine(_root, "out");

    public void Dispose()
    {
        CliProcess.Bash($"chmod -R u+rwx '{_root}'");
        Directory.Delete(_root, recursive: true);
    }

    [BashFact]
    public void Run_RecursiveWithLinksThatLoop_WalksEachFolderOnceAndWarns()
    {
        File.CreateSymbolicLink(Path.Combine(In, "l"), ".");
        File.CreateSymbolicLink(Path.Combine(In, "a", "l"), ".");
        File.CreateSymbolicLink(Path.Combine(In, "up"), "..");
        File.CreateSymbolicLink(Path.Combine(In, "z"), "a");

        (int code, _, string stderr) = Timed($"$CLI -r in -o out");

        Assert.True(code == 0, $"exit {code}: {stderr}");
        Assert.Equal([Path.Combine("a", "x.txt"), "walk.txt"], Outputs(Out));
        string[] lines = Lines(stderr);
        Assert.Equal(
            [
                "in/a/l: warning: skipped: it leads back to 'in/a', which holds it (a loop)",
                "in/l: warning: skipped: it leads back to 'in', which holds it (a loop)",
                "in/up: warning: skipped: it leads to a folder that holds 'in' (a loop)",
                "in/z: warning: skipped: the same folder as 'in/a', walked already",
                "2 of 2 files written to out",
            ],
            lines);
    }

    [BashFact]
    public void Run_FifoNamedBvhInAFolder_IsSkippedWithAWarningAndNeverOpened()
    {
        Assert.Equal(0, CliProcess.Bash($"mkfifo '{Path.Combine(In, "pipe.bvh")}'").ExitCode);

        (int code, _, string stderr) = Timed("$CLI in -o out");

        Assert.True(code == 0, $"exit {code}: {stderr}");
        Assert.Equal(["walk.txt"], Outputs(Out));
        Assert.Equal(["in/pipe.bvh: warning: skipped: a FIFO, not a regular file (it is never opened)", "1 of 1 files written to out"], Lines(stderr));
    }

    [UnprivilegedFact]
    public void Run_SubfolderTheUserMayNotRead_IsAFailedInputInTheSummaryReportAndExitCode()
    {
        string secret = Directory.CreateDirectory(Path.Combine(In, "secret")).FullName;
        File.Copy(TestPaths.DataFile("opencollar_kneel.bvh"), Path.Combine(secret, "hidden.bvh"));
        string run = ProcessSupport.UnprivilegedCli(_root);
        Directory.CreateDirectory(Out);
        Assert.Equal(0, CliProcess.Bash($"chmod -R a+rX '{In}' && chmod 000 '{secret}' && chmod 755 '{_root}' && chmod 777 '{Out}'").ExitCode);

        (int code, _, string stderr) = Timed($"{run} -r in -o out/new --report out/report.json");

        Assert.True(code == 1, $"exit {code}: {stderr}");
        Assert.Equal(["2 of 3 files written to out/new; 1 failed:", "in/secret: error: cannot read the folder (permission denied)"], Lines(stderr)[^2..]);
        Assert.Equal([Path.Combine("a", "x.txt"), "walk.txt"], Outputs(Path.Combine(Out, "new")));
        using var report = JsonDocument.Parse(File.ReadAllBytes(Path.Combine(Out, "report.json")));
        JsonElement failed = Assert.Single(report.RootElement.GetProperty("files").EnumerateArray(), f => f.GetProperty("status").GetString() == "failed");
        Assert.Equal("in/secret", failed.GetProperty("input").GetString());
    }

    [BashFact]
    public void Run_OutputFolderInsideTheTree_IsNotWalkedSoARerunWritesTheSameFiles()
    {
        string output = Path.Combine(In, "converted");
        CliResult first = CliRunner.Run("convert", In, "-r", "-o", output);
        CliResult second = CliRunner.Run("convert", In, "-r", "-o", output);

        Assert.Equal(0, first.ExitCode);
        Assert.True(second.ExitCode == 0, second.Stderr);
        Assert.Equal([Path.Combine("a", "x.bvh"), "walk.bvh"], Outputs(output));
        Assert.Equal(Lines(first.Stderr), Lines(second.Stderr));
    }

    [BashFact]
    public void Run_OutputFolderThatIsAnInputFolder_IsAUsageErrorBeforeAnyWork()
    {
        File.CreateSymbolicLink(Path.Combine(_root, "same"), "in");
        string[] before = Outputs(In);

        CliResult direct = CliRunner.Run(In, "-o", In);
        CliResult throughLink = CliRunner.Run("info", In, "-r", "-o", Path.Combine(_root, "same"));

        Assert.Equal(2, direct.ExitCode);
        Assert.StartsWith($"bvhanimator: error: -o '{In}' is the input folder '{In}': a run never reads its own outputs", direct.Stderr, StringComparison.Ordinal);
        Assert.Equal(2, throughLink.ExitCode);
        Assert.Equal(before, Outputs(In));
    }

    [Fact]
    public void Convert_OutputFolderAboveAnInputFolder_WouldReplaceAnotherInputSoIsAUsageError()
    {
        // -r in -o .. mirrors in/a/x.bvh to ../a/x.bvh; with in/a/a/x.bvh, its output is the input in/a/x.bvh.
        Directory.CreateDirectory(Path.Combine(In, "a", "a"));
        File.Copy(TestPaths.DataFile("opencollar_kneel.bvh"), Path.Combine(In, "a", "a", "x.bvh"));
        byte[] other = File.ReadAllBytes(Path.Combine(In, "a", "x.bvh"));

        CliResult result = CliRunner.Run("convert", Path.Combine(In, "a"), "-r", "--scale", "2", "-o", In);

        Assert.Equal(2, result.ExitCode);
        Assert.StartsWith($"bvhanimator: error: the output '{Path.Combine(In, "a", "x.bvh")}' would replace the input '{Path.Combine(In, "a", "x.bvh")}'", result.Stderr, StringComparison.Ordinal);
        Assert.Equal(other, File.ReadAllBytes(Path.Combine(In, "a", "x.bvh")));
    }

    [Fact]
    public void Convert_SeveralInputsIntoTheirOwnFolder_RewritesEachInPlaceAsForOneInput()
    {
        string walk = Path.Combine(In, "walk.bvh");
        string expected = CliRunner.Run("convert", walk, "--scale", "2", "-o", "-").Stdout;

        CliResult result = CliRunner.Run("convert", walk, Path.Combine(In, "a", "x.bvh"), "--scale", "2", "-o", In + "/.");

        Assert.True(result.ExitCode == 0, result.Stderr);
        Assert.Equal(expected, File.ReadAllText(walk));
    }

    [BashFact]
    public void Run_ShardsOverALinkedFolder_PartitionTheRealFilesAndItsWarningOnce()
    {
        for (int i = 0; i < 6; i++)
        {
            File.Copy(TestPaths.DataFile("dme_cmu_rest_1frame.bvh"), Path.Combine(In, "a", $"take{i}.bvh"));
        }

        File.CreateSymbolicLink(Path.Combine(In, "b"), "a");
        var inputs = new List<string>();
        var warnings = new List<string>();
        for (int k = 1; k <= 3; k++)
        {
            string report = Path.Combine(_root, $"report-{k}.json");
            CliResult result = CliRunner.Run("info", In, "-r", "-o", Path.Combine(_root, $"shard-{k}"), "--shard", $"{k}/3", "--report", report);
            Assert.True(result.ExitCode == 0, result.Stderr);
            using var json = JsonDocument.Parse(File.ReadAllBytes(report));
            inputs.AddRange(json.RootElement.GetProperty("files").EnumerateArray().Select(f => f.GetProperty("input").GetString()!));
            warnings.AddRange(json.RootElement.GetProperty("warnings").EnumerateArray().Select(w => w.GetString()!));
        }

        string[] expected = [Path.Combine(In, "walk.bvh"), Path.Combine(In, "a", "x.bvh"), .. Enumerable.Range(0, 6).Select(i => Path.Combine(In, "a", $"take{i}.bvh"))];
        Assert.Equal(expected.Order(StringComparer.Ordinal), inputs.Order(StringComparer.Ordinal));
        Assert.Equal([$"{Path.Combine(In, "b")}: warning: skipped: the same folder as '{Path.Combine(In, "a")}', walked already"], warnings);
    }

    /// <summary>Runs <paramref name="command"/> in the test's folder under a 20 s timeout (exit 124 when it hangs, as the old walk did).</summary>
    private (int Code, string Stdout, string Stderr) Timed(string command) =>
        CliProcess.Bash($"cd '{_root}' && timeout -k 5 20 {command}");

    private static string[] Lines(string text) => text.ReplaceLineEndings("\n").Trim('\n').Split('\n');

    private static string[] Outputs(string folder) =>
        Directory.Exists(folder) ? [.. Directory.GetFiles(folder, "*", SearchOption.AllDirectories).Select(f => Path.GetRelativePath(folder, f)).Order(StringComparer.Ordinal)] : [];
}
