using System.Text;
using BvhAnimator.ChannelTables;

namespace BvhAnimator.Tests;

/// <summary><see cref="ChannelTableWriter"/> and <see cref="ChannelTableReader"/>: the raw MOTION values as CSV and back, exactly.</summary>
public sealed class ChannelTableTests
{
    /// <summary>Names that need quoting, a repeated name, End Sites (no columns) and values whose shortest forms use exponents and "-0".</summary>
    private static string SmallInput =>
        TestBvh.Root(
                "Hips",
                (0, 0, 0),
                TestBvh.PositionsZxy,
                TestBvh.Joint("Arm, \"left\"", (1, 0, 0), "Zrotation Xrotation", TestBvh.EndSite(0, 1, 0)),
                TestBvh.Joint("Arm, \"left\"", (-1, 0, 0), "Yrotation", TestBvh.EndSite(0, 1, 0)))
            .FrameTime(0.0333333)
            .Frames([1, 2, 3, -0.0000001, 1.23456789, -0.0, 90, -180, 359.9999999], [0.5, -0.5, 1e-7, 12345.6789, -98.7654321, 0, 0, 0, 2.18715e-15])
            .ToString();

    private const string SmallHeader =
        "frame,time,Hips.Xposition,Hips.Yposition,Hips.Zposition,Hips.Zrotation,Hips.Xrotation,Hips.Yrotation,"
        + "\"Arm, \"\"left\"\".Zrotation\",\"Arm, \"\"left\"\".Xrotation\",\"Arm, \"\"left\"\"~2.Yrotation\"";

    private const string SmallTable = SmallHeader + "\n"
        + "0,0.000000,1,2,3,-1E-07,1.23456789,-0,90,-180,359.9999999\n"
        + "1,0.033333,0.5,-0.5,1E-07,12345.6789,-98.7654321,0,0,0,2.18715E-15\n";

    private static readonly BvhData s_small = BvhParser.ParseText(SmallInput, "small.bvh");

    public static TheoryData<string> RepositoryFiles => [.. Names(Path.Combine(TestPaths.DataDir, "bvh"))];

    public static TheoryData<string> SharedFiles => TestPaths.HasSharedData ? [.. Names(Path.Combine(TestPaths.SharedDataDir, "bvh"))] : [];

    [Fact]
    public void WriteToString_SmallTake_HeaderQuotedUniqueNamesAndShortestValues() =>
        Assert.Equal(SmallTable, ChannelTableWriter.WriteToString(s_small));

    [Fact]
    public void ReadText_SmallTable_SameValuesBitForBit()
    {
        BvhData back = ChannelTableReader.ReadText(SmallTable, s_small.Skeleton, s_small.FrameTime, "small.csv");
        AssertSameMotion(s_small, back);
        Assert.Equal(s_small.FrameTime, back.FrameTime);
        Assert.Equal("small.csv", back.SourceName);
    }

    [Theory]
    [MemberData(nameof(RepositoryFiles))]
    public void RoundTrip_RepositoryFile_SameValuesAndSameBvh(string name) => CheckRoundTrip(Path.Combine(TestPaths.DataDir, "bvh", name));

    [SharedDataTheory]
    [MemberData(nameof(SharedFiles))]
    public void RoundTrip_SharedFile_SameValuesAndSameBvh(string name) => CheckRoundTrip(Path.Combine(TestPaths.SharedDataDir, "bvh", name));

    [Fact]
    public void ReadText_CrLfBomBlankLinesQuotedNumbersAndBlanks_SameValues()
    {
        string table = "\uFEFF" + SmallTable.Replace("\n", "\r\n", StringComparison.Ordinal)
            .Replace(",1,2,3,", ",\"1\", 2 ,3\t,", StringComparison.Ordinal)
            .Replace("\r\n1,", "\r\n\r\n1,", StringComparison.Ordinal) + "\r\n";
        AssertSameMotion(s_small, ChannelTableReader.ReadText(table, s_small.Skeleton, s_small.FrameTime));
    }

    [Fact]
    public void Read_Utf8StreamWithBom_SameValues()
    {
        using var stream = new MemoryStream([.. Encoding.UTF8.GetPreamble(), .. Encoding.UTF8.GetBytes(SmallTable)]);
        AssertSameMotion(s_small, ChannelTableReader.Read(stream, s_small.Skeleton, s_small.FrameTime));
    }

    [Fact]
    public void ReadText_RowsNumberedFromTen_RebuiltFramesFromZero()
    {
        string table = SmallTable.Replace("\n0,", "\n10,", StringComparison.Ordinal).Replace("\n1,", "\n11,", StringComparison.Ordinal);
        BvhData back = ChannelTableReader.ReadText(table, s_small.Skeleton, s_small.FrameTime);
        AssertSameMotion(s_small, back);
    }

    [Fact]
    public void ReadText_HeaderOnly_NoFrames()
    {
        BvhData back = ChannelTableReader.ReadText(SmallHeader + "\n", s_small.Skeleton, 0.5);
        Assert.Equal(0, back.FrameCount);
        Assert.Equal(0.5, back.FrameTime);
    }

