using System.Text.Json;

namespace BvhAnimator.Tests;

/// <summary>Many files and folders on every command: the tree mirrored under -o DIR, collisions refused, failures summarized, reports, shards.</summary>
public sealed class CliBatchTests : IDisposable
{
    private const string Broken = """
        HIERARCHY
        ROOT
        """;

    private readonly string _root = Directory.CreateTempSubdirectory("bvhanimator-batch-").FullName;

    /// <summary>in/a/walk.bvh, in/b/walk.bvh (the same name in two subfolders), in/kneel.bvh and in/bad.bvh (broken).</summary>
    public CliBatchTests()
    {
        Directory.CreateDirectory(Path.Combine(In, "a"));
        Directory.CreateDirectory(Path.Combine(In, "b"));
        File.Copy(TestPaths.DataFile("opencollar_foot-top.bvh"), Path.Combine(In, "a", "walk.bvh"));
        File.Copy(TestPaths.DataFile("dme_cmu_rest_1frame.bvh"), Path.Combine(In, "b", "walk.bvh"));
        File.Copy(TestPaths.DataFile("opencollar_kneel.bvh"), Path.Combine(In, "kneel.bvh"));
        File.WriteAllText(Path.Combine(In, "bad.bvh"), Broken);
    }

    private string In => Path.Combine(_root, "in");

    private string Out => Path.Combine(_root, "out", "new");

    public void Dispose() => Directory.Delete(_root, recursive: true);

    [Fact]
    public void Run_FolderWithoutRecursive_TakesItsOwnFilesAndCreatesTheOutputFolder()
    {
        CliResult result = CliRunner.Run(In, "-f", "csv", "-o", Out);
        Assert.Equal(1, result.ExitCode);
        Assert.Equal(["kneel.csv"], Outputs());
        string[] lines = result.Stderr.ReplaceLineEndings("\n").Trim().Split('\n');
        Assert.Equal($"1 of 2 files written to {Out}; 1 failed:", lines[^2]);
        Assert.StartsWith($"{Path.Combine(In, "bad.bvh")}(2,5): error: ", lines[^1], StringComparison.Ordinal);
    }

    [Fact]
    public void Run_Recursive_MirrorsTheTreeSoEqualNamesDoNotCollide()
    {
        CliResult result = CliRunner.Run(In, "-r", "-f", "csv", "-o", Out);
        Assert.Equal(1, result.ExitCode);
        Assert.Equal([Path.Combine("a", "walk.csv"), Path.Combine("b", "walk.csv"), "kneel.csv"], Outputs());
        Assert.Equal(CliRunner.Run(Path.Combine(In, "b", "walk.bvh"), "-f", "csv").StdoutBytes, File.ReadAllBytes(Path.Combine(Out, "b", "walk.csv")));
        Assert.Contains("3 of 4 files written", result.Stderr, StringComparison.Ordinal);
    }

    [Fact]
    public void Run_TwoFoldersWithTheSameFileName_IsAUsageErrorBeforeAnyWork()
    {
        CliResult result = CliRunner.Run(Path.Combine(In, "a"), Path.Combine(In, "b"), "-o", Out);
        Assert.Equal(2, result.ExitCode);
        Assert.Contains($"two inputs would write the same output '{Path.Combine(Out, "walk.txt")}'", result.Stderr, StringComparison.Ordinal);
        Assert.False(Directory.Exists(Out));
    }

    [Fact]
    public void Run_Quiet_PrintsOnlyTheErrors()
    {
        CliResult result = CliRunner.Run(In, "-r", "-q", "-o", Out);
        Assert.Equal(1, result.ExitCode);
        string line = Assert.Single(result.Stderr.ReplaceLineEndings("\n").Trim().Split('\n'));
        Assert.StartsWith($"{Path.Combine(In, "bad.bvh")}(2,5): error: ", line, StringComparison.Ordinal);
    }

