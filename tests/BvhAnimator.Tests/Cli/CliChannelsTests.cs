using System.Globalization;
using BvhAnimator.Cli;

namespace BvhAnimator.Tests;

/// <summary><c>bvhanimator channels</c> and <c>convert TABLE.csv --hierarchy IN.bvh</c>: the table and back, byte for byte.</summary>
public sealed class CliChannelsTests : IDisposable
{
    private static readonly string s_kneel = TestPaths.DataFile("opencollar_kneel.bvh");
    private readonly string _dir = Directory.CreateTempSubdirectory("bvhanimator-channels-").FullName;

    public static TheoryData<string> RepositoryFiles => [.. Names(Path.Combine(TestPaths.DataDir, "bvh"))];

    public static TheoryData<string> SharedFiles => TestPaths.HasSharedData ? [.. Names(Path.Combine(TestPaths.SharedDataDir, "bvh"))] : [];

    public void Dispose() => Directory.Delete(_dir, recursive: true);

    [Theory]
    [MemberData(nameof(RepositoryFiles))]
    public void ChannelsThenConvert_RepositoryFile_ByteIdenticalToConvert(string name) =>
        CheckRoundTrip(Path.Combine(TestPaths.DataDir, "bvh", name));

    [SharedDataTheory]
    [MemberData(nameof(SharedFiles))]
    public void ChannelsThenConvert_SharedFile_ByteIdenticalToConvert(string name) =>
        CheckRoundTrip(Path.Combine(TestPaths.SharedDataDir, "bvh", name));

    [Fact]
    public void Channels_Kneel_HeaderAndFirstRowAsInTheFile()
    {
        CliResult result = CliRunner.Run("channels", s_kneel, "--frames", "1");
        Assert.Equal(0, result.ExitCode);
        string[] lines = result.Stdout.Split('\n');
        Assert.StartsWith("frame,time,hip.Xposition,hip.Yposition,hip.Zposition,hip.Xrotation,hip.Zrotation,hip.Yrotation,abdomen.Xrotation,", lines[0], StringComparison.Ordinal);
        Assert.Equal(2 + BvhParser.ParseFile(s_kneel).Skeleton.ChannelCount, lines[0].Split(',').Length);

        // Line 2 of the file's MOTION data, its numbers in their shortest exact form.
        string motionLine = File.ReadAllLines(s_kneel).SkipWhile(l => !l.StartsWith("Frame Time", StringComparison.Ordinal)).ElementAt(2);
        string[] expected = [.. motionLine.Split(' ', StringSplitOptions.RemoveEmptyEntries).Select(v => double.Parse(v, CultureInfo.InvariantCulture).ToString("R", CultureInfo.InvariantCulture))];
        Assert.Equal(["1", "0.100000", .. expected], lines[1].Split(','));
        Assert.Equal([""], lines[2..]);
    }

    [Fact]
    public void ChannelsFramesThenConvert_Slice_IsTheSlicedTake()
    {
        string table = Path.Combine(_dir, "slice.csv");
        Assert.Equal(0, CliRunner.Run("channels", s_kneel, "--frames", "10:20", "-o", table).ExitCode);
        Assert.StartsWith("10,1.000000,", File.ReadAllLines(table)[1], StringComparison.Ordinal);
        Assert.Equal(11, File.ReadAllLines(table).Length);

        CliResult rebuilt = CliRunner.Run("convert", table, "--hierarchy", s_kneel, "-o", "-");
        CliResult sliced = CliRunner.Run("convert", s_kneel, "--frames", "10:20", "-o", "-");
        Assert.Equal(0, rebuilt.ExitCode);
        Assert.Equal(sliced.Stdout, rebuilt.Stdout);
        Assert.Contains("\nFrames: 10\n", rebuilt.Stdout, StringComparison.Ordinal);
    }

