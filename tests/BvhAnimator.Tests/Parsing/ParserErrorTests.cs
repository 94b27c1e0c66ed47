using System.Text;
using Xunit.Sdk;

namespace BvhAnimator.Tests;

/// <summary>
/// What <see cref="BvhParser"/> rejects, and where it says the problem is.
/// </summary>
/// <remarks>
/// Most cases change one line of <see cref="ParserTests.Small"/>, whose lines are:
/// <code>
///  1 HIERARCHY
///  2 ROOT Hips
///  3 {
///  4     OFFSET 0 0 0
///  5     CHANNELS 3 Xposition Yposition Zposition
///  6     End Site
///  7     {
///  8         OFFSET 0 1 0
///  9     }
/// 10 }
/// 11 MOTION
/// 12 Frames: 1
/// 13 Frame Time: 0.1
/// 14 1 2 3
/// </code>
/// Columns are 1-based characters; a tab counts as one.
/// </remarks>
public sealed class ParserErrorTests
{
    private const string Source = "test.bvh";

    // ---------------------------------------------------------------- start of the file

    [Fact]
    public void Parse_EmptyText_FailsAtStart()
    {
        AssertError("", 1, 1, "expected the file to start with HIERARCHY, found an empty file");
    }

    [Fact]
    public void Parse_WhitespaceOnly_FailsAtEnd()
    {
        AssertError("\n  \t\n   ", 3, 4, "expected the file to start with HIERARCHY, found only blank lines");
    }

    [Fact]
    public void Parse_SpacesOnOneLine_FailsAtEnd()
    {
        AssertError(" \t ", 1, 4, "expected the file to start with HIERARCHY");
    }

    [Fact]
    public void Parse_FirstWordNotHierarchy_FailsAtIt()
    {
        AssertError(WithLine(Small, 1, "  HIERARCHIE"), 1, 3, "expected the file to start with HIERARCHY, found 'HIERARCHIE'");
    }

    [Fact]
    public void Parse_HierarchyMissing_FailsAtRoot()
    {
        AssertError(Small["HIERARCHY\n".Length..], 1, 1, "expected the file to start with HIERARCHY, found 'ROOT'");
    }

    [Theory]
    [InlineData("HIERARCHY", 1, 10)]
    [InlineData("HIERARCHY\n", 2, 1)]
    [InlineData("HIERARCHY  \r\n\r\n  ", 3, 3)]
    public void Parse_OnlyHierarchy_FailsAtEndExpectingRoot(string text, int line, int column)
    {
        AssertError(text, line, column, "expected ROOT, found the end of the file");
    }

    [Fact]
    public void Parse_MotionWithoutRoot_FailsAtMotion()
    {
        const string Text = """
            HIERARCHY
            MOTION
            Frames: 0
            Frame Time: 0.1
            """;

        AssertError(Text, 2, 1, "expected ROOT, found 'MOTION'");
    }

    // ---------------------------------------------------------------- ROOT, JOINT, End Site and braces

    [Theory]
    [InlineData("ROOT")]
    [InlineData("ROOT   ")]
    [InlineData("ROOT\t{")]
    [InlineData("ROOT {")]
    public void Parse_RootWithoutName_FailsAfterKeyword(string rootLine)
    {
        AssertError(WithLine(Small, 2, rootLine), 2, 5, "ROOT needs a name on the same line");
    }

    [Fact]
    public void Parse_JointWithoutName_FailsAfterKeyword()
    {
        AssertError(WithLine(Small, 6, "    JOINT"), 6, 10, "JOINT needs a name on the same line");
    }

    [Fact]
    public void Parse_MissingOpenBraceAfterRoot_FailsAtNextWord()
    {
        AssertError(WithLine(Small, 3, ""), 4, 5, "expected '{' after ROOT 'Hips', found 'OFFSET'");
    }

    [Fact]
    public void Parse_MissingOpenBraceAfterEndSite_FailsAtNextWord()
    {
        AssertError(WithLine(Small, 7, ""), 8, 9, "expected '{' after the End Site of 'Hips', found 'OFFSET'");
    }

    [Fact]
    public void Parse_FileEndsAfterRootName_FailsAtEnd()
    {
        AssertError("HIERARCHY\nROOT Hips", 2, 10, "expected '{' after ROOT 'Hips', found the end of the file");
    }

    [Fact]
    public void Parse_FileEndsInsideRoot_FailsAtEndExpectingCloseBrace()
    {
        AssertError(UpTo(Small, 9), 9, 6, "the file ends inside ROOT 'Hips' (opened on line 2); expected '}'");
    }

    [Fact]
    public void Parse_FileEndsInsideJoint_NamesTheInnermostJoint()
    {
        const string Text = """
            HIERARCHY
            ROOT Hips
            {
                OFFSET 0 0 0
                JOINT Chest
                {
                    OFFSET 0 1 0
                    End Site
                    {
                        OFFSET 0 1 0
                    }
            """;

        AssertError(Text, 11, 10, "the file ends inside JOINT 'Chest' (opened on line 5); expected '}'");
    }

