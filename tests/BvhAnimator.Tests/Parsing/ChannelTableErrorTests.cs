using System.Text;
using BvhAnimator.ChannelTables;

namespace BvhAnimator.Tests;

/// <summary>Every way <see cref="ChannelTableReader"/> refuses a table: one <see cref="BvhFormatException"/> with the line and column.</summary>
public sealed class ChannelTableErrorTests
{
    private static string Hierarchy => HierarchyWithArm("Arm, left");

    private const string Header = "frame,time,Hips.Xposition,Hips.Yposition,Hips.Zrotation,\"Arm, left.Zrotation\",\"Arm, left.Xrotation\"";

    private static readonly BvhSkeleton s_skeleton = BvhParser.ParseText(Hierarchy).Skeleton;

    [Theory]
    [InlineData("", 1, 1, "the table is empty; expected a header line")]
    [InlineData("\n\r\n", 1, 1, "the table is empty")]
    [InlineData("Frame,time", 1, 1, "column 1 of the header is 'Frame'; a channel table starts with 'frame,time'")]
    [InlineData("frame,time,joint,x,y,z", 1, 12, "this is a table of positions or matrices (one row per joint), not a channel table")]
    [InlineData("frame,time,Hips.Xposition,Hips.Yposiiton", 1, 27, "column 4 of the header is 'Hips.Yposiiton'; did you mean 'Hips.Yposition' (the hierarchy's channel there)")]
    [InlineData("frame,time,Hips.Xposition,hips.Yposition", 1, 27, "names compare exactly, case included")]
    [InlineData("frame,time,Hips.Xposition,LeftArm.Zrotation", 1, 27, "was the table written from this hierarchy?")]
    [InlineData("frame,time,Hips.Xposition,Hips.Zrotation,Hips.Yposition", 1, 27, "column 4 of the header is 'Hips.Zrotation', but the hierarchy's channel there is 'Hips.Yposition' and 'Hips.Zrotation' is column 5")]
    [InlineData("frame,time,Hips.Xposition,Hips.Yposition,Hips.Zrotation", 1, 56, "the header has 5 columns; the hierarchy's 5 channels need 7 (frame, time, then one column per channel of the hierarchy, named <joint>.<channel>): the first missing is 'Arm, left.Zrotation'")]
    [InlineData("frame,time,Hips.Xposition,Hips.Yposition,Hips.Zrotation,Arm, left.Zrotation", 1, 57, "column 6 of the header is 'Arm'")]
    [InlineData(Header + ",extra", 1, 101, "column 8 'extra' is one too many")]
    [InlineData(Header + "\n0,0,1,2,3,4", 2, 12, "this row has 6 columns; the header has 7 (frame, time and 5 channels)")]
    [InlineData(Header + "\n0,0,1,2,3,4,5,6", 2, 15, "this row has 8 columns; the header has 7 (frame, time and 5 channels) (numbers use '.' for decimals")]
    [InlineData(Header + "\n0,0,1,2,3,4,5\n2,0.2,1,2,3,4,5", 3, 1, "expected frame 1 after frame 0 (one row per frame, in order, without gaps), found 2")]
    [InlineData(Header + "\n0,0,1,2,3,4,5\n0,0.1,1,2,3,4,5", 3, 1, "expected frame 1 after frame 0")]
    [InlineData(Header + "\n-1,0,1,2,3,4,5", 2, 1, "expected a frame number (a whole number from 0) in column 1, found '-1'")]
    [InlineData(Header + "\n0.5,0,1,2,3,4,5", 2, 1, "found '0.5'")]
    [InlineData(Header + "\n0,,1,2,3,4,5", 2, 3, "expected the time of frame 0 in seconds (a finite number) in column 2, found nothing")]
    [InlineData(Header + "\n0,0,1,abc,3,4,5", 2, 7, "expected a number for 'Hips.Yposition' (column 4) of frame 0, found 'abc'")]
    [InlineData(Header + "\n0,0,1,2,3,4,nan", 2, 13, "expected a finite number for 'Arm, left.Xrotation' (column 7) of frame 0, found 'nan'")]
    [InlineData(Header + "\n0,0,1,2,3,4,-Infinity", 2, 13, "expected a finite number for 'Arm, left.Xrotation'")]
    [InlineData(Header + "\n0,0,1,2,1e999,4,5", 2, 9, "expected a finite number for 'Hips.Zrotation' (column 5) of frame 0, found '1e999'")]
    [InlineData(Header + "\n0,0,1,2,\"1,5\",4,5", 2, 9, "expected a number for 'Hips.Zrotation' (column 5) of frame 0, found '1,5'")]
    [InlineData(Header + "\n0,0,1,2,3,4,\"5", 2, 13, "the quoted field is not closed: the file ends inside it")]
    [InlineData(Header + "\n0,0,1,2,3,4,\"5\"x", 2, 16, "expected ',' or the end of the line after a quoted field, found 'x'")]
    [InlineData(Header + "\n0,0,1,2,3,4,5\"", 2, 14, "a quote inside an unquoted field")]
    public void ReadText_BadTable_ErrorWithLineAndColumn(string table, int line, int column, string reason)
    {
        BvhFormatException e = Assert.Throws<BvhFormatException>(() => ChannelTableReader.ReadText(table, s_skeleton, 0.1, "t.csv"));
        Assert.Equal((line, column), (e.Line, e.Column));
        Assert.Contains(reason, e.Reason, StringComparison.Ordinal);
        Assert.StartsWith($"t.csv({line},{column}): error: ", e.Message, StringComparison.Ordinal);
    }

