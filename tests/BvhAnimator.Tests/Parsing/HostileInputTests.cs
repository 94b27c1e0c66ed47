using System.Text;

namespace BvhAnimator.Tests;

/// <summary>Hostile and damaged input: bounded resources whatever a file claims, and lenient salvage.</summary>
public sealed class HostileInputTests
{
    private const int Megabyte = 1 << 20;

    // Two frames of three channels.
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
        Frames: 2
        Frame Time: 0.1
        1 2 3
        4 5 6
        """;

    [Theory]
    [InlineData(true)]
    [InlineData(false)]
    public void Parse_HugeDeclaredFrameCountOverTwoLines_FailsWithMemoryBoundedByInput(bool seekable)
    {
        byte[] bytes = Encoding.UTF8.GetBytes(Small.Replace("Frames: 2", "Frames: 2147483647", StringComparison.Ordinal));
        long before = GC.GetAllocatedBytesForCurrentThread();
        BvhFormatException e = Assert.Throws<BvhFormatException>(() => BvhParser.Parse(seekable ? new MemoryStream(bytes) : new ForwardOnlyStream(bytes), "x.bvh"));
        long allocated = GC.GetAllocatedBytesForCurrentThread() - before;
        Assert.Contains("the file ends after 2 frames, but Frames: on line 12 declares 2147483647", e.Message, StringComparison.Ordinal);
        Assert.True(allocated < 4 * Megabyte, $"allocated {allocated} bytes for a {bytes.Length}-byte input");
    }

    [Fact]
    public void Parse_HugeDeclaredFrameCountLenient_KeepsTheFramesThatExist()
    {
        BvhData data = BvhParser.ParseText(Small.Replace("Frames: 2", "Frames: 2147483647", StringComparison.Ordinal), "x.bvh", new BvhParseOptions { Lenient = true });
        Assert.Equal(2, data.FrameCount);
        Assert.Equal([4.0, 5.0, 6.0], data.GetFrame(1).ToArray());
        BvhWarning warning = Assert.Single(data.Warnings);
        Assert.Equal((15, 6), (warning.Line, warning.Column)); // the end of the last line
    }

    [Fact]
    public void Parse_TwoHundredThousandUnclosedBraces_FailsAtTheSecondBrace()
    {
        string text = "HIERARCHY\nROOT A\n" + string.Concat(Enumerable.Repeat("{\n", 200_000));
        BvhFormatException e = Assert.Throws<BvhFormatException>(() => BvhParser.ParseText(text, "x.bvh"));
        Assert.Equal((4, 1), (e.Line, e.Column));
        Assert.Contains("expected OFFSET, CHANNELS, JOINT, End Site or '}' in ROOT 'A', found '{'", e.Message, StringComparison.Ordinal);
    }

    [Fact]
    public void Parse_TwoHundredThousandNestedJointsNeverClosed_FailsAtTheEndWithoutStackOverflow()
    {
        var text = new StringBuilder("HIERARCHY\nROOT J\n{\nOFFSET 0 0 0\n");
        for (int i = 0; i < 200_000; i++)
        {
            text.Append("JOINT J").Append(i).Append("\n{\nOFFSET 0 1 0\n");
        }

        BvhFormatException e = Assert.Throws<BvhFormatException>(() => BvhParser.ParseText(text.ToString(), "x.bvh"));
        Assert.Equal(600_005, e.Line);
        Assert.Contains("the file ends inside JOINT 'J199999' (opened on line 600002); expected '}'", e.Message, StringComparison.Ordinal);
    }

    [Fact]
    public void Parse_FiveMegabyteLineOfSpacesInAFrame_ReadsTheFrame()
    {
        string text = Small.Replace("4 5 6", "4" + new string(' ', 5 * Megabyte) + "5\t6", StringComparison.Ordinal);
        BvhData data = BvhParser.ParseText(text, "x.bvh");
        Assert.Equal([4.0, 5.0, 6.0], data.GetFrame(1).ToArray());
    }

    [Fact]
    public void Parse_SixtyKilobyteJointName_KeepsTheName()
    {
        string name = new('n', 60_000);
        BvhData data = BvhParser.ParseText(Small.Replace("ROOT Hips", "ROOT " + name, StringComparison.Ordinal), "x.bvh");
        Assert.Equal(name, data.Skeleton.Root.Name);
        Assert.Equal(name + "_End", data.Skeleton.Joints[1].Name);
    }

    [Fact]
    public void Parse_FiveMegabyteJointName_FailsAtTheTokenCap()
    {
        string name = new('n', 5 * Megabyte);
        BvhFormatException e = Assert.Throws<BvhFormatException>(() => BvhParser.ParseText(Small.Replace("ROOT Hips", "ROOT " + name, StringComparison.Ordinal), "x.bvh"));
        Assert.Equal((2, 6), (e.Line, e.Column));
        Assert.Contains("at most 64 KiB", e.Message, StringComparison.Ordinal);
    }

    [Fact]
    public void Parse_FiveMegabyteGarbageToken_FailsWithAShortMessage()
    {
        string text = Small.Replace("4 5 6", "4 5 " + new string('x', 5 * Megabyte), StringComparison.Ordinal);
        BvhFormatException e = Assert.Throws<BvhFormatException>(() => BvhParser.ParseText(text, "x.bvh"));
        Assert.Equal((15, 5), (e.Line, e.Column));
        Assert.True(e.Message.Length < 200, e.Message);
        Assert.EndsWith("found 'xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx...'", e.Message, StringComparison.Ordinal);
    }

    [Fact]
    public void Parse_UnicodeWhitespaceName_IsAFormatError()
    {
        BvhFormatException e = Assert.Throws<BvhFormatException>(() => BvhParser.ParseText(Small.Replace("ROOT Hips", "ROOT \u00A0\u2003", StringComparison.Ordinal), "x.bvh"));
        Assert.Equal((2, 6), (e.Line, e.Column));
        Assert.Contains("ROOT needs a name, found only white space", e.Message, StringComparison.Ordinal);
    }

    [Fact]
    public void Parse_RepeatedJointName_Warns()
    {
        const string Text = """
            HIERARCHY
            ROOT Hips
            {
              OFFSET 0 0 0
              JOINT Leg
              {
                OFFSET 1 0 0
              }
              JOINT Leg
              {
                OFFSET -1 0 0
              }
            }
            MOTION
            Frames: 1
            Frame Time: 0.1