    [Fact]
    public void Parse_FileEndsInsideEndSite_FailsAtEnd()
    {
        AssertError(UpTo(Small, 8), 8, 21, "the file ends inside the End Site of 'Hips' (opened on line 6)");
    }

    [Fact]
    public void Parse_MotionBeforeRootIsClosed_FailsAtMotion()
    {
        AssertError(WithLine(Small, 10, ""), 11, 1, "expected '}' to close ROOT 'Hips' (opened on line 2) before MOTION");
    }

    [Fact]
    public void Parse_RootInsideOpenJoint_FailsAtRoot()
    {
        AssertError(WithLine(Small, 10, "ROOT Other"), 10, 1, "expected '}' to close ROOT 'Hips' (opened on line 2) before ROOT");
    }

    [Fact]
    public void Parse_ExtraCloseBrace_FailsAtIt()
    {
        AssertError(WithLine(Small, 10, "}\n  }"), 11, 3, "expected ROOT or MOTION, found '}'");
    }

    [Fact]
    public void Parse_UnknownWordInJoint_FailsAtIt()
    {
        AssertError(WithLine(Small, 5, "    CHANNEL 3 Xposition Yposition Zposition"), 5, 5, "expected OFFSET, CHANNELS, JOINT, End Site or '}' in ROOT 'Hips', found 'CHANNEL'");
    }

    [Theory]
    [InlineData("    End Sight", 9, "expected 'Site' after 'End', found 'Sight'")]
    [InlineData("    End", 8, "expected 'Site' after 'End'")]
    [InlineData("    End  ", 10, "expected 'Site' after 'End'")]
    [InlineData("    End Site Site", 14, "expected '{' after the End Site of 'Hips', found 'Site'")]
    public void Parse_EndNotFollowedBySite_Fails(string endLine, int column, string phrase)
    {
        AssertError(WithLine(Small, 6, endLine), 6, column, phrase);
    }

    [Fact]
    public void Parse_JointInsideEndSite_FailsAtJoint()
    {
        AssertError(WithLine(Small, 8, "        OFFSET 0 1 0\n        JOINT Toe"), 9, 9, "an End Site has no children");
    }

    [Fact]
    public void Parse_EndSiteWithoutOffset_FailsAtCloseBrace()
    {
        AssertError(WithLine(Small, 8, ""), 9, 5, "the End Site of 'Hips' has no OFFSET");
    }

    [Fact]
    public void Parse_ChildBeforeOffset_FailsAtChild()
    {
        AssertError(WithLine(Small, 4, ""), 6, 5, "ROOT 'Hips' needs its OFFSET before its children");
    }

    // ---------------------------------------------------------------- OFFSET

    [Theory]
    [InlineData("    OFFSET 1 2", 15, "OFFSET needs 3 numbers on its line, found 2")]
    [InlineData("    OFFSET 1", 13, "OFFSET needs 3 numbers on its line, found 1")]
    [InlineData("    OFFSET", 11, "OFFSET needs 3 numbers on its line, found 0")]
    [InlineData("    OFFSET 1 2\n    3", 15, "OFFSET needs 3 numbers on its line, found 2")]
    [InlineData("\tOFFSET\t1\t2", 12, "OFFSET needs 3 numbers on its line, found 2")]
    public void Parse_OffsetWithTooFewValues_FailsAtLineEnd(string offsetLine, int column, string phrase)
    {
        AssertError(WithLine(Small, 4, offsetLine), 4, column, phrase);
    }

    [Fact]
    public void Parse_EndSiteOffsetWithTwoValues_FailsAtLineEnd()
    {
        AssertError(WithLine(Small, 8, "        OFFSET 0 1"), 8, 19, "OFFSET needs 3 numbers on its line, found 2");
    }

    [Theory]
    [InlineData("    OFFSET 1 abc 3", 14, "expected a number for the OFFSET's Y, found 'abc'")]
    [InlineData("    OFFSET x 0 0", 12, "expected a number for the OFFSET's X, found 'x'")]
    [InlineData("    OFFSET 0 0 1e", 16, "expected a number for the OFFSET's Z, found '1e'")]
    [InlineData("    OFFSET 0 0 1e999", 16, "numbers must be finite")]
    [InlineData("    OFFSET 0 NaN 0", 14, "expected a number for the OFFSET's Y")]
    public void Parse_OffsetWithBadValue_FailsAtValue(string offsetLine, int column, string phrase)
    {
        AssertError(WithLine(Small, 4, offsetLine), 4, column, phrase);
    }

    [Fact]
    public void Parse_OffsetWithFourValues_FailsAtFourth()
    {
        AssertError(WithLine(Small, 4, "    OFFSET 1 2 3 4"), 4, 18, "OFFSET takes 3 numbers; found a fourth value '4'");
    }

