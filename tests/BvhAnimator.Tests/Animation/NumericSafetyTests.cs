using System.Globalization;
using System.Text;
using System.Text.Json;
using BvhAnimator.Cli;
using BvhAnimator.Internal;

namespace BvhAnimator.Tests;

/// <summary>Nothing non-finite escapes, numeric options have ranges, and resources stay bounded.</summary>
public sealed class NumericSafetyTests
{
    // Finite OFFSETs whose sum overflows: the End Site sits at 2e308.
    private static string Overflowing => OverflowingTake().ToString();

    // Every position finite, but near the top of the double range on every axis.
    private static string Huge =>
        TestBvh.Root("Hips", (0, 0, 0), TestBvh.Positions, TestBvh.EndSite(0, 1e307, 0))
            .Frames([1.5e308, 1.6e308, 1.5e308], [1.6e308, 1.5e308, 1.6e308])
            .ToString();

    private static string Small => SmallTake().ToString();

    private const string OverflowMessage = "<stdin>: error: frame 0, joint 'Chest_End': the world position is not finite (it overflows a double)";

    private static CliResult Run(string bvh, params string[] args) => CliRunner.RunWithInput(Encoding.UTF8.GetBytes(bvh), args);

    private static TestBvh OverflowingTake() =>
        TestBvh.Root("Hips", (0, 0, 0), TestBvh.Positions, TestBvh.Joint("Chest", (0, 1e308, 0), "Zrotation", TestBvh.EndSite(0, 1e308, 0)))
            .Frames([1, 2, 3, 0], [4, 5, 6, 0]);

    private static TestBvh SmallTake() => TestBvh.OneBone().Frames([1, 2, 3], [4, 5, 6], [7, 8, 9]);

    [Theory]
    [InlineData("positions", "text")]
    [InlineData("positions", "csv")]
    [InlineData("positions", "json")]
    [InlineData("matrices", "csv")]
    [InlineData("matrices", "json")]
    [InlineData("sample", "json")]
    public void Command_OffsetsSummingPast1e308_FailsNamingFileFrameAndJoint(string command, string format)
    {
        string[] args = command == "sample" ? [command, "-", "--time", "0.05", "-f", format] : [command, "-", "-f", format];
        CliResult result = Run(Overflowing, args);
        Assert.Equal(1, result.ExitCode);
        Assert.Equal(OverflowMessage + "\n", result.Stderr);
    }

    [Theory]
    [InlineData("npy")]
    [InlineData("npz")]
    [InlineData("csv", "--fps", "10")]
    [InlineData("npy", "--fps", "10")]
    [InlineData("npz", "--fps", "15")]
    public void Positions_NumpyOrResampledOverflow_FailsNamingFileFrameAndJointOnce(string format, params string[] options)
    {
        string output = Path.Combine(Path.GetTempPath(), $"bvhanimator-never-{Guid.NewGuid():N}.{format}");
        CliResult result = Run(Overflowing, ["-", "-f", format, "-o", output, .. options]);
        Assert.Equal(1, result.ExitCode);
        Assert.Equal(OverflowMessage + "\n", result.Stderr);
        Assert.False(File.Exists(output));
    }

    [Fact]
    public void Positions_OverflowInParallel_FailsNamingTheFrame()
    {
        TestBvh take = OverflowingTake();
        for (int i = 0; i < 598; i++)
        {
            take.Frame(4, 5, 6, 0);
        }

        string many = take.ToString();
        CliResult result = Run(many, "-", "-f", "csv", "-j", "2");
        Assert.Equal(1, result.ExitCode);
        Assert.Equal(OverflowMessage + "\n", result.Stderr);
    }

    [Theory]
    [InlineData("svg")]
    [InlineData("html")]
    public void Render_OverflowingPositions_FailsNamingTheJoint(string format)
    {
        CliResult result = Run(Overflowing, "render", "-", "-o", "-", "-f", format);
        Assert.Equal(1, result.ExitCode);
        Assert.Equal(OverflowMessage + "\n", result.Stderr);
    }

