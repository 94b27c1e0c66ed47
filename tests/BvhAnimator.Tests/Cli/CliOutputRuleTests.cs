using System.Text.Json;

namespace BvhAnimator.Tests;

/// <summary>
/// The one output rule on the newer outputs: <c>--report</c> and glTF's <c>.bin</c> never replace an input or another
/// output, binary output never goes to a terminal, every refusal is one line, and echoed values are cut.
/// </summary>
public sealed class CliOutputRuleTests : IDisposable
{
    /// <summary>Three frames 2e38 s apart: the last time, 4e38 s, overflows glTF's float32.</summary>
    private static string TimesOverflowFloat => TimesOverflowFloatTake(TestBvh.OneBone());

    private static string TimesOverflowFloatTake(TestBvh bone) => bone.FrameTime(2e38).Frames([0, 0, 0], [1, 1, 1], [2, 2, 2]).ToString();

    private readonly string _root = Directory.CreateTempSubdirectory("bvhanimator-outrule-").FullName;

    public CliOutputRuleTests()
    {
        File.Copy(TestPaths.DataFile("opencollar_kneel.bvh"), Walk);
        File.WriteAllText(Path.Combine(_root, "broken.bvh"), "HIERARCHY\nROOT\n");
    }

    private string Walk => Path.Combine(_root, "walk.bvh");

    public void Dispose() => Directory.Delete(_root, recursive: true);

    private string At(string name) => Path.Combine(_root, name);

    [Fact]
    public void Report_IsTheInput_IsUsageErrorAndTheInputIsKept()
    {
        byte[] before = File.ReadAllBytes(Walk);
        CliResult result = CliRunner.Run(Walk, "-f", "csv", "-o", At("out.csv"), "--report", Walk);
        Assert.Equal(2, result.ExitCode);
        Assert.Contains($"--report '{Walk}' is the input", result.Stderr, StringComparison.Ordinal);
        Assert.Equal(before, File.ReadAllBytes(Walk));
        Assert.False(File.Exists(At("out.csv")), "the run did its work before refusing");
    }

    [Fact]
    public void Report_IsTheHierarchy_IsUsageErrorAndTheHierarchyIsKept()
    {
        Assert.Equal(0, CliRunner.Run("channels", Walk, "-o", At("table.csv")).ExitCode);
        byte[] before = File.ReadAllBytes(Walk);
        CliResult result = CliRunner.Run("convert", At("table.csv"), "--hierarchy", Walk, "-o", At("new.bvh"), "--report", Walk);
        Assert.Equal(2, result.ExitCode);
        Assert.Equal(before, File.ReadAllBytes(Walk));
        Assert.False(File.Exists(At("new.bvh")));
    }

    [Theory]
    [InlineData("out.csv", "out.csv")]
    [InlineData("out.csv", "./out.csv")]
    [InlineData("sub/../out.csv", "out.csv")]
    public void Report_IsTheOutputFile_IsUsageErrorBeforeAnyWork(string output, string report)
    {
        Directory.CreateDirectory(At("sub"));
        CliResult result = CliRunner.Run(Walk, "-f", "csv", "-o", At(output), "--report", At(report));
        Assert.Equal(2, result.ExitCode);
        Assert.Contains("--report", result.Stderr, StringComparison.Ordinal);
        Assert.Contains("is the output", result.Stderr, StringComparison.Ordinal);
        Assert.False(File.Exists(At("out.csv")));
    }

    [Theory]
    [InlineData("1/2")]
    [InlineData("2/2")]
    public void Report_IsAnInputOfAnyShard_IsUsageErrorAndTheInputIsKept(string shard)
    {
        byte[] before = File.ReadAllBytes(Walk);
        CliResult result = CliRunner.Run(Walk, "--shard", shard, "-o", At("out"), "--report", Walk);
        Assert.Equal(2, result.ExitCode);
        Assert.Equal(before, File.ReadAllBytes(Walk));
    }

