using System.Globalization;
using System.Text;
using System.Text.Json;

namespace BvhAnimator.Tests;

/// <summary>The command-line program, run in-process: formats, options, exit codes and cultures.</summary>
public sealed class CliTests
{
    private static readonly string s_footTop = TestPaths.DataFile("opencollar_foot-top.bvh");
    private static readonly string s_kneel = TestPaths.DataFile("opencollar_kneel.bvh");

    private static string SixChannelJoint => SixChannelJointTake().ToString();

    private static TestBvh SixChannelJointTake() =>
        TestBvh.Root("Hips", (1, 2, 3), TestBvh.PositionsZxy, TestBvh.Joint("Spine", (0, 5, 0), TestBvh.PositionsZxy, TestBvh.EndSite(0, 1, 0)))
            .FrameTime(0.5)
            .Frames([10, 20, 30, 0, 0, 0, 0, 5, 0, 0, 0, 0], [11, 20, 30, 0, 0, 0, 0, 5, 0, 0, 0, 0]);

    [Fact]
    public void Run_CsvFormat_WritesHeaderAndOneRowPerNodePerFrame()
    {
        CliResult result = CliRunner.Run(s_footTop, "--format", "csv");
        Assert.Equal(0, result.ExitCode);
        BvhData data = BvhParser.ParseFile(s_footTop);
        string[] lines = result.Stdout.Split('\n', StringSplitOptions.RemoveEmptyEntries);
        Assert.Equal("frame,time,joint,x,y,z", lines[0]);
        Assert.Equal(1 + (data.FrameCount * data.Skeleton.Joints.Count), lines.Length);
        Assert.StartsWith("1,0.033333,hip,", lines[1 + data.Skeleton.Joints.Count], StringComparison.Ordinal);
        Assert.Equal("", result.Stderr);
    }

    [Fact]
    public void Run_TextFormat_WritesAlignedBlockPerFrame()
    {
        CliResult result = CliRunner.Run(s_footTop);
        Assert.Equal(0, result.ExitCode);
        string[] lines = result.Stdout.Split('\n');
        Assert.Equal("Frame 0 (t = 0.000000 s)", lines[0]);
        Assert.Contains("Frame 1 (t = 0.033333 s)", lines);

        // Every node line of a block has the same length: names padded, numbers right-aligned.
        int nodes = BvhParser.ParseFile(s_footTop).Skeleton.Joints.Count;
        Assert.Single(lines.Skip(1).Take(nodes).Select(l => l.Length).Distinct());
        Assert.StartsWith("  hip ", lines[1], StringComparison.Ordinal);
    }

    [Fact]
    public void Run_JsonFormat_IsOneDocumentWithNamesOnceAndPositions()
    {
        CliResult result = CliRunner.Run(s_kneel, "--format", "json", "--frames", "3:5");
        Assert.Equal(0, result.ExitCode);
        using var json = JsonDocument.Parse(result.StdoutBytes);
        JsonElement root = json.RootElement;
        BvhData data = BvhParser.ParseFile(s_kneel);
        Assert.Equal(s_kneel, root.GetProperty("source").GetString());
        Assert.Equal(data.FrameTime, root.GetProperty("frameTime").GetDouble());
        Assert.Equal(data.Skeleton.Joints.Select(j => j.Name), root.GetProperty("joints").EnumerateArray().Select(e => e.GetString()!));
        Assert.Equal(data.Skeleton.Joints.Select(j => j.Parent?.Index ?? -1), root.GetProperty("parents").EnumerateArray().Select(e => e.GetInt32()));
        JsonElement[] frames = [.. root.GetProperty("frames").EnumerateArray()];
        Assert.Equal([3, 4], frames.Select(f => f.GetProperty("frame").GetInt32()));

        var fk = new ForwardKinematics(data.Skeleton);
        var positions = new Vector3d[fk.NodeCount];
        fk.ComputePositions(data.GetFrame(4), positions);
        JsonElement[] rows = [.. frames[1].GetProperty("positions").EnumerateArray()];
        Assert.Equal(positions.Length, rows.Length);
        for (int i = 0; i < rows.Length; i++)
        {
            var got = new Vector3d(rows[i][0].GetDouble(), rows[i][1].GetDouble(), rows[i][2].GetDouble());
            Approx.Equal(positions[i], got, 5e-7, $"frame 4, {data.Skeleton.Joints[i].Name}");
        }
    }