    [Theory]
    [InlineData("json")]
    [InlineData("csv")]
    public void Positions_FrameTimeNear1e308_FailsAtTheFrameWhoseTimeOverflows(string format)
    {
        CliResult result = Run(SmallTake().FrameTime(1e308).ToString(), "-", "-f", format);
        Assert.Equal(1, result.ExitCode);
        Assert.Equal("<stdin>: error: frame 2: the time is not finite (it overflows a double)\n", result.Stderr);
    }

    [Fact]
    public void InfoAndConvert_LastFrameTimeOverflows_FailNamingTheFrameAsPositionsDoes()
    {
        string bvh = SmallTake().FrameTime(1e308).ToString();
        string output = Path.Combine(Path.GetTempPath(), $"bvhanimator-never-{Guid.NewGuid():N}.bvh");
        foreach (CliResult result in new[] { Run(bvh, "info", "-"), Run(bvh, "convert", "-", "-o", output), Run(bvh, "-") })
        {
            Assert.Equal(1, result.ExitCode);
            Assert.Equal("<stdin>: error: frame 2: the time is not finite (it overflows a double)\n", result.Stderr);
        }

        Assert.False(File.Exists(output));
    }

    [Fact]
    public void Info_DurationOverflowsButEveryFrameTimeIsFinite_SaysSo()
    {
        string bvh = TestBvh.OneBone().FrameTime(1e308).Frames([1, 2, 3], [4, 5, 6]).ToString();
        CliResult result = Run(bvh, "info", "-");
        Assert.True(result.ExitCode == 0, result.Stderr);
        Assert.Contains("Duration:    more than a double holds\n", result.Stdout, StringComparison.Ordinal);
    }

    [Fact]
    public void Info_TinyFrameTime_OmitsTheRateRatherThanPrintingInfinity()
    {
        CliResult result = Run(SmallTake().FrameTime(1e-310).ToString(), "info", "-");
        Assert.Equal(0, result.ExitCode);
        Assert.DoesNotContain("Infinity", result.Stdout, StringComparison.Ordinal);
        Assert.Contains("Frame time:  0 s\n", result.Stdout, StringComparison.Ordinal);
    }

    [Theory]
    [InlineData("positions")]
    [InlineData("convert")]
    public void Resample_LastFrameTimeOverflows_FailsNamingTheFrame(string command)
    {
        string bvh = SmallTake().FrameTime(1e308).ToString();
        string output = Path.Combine(Path.GetTempPath(), $"bvhanimator-never-{Guid.NewGuid():N}.bvh");
        CliResult result = command == "convert" ? Run(bvh, "convert", "-", "-o", output, "--fps", "1") : Run(bvh, "-", "--fps", "1");
        Assert.Equal(1, result.ExitCode);
        Assert.Equal("<stdin>: error: frame 2: the time is not finite (it overflows a double)\n", result.Stderr);
    }

    [Fact]
    public void Render_HtmlFinitePositionsNear1e308_CentresWithoutOverflow()
    {
        CliResult result = Run(Huge, "render", "-", "-o", "-", "-f", "html");
        Assert.Equal(0, result.ExitCode);
        Assert.Contains("\"center\":[1.55E+308,1.6E+308,1.55E+308]", result.Stdout, StringComparison.Ordinal);
    }

    [Fact]
    public void Render_SvgFinitePositionsNear1e308_Succeeds()
    {
        CliResult result = Run(Huge, "render", "-", "-o", "-", "-f", "svg");
        Assert.Equal(0, result.ExitCode);
        Assert.DoesNotContain("NaN", result.Stdout, StringComparison.Ordinal);
        Assert.DoesNotContain("Infinity", result.Stdout, StringComparison.Ordinal);
    }