    [Fact]
    public void Parse_SecondOffset_FailsAtIt()
    {
        AssertError(WithLine(Small, 5, "    OFFSET 1 1 1"), 5, 5, "ROOT 'Hips' has a second OFFSET (the first is on line 4)");
    }

    [Fact]
    public void Parse_SecondOffsetInEndSite_FailsAtIt()
    {
        AssertError(WithLine(Small, 8, "        OFFSET 0 1 0\n\tOFFSET 0 2 0"), 9, 2, "the End Site of 'Hips' has a second OFFSET (the first is on line 8)");
    }

    // ---------------------------------------------------------------- CHANNELS

    [Theory]
    [InlineData("    CHANNELS 2 Xposition Yposition Zposition", "CHANNELS declares 2 channels but lists 3")]
    [InlineData("    CHANNELS 4 Xposition Yposition Zposition", "CHANNELS declares 4 channels but lists 3")]
    [InlineData("    CHANNELS 1", "CHANNELS declares 1 channel but lists 0")]
    [InlineData("    CHANNELS 0 Xposition", "CHANNELS declares 0 channels but lists 1")]
    public void Parse_ChannelCountNotMatchingNames_FailsAtCount(string channelsLine, string phrase)
    {
        AssertError(WithLine(Small, 5, channelsLine), 5, 14, phrase);
    }

    [Fact]
    public void Parse_SixChannelsDeclaredAndSevenListed_FailsAtSeventh()
    {
        AssertError(
            WithLine(Small, 5, "    CHANNELS 6 Xposition Yposition Zposition Xrotation Yrotation Zrotation Xrotation"),
            5,
            76,
            "CHANNELS declares 6 channels but lists more; found 'Xrotation'");
    }

    [Theory]
    [InlineData("    CHANNELS -1 Xposition", "expected the number of channels (0 to 6), found '-1'")]
    [InlineData("    CHANNELS three Xposition Yposition Zposition", "expected the number of channels (0 to 6), found 'three'")]
    [InlineData("    CHANNELS 3.0 Xposition Yposition Zposition", "expected the number of channels (0 to 6), found '3.0'")]
    [InlineData("    CHANNELS Xposition Yposition Zposition", "expected the number of channels (0 to 6), found 'Xposition'")]
    [InlineData("    CHANNELS 7 Xposition Yposition Zposition Xrotation Yrotation Zrotation Xposition", "a joint has at most 6 channels, but CHANNELS declares 7")]
    [InlineData("    CHANNELS 2000000000 Xposition Yposition Zposition", "a joint has at most 6 channels, but CHANNELS declares 2000000000")]
    [InlineData("    CHANNELS 99999999999999999999999 Xposition", "a joint has at most 6 channels, but CHANNELS declares 99999999999999999999999")]
    public void Parse_BadChannelCount_FailsAtCount(string channelsLine, string phrase)
    {
        AssertError(WithLine(Small, 5, channelsLine), 5, 14, phrase);
    }

    [Fact]
    public void Parse_ChannelsWithoutCount_FailsAtLineEnd()
    {
        AssertError(WithLine(Small, 5, "    CHANNELS"), 5, 13, "CHANNELS needs a channel count");
    }

    [Theory]
    [InlineData("    CHANNELS 3 Xposition Wrotation Zposition", 26, "'Wrotation'")]
    [InlineData("    CHANNELS 3 Xposition Yposition Zpos", 36, "'Zpos'")]
    [InlineData("    CHANNELS 3 Xposition Yposition Zpositions", 36, "'Zpositions'")]
    [InlineData("    CHANNELS 3 X Y Z", 16, "'X'")]
    public void Parse_UnknownChannelName_FailsAtIt(string channelsLine, int column, string quoted)
    {
        BvhFormatException error = AssertError(WithLine(Small, 5, channelsLine), 5, column, "unknown channel " + quoted);

        Assert.Contains("expected Xposition, Yposition, Zposition, Xrotation, Yrotation or Zrotation", error.Reason, StringComparison.Ordinal);
    }

    [Theory]
    [InlineData("    CHANNELS 3 Xposition Yposition Xposition", 36, "the channel Xposition is listed twice")]
    [InlineData("    CHANNELS 2 Zrotation Zrotation", 26, "the channel Zrotation is listed twice")]
    public void Parse_RepeatedChannelName_FailsAtRepeat(string channelsLine, int column, string phrase)
    {
        AssertError(WithLine(Small, 5, channelsLine), 5, column, phrase);
    }

    [Fact]
    public void Parse_ChannelsInsideEndSite_FailsAtChannels()
    {
        AssertError(WithLine(Small, 8, "        OFFSET 0 1 0\n        CHANNELS 1 Xrotation"), 9, 9, "an End Site has no channels");
    }

