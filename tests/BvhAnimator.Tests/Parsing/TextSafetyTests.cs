using System.Text;
using BvhAnimator.Internal;
using BvhAnimator.Positions;

namespace BvhAnimator.Tests;

/// <summary>Text from a file cannot exhaust memory, reach the terminal raw, or collide in outputs; <c>--</c> ends the options.</summary>
public sealed class TextSafetyTests : IDisposable
{
    private const string Evil = "Evil\u001b]0;pwned\u0007\u001b[2J\u009b";
    private const string EvilEscaped = "Evil\\x1b]0;pwned\\x07\\x1b[2J\\u009b";

    private const string Small = """
        HIERARCHY
        ROOT Hips
        {
          OFFSET 0 0 0
          CHANNELS 3 Xposition Yposition Zposition
          End Site
          {
            OFFSET 0 1 0
          }
        }
        MOTION
        Frames: 1
        Frame Time: 0.1
        1 2 3
        """;

    // A joint called Hips_End beside Hips's own End Site.
    private const string Colliding = """
        HIERARCHY
        ROOT Hips
        {
          OFFSET 0 0 0
          CHANNELS 3 Xposition Yposition Zposition
          JOINT Hips_End
          {
            OFFSET 1 0 0
            End Site
            {
              OFFSET 0 1 0
            }
          }
          End Site
          {
            OFFSET 0 1 0
          }
        }
        MOTION
        Frames: 1
        Frame Time: 0.1
        1 2 3
        """;

    private readonly string _folder = Directory.CreateTempSubdirectory("bvh-text-").FullName;

    public void Dispose() => Directory.Delete(_folder, recursive: true);

    [Fact]
    public void Parse_EndlessNulToken_FailsAtTheTokenCapWithBoundedMemory()
    {
        long before = GC.GetAllocatedBytesForCurrentThread();
        BvhFormatException e = Assert.Throws<BvhFormatException>(() => BvhParser.Parse(new ZeroStream(64 << 20), "zero"));
        long allocated = GC.GetAllocatedBytesForCurrentThread() - before;
        Assert.Equal((1, 1), (e.Line, e.Column));
        Assert.StartsWith("zero(1,1): error: expected a token or name of at most 64 KiB (65536 bytes), found '\\x00\\x00", e.Message, StringComparison.Ordinal);
        Assert.True(allocated < 4 << 20, $"allocated {allocated} bytes");
    }

    [Fact]
    public void Parse_TwentyMegabyteFrameLine_FailsAtTheLineCap()
    {
        string text = Small.Replace("1 2 3", "1" + string.Concat(Enumerable.Repeat(" 2", 10 << 20)), StringComparison.Ordinal);
        BvhFormatException e = Assert.Throws<BvhFormatException>(() => BvhParser.ParseText(text, "long.bvh"));
        Assert.Equal(14, e.Line);
        Assert.Contains("the line is longer than 16 MiB", e.Message, StringComparison.Ordinal);
    }

    [Fact]
    public void TextWriter_SixtyKilobyteName_DoesNotPadOtherRows()
    {
        string name = new('n', 60_000);
        BvhData data = BvhParser.ParseText(Small.Replace("ROOT Hips", "ROOT " + name, StringComparison.Ordinal), "x.bvh");
        string text = PositionsText(data, PositionFormat.Text);
        string[] lines = text.Split('\n');
        Assert.StartsWith("  " + name + " ", lines[1], StringComparison.Ordinal);
        Assert.True(lines[2].Length < 100 + name.Length, "the End Site row");
        Assert.True(text.Length < 3 * name.Length, $"{text.Length} characters for one frame");
    }

    [Fact]
    public void TextWriter_ShortNames_AreStillAligned()
    {
        BvhData data = BvhParser.ParseText(Small, "x.bvh");
        string[] lines = PositionsText(data, PositionFormat.Text).Split('\n');
        Assert.Equal(lines[1].Length, lines[2].Length);
    }

    [Fact]
    public void TextWriter_ControlCharactersInName_AreEscaped()
    {
        BvhData data = BvhParser.ParseText(Small.Replace("ROOT Hips", "ROOT " + Evil, StringComparison.Ordinal), "x.bvh");
        string text = PositionsText(data, PositionFormat.Text);
        Assert.Contains("  " + EvilEscaped + " ", text, StringComparison.Ordinal);
        AssertNoControls(text);
    }

    [Theory]
    [InlineData(PositionFormat.Csv)]
    [InlineData(PositionFormat.Json)]
    public void MachineFormats_ControlCharactersInName_AreKeptVerbatim(PositionFormat format)
    {
        BvhData data = BvhParser.ParseText(Small.Replace("ROOT Hips", "ROOT " + Evil, StringComparison.Ordinal), "x.bvh");
        string text = PositionsText(data, format);
        Assert.Contains(format == PositionFormat.Csv ? Evil : "Evil\\u001B]0;pwned\\u0007", text, StringComparison.OrdinalIgnoreCase);
    }