    [Fact]
    public void TakeBounds_Center_OfBoxNear1e308_IsFinite()
    {
        Vector3d center = TakeBounds.Center(new Vector3d(1.5e308, -1e308, 1e308), new Vector3d(1.7e308, 1e308, 1.7e308));
        Assert.Equal(new Vector3d(1.6e308, 0.0, 1.35e308), center);
    }

    [Fact]
    public void Positions_FolderWithAnOverflowingFile_ReportsItAndWritesTheOthers()
    {
        string root = Directory.CreateTempSubdirectory("bvhanimator-numbers-").FullName;
        try
        {
            string input = Directory.CreateDirectory(Path.Combine(root, "in")).FullName;
            string output = Directory.CreateDirectory(Path.Combine(root, "out")).FullName;
            File.WriteAllText(Path.Combine(input, "a.bvh"), Overflowing);
            File.WriteAllText(Path.Combine(input, "b.bvh"), Small);
            CliResult result = CliRunner.Run(input, "-o", output, "-f", "json");
            Assert.Equal(1, result.ExitCode);
            Assert.Contains($"{Path.Combine(input, "a.bvh")}: error: frame 0, joint 'Chest_End': the world position is not finite", result.Stderr, StringComparison.Ordinal);
            Assert.Contains($"1 of 2 files written to {output}; 1 failed", result.Stderr, StringComparison.Ordinal);
            Assert.True(File.Exists(Path.Combine(output, "b.json")));
            Assert.False(File.Exists(Path.Combine(output, "a.json")));
        }
        finally
        {
            Directory.Delete(root, recursive: true);
        }
    }

    [Theory]
    [InlineData("--scale", "0")]
    [InlineData("--scale", "1e308")]
    [InlineData("--scale", "-1e-300")]
    [InlineData("--fps", "1e-310")]
    [InlineData("--fps", "1e9")]
    public void Convert_NumberOutsideItsRange_IsAUsageErrorNamingOptionValueAndRange(string option, string value)
    {
        CliResult result = Run(Small, "convert", "-", "-o", Path.Combine(Path.GetTempPath(), $"bvhanimator-never-{Guid.NewGuid():N}.bvh"), option, value);
        Assert.Equal(2, result.ExitCode);
        Assert.StartsWith($"bvhanimator: error: {option} takes a ", result.Stderr, StringComparison.Ordinal);
        Assert.Contains($" to ", result.Stderr, StringComparison.Ordinal);
        Assert.Contains($"not '{value}'", result.Stderr, StringComparison.Ordinal);
    }

    [Theory]
    [InlineData("positions", "--fps", "1e9")]
    [InlineData("positions", "--fps", "0")]
    [InlineData("sample", "--speed", "1e-300")]
    [InlineData("sample", "--speed", "1e300")]
    public void Command_NumberOutsideItsRange_IsAUsageError(string command, string option, string value)
    {
        string[] args = command == "sample" ? [command, "-", "--time", "0", option, value] : ["-", option, value];
        CliResult result = Run(Small, args);
        Assert.Equal(2, result.ExitCode);
        Assert.StartsWith($"bvhanimator: error: {option} takes a number from ", result.Stderr, StringComparison.Ordinal);
        Assert.Empty(result.StdoutBytes);
    }

    [Fact]
    public void Convert_ScaleThatOverflowsAnOffset_FailsNamingTheJoint()
    {
        string output = Path.Combine(Path.GetTempPath(), $"bvhanimator-never-{Guid.NewGuid():N}.bvh");
        CliResult result = Run(TestBvh.Root("Hips", (0, 0, 0), TestBvh.Positions, TestBvh.EndSite(0, 1e303, 0)).Frames([1, 2, 3], [4, 5, 6], [7, 8, 9]).ToString(), "convert", "-", "-o", output, "--scale", "1e6");
        Assert.Equal(1, result.ExitCode);
        Assert.Equal("<stdin>: error: joint 'Hips_End': the edited OFFSET is not finite (it overflows a double)\n", result.Stderr);
        Assert.False(File.Exists(output));
    }

