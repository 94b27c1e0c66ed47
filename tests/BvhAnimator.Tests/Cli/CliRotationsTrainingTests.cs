using System.Globalization;
using System.Text.Json;

namespace BvhAnimator.Tests;

/// <summary>rotations --as 6d and --as axis-angle on the command line: the CSV columns, 6D against the matrix CSV, and every format and space.</summary>
public sealed class CliRotationsTrainingTests
{
    private static readonly string s_kneel = TestPaths.DataFile("opencollar_kneel.bvh");

    public static TheoryData<string, string> RepresentationsAndFormats
    {
        get
        {
            var data = new TheoryData<string, string>();
            foreach (string representation in (string[])["6d", "axis-angle"])
            {
                foreach (string format in (string[])["text", "csv", "json", "npz"])
                {
                    data.Add(representation, format);
                }
            }

            return data;
        }
    }

    [Theory]
    [InlineData("6d", "local", "frame,time,joint,space,r00,r10,r20,r01,r11,r21")]
    [InlineData("6d", "world", "frame,time,joint,space,r00,r10,r20,r01,r11,r21")]
    [InlineData("axis-angle", "local", "frame,time,joint,space,ax,ay,az")]
    [InlineData("axis-angle", "both", "frame,time,joint,space,ax,ay,az")]
    public void Rotations_CsvAs_HeaderIsExactlyTheDocumentedColumnsAndOneRowPerJointSpaceAndFrame(string representation, string space, string header)
    {
        CliResult result = CliRunner.Run("rotations", s_kneel, "--as", representation, "--space", space, "-f", "csv");
        Assert.True(result.ExitCode == 0, result.Stderr);
        string[] lines = result.Stdout.Split('\n', StringSplitOptions.RemoveEmptyEntries);
        Assert.Equal(header, lines[0]);
        int spaces = space == "both" ? 2 : 1;
        Assert.Equal(89 * 19 * spaces, lines.Length - 1); // the kneel: 89 frames, 19 joints
        Assert.All(lines.Skip(1), l => Assert.Equal(header.Split(',').Length, l.Split(',').Length));
    }

    [Fact]
    public void Rotations_Csv6d_IsTheMatrixCsvsFirstTwoColumnsElementwise()
    {
        string[][] sixD = Rows(CliRunner.Run("rotations", s_kneel, "--as", "6d", "--space", "both", "-f", "csv", "-p", "15"));
        string[][] matrix = Rows(CliRunner.Run("rotations", s_kneel, "--as", "matrix", "--space", "both", "-f", "csv", "-p", "15"));
        Assert.Equal(matrix.Length, sixD.Length);

        // r00 r10 r20 r01 r11 r21 are the matrix's r11 r21 r31 r12 r22 r32: the same numbers, so the same digits.
        int[] columns = [4, 7, 10, 5, 8, 11];
        for (int r = 0; r < sixD.Length; r++)
        {
            Assert.Equal(matrix[r][..4], sixD[r][..4]);
            Assert.Equal(columns.Select(c => matrix[r][c]), sixD[r][4..]);
        }
    }

    [Theory]
    [MemberData(nameof(RepresentationsAndFormats))]
    public void Rotations_As6dOrAxisAngleInEveryFormat_WritesTheComponentsOfEveryJointAndSpace(string representation, string format)
    {
        CliResult result = CliRunner.Run("rotations", s_kneel, "--as", representation, "--space", "both", "--frames", "10:20", "-f", format);
        Assert.True(result.ExitCode == 0, result.Stderr);
        Assert.Empty(result.Stderr);
        string[] components = representation == "6d" ? ["r00", "r10", "r20", "r01", "r11", "r21"] : ["ax", "ay", "az"];
        BvhData data = BvhParser.ParseFile(s_kneel);
        switch (format)
        {
            case "text":
                string[] lines = result.Stdout.Split('\n');
                Assert.Equal(["joint", "space", .. components], lines[0].Split(' ', StringSplitOptions.RemoveEmptyEntries));
                Assert.Equal("Frame 10 (t = 1.000000 s)", lines[1]);
                Assert.Equal(10 * ((19 * 2) + 2), lines.Length - 2); // the legend, then per frame a title, 19 joints x 2 spaces, a blank line; the final newline
                break;
            case "csv":
                Assert.Equal("frame,time,joint,space," + string.Join(',', components), result.Stdout.Split('\n')[0]);
                break;
            case "json":
                using (var json = JsonDocument.Parse(result.StdoutBytes))
                {
                    JsonElement root = json.RootElement;
                    Assert.Equal(representation, root.GetProperty("representation").GetString());
                    Assert.Equal(components, root.GetProperty("components").EnumerateArray().Select(c => c.GetString()));
                    JsonElement[] frames = [.. root.GetProperty("frames").EnumerateArray()];
                    Assert.Equal(10, frames.Length);
                    Assert.All(frames, f => Assert.All((string[])["local", "world"], s =>
                    {
                        Assert.Equal(19, f.GetProperty(s).GetArrayLength());
                        Assert.All(f.GetProperty(s).EnumerateArray(), r => Assert.Equal(components.Length, r.GetArrayLength()));
                    }));
                }

                break;
            default:
                RotationNpzChecks.Check(data, NpyReader.ReadArchive(result.StdoutBytes), new RotationNpzExpectation(representation, "both") { Start = 10, End = 20 }, $"{representation} npz");
                break;
        }
    }

    [Fact]
    public void Rotations_AxisAngleCsv_IsTheNpzsRadiansRounded()
    {
        CliResult csv = CliRunner.Run("rotations", s_kneel, "--as", "axis-angle", "-f", "csv", "-p", "9");
        CliResult npz = CliRunner.Run("rotations", s_kneel, "--as", "axis-angle", "-f", "npz");
        Assert.True(csv.ExitCode == 0 && npz.ExitCode == 0, csv.Stderr + npz.Stderr);
        double[] values = NpyReader.ReadArchive(npz.StdoutBytes)["local_rotations"].Doubles();
        string[][] rows = Rows(csv);
        Assert.Equal(values.Length / 3, rows.Length);
        for (int r = 0; r < rows.Length; r++)
        {
            for (int c = 0; c < 3; c++)
            {
                Approx.Equal(values[(3 * r) + c], double.Parse(rows[r][4 + c], CultureInfo.InvariantCulture), 5e-10, $"row {r} {"xyz"[c]}");
            }
        }
    }

    private static string[][] Rows(CliResult result)
    {
        Assert.True(result.ExitCode == 0, result.Stderr);
        return [.. result.Stdout.Split('\n', StringSplitOptions.RemoveEmptyEntries).Skip(1).Select(l => l.Split(','))];
    }
}