    [Fact]
    public void ReadText_EditedRootPosition_EveryNodeMovesByTheEdit()
    {
        BvhData data = BvhParser.ParseFile(TestPaths.DataFile("opencollar_kneel.bvh"));
        string[] lines = ChannelTableWriter.WriteToString(data).Split('\n');
        string[] row = lines[1 + 40].Split(',');
        Assert.Equal("40", row[0]);
        double x = double.Parse(row[2], System.Globalization.CultureInfo.InvariantCulture);
        row[2] = (x + 10.0).ToString("R", System.Globalization.CultureInfo.InvariantCulture);
        lines[1 + 40] = string.Join(',', row);

        BvhData edited = ChannelTableReader.ReadText(string.Join('\n', lines), data.Skeleton, data.FrameTime);

        Assert.Equal(x + 10.0, edited.GetFrame(40)[data.Skeleton.Root.ColumnOf(BvhChannel.XPosition)]);
        Vector3d[] before = new ForwardKinematics(data.Skeleton).ComputePositions(data.GetFrame(40));
        Vector3d[] after = new ForwardKinematics(edited.Skeleton).ComputePositions(edited.GetFrame(40));
        for (int i = 0; i < before.Length; i++)
        {
            // The root's translation is applied last (M = T * R): every node shifts by the same world vector.
            Approx.Equal(before[i] + new Vector3d(10.0, 0.0, 0.0), after[i], 1e-9, $"frame 40, {data.Skeleton.Joints[i].UniqueName}");
        }

        for (int frame = 0; frame < data.FrameCount; frame++)
        {
            for (int c = 0; c < data.Skeleton.ChannelCount; c++)
            {
                if (frame != 40 || c != data.Skeleton.Root.ColumnOf(BvhChannel.XPosition))
                {
                    Assert.Equal(data.GetFrame(frame)[c], edited.GetFrame(frame)[c]);
                }
            }
        }
    }

    [Fact]
    public void ReadText_EditedShoulderRotation_ForearmMovesShoulderStays()
    {
        BvhData data = BvhParser.ParseFile(TestPaths.DataFile("opencollar_kneel.bvh"));
        BvhJoint shoulder = data.Skeleton["lShldr"];
        BvhJoint forearm = data.Skeleton["lForeArm"];
        int column = 2 + shoulder.ColumnOf(BvhChannel.ZRotation);
        string[] lines = ChannelTableWriter.WriteToString(data).Split('\n');
        Assert.Equal("lShldr.Zrotation", lines[0].Split(',')[column]);
        string[] row = lines[1 + 12].Split(',');
        row[column] = "45";
        lines[1 + 12] = string.Join(',', row);

        BvhData edited = ChannelTableReader.ReadText(string.Join('\n', lines), data.Skeleton, data.FrameTime);

        Assert.Equal(45.0, edited.GetFrame(12)[column - 2]);
        Vector3d[] before = new ForwardKinematics(data.Skeleton).ComputePositions(data.GetFrame(12));
        Vector3d[] after = new ForwardKinematics(edited.Skeleton).ComputePositions(edited.GetFrame(12));
        Approx.Equal(before[shoulder.Index], after[shoulder.Index], 1e-12, "the shoulder");
        Assert.True((before[forearm.Index] - after[forearm.Index]).Length > 1.0, "the forearm moves");
        Approx.Equal((before[forearm.Index] - before[shoulder.Index]).Length, (after[forearm.Index] - after[shoulder.Index]).Length, 1e-9, "the upper arm's length");
    }

    private static void CheckRoundTrip(string path)
    {
        BvhData data = BvhParser.ParseFile(path);
        string table = ChannelTableWriter.WriteToString(data);
        BvhData back = ChannelTableReader.ReadText(table, data.Skeleton, data.FrameTime, path + ".csv");
        AssertSameMotion(data, back);
        Assert.Equal(BvhWriter.WriteToString(data), BvhWriter.WriteToString(back));
        Assert.Equal(BvhWriter.WriteToString(data, new BvhWriteOptions { Precision = 15 }), BvhWriter.WriteToString(back, new BvhWriteOptions { Precision = 15 }));
    }

    private static void AssertSameMotion(BvhData expected, BvhData actual)
    {
        Assert.Same(expected.Skeleton, actual.Skeleton);
        Assert.Equal(expected.FrameCount, actual.FrameCount);
        ReadOnlySpan<double> a = expected.Motion.Span;
        ReadOnlySpan<double> b = actual.Motion.Span;
        for (int i = 0; i < a.Length; i++)
        {
            if (BitConverter.DoubleToInt64Bits(a[i]) != BitConverter.DoubleToInt64Bits(b[i]))
            {
                Assert.Fail($"value {i % expected.Skeleton.ChannelCount} of frame {i / expected.Skeleton.ChannelCount}: expected {a[i]:R}, got {b[i]:R}");
            }
        }
    }

    private static IEnumerable<string> Names(string dir) => Directory.EnumerateFiles(dir, "*.bvh").Select(Path.GetFileName).Order(StringComparer.Ordinal)!;
}
