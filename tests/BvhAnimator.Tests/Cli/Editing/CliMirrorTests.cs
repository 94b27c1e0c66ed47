using System.Text.Json;

namespace BvhAnimator.Tests;

/// <summary><c>convert --mirror [--mirror-axis] [--mirror-pairs]</c> and the pairs <c>info --format json</c> lists.</summary>
public sealed class CliMirrorTests : IDisposable
{
    private const double Printed = 1e-5;

    private static readonly string s_kneel = TestPaths.DataFile("opencollar_kneel.bvh");

    private readonly string _dir = Directory.CreateTempSubdirectory("bvhanimator-mirror-").FullName;

    public void Dispose() => Directory.Delete(_dir, recursive: true);

    [Theory]
    [InlineData("x")]
    [InlineData("y")]
    [InlineData("z")]
    public void Convert_Mirror_PutsEachNodeAtItsPartnersReflection(string axis)
    {
        string output = Path.Combine(_dir, "mirrored.bvh");

        CliResult result = CliRunner.Run("convert", s_kneel, "-o", output, "--mirror", "--mirror-axis", axis, "-p", "12");

        Assert.Equal(0, result.ExitCode);
        int a = "xyz".IndexOf(axis, StringComparison.Ordinal);
        AssertPositions(BvhParser.ParseFile(s_kneel), BvhParser.ParseFile(output), p => Negate(p, a), partners: true);
    }

    [Fact]
    public void Convert_MirrorWithAxesUnity_CombinesTwoReflections()
    {
        // --mirror swaps partners and reflects x; --axes unity reflects x again: each node ends where its partner was.
        string output = Path.Combine(_dir, "both.bvh");

        CliResult result = CliRunner.Run("convert", s_kneel, "-o", output, "--mirror", "--axes", "unity", "-p", "12");

        Assert.Equal(0, result.ExitCode);
        AssertPositions(BvhParser.ParseFile(s_kneel), BvhParser.ParseFile(output), p => p, partners: true);
    }

    [Fact]
    public void Convert_MirrorAndAxes_MirrorsBeforeTheChangeOfAxes()
    {
        // Mirrored across y, then y-up to z-up (x, y, z) -> (x, -z, y): (x, y, z) -> (x, -y, z) -> (x, -z, -y).
        // In the other order the result would be (x, z, y).
        string output = Path.Combine(_dir, "ordered.bvh");

        CliResult result = CliRunner.Run("convert", s_kneel, "-o", output, "--axes", "y-up-to-z-up", "--mirror", "--mirror-axis", "y", "-p", "12");

        Assert.Equal(0, result.ExitCode);
        AssertPositions(BvhParser.ParseFile(s_kneel), BvhParser.ParseFile(output), p => new Vector3d(p.X, -p.Z, -p.Y), partners: true);
    }

    [Fact]
    public void Convert_MirrorPairsOverride_SwapsTheNamedJoints()
    {
        // ArmA=ArmB pairs two joints the names leave alone (without it each would mirror itself); the hands still swap.
        string text = TestBvh.Root("hip", (0, 0, 0), TestBvh.PositionsZxy,
                TestBvh.Joint("ArmA", (1, 1, 0), TestBvh.Zxy, TestBvh.Joint("lHand", (1, 0, 0), TestBvh.Zxy, TestBvh.EndSite(1, 0, 0))),
                TestBvh.Joint("ArmB", (-1, 1, 0), TestBvh.Zxy, TestBvh.Joint("rHand", (-1, 0, 0), TestBvh.Zxy, TestBvh.EndSite(-1, 0, 0))))
            .Frames([1, 2, 3, 10, 20, 30, 40, 50, 60, 5, 15, 25, -5, -15, -25, 7, 8, 9])
            .ToString();
        string input = Path.Combine(_dir, "in.bvh");
        File.WriteAllText(input, text);
        string output = Path.Combine(_dir, "out.bvh");

        CliResult result = CliRunner.Run("convert", input, "-o", output, "--mirror", "--mirror-pairs", "ArmB = ArmA", "-p", "12");

        Assert.Equal(0, result.ExitCode);
        BvhData data = BvhParser.ParseText(text);
        var pairs = MirrorPairs.Find(data.Skeleton, [("ArmA", "ArmB")]);
        Assert.Same(data.Skeleton["ArmB"], pairs.PartnerOf(data.Skeleton["ArmA"]));
        AssertPositions(data, BvhParser.ParseFile(output), p => Negate(p, 0), partners: true, pairs);
    }