    [Theory]
    [InlineData("info", ".txt")]
    [InlineData("matrices", ".csv")]
    [InlineData("convert", ".bvh")]
    [InlineData("render", ".svg")]
    [InlineData("sample", ".txt", "--time", "0")]
    public void Run_EveryCommandOnAFolder_WritesOneOutputPerInput(string command, string extension, params string[] more)
    {
        CliResult result = CliRunner.Run([command, In, "-r", "-o", Out, .. more]);
        Assert.Equal(1, result.ExitCode);
        Assert.Equal([Path.Combine("a", "walk" + extension), Path.Combine("b", "walk" + extension), "kneel" + extension], Outputs());
        Assert.Contains("bad.bvh(2,5): error: ", result.Stderr, StringComparison.Ordinal);
    }

    [Fact]
    public void Run_Report_DescribesEveryInput()
    {
        string report = Path.Combine(_root, "report.json");
        CliResult result = CliRunner.Run(In, "-r", "-o", Out, "--report", report);
        Assert.Equal(1, result.ExitCode);
        using var json = JsonDocument.Parse(File.ReadAllBytes(report));
        JsonElement[] files = [.. json.RootElement.GetProperty("files").EnumerateArray()];
        Assert.Equal(4, json.RootElement.GetProperty("inputs").GetInt32());
        Assert.Equal(1, json.RootElement.GetProperty("failed").GetInt32());
        JsonElement bad = Assert.Single(files, f => f.GetProperty("status").GetString() == "failed");
        Assert.Equal(Path.Combine(In, "bad.bvh"), bad.GetProperty("input").GetString());
        Assert.StartsWith($"{Path.Combine(In, "bad.bvh")}(2,5): error: ", bad.GetProperty("error").GetString(), StringComparison.Ordinal);
        JsonElement kneel = Assert.Single(files, f => f.GetProperty("input").GetString() == Path.Combine(In, "kneel.bvh"));
        Assert.Equal("ok", kneel.GetProperty("status").GetString());
        Assert.Equal(Path.Combine(Out, "kneel.txt"), kneel.GetProperty("output").GetString());
        Assert.Equal(JsonValueKind.Null, kneel.GetProperty("error").ValueKind);
        Assert.True(kneel.GetProperty("frames").GetInt32() > 0);
        Assert.Equal(kneel.GetProperty("warningCount").GetInt32(), kneel.GetProperty("warnings").GetArrayLength());
    }

    [Fact]
    public void Run_Shards_PartitionTheInputsWhateverTheOrder()
    {
        string more = Directory.CreateDirectory(Path.Combine(_root, "more")).FullName;
        string[] extra = [.. Enumerable.Range(0, 6).Select(i => Path.Combine(more, $"take{i}.bvh"))];
        Array.ForEach(extra, e => File.Copy(TestPaths.DataFile("dme_cmu_rest_1frame.bvh"), e));
        string[] forwardArgs = [In, "-r", .. extra];
        string[] backwardArgs = [.. extra.Reverse(), "-r", In];
        var seen = new List<string>();
        for (int k = 1; k <= 3; k++)
        {
            string[] forward = ShardInputs(k, forwardArgs);
            Assert.Equal(forward.Order(StringComparer.Ordinal), ShardInputs(k, backwardArgs).Order(StringComparer.Ordinal));
            seen.AddRange(forward);
        }

        string[] everything = ShardInputs(1, forwardArgs, shards: 1);
        Assert.Equal(10, everything.Length);
        Assert.Equal(everything.Order(StringComparer.Ordinal), seen.Order(StringComparer.Ordinal));
    }

    private string[] ShardInputs(int k, string[] inputs, int shards = 3)
    {
        string report = Path.Combine(_root, $"shard-{k}-{Guid.NewGuid():N}.json");
        CliResult result = CliRunner.Run(["info", .. inputs, "-o", Path.Combine(_root, $"shard-{Guid.NewGuid():N}"), "--shard", $"{k}/{shards}", "--report", report]);
        Assert.NotEqual(2, result.ExitCode);
        using var json = JsonDocument.Parse(File.ReadAllBytes(report));
        return [.. json.RootElement.GetProperty("files").EnumerateArray().Select(f => f.GetProperty("input").GetString()!)];
    }

    private string[] Outputs() =>
        Directory.Exists(Out) ? [.. Directory.GetFiles(Out, "*", SearchOption.AllDirectories).Select(f => Path.GetRelativePath(Out, f)).Order(StringComparer.Ordinal)] : [];
}
