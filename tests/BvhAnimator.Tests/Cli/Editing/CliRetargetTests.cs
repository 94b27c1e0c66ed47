namespace BvhAnimator.Tests;

/// <summary><c>bvhanimator retarget IN --to TARGET.bvh -o OUT.bvh [--map FILE.csv] [--up y|z]</c>.</summary>
public sealed class CliRetargetTests : IDisposable
{
    private static readonly string s_kneel = TestPaths.DataFile("opencollar_kneel.bvh");
    private readonly string _dir = Directory.CreateTempSubdirectory("bvhanimator-retarget-").FullName;

    public void Dispose() => Directory.Delete(_dir, recursive: true);

    [Fact]
    public void Retarget_OntoAScaledCopy_TargetsHierarchyAndScaledPositions()
    {
        string small = Path.Combine(_dir, "small.bvh");
        Assert.Equal(0, CliRunner.Run("convert", s_kneel, "--scale", "0.5", "-o", small).ExitCode);
        string output = Path.Combine(_dir, "out.bvh");

        CliResult result = CliRunner.Run("retarget", s_kneel, "--to", small, "-o", output);

        Assert.Equal((0, ""), (result.ExitCode, result.Stderr));
        BvhData take = BvhParser.ParseFile(s_kneel);
        BvhData retargeted = BvhParser.ParseFile(output);
        string hierarchy(string path) => File.ReadAllText(path)[..File.ReadAllText(path).IndexOf("MOTION", StringComparison.Ordinal)];
        Assert.Equal(hierarchy(small), hierarchy(output));
        Assert.Equal(take.FrameCount, retargeted.FrameCount);
        var a = new ForwardKinematics(take.Skeleton);
        var b = new ForwardKinematics(retargeted.Skeleton);
        for (int f = 0; f < take.FrameCount; f += 10)
        {
            Vector3d[] pa = a.ComputePositions(take.GetFrame(f));
            Vector3d[] pb = b.ComputePositions(retargeted.GetFrame(f));
            for (int n = 0; n < pa.Length; n++)
            {
                Approx.Equal(pa[n] * 0.5, pb[n], 1e-5, $"frame {f} node {n}"); // 6 decimals written
            }
        }
    }

    [Fact]
    public void Retarget_Map_PairsJointsOfOtherNames()
    {
        string source = TestBvh.Root("pelvis", (0, 0, 0), TestBvh.PositionsZxy, TestBvh.Joint("thigh", (0, -1, 0), TestBvh.Zxy, TestBvh.EndSite(0, -1, 0)))
            .Frames([1, 2, 3, 0, 0, 0, 10, 20, 30]).WriteTo(Path.Combine(_dir, "source.bvh"));
        string target = TestBvh.Root("Hips", (0, 0, 0), TestBvh.PositionsZxy, TestBvh.Joint("LeftUpLeg", (0, -1, 0), TestBvh.Zxy, TestBvh.EndSite(0, -1, 0)))
            .Frames(new double[9]).WriteTo(Path.Combine(_dir, "target.bvh"));
        string map = Path.Combine(_dir, "map.csv");
        File.WriteAllText(map, "source,target\npelvis,Hips\nthigh,LeftUpLeg\n");

        CliResult result = CliRunner.Run("retarget", source, "--to", target, "--map", map, "-o", "-", "-p", "1");

        Assert.Equal((0, ""), (result.ExitCode, result.Stderr));
        Assert.Contains("ROOT Hips", result.Stdout, StringComparison.Ordinal);
        Assert.EndsWith("\n1.0 2.0 3.0 0.0 0.0 0.0 10.0 20.0 30.0\n", result.Stdout, StringComparison.Ordinal);
        CliResult unmapped = CliRunner.Run("retarget", source, "--to", target, "-o", "-", "-p", "1");
        Assert.EndsWith("\n0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0\n", unmapped.Stdout, StringComparison.Ordinal); // nothing matched: the rest pose
    }

    [Fact]
    public void Retarget_BadMapLine_PositionedErrorExit1()
    {
        string map = Path.Combine(_dir, "map.csv");
        File.WriteAllText(map, "source,target\nhip,Pelvis\n");

        CliResult result = CliRunner.Run("retarget", s_kneel, "--to", s_kneel, "--map", map, "-o", Path.Combine(_dir, "out.bvh"));

        Assert.Equal(1, result.ExitCode);
        Assert.Equal($"{map}(2,5): error: 'Pelvis' is not a joint of the target skeleton\n", result.Stderr);
        Assert.False(File.Exists(Path.Combine(_dir, "out.bvh")));
    }

    [Fact]
    public void Retarget_ZeroHipHeight_WarnsNamingTheFile()
    {
        string flat = TestBvh.Root("hip", (0, 0, 0), TestBvh.PositionsZxy, TestBvh.EndSite(1, 0, 0)).Frames([1, 2, 3, 0, 0, 0]).WriteTo(Path.Combine(_dir, "flat.bvh"));

        CliResult result = CliRunner.Run("retarget", flat, "--to", s_kneel, "-o", Path.Combine(_dir, "out.bvh"));

        Assert.Equal(0, result.ExitCode);
        Assert.Equal($"{flat}: warning: the rest hip height is zero (the root is not above the lowest End Site along +Y): the root's translation is not scaled\n", result.Stderr);
    }

    [Fact]
    public void Retarget_WithoutTo_UsageError()
    {
        CliResult result = CliRunner.Run("retarget", s_kneel, "-o", "-");

        Assert.Equal(2, result.ExitCode);
        Assert.StartsWith("bvhanimator: error: retarget needs --to TARGET.bvh", result.Stderr, StringComparison.Ordinal);
    }

    [Fact]
    public void Retarget_OutputIsTheTarget_UsageErrorAndTheTargetIsKept()
    {
        string target = Path.Combine(_dir, "target.bvh");
        File.Copy(s_kneel, target);
        byte[] before = File.ReadAllBytes(target);

        CliResult result = CliRunner.Run("retarget", s_kneel, "--to", target, "-o", target);

        Assert.Equal(2, result.ExitCode);
        Assert.StartsWith($"bvhanimator: error: the output '{target}' is --to '{target}'", result.Stderr, StringComparison.Ordinal);
        Assert.Equal(before, File.ReadAllBytes(target));
    }
}