            """;
        BvhData data = BvhParser.ParseText(Text, "x.bvh");
        BvhWarning warning = Assert.Single(data.Warnings);
        Assert.Equal("x.bvh(9,9): warning: the joint name 'Leg' is used again (first on line 5); FindJoint returns the first, outputs call this one 'Leg~2'", warning.ToString());
        Assert.Equal(new Vector3d(1, 0, 0), data.Skeleton.FindJoint("Leg")!.Offset);
    }

    [Fact]
    public void ParseLenient_BadValues_TakePreviousFrameAndWarnWithPosition()
    {
        string text = Small.Replace("4 5 6", "4 1,5 nan", StringComparison.Ordinal);
        Assert.Throws<BvhFormatException>(() => BvhParser.ParseText(text, "x.bvh"));
        BvhData data = BvhParser.ParseText(text, "x.bvh", new BvhParseOptions { Lenient = true });
        Assert.Equal([4.0, 2.0, 3.0], data.GetFrame(1).ToArray());
        Assert.Equal(
            [
                "x.bvh(15,3): warning: expected a number for value 2 of frame 1, found '1,5' (BVH numbers use '.' for decimals and no thousands separators); the previous frame's value is used",
                "x.bvh(15,7): warning: expected a number for value 3 of frame 1, found 'nan' (numbers must be finite); the previous frame's value is used",
            ],
            data.Warnings.Select(w => w.ToString()));
    }

    [Fact]
    public void ParseLenient_ShortAndLongLines_FillFromPreviousAndIgnoreExtras()
    {
        string text = Small.Replace("1 2 3", "1 2 3 99 98", StringComparison.Ordinal).Replace("4 5 6", "4", StringComparison.Ordinal);
        BvhData data = BvhParser.ParseText(text, "x.bvh", new BvhParseOptions { Lenient = true });
        Assert.Equal([1.0, 2.0, 3.0], data.GetFrame(0).ToArray());
        Assert.Equal([4.0, 2.0, 3.0], data.GetFrame(1).ToArray());
        Assert.Equal(
            [
                "x.bvh(14,7): warning: frame 0 has more than 3 values (one per channel); found '99'",
                "x.bvh(15,2): warning: frame 1 has 1 value, expected 3 (one per channel)",
            ],
            data.Warnings.Select(w => w.ToString()));
    }

    [Fact]
    public void ParseLenient_FileCutMidFrame_KeepsWhatWasRead()
    {
        string text = Small[..Small.LastIndexOf("5 6", StringComparison.Ordinal)];
        BvhData data = BvhParser.ParseText(text, "x.bvh", new BvhParseOptions { Lenient = true });
        Assert.Equal(2, data.FrameCount);
        Assert.Equal([4.0, 2.0, 3.0], data.GetFrame(1).ToArray());
        Assert.Single(data.Warnings);
    }

    [Fact]
    public void ParseLenient_ManyProblems_KeepsMaxWarningsAndCountsTheRest()
    {
        var text = new StringBuilder(Small.Replace("Frames: 2", "Frames: 250", StringComparison.Ordinal));
        text.Append('\n');
        for (int i = 2; i < 250; i++)
        {
            text.Append("x y z\n");
        }

        BvhData data = BvhParser.ParseText(text.ToString(), "x.bvh", new BvhParseOptions { Lenient = true, MaxWarnings = 10 });
        Assert.Equal(250, data.FrameCount);
        Assert.Equal(11, data.Warnings.Count);
        Assert.EndsWith("734 more warnings not listed", data.Warnings[^1].Message, StringComparison.Ordinal);
        Assert.Equal([4.0, 5.0, 6.0], data.GetFrame(249).ToArray());
    }

    [Fact]
    public void ParseLenient_BrokenHierarchy_IsStillAnError()
    {
        string text = Small.Replace("OFFSET 0 1 0", "OFFSET 0 1", StringComparison.Ordinal);
        BvhFormatException e = Assert.Throws<BvhFormatException>(() => BvhParser.ParseText(text, "x.bvh", new BvhParseOptions { Lenient = true }));
        Assert.Equal(8, e.Line);
    }

    [Fact]
    public void Info_VeryDeepChain_KeepsLinesShort()
    {
        var text = new StringBuilder("HIERARCHY\nROOT J\n{\nOFFSET 0 0 0\n");
        for (int i = 0; i < 5_000; i++)
        {
            text.Append("JOINT J").Append(i).Append("\n{\nOFFSET 0 1 0\n");
        }

        text.Append('}', 5_001).Append("\nMOTION\nFrames: 0\nFrame Time: 0.1\n");
        CliResult result = CliRunner.RunWithInput(Encoding.UTF8.GetBytes(text.ToString()), "info", "-");
        Assert.Equal(0, result.ExitCode);
        Assert.All(result.Stdout.Split('\n'), line => Assert.True(line.Length < 120, line));
        Assert.Contains("[depth 5000] JOINT J4999  offset (0, 1, 0)", result.Stdout, StringComparison.Ordinal);
    }

    [Fact]
    public void Parse_RealFileCutAtEveryByte_FailsWithPositionOrParsesWhenComplete()
    {
        byte[] whole = File.ReadAllBytes(TestPaths.DataFile("opencollar_foot-top.bvh"));
        int lastLineStart = Array.LastIndexOf(whole, (byte)'\n', whole.Length - 2) + 1;
        for (int length = 0; length < whole.Length; length++)
        {
            byte[] cut = whole[..length];
            try
            {
                BvhData data = BvhParser.Parse(new MemoryStream(cut), "cut.bvh");

                // Only a cut inside the last frame line can still hold every value (a shorter last number).
                Assert.True(length > lastLineStart, $"a file cut to {length} bytes parsed");
                Assert.Equal(2, data.FrameCount);
            }
            catch (BvhFormatException e)
            {
                Assert.True(e.Line >= 1 && e.Column >= 1, $"cut at {length}: {e.Message}");
            }
        }
    }

    /// <summary>A stream that cannot seek or report its length, like a pipe.</summary>
    private sealed class ForwardOnlyStream(byte[] bytes) : MemoryStream(bytes)
    {
        public override bool CanSeek => false;

        public override long Length => throw new NotSupportedException();
    }
}