    [Fact]
    public void Info_ControlCharactersInName_AreEscaped()
    {
        string path = Write("evil.bvh", Small.Replace("ROOT Hips", "ROOT " + Evil, StringComparison.Ordinal));
        CliResult result = CliRunner.Run("info", path);
        Assert.Equal(0, result.ExitCode);
        Assert.Contains("ROOT " + EvilEscaped + "  offset", result.Stdout, StringComparison.Ordinal);
        Assert.Contains("End Site " + EvilEscaped + "_End", result.Stdout, StringComparison.Ordinal);
        AssertNoControls(result.Stdout);
    }

    [Fact]
    public void Warnings_ControlCharactersInName_AreEscaped()
    {
        string text = Small.Replace("ROOT Hips", "ROOT " + Evil, StringComparison.Ordinal)
            .Replace("  End Site", $"  JOINT {Evil}\n  {{\n    OFFSET 0 1 0\n  }}\n  End Site", StringComparison.Ordinal);
        CliResult result = CliRunner.Run("info", Write("evil.bvh", text));
        Assert.Equal(0, result.ExitCode);
        Assert.Contains($"warning: the joint name '{EvilEscaped}' is used again", result.Stderr, StringComparison.Ordinal);
        AssertNoControls(result.Stderr);
    }

    [Fact]
    public void Errors_ControlCharactersInNameAndPath_AreEscaped()
    {
        string text = Small.Replace("ROOT Hips", "ROOT " + Evil, StringComparison.Ordinal).Replace("  OFFSET 0 0 0\n", "", StringComparison.Ordinal);
        BvhFormatException e = Assert.Throws<BvhFormatException>(() => BvhParser.ParseText(text, "x\u001b.bvh"));
        Assert.Contains($"x\\x1b.bvh(", e.Message, StringComparison.Ordinal);
        Assert.Contains($"ROOT '{EvilEscaped}'", e.Message, StringComparison.Ordinal);
        AssertNoControls(e.Message);

        CliResult result = CliRunner.Run("info", Write("evil.bvh", text));
        Assert.Equal(1, result.ExitCode);
        Assert.Contains(EvilEscaped, result.Stderr, StringComparison.Ordinal);
        AssertNoControls(result.Stderr);
    }

    [Fact]
    public void CliError_ControlCharactersInPath_AreEscaped()
    {
        CliResult result = CliRunner.Run("info", Path.Combine(_folder, "no\u001b[2Jsuch.bvh"));
        Assert.Equal(1, result.ExitCode);
        Assert.Contains("no\\x1b[2Jsuch.bvh: error: no such file", result.Stderr, StringComparison.Ordinal);
        AssertNoControls(result.Stderr);
    }

    [Fact]
    public void ManyInputs_ControlCharactersInAFailingPath_AreEscaped()
    {
        string output = Directory.CreateDirectory(Path.Combine(_folder, "out")).FullName;
        string good = Write("good.bvh", Small);
        string bad = Write("bad\u001b[2J.bvh", "HIERARCHY\nROOT\n");
        CliResult result = CliRunner.Run(good, bad, "-o", output);
        Assert.Equal(1, result.ExitCode);
        Assert.Contains("bad\\x1b[2J.bvh(", result.Stderr, StringComparison.Ordinal);
        AssertNoControls(result.Stderr);
    }

    [Fact]
    public void ForDisplay_C0DelAndC1_AreEscapedAndTheRestKept()
    {
        Assert.Equal("a\\x00\\x1f\\x7f\\u0080\\u009f\u00a0é\\z", BvhText.ForDisplay("a\0\u001f\u007f\u0080\u009f\u00a0é\\z"));
        Assert.Same("plain", BvhText.ForDisplay("plain"));
    }

    [Fact]
    public void Parse_JointNamedLikeAnEndSite_GetsAUniqueOutputNameAndAWarning()
    {
        BvhData data = BvhParser.ParseText(Colliding, "x.bvh");
        Assert.Equal(["Hips", "Hips_End", "Hips_End_End", "Hips_End~2"], data.Skeleton.Joints.Select(j => j.UniqueName));
        Assert.Equal("Hips_End", data.Skeleton.Joints[3].Name);
        BvhWarning warning = Assert.Single(data.Warnings);
        Assert.Equal("x.bvh(14,3): warning: the End Site name 'Hips_End' is used again (first on line 6); FindJoint returns the first, outputs call this one 'Hips_End~2'", warning.ToString());
        Assert.Same(data.Skeleton.Joints[3], data.Skeleton.FindJoint("Hips_End~2"));
    }

    [Fact]
    public void UniqueNames_ASuffixAlreadyTaken_IsSkipped()
    {
        var root = new BvhJoint("a", Vector3d.Zero, []);
        root.AddChild(new BvhJoint("a", Vector3d.Zero, []));
        root.AddChild(new BvhJoint("a~2", Vector3d.Zero, []));
        root.AddChild(new BvhJoint("a", Vector3d.Zero, []));
        var skeleton = new BvhSkeleton([root]);
        Assert.Equal(["a", "a~3", "a~2", "a~4"], skeleton.Joints.Select(j => j.UniqueName));
    }