    [Theory]
    [InlineData("0:3", 0, 3)]
    [InlineData("85:", 85, 89)]
    [InlineData(":2", 0, 2)]
    [InlineData("7", 7, 8)]
    [InlineData("-2:", 87, 89)]
    [InlineData("-1", 88, 89)]
    [InlineData("80:1000", 80, 89)]
    public void Run_FramesOption_SelectsZeroBasedEndExclusiveRange(string range, int first, int endExclusive)
    {
        CliResult result = CliRunner.Run(s_kneel, "--format", "csv", "--frames", range);
        Assert.Equal(0, result.ExitCode);
        int[] frames = [.. result.Stdout.Split('\n', StringSplitOptions.RemoveEmptyEntries).Skip(1)
            .Select(l => int.Parse(l[..l.IndexOf(',', StringComparison.Ordinal)], CultureInfo.InvariantCulture)).Distinct()];
        Assert.Equal(Enumerable.Range(first, endExclusive - first), frames);
    }

    [Theory]
    [InlineData("89")]
    [InlineData("-90")]
    [InlineData("100:")]
    [InlineData("a:b")]
    [InlineData("1:2:3")]
    public void Run_BadFramesOption_ExitsWithUsageError(string range)
    {
        CliResult result = CliRunner.Run(s_kneel, "--frames", range);
        Assert.Equal(2, result.ExitCode);
        Assert.Contains("--frames", result.Stderr, StringComparison.Ordinal);
        Assert.Contains("--help", result.Stderr, StringComparison.Ordinal);
        Assert.Empty(result.StdoutBytes);
    }

    [Fact]
    public void Run_TranslationOption_ReplaceAndAddDifferByOffsets()
    {
        string path = WriteTemp(SixChannelJoint);
        try
        {
            // Replace: Hips = (10,20,30), Spine = Hips + (0,5,0); add: Hips = (11,22,33), Spine = Hips + (0,10,0).
            string replace = CliRunner.Run(path, "--format", "csv", "--frames", "0", "--translation", "replace").Stdout;
            string add = CliRunner.Run(path, "--format", "csv", "--frames", "0", "-t", "add").Stdout;
            Assert.Contains("0,0.000000,Hips,10.000000,20.000000,30.000000\n", replace, StringComparison.Ordinal);
            Assert.Contains("0,0.000000,Spine,10.000000,25.000000,30.000000\n", replace, StringComparison.Ordinal);
            Assert.Contains("0,0.000000,Hips,11.000000,22.000000,33.000000\n", add, StringComparison.Ordinal);
            Assert.Contains("0,0.000000,Spine,11.000000,32.000000,33.000000\n", add, StringComparison.Ordinal);
            Assert.Contains("0,0.000000,Spine_End,11.000000,33.000000,33.000000\n", add, StringComparison.Ordinal);
        }
        finally
        {
            File.Delete(path);
        }
    }

    [Theory]
    [InlineData("0", "0,0.000000,hip,0,44,0")]
    [InlineData("2", "0,0.000000,hip,0.00,43.53,0.00")]
    [InlineData("9", "0,0.000000000,hip,0.000000000,43.528519000,0.000000000")]
    public void Run_PrecisionOption_SetsDecimals(string precision, string firstRow)
    {
        CliResult result = CliRunner.Run(s_footTop, "--format=csv", "--frames", "0", "--precision", precision);
        Assert.Equal(0, result.ExitCode);
        Assert.Equal(firstRow, result.Stdout.Split('\n')[1]);
    }

    [Fact]
    public void Run_OutputOption_WritesFileAndNothingToStdout()
    {
        string dir = Directory.CreateTempSubdirectory("bvhanimator-").FullName;
        try
        {
            string output = Path.Combine(dir, "out.csv");
            CliResult result = CliRunner.Run(s_footTop, "-f", "csv", "-o", output);
            Assert.Equal(0, result.ExitCode);
            Assert.Empty(result.StdoutBytes);
            Assert.Equal(CliRunner.Run(s_footTop, "-f", "csv").StdoutBytes, File.ReadAllBytes(output));
            Assert.Equal(["out.csv"], Directory.GetFiles(dir).Select(Path.GetFileName));
        }
        finally
        {
            Directory.Delete(dir, recursive: true);
        }
    }