    [Fact]
    public void Parse_ChannelsAfterChildJoint_FailsAtChannels()
    {
        const string Text = """
            HIERARCHY
            ROOT Hips
            {
                OFFSET 0 0 0
                JOINT Chest
                {
                    OFFSET 0 1 0
                    End Site
                    {
                        OFFSET 0 1 0
                    }
                }
                CHANNELS 3 Xposition Yposition Zposition
            }
            MOTION
            Frames: 0
            Frame Time: 0.1
            """;

        AssertError(Text, 13, 5, "the CHANNELS of ROOT 'Hips' must come before its children");
    }

    [Fact]
    public void Parse_SecondChannelsLine_FailsAtIt()
    {
        AssertError(WithLine(Small, 6, "    CHANNELS 1 Xrotation\n    End Site"), 6, 5, "ROOT 'Hips' has a second CHANNELS line (the first is on line 5)");
    }

    // ---------------------------------------------------------------- MOTION header

    [Fact]
    public void Parse_NoMotion_FailsAtEnd()
    {
        AssertError(UpTo(Small, 10), 10, 2, "expected ROOT or MOTION, found the end of the file");
        AssertError(UpTo(Small, 10) + "\n\n", 12, 1, "expected ROOT or MOTION, found the end of the file");
    }

    [Fact]
    public void Parse_WordOtherThanMotionAfterRoot_FailsAtIt()
    {
        AssertError(WithLine(Small, 11, "MOTIONS"), 11, 1, "expected ROOT or MOTION, found 'MOTIONS'");
    }

    [Fact]
    public void Parse_FileEndsAfterMotion_FailsAtEnd()
    {
        AssertError(UpTo(Small, 11), 11, 7, "expected 'Frames:' after MOTION, found the end of the file");
    }

    [Theory]
    [InlineData("")]
    [InlineData("Frames 1")]
    [InlineData("Frame: 1")]
    public void Parse_MissingFrames_FailsAtNextWord(string framesLine)
    {
        string text = WithLine(Small, 12, framesLine);
        string found = framesLine.Length == 0 ? "'Frame'" : $"'{framesLine.Split(' ')[0]}'";

        AssertError(text, framesLine.Length == 0 ? 13 : 12, 1, "expected 'Frames:' after MOTION, found " + found);
    }

    [Theory]
    [InlineData("Frames: two", "found 'two'")]
    [InlineData("Frames: -1", "found '-1'")]
    [InlineData("Frames: 1.5", "found '1.5'")]
    [InlineData("Frames: +1", "found '+1'")]
    public void Parse_BadFrameCount_FailsAtValue(string framesLine, string found)
    {
        AssertError(WithLine(Small, 12, framesLine), 12, 9, "expected the number of frames (a whole number, 0 or more) after 'Frames:', " + found);
    }

    [Theory]
    [InlineData("Frames: 2147483648", "the frame count 2147483648 is too large (at most 2147483647)")]
    [InlineData("Frames: 4294967297", "the frame count 4294967297 is too large")]
    [InlineData("Frames: 99999999999999999999", "the frame count 99999999999999999999 is too large (at most 2147483647)")]
    public void Parse_FrameCountAboveIntMax_FailsAtValue(string framesLine, string phrase)
    {
        AssertError(WithLine(Small, 12, framesLine), 12, 9, phrase);
    }

    [Fact]
    public void Parse_FramesWithoutValue_FailsAtLineEnd()
    {
        AssertError(WithLine(Small, 12, "Frames:  "), 12, 10, "expected the number of frames after 'Frames:'");
    }

    [Fact]
    public void Parse_MissingFrameTime_FailsAtFirstValue()
    {
        AssertError(WithLine(Small, 13, ""), 14, 1, "expected 'Frame Time:' after the frame count, found '1'");
    }

    [Fact]
    public void Parse_FileEndsAfterFrames_FailsAtEnd()
    {
        AssertError(UpTo(Small, 12), 12, 10, "expected 'Frame Time:' after the frame count, found the end of the file");
    }

    [Theory]
    [InlineData("Frame 0.1", 7, "expected 'Time:' after 'Frame', found '0.1'")]
    [InlineData("Frame Time 0.1", 7, "expected 'Time:' after 'Frame', found 'Time'")]
    [InlineData("Frame", 6, "expected 'Time:' after 'Frame'")]
    [InlineData("Frame Time:", 12, "expected the frame time in seconds after 'Frame Time:'")]
    [InlineData("Frame Time: 0.1 1 2 3", 17, "expected the end of the line after the frame time, found '1'")]
    public void Parse_MalformedFrameTimeLine_Fails(string frameTimeLine, int column, string phrase)
    {
        AssertError(WithLine(Small, 13, frameTimeLine), 13, column, phrase);
    }

    [Theory]
    [InlineData("fast", "expected a number for the frame time, found 'fast'")]
    [InlineData("0.1s", "expected a number for the frame time, found '0.1s'")]
    [InlineData("nan", "expected a number for the frame time")]
    [InlineData("inf", "expected a number for the frame time")]
    [InlineData("1e999", "numbers must be finite")]
    public void Parse_NonNumericFrameTime_FailsAtValue(string value, string phrase)
    {
        AssertError(WithLine(Small, 13, "Frame Time: " + value), 13, 13, phrase);
    }

