using System.Globalization;

namespace BvhAnimator.Tests;

/// <summary><c>convert --in-place [--up z] [--root-motion FILE.csv]</c> and <c>positions --root-relative</c>.</summary>
public sealed class CliRootMotionTests : IDisposable
{
    private static readonly string s_walk = TestPaths.DataFile("pymo_AV_8Walk_Meredith_HVHA_Rep1.bvh");
    private readonly string _dir = Directory.CreateTempSubdirectory("bvhanimator-rootmotion-").FullName;

    public void Dispose() => Directory.Delete(_dir, recursive: true);

    [Fact]
    public void Convert_InPlaceWithRootMotion_RootAtZeroAndTheTableHoldsWhatWasRemoved()
    {
        string output = Path.Combine(_dir, "in-place.bvh");
        string table = Path.Combine(_dir, "root.csv");

        CliResult result = CliRunner.Run("convert", s_walk, "-o", output, "--in-place", "--root-motion", table);

        Assert.True(result.ExitCode == 0, result.Stderr);
        BvhData original = BvhParser.ParseFile(s_walk);
        BvhData edited = BvhParser.ParseFile(output);
        string[] rows = File.ReadAllLines(table);
        Assert.Equal("frame,time,x,z,heading", rows[0]);
        Assert.Equal(original.FrameCount + 1, rows.Length);
        var before = new ForwardKinematics(original.Skeleton);
        var after = new ForwardKinematics(edited.Skeleton);
        foreach (int f in new[] { 0, 500, original.FrameCount - 1 })
        {
            Vector3d root = before.ComputePositions(original.GetFrame(f))[0];
            Vector3d moved = after.ComputePositions(edited.GetFrame(f))[0];
            Assert.Equal((0.0, 0.0), (moved.X, moved.Z));
            Approx.Equal(root.Y, moved.Y, 1e-6, $"frame {f}: the height is kept");
            string[] row = rows[f + 1].Split(',');
            Assert.Equal(f.ToString(CultureInfo.InvariantCulture), row[0]);
            Approx.Equal(root.X, double.Parse(row[2], CultureInfo.InvariantCulture), 1e-6, $"frame {f}: x removed");
            Approx.Equal(root.Z, double.Parse(row[3], CultureInfo.InvariantCulture), 1e-6, $"frame {f}: z removed");
        }
    }

    [Fact]
    public void Convert_RootMotionOntoTheInput_IsRefusedAndTheInputKept()
    {
        string input = Path.Combine(_dir, "walk.bvh");
        File.Copy(s_walk, input);
        byte[] bytes = File.ReadAllBytes(input);

        CliResult result = CliRunner.Run("convert", input, "-o", Path.Combine(_dir, "out.bvh"), "--in-place", "--root-motion", input);

        Assert.Equal(2, result.ExitCode);
        Assert.Contains("--root-motion", result.Stderr, StringComparison.Ordinal);
        Assert.Equal(bytes, File.ReadAllBytes(input));
        Assert.False(File.Exists(Path.Combine(_dir, "out.bvh")));
    }

    [Fact]
    public void Convert_RootMotionWithAFailingInput_LeavesNoTable()
    {
        string broken = Path.Combine(_dir, "broken.bvh");
        File.WriteAllText(broken, TestBvh.OneBone(TestBvh.PositionsZxy).Frame(1, 2, 3, 0, 0, 0).Declaring(3).ToString());
        string table = Path.Combine(_dir, "root.csv");

        CliResult result = CliRunner.Run("convert", broken, "-o", Path.Combine(_dir, "out.bvh"), "--in-place", "--root-motion", table);

        Assert.Equal(1, result.ExitCode);
        Assert.False(File.Exists(table), "a table was left behind");
        Assert.Equal([broken], Directory.GetFiles(_dir));
    }

    [Fact]
    public void Positions_RootRelative_RootAtTheOriginAndTheOthersRelativeToIt()
    {
        CliResult plain = CliRunner.Run(s_walk, "-f", "csv", "--frames", "100");
        CliResult relative = CliRunner.Run(s_walk, "-f", "csv", "--frames", "100", "--root-relative");

        Assert.Equal(0, relative.ExitCode);
        double[][] p = Rows(plain.Stdout);
        double[][] q = Rows(relative.Stdout);
        Assert.Equal([0.0, 0.0, 0.0], q[0]);
        for (int i = 0; i < p.Length; i++)
        {
            for (int a = 0; a < 3; a++)
            {
                Approx.Equal(p[i][a] - p[0][a], q[i][a], 2e-6, $"node {i} axis {a}");
            }
        }
    }

    private static double[][] Rows(string csv) =>
        [.. csv.Split('\n', StringSplitOptions.RemoveEmptyEntries).Skip(1).Select(l => l.Split(',')[3..].Select(v => double.Parse(v, CultureInfo.InvariantCulture)).ToArray())];
}