    [Fact]
    public void Run_OutputOptionOnBadInput_LeavesExistingFileUntouched()
    {
        string dir = Directory.CreateTempSubdirectory("bvhanimator-").FullName;
        try
        {
            string bad = Path.Combine(dir, "bad.bvh");
            File.WriteAllText(bad, SixChannelJoint.Replace("11 20 30", "11 20 x", StringComparison.Ordinal));
            string output = Path.Combine(dir, "out.csv");
            File.WriteAllText(output, "precious");
            CliResult result = CliRunner.Run(bad, "-f", "csv", "-o", output);
            Assert.Equal(1, result.ExitCode);
            Assert.Equal("precious", File.ReadAllText(output));
            Assert.Equal(2, Directory.GetFiles(dir).Length);
        }
        finally
        {
            Directory.Delete(dir, recursive: true);
        }
    }

    [Fact]
    public void Run_OutputFolderMissing_ExitsWithInputError()
    {
        CliResult result = CliRunner.Run(s_footTop, "-o", Path.Combine(Path.GetTempPath(), "no-such-folder-" + Guid.NewGuid(), "x.csv"));
        Assert.Equal(1, result.ExitCode);
        Assert.Contains("does not exist", result.Stderr, StringComparison.Ordinal);
    }

    [Fact]
    public void Run_DashInput_ReadsStandardInput()
    {
        CliResult fromStdin = CliRunner.RunWithInput(File.ReadAllBytes(s_footTop), "-", "--format", "csv");
        Assert.Equal(0, fromStdin.ExitCode);
        Assert.Equal(CliRunner.Run(s_footTop, "--format", "csv").Stdout, fromStdin.Stdout);
    }

    [Fact]
    public void Run_MalformedFile_ExitsOneWithOneLineMessage()
    {
        string path = WriteTemp(SixChannelJoint.Replace("CHANNELS 6 Xposition", "CHANNELS 5 Xposition", StringComparison.Ordinal));
        try
        {
            CliResult result = CliRunner.Run(path);
            Assert.Equal(1, result.ExitCode);
            Assert.Equal($"{path}(5,12): error: CHANNELS declares 5 channels but lists 6\n", result.Stderr.ReplaceLineEndings("\n"));
            Assert.Empty(result.StdoutBytes);
        }
        finally
        {
            File.Delete(path);
        }
    }

    [Fact]
    public void Run_MissingFile_ExitsOneWithoutStackTrace()
    {
        CliResult result = CliRunner.Run("no-such-file.bvh");
        Assert.Equal(1, result.ExitCode);
        Assert.Equal("no-such-file.bvh: error: no such file", result.Stderr.Trim());
    }

    [Fact]
    public void Run_FolderWithoutBvhFiles_ExitsOne()
    {
        CliResult result = CliRunner.Run(TestPaths.DataDir, "-o", Path.GetTempPath());
        Assert.Equal(1, result.ExitCode);
        Assert.Equal($"{TestPaths.DataDir}: error: the folder holds no .bvh files", result.Stderr.Trim());
    }

    [Fact]
    public void Info_FolderWithoutOutputFolder_IsAUsageError()
    {
        CliResult result = CliRunner.Run("info", Path.GetDirectoryName(s_kneel)!);
        Assert.Equal(2, result.ExitCode);
        Assert.Contains("inputs need -o FOLDER", result.Stderr, StringComparison.Ordinal);
    }

    [Theory]
    [InlineData("--bogus")]
    [InlineData("--format", "xml")]
    [InlineData("--precision", "16")]
    [InlineData("--translation", "sideways")]
    [InlineData("--format")]
    public void Run_BadUsage_ExitsTwoAndPointsToHelp(params string[] options)
    {
        CliResult result = CliRunner.Run([s_footTop, .. options]);
        Assert.Equal(2, result.ExitCode);
        Assert.StartsWith("bvhanimator: error: ", result.Stderr, StringComparison.Ordinal);
        Assert.Contains("Try 'bvhanimator --help'", result.Stderr, StringComparison.Ordinal);
    }