    [Fact]
    public void Report_IsALinkToTheExistingOutput_IsUsageErrorAndTheOutputIsKept()
    {
        File.WriteAllText(At("out.csv"), "keep");
        File.CreateSymbolicLink(At("report.json"), At("out.csv"));
        CliResult result = CliRunner.Run(Walk, "-f", "csv", "-o", At("out.csv"), "--report", At("report.json"));
        Assert.Equal(2, result.ExitCode);
        Assert.Equal("keep", File.ReadAllText(At("out.csv")));
    }

    [Fact]
    public void Report_IsAFileTheFolderRunWrites_IsUsageError_ButBesideThemItIsWritten()
    {
        string folder = At("in");
        Directory.CreateDirectory(folder);
        File.Copy(Walk, Path.Combine(folder, "kneel.bvh"));
        string output = At("out");
        CliResult refused = CliRunner.Run(folder, "-o", output, "--report", Path.Combine(output, "kneel.txt"));
        Assert.Equal(2, refused.ExitCode);
        Assert.Contains("is the output", refused.Stderr, StringComparison.Ordinal);
        Assert.False(Directory.Exists(output), "the run did its work before refusing");

        CliResult written = CliRunner.Run(folder, "-o", output, "--report", Path.Combine(output, "report.json"));
        Assert.Equal(0, written.ExitCode);
        using var json = JsonDocument.Parse(File.ReadAllBytes(Path.Combine(output, "report.json")));
        Assert.Equal(1, json.RootElement.GetProperty("inputs").GetInt32());
        Assert.True(File.Exists(Path.Combine(output, "kneel.txt")));
    }

    [Fact]
    public void Report_Dash_IsRefusedWhenTheOutputGoesToStandardOutputToo()
    {
        CliResult refused = CliRunner.Run(Walk, "-f", "csv", "--report", "-");
        Assert.Equal(2, refused.ExitCode);
        Assert.Contains("--report -", refused.Stderr, StringComparison.Ordinal);
        Assert.Empty(refused.StdoutBytes);

        CliResult written = CliRunner.Run(Walk, "-f", "csv", "-o", At("out.csv"), "--report", "-");
        Assert.Equal(0, written.ExitCode);
        using var json = JsonDocument.Parse(written.StdoutBytes);
        Assert.Equal(At("out.csv"), json.RootElement.GetProperty("files")[0].GetProperty("output").GetString());
    }

    [Fact]
    public void Report_Empty_IsUsageErrorNamingReportBeforeAnyWork()
    {
        CliResult result = CliRunner.Run(Walk, "-f", "csv", "-o", At("out.csv"), "--report", "");
        Assert.Equal(2, result.ExitCode);
        Assert.Contains("--report needs a file name", result.Stderr, StringComparison.Ordinal);
        Assert.False(File.Exists(At("out.csv")), "the run did its work before refusing");
    }

    [Fact]
    public void Report_FailedFile_NamesNoOutput()
    {
        string report = At("report.json");
        CliResult result = CliRunner.Run(At("broken.bvh"), "-f", "csv", "-o", At("out.csv"), "--report", report);
        Assert.Equal(1, result.ExitCode);
        using var json = JsonDocument.Parse(File.ReadAllBytes(report));
        JsonElement file = json.RootElement.GetProperty("files")[0];
        Assert.Equal("failed", file.GetProperty("status").GetString());
        Assert.Equal(JsonValueKind.Null, file.GetProperty("output").ValueKind);
        Assert.False(File.Exists(At("out.csv")));
    }

    [Fact]
    public void Bin_OutputEndsInDotBin_IsUsageErrorBeforeAnyWork()
    {
        CliResult result = CliRunner.Run("convert", Walk, "-o", At("x.bin"), "--format", "gltf", "--bin");
        Assert.Equal(2, result.ExitCode);
        Assert.Contains("which is the glTF file itself", result.Stderr, StringComparison.Ordinal);
        Assert.False(File.Exists(At("x.bin")));
    }

    [Fact]
    public void Bin_BufferWouldBeTheReport_IsUsageErrorBeforeAnyWork()
    {
        CliResult result = CliRunner.Run("convert", Walk, "-o", At("walk.gltf"), "--bin", "--report", At("walk.bin"));
        Assert.Equal(2, result.ExitCode);
        Assert.False(File.Exists(At("walk.gltf")));
        Assert.False(File.Exists(At("walk.bin")));
    }