    [Fact]
    public void Convert_MirrorPairsUnknownNames_IsAUsageErrorNamingThem()
    {
        string output = Path.Combine(_dir, "never.bvh");

        CliResult result = CliRunner.Run("convert", s_kneel, "-o", output, "--mirror", "--mirror-pairs", "lHand=Nope,Other=rHand");

        Assert.Equal(2, result.ExitCode);
        Assert.Contains("'Nope'", result.Stderr, StringComparison.Ordinal);
        Assert.Contains("'Other'", result.Stderr, StringComparison.Ordinal);
        Assert.False(File.Exists(output));
    }

    [Theory]
    [InlineData("--mirror-axis", "y")]
    [InlineData("--mirror-pairs", "lHand=rHand")]
    public void Convert_MirrorOptionWithoutMirror_IsAUsageError(string option, string value)
    {
        CliResult result = CliRunner.Run("convert", s_kneel, "-o", Path.Combine(_dir, "never.bvh"), option, value);

        Assert.Equal(2, result.ExitCode);
        Assert.Contains($"{option} goes with --mirror", result.Stderr, StringComparison.Ordinal);
    }

    [Theory]
    [InlineData("lHand")]
    [InlineData("lHand=")]
    [InlineData("a=b=c")]
    [InlineData("lHand=rHand,")]
    public void Convert_MirrorPairsMalformed_IsAUsageError(string pairs)
    {
        CliResult result = CliRunner.Run("convert", s_kneel, "-o", Path.Combine(_dir, "never.bvh"), "--mirror", "--mirror-pairs", pairs);

        Assert.Equal(2, result.ExitCode);
        Assert.Contains("--mirror-pairs takes A=B", result.Stderr, StringComparison.Ordinal);
    }

    [Fact]
    public void Info_FormatJson_ListsTheMirrorPairs()
    {
        CliResult result = CliRunner.Run("info", s_kneel, "--format", "json");

        Assert.Equal(0, result.ExitCode);
        Assert.Equal(
            [["lCollar", "rCollar"], ["lShldr", "rShldr"], ["lForeArm", "rForeArm"], ["lHand", "rHand"], ["lThigh", "rThigh"], ["lShin", "rShin"], ["lFoot", "rFoot"]],
            Pairs(result));
    }

    [Fact]
    public void Info_FormatJsonWithMirrorPairs_ListsTheOverrides()
    {
        CliResult result = CliRunner.Run("info", s_kneel, "--format", "json", "--mirror-pairs", "lHand=rFoot,chest=neck");

        Assert.Equal(0, result.ExitCode);
        Assert.Equal(
            [["chest", "neck"], ["lCollar", "rCollar"], ["lShldr", "rShldr"], ["lForeArm", "rForeArm"], ["lHand", "rFoot"], ["lThigh", "rThigh"], ["lShin", "rShin"]],
            Pairs(result));
    }

    private static string[][] Pairs(CliResult result)
    {
        using var json = JsonDocument.Parse(result.StdoutBytes);
        return [.. json.RootElement.GetProperty("mirrorPairs").EnumerateArray().Select(p => p.EnumerateArray().Select(n => n.GetString()!).ToArray())];
    }

    private static Vector3d Negate(Vector3d p, int axis) => axis switch
    {
        0 => new(-p.X, p.Y, p.Z),
        1 => new(p.X, -p.Y, p.Z),
        _ => new(p.X, p.Y, -p.Z),
    };

    /// <summary>Every node of <paramref name="output"/> in every frame at <paramref name="map"/> of its partner's position in <paramref name="input"/>.</summary>
    private static void AssertPositions(BvhData input, BvhData output, Func<Vector3d, Vector3d> map, bool partners, MirrorPairs? pairs = null)
    {
        pairs ??= MirrorPairs.Find(input.Skeleton);
        Assert.Equal(input.FrameCount, output.FrameCount);
        var before = new ForwardKinematics(input.Skeleton);
        var after = new ForwardKinematics(output.Skeleton);
        for (int f = 0; f < input.FrameCount; f++)
        {
            Vector3d[] p = before.ComputePositions(input.GetFrame(f));
            Vector3d[] q = after.ComputePositions(output.GetFrame(f));
            foreach (BvhJoint joint in input.Skeleton.Joints)
            {
                BvhJoint source = partners ? pairs.PartnerOf(joint) : joint;
                Approx.Equal(map(p[source.Index]), q[joint.Index], Printed, $"frame {f}, {joint.UniqueName}");
            }
        }
    }
}