    [Fact]
    public void Run_NoArguments_ExitsTwo()
    {
        Assert.Equal(2, CliRunner.Run().ExitCode);
        Assert.Equal(2, CliRunner.Run("info").ExitCode);
    }

    [Fact]
    public void Run_Help_PrintsUsageAndExitsZero()
    {
        foreach (string[] args in new[] { ["--help"], ["-h"], ["help", "info"], ["info", "--help"], new[] { s_footTop, "--help" } })
        {
            CliResult result = CliRunner.Run(args);
            Assert.Equal(0, result.ExitCode);
            Assert.Contains("Usage", result.Stdout, StringComparison.Ordinal);
            Assert.Contains("Example", result.Stdout, StringComparison.Ordinal);
        }
    }

    [Fact]
    public void Run_Version_PrintsSemanticVersion()
    {
        CliResult result = CliRunner.Run("--version");
        Assert.Equal(0, result.ExitCode);
        Assert.Matches(@"^bvhanimator \d+\.\d+\.\d+", result.Stdout);
    }

    [Fact]
    public void Run_Info_PrintsTreeCountsAndTranslationNote()
    {
        string path = WriteTemp(SixChannelJoint);
        try
        {
            CliResult result = CliRunner.Run("info", path);
            Assert.Equal(0, result.ExitCode);
            string text = result.Stdout;
            Assert.Contains("Frames:      2\n", text, StringComparison.Ordinal);
            Assert.Contains("Frame time:  0.5 s (2 fps)\n", text, StringComparison.Ordinal);
            Assert.Contains("Duration:    1 s\n", text, StringComparison.Ordinal);
            Assert.Contains("Joints:      2 + 1 End Sites, 1 root\n", text, StringComparison.Ordinal);
            Assert.Contains("ROOT Hips  offset (1, 2, 3)  channels Xposition Yposition Zposition Zrotation Xrotation Yrotation\n", text, StringComparison.Ordinal);
            Assert.Contains("\n  JOINT Spine  offset (0, 5, 0)  channels ", text, StringComparison.Ordinal);
            Assert.Contains("\n    End Site Spine_End  offset (0, 1, 0)\n", text, StringComparison.Ordinal);
            Assert.Contains("Note: 2 joints have position channels and a non-zero OFFSET (Hips, Spine)", text, StringComparison.Ordinal);
        }
        finally
        {
            File.Delete(path);
        }
    }

    [Fact]
    public void Run_InfoOnFileWithoutPositionOffsets_HasNoNote()
    {
        CliResult result = CliRunner.Run("info", s_kneel);
        Assert.Equal(0, result.ExitCode);
        Assert.DoesNotContain("Note:", result.Stdout, StringComparison.Ordinal);
    }

    [Fact]
    public void Run_ExtraDataLines_WarnsOnStderrAndSucceeds()
    {
        string path = WriteTemp(SixChannelJointTake().Frame(12, 20, 30, 0, 0, 0, 0, 5, 0, 0, 0, 0).Declaring(2).ToString());
        try
        {
            CliResult result = CliRunner.Run(path, "-f", "csv");
            Assert.Equal(0, result.ExitCode);
            Assert.Equal($"{path}(21,1): warning: 1 more line after the 2 frames that Frames: declares; ignored", result.Stderr.Trim());
            Assert.DoesNotContain("\n2,", result.Stdout, StringComparison.Ordinal);
        }
        finally
        {
            File.Delete(path);
        }
    }

    [Theory]
    [InlineData("de-DE")]
    [InlineData("fr-FR")]
    [InlineData("tr-TR")]
    public void Run_CommaDecimalCulture_GivesByteIdenticalOutput(string culture)
    {
        foreach (string format in new[] { "text", "csv", "json" })
        {
            byte[] invariant = CliRunner.RunInCulture("", s_kneel, "--format", format).StdoutBytes;
            byte[] local = CliRunner.RunInCulture(culture, s_kneel, "--format", format).StdoutBytes;
            Assert.True(invariant.AsSpan().SequenceEqual(local), $"{format} output differs under {culture}");
        }

        Assert.Equal(CliRunner.RunInCulture("", "info", s_kneel).Stdout, CliRunner.RunInCulture(culture, "info", s_kneel).Stdout);
    }