    [Fact]
    public void Convert_ResampledTakeOverTheCap_IsRefusedBeforeAllocating()
    {
        // 592 frames at 120 fps of 132 channels, resampled at 30,000 fps: 147,750 frames, 19.5 million values.
        long before = GC.GetTotalAllocatedBytes(precise: true);
        CliResult result = CliRunner.Run("convert", TestPaths.DataFile("threejs_pirouette.bvh"), "-o", Path.Combine(Path.GetTempPath(), $"bvhanimator-never-{Guid.NewGuid():N}.bvh"), "--fps", "30000");
        long allocated = GC.GetTotalAllocatedBytes(precise: true) - before;
        Assert.Equal(2, result.ExitCode);
        Assert.Contains("--fps 30000 would make 147750 frames of 132 channels; convert makes at most 10000000 frames and 16777216 values", result.Stderr, StringComparison.Ordinal);
        Assert.True(allocated < 64 << 20, $"allocated {allocated} bytes");
    }

    [Fact]
    public void BvhEdit_ResampledFrameCount_HugeRateDoesNotWrap()
    {
        BvhData data = BvhParser.ParseText(Small, "x.bvh");
        Assert.Equal(3, BvhEdit.ResampledFrameCount(data, 10.0));
        Assert.Equal(long.MaxValue, BvhEdit.ResampledFrameCount(data, 1e300));
        Assert.Throws<ArgumentOutOfRangeException>(() => BvhEdit.Resample(data, 1e9));
    }

    [Fact]
    public void Sample_HugeTimeLooping_GivesTheWrappedPose()
    {
        // 3 frames of 0.1 s loop with a period of 0.3 s; 1e308 mod 0.3 (exact in doubles) picks the pose.
        double wrapped = 1e308 % 0.30000000000000004;
        CliResult huge = Run(Small, "sample", "-", "--time", "1e308", "--end", "loop", "-f", "csv");
        CliResult expected = Run(Small, "sample", "-", "--time", wrapped.ToString("R", CultureInfo.InvariantCulture), "--end", "loop", "-f", "csv");
        Assert.Equal(0, huge.ExitCode);
        Assert.DoesNotContain("NaN", huge.Stdout, StringComparison.Ordinal);
        string[] hugeRows = huge.Stdout.Split('\n');
        string[] expectedRows = expected.Stdout.Split('\n');
        Assert.Equal(expectedRows.Length, hugeRows.Length);
        for (int i = 1; i < hugeRows.Length - 1; i++)
        {
            Assert.Equal(expectedRows[i].Split(',')[2..], hugeRows[i].Split(',')[2..]);
        }
    }

    [Fact]
    public void Parse_NoChannelsAndHugeFrameCount_FailsAtTheFramesLine()
    {
        const string text = "HIERARCHY\nROOT A\n{\n  OFFSET 0 0 0\n  CHANNELS 0\n  End Site\n  {\n    OFFSET 0 1 0\n  }\n}\nMOTION\nFrames: 2147483647\nFrame Time: 0.1\n";
        Assert.Equal(127, text.Length);
        BvhFormatException e = Assert.Throws<BvhFormatException>(() => BvhParser.ParseText(text, "x.bvh"));
        Assert.Equal((12, 9), (e.Line, e.Column));
        Assert.Contains("a file without channels may declare at most 100000", e.Message, StringComparison.Ordinal);
        Assert.Equal(3, BvhParser.ParseText(text.Replace("2147483647", "3", StringComparison.Ordinal), "x.bvh").FrameCount);
    }

    [Fact]
    public void TakeBounds_SampleStride_LargestFrameCountDoesNotOverflow()
    {
        var skeleton = new BvhSkeleton([new BvhJoint("A", Vector3d.Zero, [])]);
        var data = new BvhData(skeleton, int.MaxValue, 0.1, []);
        Assert.Equal(1_073_742, TakeBounds.SampleStride(data));
    }