    [Fact]
    public void Bin_OutputIsADevice_IsUsageErrorAndNothingIsCreatedBesideIt()
    {
        const string device = "/dev/null";
        if (!File.Exists(device) || File.Exists(device + ".bin"))
        {
            return; // no /dev/null, or a stray /dev/null.bin this test could not tell from its own
        }

        try
        {
            CliResult result = CliRunner.Run("convert", Walk, "-o", device, "--format", "gltf", "--bin");
            Assert.Equal(2, result.ExitCode);
            Assert.Contains("is not a regular file", result.Stderr, StringComparison.Ordinal);
            Assert.False(File.Exists(device + ".bin"));
        }
        finally
        {
            File.Delete(device + ".bin");
        }
    }

    [Fact]
    public void Bin_OutputIsASymbolicLink_BufferGoesBesideTheTargetNamedAfterIt()
    {
        Directory.CreateDirectory(At("real"));
        File.CreateSymbolicLink(At("link.gltf"), Path.Combine("real", "take.gltf"));
        CliResult result = CliRunner.Run("convert", Walk, "-o", At("link.gltf"), "--bin");
        Assert.Equal(0, result.ExitCode);
        Assert.False(File.Exists(At("link.bin")));
        Assert.True(File.Exists(At(Path.Combine("real", "take.bin"))));
        Assert.NotNull(new FileInfo(At("link.gltf")).LinkTarget);
        using var json = JsonDocument.Parse(File.ReadAllBytes(At(Path.Combine("real", "take.gltf"))));
        Assert.Equal("take.bin", json.RootElement.GetProperty("buffers")[0].GetProperty("uri").GetString());
        GltfTestReader.Load(At(Path.Combine("real", "take.gltf"))); // the buffer resolves where the file really is
    }

    [Theory]
    [InlineData("x.gltf", "--bin")]
    [InlineData("x.glb")]
    [InlineData("x.gltf")]
    public void Convert_GltfTimesOverflowFloat32_IsOneErrorLine(string output, params string[] options)
    {
        File.WriteAllText(At("far.bvh"), TimesOverflowFloat);
        CliResult result = CliRunner.Run(["convert", At("far.bvh"), "-o", At(output), .. options]);
        Assert.Equal(1, result.ExitCode);
        Assert.Equal($"{At("far.bvh")}: error: frame 2's time (4E+38 s) does not fit glTF's float32 (its magnitude exceeds 3.4e38); export fewer frames (--frames)", result.Stderr.TrimEnd());
        Assert.False(File.Exists(At(output)));
    }

    [Theory]
    [InlineData("x.glb")]
    [InlineData("x.gltf", "--bin")]
    public void Convert_GltfWriterRefusesAnOffset_HasTheErrorForm(string output, params string[] options)
    {
        File.WriteAllText(At("offset.bvh"), TimesOverflowFloatTake(TestBvh.Root("Hips", (0, 0, 0), TestBvh.Positions, TestBvh.EndSite(0, 1e39, 0))));
        CliResult result = CliRunner.Run(["convert", At("offset.bvh"), "-o", At(output), .. options]);
        Assert.Equal(1, result.ExitCode);
        Assert.Equal($"{At("offset.bvh")}: error: joint 'Hips_End': an OFFSET does not fit glTF's float32 (its magnitude exceeds 3.4e38)", result.Stderr.TrimEnd());
    }