    [Theory]
    [InlineData("-0.1")]
    [InlineData("-1e-300")]
    public void Parse_NegativeFrameTime_FailsAtValue(string value)
    {
        AssertError(WithLine(Small, 13, "Frame Time: " + value), 13, 13, $"the frame time must not be negative, found '{value}'");
    }

    // ---------------------------------------------------------------- frames

    [Theory]
    [InlineData("1 2", 4, "frame 0 has 2 values, expected 3 (one per channel)")]
    [InlineData("1", 2, "frame 0 has 1 value, expected 3 (one per channel)")]
    [InlineData("\t1\t2", 5, "frame 0 has 2 values, expected 3")]
    public void Parse_FrameWithTooFewValues_FailsAtLineEnd(string frameLine, int column, string phrase)
    {
        AssertError(WithLine(Small, 14, frameLine), 14, column, phrase);
        AssertError(WithLine(Small, 14, frameLine + "\r\n"), 14, column, phrase);
    }

    [Fact]
    public void Parse_LaterFrameWithTooFewValues_DoesNotTakeValuesFromNextLine()
    {
        string text = WithLine(WithLine(Small, 12, "Frames: 3"), 14, "1 2 3\n4 5\n6 7 8");

        AssertError(text, 15, 4, "frame 1 has 2 values, expected 3");
    }

    [Theory]
    [InlineData("1 2 3 4", 7, "frame 0 has more than 3 values (one per channel); found '4'")]
    [InlineData("1 2 3 x", 7, "found 'x'")]
    [InlineData("1\t2\t3\t\t4", 8, "found '4'")]
    public void Parse_FrameWithTooManyValues_FailsAtExtraValue(string frameLine, int column, string phrase)
    {
        AssertError(WithLine(Small, 14, frameLine), 14, column, phrase);
    }

    [Theory]
    [InlineData("1 x 3", 3, "expected a number for value 2 of frame 0, found 'x'")]
    [InlineData("a 2 3", 1, "expected a number for value 1 of frame 0, found 'a'")]
    [InlineData("1 2 3-", 5, "expected a number for value 3 of frame 0, found '3-'")]
    [InlineData("1 2 0x10", 5, "found '0x10'")]
    [InlineData("1 2 --3", 5, "found '--3'")]
    [InlineData("1 2 1e", 5, "found '1e'")]
    [InlineData("1 2 .", 5, "found '.'")]
    public void Parse_NonNumericFrameValue_FailsAtValue(string frameLine, int column, string phrase)
    {
        AssertError(WithLine(Small, 14, frameLine), 14, column, phrase);
    }

    [Theory]
    [InlineData("nan")]
    [InlineData("NaN")]
    [InlineData("-nan")]
    [InlineData("inf")]
    [InlineData("-inf")]
    [InlineData("Infinity")]
    [InlineData("-Infinity")]
    [InlineData("1e999")]
    [InlineData("-1e999")]
    [InlineData("1e400")]
    public void Parse_NonFiniteFrameValue_FailsAtValue(string value)
    {
        AssertError(WithLine(Small, 14, $"1 {value} 3"), 14, 3, $"expected a number for value 2 of frame 0, found '{value}'");
    }

    [Fact]
    public void Parse_OverflowingFrameValue_SaysNumbersMustBeFinite()
    {
        AssertError(WithLine(Small, 14, "1 2 1e999"), 14, 5, "(numbers must be finite)");
    }

    [Fact]
    public void Parse_FewerDataLinesThanDeclared_FailsAtEndNamingCountAndLine()
    {
        string text = WithLine(WithLine(Small, 12, "Frames: 3"), 14, "1 2 3\n4 5 6");

        AssertError(text, 15, 6, "the file ends after 2 frames, but Frames: on line 12 declares 3");
        AssertError(text + "\n\n", 17, 1, "the file ends after 2 frames, but Frames: on line 12 declares 3");
    }

    [Fact]
    public void Parse_NoDataLines_FailsAtEnd()
    {
        AssertError(UpTo(Small, 13), 13, 16, "the file ends after 0 frames, but Frames: on line 12 declares 1");
    }

    [Fact]
    public void Parse_FramesLineAfterBlankLines_ReportsItsLine()
    {
        string text = WithLine(Small, 12, "\n\nFrames: 2");

        AssertError(text, 16, 6, "the file ends after 1 frame, but Frames: on line 14 declares 2");
    }

    // ---------------------------------------------------------------- numbers and cultures