    [Theory]
    [InlineData("positions", "-f", "csv")]
    [InlineData("positions", "-f", "csv", "--layout", "wide")]
    [InlineData("positions", "-f", "json")]
    [InlineData("positions", "-f", "text")]
    [InlineData("matrices")]
    [InlineData("sample", "--time", "0")]
    public void Cli_CollidingNames_AreUniqueInEveryOutput(params string[] args)
    {
        string path = Write("c.bvh", Colliding);
        CliResult result = CliRunner.Run([args[0], path, .. args[1..]]);
        Assert.Equal(0, result.ExitCode);
        Assert.Contains("Hips_End~2", result.Stdout, StringComparison.Ordinal);
        Assert.Contains("outputs call this one 'Hips_End~2'", result.Stderr, StringComparison.Ordinal);
    }

    [Fact]
    public void Render_CollidingNames_AreUniqueInHoverNames()
    {
        string path = Write("c.bvh", Colliding.Replace("JOINT Hips_End", "JOINT Hips", StringComparison.Ordinal));
        string svg = Path.Combine(_folder, "c.svg");
        CliResult result = CliRunner.Run("render", path, "-o", svg);
        Assert.Equal(0, result.ExitCode);
        Assert.Contains("<title>Hips~2</title>", File.ReadAllText(svg), StringComparison.Ordinal);
    }

    [Fact]
    public void Parse_NameEndingInBrace_IsAFormatError()
    {
        BvhFormatException e = Assert.Throws<BvhFormatException>(() => BvhParser.ParseText(Small.Replace("ROOT Hips", "ROOT hip{ {", StringComparison.Ordinal), "x.bvh"));
        Assert.Equal("x.bvh(2,6): error: the ROOT name 'hip{' ends in '{', which readers take for the opening brace", e.Message);
    }

    [Fact]
    public void Convert_NameEndingInBrace_FailsWithOneLine()
    {
        string path = Write("b.bvh", Small.Replace("ROOT Hips", "ROOT hip{ {", StringComparison.Ordinal));
        CliResult result = CliRunner.Run("convert", path, "-o", Path.Combine(_folder, "out.bvh"));
        Assert.Equal(1, result.ExitCode);
        Assert.Single(result.Stderr.TrimEnd('\n').Split('\n'));
        Assert.False(File.Exists(Path.Combine(_folder, "out.bvh")));
    }

    [Theory]
    [InlineData("info", "--")]
    [InlineData("positions", "--")]
    [InlineData("--")]
    [InlineData("-f", "csv", "--")]
    [InlineData("sample", "--time", "0", "--")]
    [InlineData("matrices", "--")]
    [InlineData("convert", "-o", "out.bvh", "--")]
    [InlineData("render", "-o", "out.svg", "--")]
    public void Cli_DoubleDash_MakesTheNextArgumentAFileEvenWithALeadingDash(params string[] args)
    {
        File.WriteAllText(Path.Combine(_folder, "-x.bvh"), Small);
        (int exitCode, string stdout, string stderr) = CliProcess.Run(_folder, [.. args, "-x.bvh"]);
        Assert.True(exitCode == 0, stderr);
        Assert.True(stdout.Length > 0 || File.Exists(Path.Combine(_folder, args[^2])), "no output");
    }

    [Fact]
    public void Cli_DoubleDash_OptionsAfterItAreFiles()
    {
        CliResult result = CliRunner.Run("info", "--", "--help");
        Assert.Equal(1, result.ExitCode);
        Assert.Contains("./--help: error: no such file", result.Stderr, StringComparison.Ordinal);
    }

    private static string PositionsText(BvhData data, PositionFormat format)
    {
        using var stream = new MemoryStream();
        var writer = BvhPositionWriter.Create(format, stream, data);
        writer.WriteFrame(0, new Vector3d[data.Skeleton.Joints.Count]);
        writer.Complete();
        return Encoding.UTF8.GetString(stream.ToArray());
    }

    private static void AssertNoControls(string text)
    {
        foreach (char c in text)
        {
            Assert.False(c != '\n' && (c < 0x20 || c is >= '\u007f' and <= '\u009f'), $"U+{(int)c:X4} in {text}");
        }
    }

    private string Write(string name, string text)
    {
        string path = Path.Combine(_folder, name);
        File.WriteAllText(path, text);
        return path;
    }

    /// <summary>Like /dev/zero, but ending after <c>length</c> bytes, and not seekable.</summary>
    private sealed class ZeroStream(long length) : Stream
    {
        private long _left = length;

        public override bool CanRead => true;

        public override bool CanSeek => false;

        public override bool CanWrite => false;

        public override long Length => throw new NotSupportedException();

        public override long Position { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }

        public override int Read(byte[] buffer, int offset, int count)
        {
            int n = (int)Math.Min(count, _left);
            Array.Clear(buffer, offset, n);
            _left -= n;
            return n;
        }

        public override void Flush()
        {
        }

        public override long Seek(long offset, SeekOrigin origin) => throw new NotSupportedException();

        public override void SetLength(long value) => throw new NotSupportedException();

        public override void Write(byte[] buffer, int offset, int count) => throw new NotSupportedException();
    }
}