    [Fact]
    public void OptionRanges_EffectiveThreads_AtMostFourPerCore()
    {
        Assert.Equal(0, OptionRanges.EffectiveThreads(0));
        Assert.Equal(1, OptionRanges.EffectiveThreads(1));
        Assert.Equal(4 * Environment.ProcessorCount, OptionRanges.EffectiveThreads(1024));
    }

    [Fact]
    public void Positions_ThreadsBeyondTheCap_SameOutputAsOneThread()
    {
        string path = TestPaths.DataFile("threejs_pirouette.bvh");
        CliResult one = CliRunner.Run(path, "-f", "csv", "-j", "1");
        CliResult many = CliRunner.Run(path, "-f", "csv", "-j", "1024");
        Assert.Equal(0, many.ExitCode);
        Assert.Equal(one.StdoutBytes, many.StdoutBytes);
    }

    [Fact]
    public void Json_PirouetteAtThreeDecimals_HasTheDigitsCsvHas()
    {
        string path = TestPaths.DataFile("threejs_pirouette.bvh");
        string[] csv = CliRunner.Run(path, "-f", "csv", "-p", "3").Stdout.Split('\n', StringSplitOptions.RemoveEmptyEntries)[1..];
        using var json = JsonDocument.Parse(CliRunner.Run(path, "-f", "json", "-p", "3").StdoutBytes);
        var fromJson = new List<double>();
        foreach (JsonElement frame in json.RootElement.GetProperty("frames").EnumerateArray())
        {
            foreach (JsonElement position in frame.GetProperty("positions").EnumerateArray())
            {
                fromJson.AddRange(position.EnumerateArray().Select(v => v.GetDouble()));
            }
        }

        double[] fromCsv = [.. csv.SelectMany(row => row.Split(',')[3..]).Select(v => double.Parse(v, CultureInfo.InvariantCulture))];
        Assert.Equal(101_232, fromCsv.Length);
        Assert.Equal(fromCsv, fromJson);
    }

    [Fact]
    public void Matrices_JsonAtThreeDecimals_HasTheDigitsCsvHas()
    {
        string path = TestPaths.DataFile("threejs_pirouette.bvh");
        string[] csv = CliRunner.Run("matrices", path, "-f", "csv", "-p", "3", "--frames", "0:50").Stdout.Split('\n', StringSplitOptions.RemoveEmptyEntries)[1..];
        using var json = JsonDocument.Parse(CliRunner.Run("matrices", path, "-f", "json", "-p", "3", "--frames", "0:50").StdoutBytes);
        double[] fromJson = [.. json.RootElement.GetProperty("frames").EnumerateArray()
            .SelectMany(f => f.GetProperty("matrices").EnumerateArray()).SelectMany(m => m.EnumerateArray()).Select(v => v.GetDouble())];
        double[] fromCsv = [.. csv.SelectMany(row => row.Split(',')[3..]).Select(v => double.Parse(v, CultureInfo.InvariantCulture))];
        Assert.Equal(fromCsv, fromJson);
    }

    [Fact]
    public void JsonPositionWriter_FixedDigits_TrailingZerosDroppedAndNoNegativeZero()
    {
        using var output = new MemoryStream();
        var skeleton = new BvhSkeleton([new BvhJoint("A", Vector3d.Zero, [])]);
        var writer = new JsonPositionWriter(output, skeleton, 0.5, "x", precision: 3);
        writer.WriteFrame(1, [new Vector3d(84.8855, -0.0004, 2.5)]);
        writer.Complete();
        Assert.Contains("{\"frame\":1,\"time\":0.5,\"positions\":[[84.885,0,2.5]]}", Encoding.UTF8.GetString(output.ToArray()), StringComparison.Ordinal);
    }
}