    [Theory]
    [InlineData("")]
    [InlineData("de-DE")]
    [InlineData("tr-TR")]
    public void Parse_CommaInFrameValue_IsErrorUnderAnyCulture(string cultureName)
    {
        using var scope = new CultureScope(cultureName);

        BvhFormatException error = AssertError(WithLine(Small, 14, "1 1,5 3"), 14, 3, "expected a number for value 2 of frame 0, found '1,5'");

        Assert.Contains("(BVH numbers use '.' for decimals and no thousands separators)", error.Reason, StringComparison.Ordinal);
    }

    [Theory]
    [InlineData("    OFFSET 1,5 0 0", 12, "the OFFSET's X, found '1,5'")]
    [InlineData("    OFFSET 0 0 1,000", 16, "the OFFSET's Z, found '1,000'")]
    [InlineData("    OFFSET 0 1,5,0 0", 14, "the OFFSET's Y, found '1,5,0'")]
    public void Parse_CommaInOffset_IsErrorWithHint(string offsetLine, int column, string phrase)
    {
        BvhFormatException error = AssertError(WithLine(Small, 4, offsetLine), 4, column, phrase);

        Assert.Contains("thousands separators", error.Reason, StringComparison.Ordinal);
    }

    [Fact]
    public void Parse_CommaInFrameTime_IsErrorWithHint()
    {
        BvhFormatException error = AssertError(WithLine(Small, 13, "Frame Time: 0,033"), 13, 13, "the frame time, found '0,033'");

        Assert.Contains("'.' for decimals", error.Reason, StringComparison.Ordinal);
    }

    [Fact]
    public void Parse_ThousandsSeparatorInFrameValue_IsErrorNotThousands()
    {
        BvhFormatException error = AssertError(WithLine(Small, 14, "1 2 1,000.5"), 14, 5, "found '1,000.5'");

        Assert.Contains("no thousands separators", error.Reason, StringComparison.Ordinal);
    }

    [Fact]
    public void Parse_LowercaseMotionInOpenJointUnderTurkishCulture_NamesItInvariantly()
    {
        using var scope = new CultureScope("tr-TR");

        AssertError(WithLine(WithLine(Small, 10, ""), 11, "motion"), 11, 1, "before MOTION");
    }

    // ---------------------------------------------------------------- line ends, tabs, BOM and long lines

    [Theory]
    [InlineData("\n")]
    [InlineData("\r\n")]
    [InlineData("\r")]
    public void Parse_ErrorUnderEachLineEnd_ReportsSameLine(string lineEnd)
    {
        string offsetError = WithLine(Small, 8, "        OFFSET 0 x 0").ReplaceLineEndings(lineEnd);
        string frameError = (WithLine(Small, 14, "1 2") + "\n").ReplaceLineEndings(lineEnd);

        AssertError(offsetError, 8, 18, "the OFFSET's Y, found 'x'");
        AssertError(frameError, 14, 4, "frame 0 has 2 values");
    }

    [Fact]
    public void Parse_MixedLineEnds_CountEachOnce()
    {
        string[] lines = WithLine(Small, 14, "1 2 3 4").Split('\n');
        string[] ends = ["\n", "\r\n", "\r"];
        string text = string.Concat(lines.Select((line, i) => line + ends[i % 3]));
        Assert.Contains("\r\n", text, StringComparison.Ordinal);

        AssertError(text, 14, 7, "more than 3 values");
    }

    [Fact]
    public void Parse_LineFeedThenCarriageReturn_CountsTwoLines()
    {
        string text = WithLine(Small, 4, "    OFFSET 0 0 0\n\r    OFFSET 1 1 1");

        AssertError(text, 6, 5, "has a second OFFSET (the first is on line 4)");
    }

    [Fact]
    public void Parse_ErrorOnFirstLineAfterByteOrderMarkInString_DoesNotCountMark()
    {
        AssertError("\uFEFFHIERARCHY x", 1, 11, "expected ROOT, found 'x'");
        AssertError("\uFEFFROOT Hips", 1, 1, "expected the file to start with HIERARCHY, found 'ROOT'");
    }

    [Fact]
    public void Parse_ErrorOnFirstLineAfterByteOrderMarkInStream_DoesNotCountMark()
    {
        AssertError([0xEF, 0xBB, 0xBF, .. "HIERARCHY x"u8], 1, 11, "expected ROOT, found 'x'");
        AssertError([0xEF, 0xBB, 0xBF], 1, 1, "found an empty file");
    }

    [Fact]
    public void Parse_ByteOrderMarkNotAtStart_IsNotSkipped()
    {
        AssertError("HIERARCHY\n\uFEFFROOT Hips", 2, 1, "expected ROOT, found '\uFEFFROOT'");
    }

    [Fact]
    public void Parse_ErrorAfterLongLine_CountsColumnsAcrossReadBuffer()
    {
        string padding = new(' ', 70_000);
        string text = WithLine(Small, 14, $"1{padding}2 3 4");

        AssertError(text, 14, 70_006, "found '4'");
        AssertError(new OneByteAtATimeStream(Encoding.UTF8.GetBytes(text)), 14, 70_006, "found '4'");
    }