    [Fact]
    public void Run_WideLayout_WritesOneRowPerFrame()
    {
        CliResult result = CliRunner.Run(s_footTop, "--format", "csv", "--layout", "wide", "--precision", "2");
        Assert.Equal(0, result.ExitCode);
        string[] lines = result.Stdout.Split('\n', StringSplitOptions.RemoveEmptyEntries);
        BvhData data = BvhParser.ParseFile(s_footTop);
        Assert.Equal(1 + data.FrameCount, lines.Length);
        Assert.StartsWith("frame,time,hip.x,hip.y,hip.z,abdomen.x,", lines[0], StringComparison.Ordinal);
        Assert.StartsWith("0,0.000000,0.00,43.53,0.00,0.00,46.95,0.00,", lines[1], StringComparison.Ordinal);
        Assert.Equal(2 + (3 * data.Skeleton.Joints.Count), lines[1].Split(',').Length);
    }

    [Fact]
    public void Run_WideLayoutWithoutCsv_IsAUsageError()
    {
        Assert.Equal(2, CliRunner.Run(s_footTop, "--layout", "wide").ExitCode);
        Assert.Equal(2, CliRunner.Run(s_footTop, "-f", "csv", "--layout", "tall").ExitCode);
    }

    [Theory]
    [InlineData("1")]
    [InlineData("2")]
    [InlineData("3")]
    public void Run_ThreadsOption_GivesTheSameBytes(string threads)
    {
        byte[] expected = CliRunner.Run(s_kneel, "-f", "csv", "-j", "1").StdoutBytes;
        Assert.Equal(expected, CliRunner.Run(s_kneel, "-f", "csv", "--threads", threads).StdoutBytes);
    }

    [Fact]
    public void Run_SeveralInputsAndAFolder_WriteOneOutputEachInTheOutputFolder()
    {
        string dir = Directory.CreateTempSubdirectory("bvhanimator-many-").FullName;
        try
        {
            string inputs = Path.Combine(dir, "in");
            string outputs = Path.Combine(dir, "out");
            Directory.CreateDirectory(inputs);
            Directory.CreateDirectory(outputs);
            File.Copy(s_footTop, Path.Combine(inputs, "a.bvh"));
            File.Copy(s_kneel, Path.Combine(inputs, "b.BVH"));
            File.WriteAllText(Path.Combine(inputs, "notes.txt"), "not a BVH file");
            File.WriteAllText(Path.Combine(inputs, "bad.bvh"), "HIERARCHY\nROOT\n");

            CliResult result = CliRunner.Run(inputs, TestPaths.DataFile("dme_cmu_rest_1frame.bvh"), "-f", "csv", "-o", outputs);
            Assert.Equal(1, result.ExitCode);
            Assert.Contains("bad.bvh(2,5): error: ROOT needs a name on the same line", result.Stderr, StringComparison.Ordinal);
            Assert.EndsWith($"3 of 4 files written to {outputs}; 1 failed:\n{Path.Combine(inputs, "bad.bvh")}(2,5): error: ROOT needs a name on the same line", result.Stderr.Trim().ReplaceLineEndings("\n"), StringComparison.Ordinal);
            Assert.Equal(["a.csv", "b.csv", "dme_cmu_rest_1frame.csv"], Directory.GetFiles(outputs).Select(Path.GetFileName).Order(StringComparer.Ordinal));
            Assert.Equal(CliRunner.Run(s_kneel, "-f", "csv").StdoutBytes, File.ReadAllBytes(Path.Combine(outputs, "b.csv")));
        }
        finally
        {
            Directory.Delete(dir, recursive: true);
        }
    }

    [Fact]
    public void Run_SeveralInputsWithoutOutputFolder_IsAUsageError()
    {
        CliResult result = CliRunner.Run(s_footTop, s_kneel);
        Assert.Equal(2, result.ExitCode);
        Assert.Contains("2 inputs need -o FOLDER", result.Stderr, StringComparison.Ordinal);
    }

    private static string WriteTemp(string text)
    {
        string path = Path.Combine(Path.GetTempPath(), $"bvhanimator-test-{Guid.NewGuid():N}.bvh");
        File.WriteAllText(path, text, new UTF8Encoding(false));
        return path;
    }
}