    [Fact]
    public void Convert_EditedTable_BvhHasTheEditedValue()
    {
        string table = Path.Combine(_dir, "edit.csv");
        Assert.Equal(0, CliRunner.Run("channels", s_kneel, "-o", table).ExitCode);
        string[] lines = File.ReadAllLines(table);
        int column = Array.IndexOf(lines[0].Split(','), "lShldr.Zrotation");
        string[] row = lines[1 + 7].Split(',');
        row[column] = "-33.25";
        lines[1 + 7] = string.Join(',', row);
        File.WriteAllLines(table, lines);

        string output = Path.Combine(_dir, "edit.bvh");
        CliResult result = CliRunner.Run("convert", table, "--hierarchy", s_kneel, "-o", output);

        Assert.Equal(0, result.ExitCode);
        BvhData original = BvhParser.ParseFile(s_kneel);
        BvhData edited = BvhParser.ParseFile(output);
        int c = original.Skeleton["lShldr"].ColumnOf(BvhChannel.ZRotation);
        Assert.Equal(-33.25, edited.GetFrame(7)[c]);
        Assert.NotEqual(original.GetFrame(7)[c], edited.GetFrame(7)[c]);
        BvhData reference = BvhParser.ParseText(CliRunner.Run("convert", s_kneel, "-o", "-").Stdout);
        for (int i = 0; i < reference.Motion.Length; i++)
        {
            if (i != (7 * reference.Skeleton.ChannelCount) + c)
            {
                Assert.Equal(reference.Motion.Span[i], edited.Motion.Span[i]);
            }
        }
    }

    [Fact]
    public void Convert_TableWithEdits_SameAsEditingTheBvh()
    {
        string table = Path.Combine(_dir, "kneel.csv");
        Assert.Equal(0, CliRunner.Run("channels", s_kneel, "-o", table).ExitCode);
        string[] edits = ["--scale", "0.01", "--axes", "y-up-to-z-up", "--fps", "25", "--precision", "4"];
        CliResult fromTable = CliRunner.Run(["convert", table, "--hierarchy", s_kneel, "-o", "-", .. edits]);
        CliResult fromBvh = CliRunner.Run(["convert", s_kneel, "-o", "-", .. edits]);
        Assert.Equal(0, fromTable.ExitCode);
        Assert.Equal(fromBvh.Stdout, fromTable.Stdout);
    }

    [Fact]
    public void Convert_TableOnStandardInput_ReadWithHierarchy()
    {
        byte[] table = CliRunner.Run("channels", s_kneel).StdoutBytes;
        CliResult result = CliRunner.RunWithInput(table, "convert", "-", "--hierarchy", s_kneel, "-o", "-");
        Assert.Equal(0, result.ExitCode);
        Assert.Equal(CliRunner.Run("convert", s_kneel, "-o", "-").Stdout, result.Stdout);
    }

    [Fact]
    public void Convert_CrLfTable_SameBvh()
    {
        string table = Path.Combine(_dir, "crlf.csv");
        File.WriteAllText(table, CliRunner.Run("channels", s_kneel).Stdout.Replace("\n", "\r\n", StringComparison.Ordinal));
        CliResult result = CliRunner.Run("convert", table, "--hierarchy", s_kneel, "-o", "-");
        Assert.Equal(0, result.ExitCode);
        Assert.Equal(CliRunner.Run("convert", s_kneel, "-o", "-").Stdout, result.Stdout);
    }

    [Fact]
    public void Convert_HeaderOfAnotherHierarchy_ErrorWithLineAndColumn()
    {
        string table = Path.Combine(_dir, "foot.csv");
        Assert.Equal(0, CliRunner.Run("channels", TestPaths.DataFile("dme_cmu_rest_1frame.bvh"), "-o", table).ExitCode);
        CliResult result = CliRunner.Run("convert", table, "--hierarchy", s_kneel, "-o", Path.Combine(_dir, "x.bvh"));
        Assert.Equal(1, result.ExitCode);
        Assert.StartsWith($"{table}(1,12): error: column 3 of the header is 'Hips.Xposition'; did you mean 'hip.Xposition'", result.Stderr, StringComparison.Ordinal);
        Assert.False(File.Exists(Path.Combine(_dir, "x.bvh")));
    }