    [Fact]
    public void FolderRun_OneFileFailsGltf_TheOthersAreWrittenAndTheReportSaysWhich()
    {
        string folder = At("in");
        Directory.CreateDirectory(folder);
        File.Copy(Walk, Path.Combine(folder, "kneel.bvh"));
        File.WriteAllText(Path.Combine(folder, "far.bvh"), TimesOverflowFloat);
        string output = At("out");
        string report = At("report.json");
        CliResult result = CliRunner.Run("convert", folder, "-o", output, "--format", "gltf", "--bin", "--report", report);
        Assert.Equal(1, result.ExitCode);
        Assert.True(File.Exists(Path.Combine(output, "kneel.gltf")));
        Assert.True(File.Exists(Path.Combine(output, "kneel.bin")));
        Assert.False(File.Exists(Path.Combine(output, "far.gltf")));
        Assert.Contains($"{Path.Combine(folder, "far.bvh")}: error: frame 2's time", result.Stderr, StringComparison.Ordinal);
        using var json = JsonDocument.Parse(File.ReadAllBytes(report));
        JsonElement[] files = [.. json.RootElement.GetProperty("files").EnumerateArray()];
        JsonElement far = files.Single(f => f.GetProperty("input").GetString()!.EndsWith("far.bvh", StringComparison.Ordinal));
        Assert.Equal("failed", far.GetProperty("status").GetString());
        Assert.Equal(JsonValueKind.Null, far.GetProperty("output").ValueKind);
        JsonElement kneel = files.Single(f => f.GetProperty("input").GetString()!.EndsWith("kneel.bvh", StringComparison.Ordinal));
        Assert.Equal(Path.Combine(output, "kneel.gltf"), kneel.GetProperty("output").GetString());
    }

    [Theory]
    [InlineData("--joints")]
    [InlineData("--format")]
    [InlineData("--shard")]
    [InlineData("--frames")]
    [InlineData("--fps")]
    [InlineData("-p")]
    [InlineData("--translation")]
    public void Options_LongValue_IsEchoedCutTo40Characters(string option)
    {
        string value = "Q" + new string('x', 9_999);
        CliResult result = CliRunner.Run(Walk, option, value);
        Assert.Equal(2, result.ExitCode);
        Assert.Contains("'Q" + new string('x', 39) + "...'", result.Stderr, StringComparison.Ordinal);
        Assert.DoesNotContain(new string('x', 41), result.Stderr, StringComparison.Ordinal);
    }

    [Fact]
    public void Options_UnknownLongOptionAndCommand_AreEchoedCut()
    {
        CliResult option = CliRunner.Run(Walk, "--" + new string('y', 5_000));
        Assert.Equal(2, option.ExitCode);
        Assert.DoesNotContain(new string('y', 41), option.Stderr, StringComparison.Ordinal);
        CliResult command = CliRunner.Run("help", new string('z', 5_000));
        Assert.Equal(2, command.ExitCode);
        Assert.DoesNotContain(new string('z', 41), command.Stderr, StringComparison.Ordinal);
    }

    [Fact]
    public void Options_CutFallsInASurrogatePair_KeepsThePairWhole()
    {
        string value = new string('a', 39) + "\U0001F600" + "tail";
        CliResult result = CliRunner.Run(Walk, "--format", value);
        Assert.Equal(2, result.ExitCode);
        Assert.Contains("'" + new string('a', 39) + "...'", result.Stderr, StringComparison.Ordinal);
        Assert.DoesNotContain("tail", result.Stderr, StringComparison.Ordinal);
    }

    [TerminalFact]
    public void Binary_ToATerminalByAnyName_IsUsageError()
    {
        string walk = Walk;
        string[] commands =
        [
            $"'{walk}' -f npy -o /dev/stdout",
            $"'{walk}' -f npy -o /dev/tty",
            $"'{walk}' -f npz -o /dev/fd/1",
            $"rotations '{walk}' -f npz -o /dev/tty",
            $"convert '{walk}' -o /dev/tty --format glb",
            $"convert '{walk}' -o /dev/stdout --format glb",
        ];
        foreach (string command in commands)
        {
            (int code, string stdout, _) = CliProcess.Bash($"script -qec \"$CLI {command}; echo exit=\\$?\" /dev/null");
            Assert.True(stdout.Contains("exit=2", StringComparison.Ordinal), $"{command}: {stdout[..Math.Min(300, stdout.Length)]} (exit {code})");
            Assert.Contains("is binary and", stdout, StringComparison.Ordinal);
            Assert.Contains("is a terminal", stdout, StringComparison.Ordinal);
        }
    }
}
