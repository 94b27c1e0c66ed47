namespace BvhAnimator.Tests;

/// <summary><c>bvhanimator concat A.bvh B.bvh ... -o OUT.bvh [--fps N] [--align-root]</c>.</summary>
public sealed class CliConcatTests : IDisposable
{
    private static readonly string s_kneel = TestPaths.DataFile("opencollar_kneel.bvh");
    private readonly string _dir = Directory.CreateTempSubdirectory("bvhanimator-concat-").FullName;

    public void Dispose() => Directory.Delete(_dir, recursive: true);

    [Fact]
    public void Concat_TwoTakes_FramesOneAfterTheOtherAndTheHeaderCountsThem()
    {
        string a = Write("a.bvh", TestBvh.ThreeJointArm().Frames([1, 2, 3, 10, 20, 30, 1, 2, 3, 4, 5, 6], [2, 2, 3, 11, 20, 30, 1, 2, 3, 4, 5, 6]));
        string b = Write("b.bvh", TestBvh.ThreeJointArm().Frames([9, 8, 7, 6, 5, 4, 3, 2, 1, 0, -1, -2]));
        string output = Path.Combine(_dir, "ab.bvh");

        CliResult result = CliRunner.Run("concat", a, b, a, "-o", output);

        Assert.Equal((0, ""), (result.ExitCode, result.Stderr));
        BvhData joined = BvhParser.ParseFile(output);
        Assert.Equal(5, joined.FrameCount);
        Assert.Contains("\nFrames: 5\n", File.ReadAllText(output), StringComparison.Ordinal);
        BvhData first = BvhParser.ParseFile(a);
        BvhData second = BvhParser.ParseFile(b);
        Assert.Equal([.. first.Motion.ToArray(), .. second.Motion.ToArray(), .. first.Motion.ToArray()], joined.Motion.ToArray());
    }

    [Fact]
    public void Concat_OtherChannels_OneLineNamingTheFileTheJointAndWhatDiffers()
    {
        string a = Write("a.bvh", TestBvh.ThreeJointArm().Frames(new double[12]));
        string b = Write("b.bvh", TestBvh.Root("Hips", (0, 0, 0), TestBvh.PositionsZxy, TestBvh.Joint("Spine", (0, 1, 0), TestBvh.Xyz, TestBvh.Joint("LeftHand", (1, 0, 0), TestBvh.Zxy, TestBvh.EndSite(0.5, 0, 0)))).Frames(new double[12]));
        string output = Path.Combine(_dir, "ab.bvh");

        CliResult result = CliRunner.Run("concat", a, b, "-o", output);

        Assert.Equal(1, result.ExitCode);
        Assert.Equal($"{b}: error: does not match {a}: the joint 'Spine' has the channels Xrotation Yrotation Zrotation here, Zrotation Xrotation Yrotation in {a}\n", result.Stderr);
        Assert.False(File.Exists(output));
    }

    [Fact]
    public void Concat_OtherFrameTime_RefusedUnlessFps()
    {
        string a = Write("a.bvh", TestBvh.OneBone().FrameTime(0.1).Frames([0, 0, 0], [1, 0, 0]));
        string b = Write("b.bvh", TestBvh.OneBone().FrameTime(0.05).Frames([0, 0, 0], [1, 0, 0], [2, 0, 0]));
        string output = Path.Combine(_dir, "ab.bvh");

        CliResult refused = CliRunner.Run("concat", a, b, "-o", output);
        Assert.Equal(1, refused.ExitCode);
        Assert.Equal($"{b}: error: the frame time 0.05 s is not {a}'s 0.1 s; give --fps N to resample every take to one rate\n", refused.Stderr);

        CliResult resampled = CliRunner.Run("concat", a, b, "-o", output, "--fps", "10");
        Assert.Equal((0, ""), (resampled.ExitCode, resampled.Stderr));
        BvhData joined = BvhParser.ParseFile(output);
        Assert.Equal((4, 0.1), (joined.FrameCount, joined.FrameTime));
        Assert.Equal([0, 0, 0, 1, 0, 0, 0, 0, 0, 2, 0, 0], joined.Motion.ToArray());
    }

    [Fact]
    public void Concat_AlignRoot_SecondTakeStartsWhereTheFirstEnded()
    {
        string a = Write("a.bvh", TestBvh.OneBone(TestBvh.PositionsZxy).Frames([1, 2, 3, 0, 0, 0], [5, 2, 3, 0, 0, 90]));
        string b = Write("b.bvh", TestBvh.OneBone(TestBvh.PositionsZxy).Frames([0, 1, 0, 0, 0, 0], [0, 1, 1, 0, 0, 0]));

        CliResult result = CliRunner.Run("concat", a, b, "-o", "-", "--align-root", "-p", "3");

        Assert.Equal(0, result.ExitCode);
        string[] rows = result.Stdout.TrimEnd('\n').Split('\n')[^2..];
        Assert.Equal(["5.000 1.000 3.000 0.000 0.000 90.000", "6.000 1.000 3.000 0.000 0.000 90.000"], rows);
    }

    [Fact]
    public void Concat_OutputIsAnInput_UsageErrorAndTheInputIsKept()
    {
        string a = Write("a.bvh", TestBvh.OneBone().Frames([0, 0, 0]));
        byte[] before = File.ReadAllBytes(a);

        CliResult result = CliRunner.Run("concat", s_kneel, a, "-o", a);

        Assert.Equal(2, result.ExitCode);
        Assert.StartsWith($"bvhanimator: error: the output '{a}' is the input '{a}'", result.Stderr, StringComparison.Ordinal);
        Assert.Equal(before, File.ReadAllBytes(a));
    }

    [Fact]
    public void Concat_WithoutOutput_UsageError()
    {
        CliResult result = CliRunner.Run("concat", s_kneel, s_kneel);

        Assert.Equal(2, result.ExitCode);
        Assert.StartsWith("bvhanimator: error: concat needs -o OUT.bvh", result.Stderr, StringComparison.Ordinal);
    }

    private string Write(string name, TestBvh bvh) => bvh.WriteTo(Path.Combine(_dir, name));
}