    [Theory]
    [InlineData("convert {csv} -o -", "'{csv}' is a channel table: convert needs --hierarchy FILE.bvh")]
    [InlineData("convert {bvh} --hierarchy {bvh} -o -", "--hierarchy goes with channel tables (.csv) as input; '{bvh}' is not a .csv file")]
    [InlineData("convert {csv} --hierarchy {bvh} --lenient -o -", "--lenient salvages damaged BVH motion; a channel table is read strictly")]
    [InlineData("convert - --hierarchy - -o -", "cannot both be standard input")]
    [InlineData("channels {bvh} --scale 2", "'--scale' is an option of convert; channels does not take it")]
    [InlineData("channels {bvh} -o {bvh}", "is the input")]
    public void Run_BadChannelTableUsage_ExitTwo(string command, string message)
    {
        string csv = Path.Combine(_dir, "t.csv");
        File.WriteAllText(csv, "frame,time\n");
        string[] args = [.. command.Split(' ').Select(a => a.Replace("{csv}", csv, StringComparison.Ordinal).Replace("{bvh}", s_kneel, StringComparison.Ordinal))];
        CliResult result = CliRunner.Run(args);
        Assert.Equal((int)ExitCode.BadUsage, result.ExitCode);
        Assert.Contains(message.Replace("{csv}", csv, StringComparison.Ordinal).Replace("{bvh}", s_kneel, StringComparison.Ordinal), result.Stderr, StringComparison.Ordinal);
    }

    [Fact]
    public void Channels_Folder_OneTablePerFileAndEachConvertsBack()
    {
        string tables = Path.Combine(_dir, "tables");
        CliResult result = CliRunner.Run("channels", Path.Combine(TestPaths.DataDir, "bvh"), "-o", tables, "-q");
        Assert.Equal(0, result.ExitCode);
        string[] names = [.. Names(Path.Combine(TestPaths.DataDir, "bvh")).Select(n => Path.ChangeExtension(n, ".csv"))];
        Assert.Equal(names, Directory.GetFiles(tables).Select(Path.GetFileName).Order(StringComparer.Ordinal));

        string hierarchy = TestPaths.DataFile("perfume_A_test.bvh");
        Assert.Equal(0, CliRunner.Run("convert", Path.Combine(tables, "perfume_A_test.csv"), "--hierarchy", hierarchy, "-o", Path.Combine(_dir, "p.bvh")).ExitCode);
        Assert.Equal(CliRunner.Run("convert", hierarchy, "-o", "-").StdoutBytes, File.ReadAllBytes(Path.Combine(_dir, "p.bvh")));
    }

    [Fact]
    public void Convert_SeveralTablesOfOneHierarchy_OneBvhEach()
    {
        string a = Path.Combine(_dir, "a.csv");
        string b = Path.Combine(_dir, "b.csv");
        Assert.Equal(0, CliRunner.Run("channels", s_kneel, "--frames", ":10", "-o", a).ExitCode);
        Assert.Equal(0, CliRunner.Run("channels", s_kneel, "--frames", "10:", "-o", b).ExitCode);
        string output = Path.Combine(_dir, "out");

        CliResult result = CliRunner.Run("convert", a, b, "--hierarchy", s_kneel, "-o", output, "-q");

        Assert.Equal(0, result.ExitCode);
        Assert.Equal(CliRunner.Run("convert", s_kneel, "--frames", ":10", "-o", "-").StdoutBytes, File.ReadAllBytes(Path.Combine(output, "a.bvh")));
        Assert.Equal(CliRunner.Run("convert", s_kneel, "--frames", "10:", "-o", "-").StdoutBytes, File.ReadAllBytes(Path.Combine(output, "b.bvh")));
    }

    private void CheckRoundTrip(string path)
    {
        string table = Path.Combine(_dir, "t.csv");
        CliResult channels = CliRunner.Run("channels", path, "-o", table);
        Assert.True(channels.ExitCode == 0, channels.Stderr);
        foreach (string decimals in (string[])["6", "15"])
        {
            CliResult rebuilt = CliRunner.Run("convert", table, "--hierarchy", path, "-o", "-", "--precision", decimals);
            CliResult reference = CliRunner.Run("convert", path, "-o", "-", "--precision", decimals);
            Assert.True(rebuilt.ExitCode == 0, rebuilt.Stderr);
            Assert.True(reference.StdoutBytes.AsSpan().SequenceEqual(rebuilt.StdoutBytes), $"{path}: --precision {decimals} differs");
        }

        Assert.Equal("frame,time"u8.ToArray(), File.ReadAllBytes(table)[..10]); // no byte order mark
    }

    private static IEnumerable<string> Names(string dir) => Directory.EnumerateFiles(dir, "*.bvh").Select(Path.GetFileName).Order(StringComparer.Ordinal)!;
}