    [Fact]
    public void Parse_ErrorAfterManyLines_CountsLinesAcrossReadBuffer()
    {
        string frames = string.Concat(Enumerable.Repeat("1 2 3\r\n", 30_000));
        string text = WithLine(WithLine(Small, 12, "Frames: 30001"), 14, frames + "1 2 3 4");

        AssertError(text, 30_014, 7, "frame 30000 has more than 3 values");
    }

    [Fact]
    public void Parse_SameErrorsThroughEveryEntryPoint()
    {
        string[] texts =
        [
            WithLine(Small, 4, "    OFFSET 1 2"),
            WithLine(Small, 5, "    CHANNELS 3 Xposition Wrotation Zposition"),
            WithLine(Small, 10, ""),
            WithLine(Small, 12, "Frames: -1"),
            WithLine(Small, 14, "1 2"),
            "\uFEFF" + WithLine(Small, 14, "1 2 3 4").ReplaceLineEndings("\r\n"),
            UpTo(Small, 13),
            "",
        ];

        foreach (string text in texts)
        {
            BvhFormatException expected = Assert.Throws<BvhFormatException>(() => BvhParser.ParseText(text, Source));
            using var reader = new StringReader(text);
            BvhFormatException fromReader = Assert.Throws<BvhFormatException>(() => BvhParser.Parse(reader, Source));
            using var trickle = new OneByteAtATimeStream(Encoding.UTF8.GetBytes(text));
            BvhFormatException fromTrickle = Assert.Throws<BvhFormatException>(() => BvhParser.Parse(trickle, Source));

            Assert.Equal(expected.Message, fromReader.Message);
            Assert.Equal(expected.Message, fromTrickle.Message);
        }
    }

    [Fact]
    public void ParseFile_Error_UsesPathAsSourceName()
    {
        string path = Path.Combine(Path.GetTempPath(), $"bvhanimator-parser-error-{Guid.NewGuid():N}.bvh");
        try
        {
            File.WriteAllText(path, WithLine(Small, 14, "1 2"));

            BvhFormatException error = Assert.Throws<BvhFormatException>(() => BvhParser.ParseFile(path));

            Assert.Equal(path, error.SourceName);
            Assert.Equal((14, 4), (error.Line, error.Column));
            Assert.StartsWith($"{path}(14,4): error: frame 0 has 2 values", error.Message, StringComparison.Ordinal);
        }
        finally
        {
            File.Delete(path);
        }
    }

    // ---------------------------------------------------------------- bytes that are not UTF-8 text

    [Theory]
    [InlineData("ROOT Hi§ps", "00", 2, 6, "the ROOT name")]
    [InlineData("ROOT Hi§ps", "FF", 2, 6, "the ROOT name")]
    [InlineData("ROOT Hi§ps", "C3", 2, 6, "is not valid UTF-8 text")]
    [InlineData("ROOT Hi§ps", "C0AF", 2, 6, "is not valid UTF-8 text")]
    [InlineData("ROOT Hi§ps", "EDA080", 2, 6, "is not valid UTF-8 text")]
    [InlineData("ROOT §", "80", 2, 6, "is not valid UTF-8 text")]
    [InlineData("    JOINT Ch§est", "00", 6, 11, "the JOINT name")]
    public void Parse_BadBytesInName_FailsAtName(string line, string hex, int lineNumber, int column, string phrase)
    {
        AssertError(WithRawBytes(WithLine(Small, lineNumber, line), hex), lineNumber, column, phrase);
    }

    [Theory]
    [InlineData(14, "1 2§ 3", "FF", 3, "expected a number for value 2 of frame 0")]
    [InlineData(14, "1 § 3", "00", 3, "expected a number for value 2 of frame 0")]
    [InlineData(14, "1 2 3§", "00", 5, "expected a number for value 3 of frame 0")]
    [InlineData(14, "§1 2 3", "FEFF", 1, "expected a number for value 1 of frame 0")]
    [InlineData(14, "1 2 3§", "E282", 5, "expected a number for value 3 of frame 0")]
    [InlineData(4, "    OFFSET 0 §0 0", "00", 14, "expected a number for the OFFSET's Y")]
    [InlineData(4, "    OFFSET 0 0§ 0", "C3", 14, "expected a number for the OFFSET's Y")]
    [InlineData(4, "    OFFSET 0 0.5§ 0", "00", 14, "expected a number for the OFFSET's Y")]
    [InlineData(5, "    CHANNELS 3 Xposition Yposition Zposi§tion", "00", 36, "unknown channel")]
    [InlineData(5, "    CHANNELS 3§ Xposition Yposition Zposition", "FF", 14, "expected the number of channels")]
    [InlineData(12, "Frames: 1§", "00", 9, "expected the number of frames")]
    [InlineData(13, "Frame Time: 0.1§", "00", 13, "expected a number for the frame time")]
    [InlineData(1, "HIER§ARCHY", "00", 1, "expected the file to start with HIERARCHY")]
    [InlineData(11, "MOTION§", "FF", 1, "expected ROOT or MOTION")]
    [InlineData(6, "    End§ Site", "00", 5, "expected OFFSET, CHANNELS, JOINT, End Site or '}'")]
    public void Parse_BadBytesInValueOrKeyword_FailsAtToken(int lineNumber, string line, string hex, int column, string phrase)
    {
        BvhFormatException error = AssertError(WithRawBytes(WithLine(Small, lineNumber, line), hex), lineNumber, column, phrase);

        Assert.DoesNotContain("\0", error.Message, StringComparison.Ordinal);
    }