    [Fact]
    public void ReadText_CrLfTable_ErrorsCountLinesOnce()
    {
        string table = Header + "\r\n0,0,1,2,3,4,5\r\n1,0.1,1,2,x,4,5\r\n";
        BvhFormatException e = Assert.Throws<BvhFormatException>(() => ChannelTableReader.ReadText(table, s_skeleton, 0.1));
        Assert.Equal((3, 11), (e.Line, e.Column));
    }

    [Fact]
    public void ReadText_QuotedNameWithLineBreak_LaterLinesCounted()
    {
        BvhData data = BvhParser.ParseText(Hierarchy);
        string table = Header.Replace("\"Arm, left.Zrotation\"", "\"Arm,\nleft.Zrotation\"", StringComparison.Ordinal);
        BvhFormatException e = Assert.Throws<BvhFormatException>(() => ChannelTableReader.ReadText(table, data.Skeleton, 0.1));
        Assert.Equal((1, 57), (e.Line, e.Column));
        Assert.Contains("is 'Arm,\\x0aleft.Zrotation'", e.Reason, StringComparison.Ordinal);
    }

    [Fact]
    public void Read_InvalidUtf8_ErrorNotAnotherException()
    {
        using var stream = new MemoryStream([.. Encoding.UTF8.GetBytes(Header + "\n0,0,1,2,3,"), 0xFF, 0xFE, (byte)'\n']);
        BvhFormatException e = Assert.Throws<BvhFormatException>(() => ChannelTableReader.Read(stream, s_skeleton, 0.1, "t.csv"));
        Assert.Contains("expected UTF-8 text", e.Reason, StringComparison.Ordinal);
    }

    [Theory]
    [InlineData("\n", new byte[] { 0xFF })]
    [InlineData("\r\n", new byte[] { 0xC3, 0x28 })]
    [InlineData("\r", new byte[] { 0xED, 0xA0, 0x80 })]
    public void Read_InvalidUtf8DeepInALargeFile_ErrorAtTheBadByte(string lineEnd, byte[] bad)
    {
        // About 700 KB: the bad byte is far beyond the first read buffer (64 KiB); the header's two- and four-byte
        // characters (a 24,000-character joint name, twice) straddle a buffer boundary on the way.
        string name = "Arm, " + string.Concat(Enumerable.Repeat("\u00e9\U0001F600", 8000));
        var table = new StringBuilder(Header.Replace("Arm, left", name, StringComparison.Ordinal) + lineEnd);
        for (int f = 0; f < 20_000; f++)
        {
            table.Append(f).Append(",0,1,2,3,4,5").Append(lineEnd);
        }

        byte[] head = Encoding.UTF8.GetBytes(table.ToString() + "20000,0,1,2,");
        byte[] bytes = [.. head, .. bad, .. "3,4,5"u8, .. Encoding.UTF8.GetBytes(lineEnd)];
        BvhSkeleton skeleton = BvhParser.ParseText(HierarchyWithArm(name)).Skeleton;
        string path = Path.Combine(Path.GetTempPath(), $"bad-utf8-{Guid.NewGuid():N}.csv");
        File.WriteAllBytes(path, bytes);
        try
        {
            using var stream = new MemoryStream(bytes);
            BvhFormatException fromStream = Assert.Throws<BvhFormatException>(() => ChannelTableReader.Read(stream, skeleton, 0.1, "t.csv"));
            BvhFormatException fromFile = Assert.Throws<BvhFormatException>(() => ChannelTableReader.ReadFile(path, skeleton, 0.1));

            foreach (BvhFormatException e in new[] { fromStream, fromFile })
            {
                Assert.Equal((20_002, 13), (e.Line, e.Column));
                Assert.Contains("expected UTF-8 text", e.Reason, StringComparison.Ordinal);
            }
        }
        finally
        {
            File.Delete(path);
        }
    }

    [Fact]
    public void ReadText_FieldLongerThan64KiB_Error()
    {
        string table = Header + "\n0,0," + new string('1', 70_000);
        BvhFormatException e = Assert.Throws<BvhFormatException>(() => ChannelTableReader.ReadText(table, s_skeleton, 0.1));
        Assert.Equal((2, 5), (e.Line, e.Column));
        Assert.Contains("at most 64 KiB", e.Reason, StringComparison.Ordinal);
    }

    [Fact]
    public void ReadText_LineOfMillionsOfEmptyFields_LineTooLongError()
    {
        string table = new(',', 17 * 1024 * 1024);
        BvhFormatException e = Assert.Throws<BvhFormatException>(() => ChannelTableReader.ReadText(table, s_skeleton, 0.1));
        Assert.Equal((1, 1), (e.Line, e.Column));
        Assert.Contains("a line of at most 16 Mi characters", e.Reason, StringComparison.Ordinal);
    }

    [Theory]
    [InlineData(-1.0)]
    [InlineData(double.NaN)]
    [InlineData(double.PositiveInfinity)]
    public void ReadText_BadFrameTime_ArgumentException(double frameTime) =>
        Assert.Throws<ArgumentException>(() => ChannelTableReader.ReadText(Header, s_skeleton, frameTime));

    private static string HierarchyWithArm(string arm) =>
        TestBvh.Root("Hips", (0, 0, 0), "Xposition Yposition Zrotation", TestBvh.Joint(arm, (1, 0, 0), "Zrotation Xrotation", TestBvh.EndSite(0, 1, 0))).ToString();
}