    [Fact]
    public void Parse_NulInNameOfString_FailsAtName()
    {
        AssertError(WithLine(Small, 2, "ROOT Hi\0ps"), 2, 6, "the ROOT name 'Hi\\x00ps' is not valid UTF-8 text");
    }

    [Theory]
    [InlineData("FFFE")]
    [InlineData("FEFF")]
    public void Parse_Utf16Bytes_FailsMentioningUtf16(string byteOrderMark)
    {
        Encoding encoding = byteOrderMark == "FFFE" ? Encoding.Unicode : Encoding.BigEndianUnicode;
        byte[] bytes = [.. encoding.GetPreamble(), .. encoding.GetBytes(ParserTests.ClassicExample)];
        Assert.Equal(Convert.FromHexString(byteOrderMark), bytes[..2]);

        BvhFormatException error = AssertError(bytes, 1, 1, "expected the file to start with HIERARCHY");

        Assert.Contains("UTF-16", error.Reason, StringComparison.Ordinal);
        Assert.DoesNotContain("\0", error.Message, StringComparison.Ordinal);
    }

    [Fact]
    public void Parse_Utf8WithoutUtf16Mark_HasNoUtf16Hint()
    {
        BvhFormatException error = AssertError(WithLine(Small, 1, "HIERARCH"), 1, 1, "expected the file to start with HIERARCHY");

        Assert.DoesNotContain("UTF-16", error.Reason, StringComparison.Ordinal);
    }

    // ---------------------------------------------------------------- helpers

    /// <summary>Parses <paramref name="text"/> and asserts a <see cref="BvhFormatException"/> at the given place.</summary>
    internal static BvhFormatException AssertError(string text, int line, int column, string phrase) =>
        AssertError(() => BvhParser.ParseText(text, Source), line, column, phrase);

    /// <summary>Parses raw bytes through <see cref="BvhParser.Parse(Stream, string, BvhParseOptions)"/> and asserts the error.</summary>
    internal static BvhFormatException AssertError(byte[] bytes, int line, int column, string phrase)
    {
        using var stream = new MemoryStream(bytes, writable: false);
        return AssertError(stream, line, column, phrase);
    }

    private static BvhFormatException AssertError(Stream stream, int line, int column, string phrase) =>
        AssertError(() => BvhParser.Parse(stream, Source), line, column, phrase);

    private static BvhFormatException AssertError(Func<BvhData> parse, int line, int column, string phrase)
    {
        BvhFormatException error = Assert.Throws<BvhFormatException>(() => parse());
        if (error.Line != line || error.Column != column)
        {
            throw new XunitException($"expected the error at ({line},{column}), got ({error.Line},{error.Column}): {error.Message}");
        }

        Assert.Equal(Source, error.SourceName);
        Assert.Contains(phrase, error.Reason, StringComparison.Ordinal);
        Assert.StartsWith($"{Source}({line},{column}): error: ", error.Message, StringComparison.Ordinal);
        Assert.Equal($"{Source}({line},{column}): error: {error.Reason}", error.Message);
        return error;
    }

    /// <summary><see cref="ParserTests.Small"/>, the file the line-numbered cases edit.</summary>
    private static string Small => ParserTests.Small.ReplaceLineEndings("\n");

    /// <summary>Replaces the 1-based line <paramref name="line"/> of LF-separated <paramref name="text"/>.</summary>
    private static string WithLine(string text, int line, string content)
    {
        string[] lines = text.Split('\n');
        Assert.InRange(line, 1, lines.Length);
        lines[line - 1] = content;
        return string.Join('\n', lines);
    }

    /// <summary>The first <paramref name="lastLine"/> lines of <paramref name="text"/>, without a final line end.</summary>
    private static string UpTo(string text, int lastLine) => string.Join('\n', text.Split('\n').Take(lastLine));

    /// <summary>UTF-8 bytes of <paramref name="text"/> with its one '§' replaced by the raw bytes in <paramref name="hex"/>.</summary>
    private static byte[] WithRawBytes(string text, string hex)
    {
        int at = text.IndexOf('§', StringComparison.Ordinal);
        Assert.True(at >= 0);
        return [.. Encoding.UTF8.GetBytes(text[..at]), .. Convert.FromHexString(hex), .. Encoding.UTF8.GetBytes(text[(at + 1)..])];
    }
}
