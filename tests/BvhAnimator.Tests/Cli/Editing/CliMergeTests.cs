namespace BvhAnimator.Tests;

/// <summary><c>bvhanimator convert A.bvh B.bvh ... -o takes.glb --merge</c>: one glTF, one animation per input, each its take's motion.</summary>
public sealed class CliMergeTests : IDisposable
{
    private static readonly string s_kneel = TestPaths.DataFile("opencollar_kneel.bvh");
    private static readonly string s_foot = TestPaths.DataFile("opencollar_foot-top.bvh");
    private readonly string _dir = Directory.CreateTempSubdirectory("bvhanimator-merge-").FullName;

    public void Dispose() => Directory.Delete(_dir, recursive: true);

    [Fact]
    public void Convert_MergeTwoTakesAndARepeat_OneAnimationPerInputEachItsTake()
    {
        string output = Path.Combine(_dir, "takes.glb");

        CliResult result = CliRunner.Run("convert", s_kneel, s_foot, s_kneel, "-o", output, "--merge");

        Assert.Equal((0, ""), (result.ExitCode, result.Stderr));
        BvhData[] takes = [BvhParser.ParseFile(s_kneel), BvhParser.ParseFile(s_foot), BvhParser.ParseFile(s_kneel)];
        Assert.Equal(["opencollar_kneel", "opencollar_foot-top", "opencollar_kneel~2"], GltfTestReader.Load(output).AnimationNames);
        for (int a = 0; a < takes.Length; a++)
        {
            CheckAnimation(GltfTestReader.Load(output, a), takes[a]);
        }
    }

    /// <summary>Each input is edited as convert edits one: the animation is what <c>convert IN -o OUT.bvh</c> with the same edits writes.</summary>
    [Fact]
    public void Convert_MergeWithEdits_EachAnimationIsThatInputsConvertOutput()
    {
        string output = Path.Combine(_dir, "edited.gltf");
        string[] edits = ["--frames", "0:40", "--fps", "12", "--mirror", "--scale", "0.5"];

        CliResult result = CliRunner.Run(["convert", s_foot, s_kneel, "-o", output, "--merge", "--bin", .. edits]);

        Assert.Equal((0, ""), (result.ExitCode, result.Stderr));
        Assert.True(File.Exists(Path.ChangeExtension(output, ".bin")));
        string[] inputs = [s_foot, s_kneel];
        for (int a = 0; a < inputs.Length; a++)
        {
            string single = Path.Combine(_dir, $"single{a}.bvh");
            Assert.Equal(0, CliRunner.Run(["convert", inputs[a], "-o", single, "-p", "9", .. edits]).ExitCode);
            CheckAnimation(GltfTestReader.Load(output, a), BvhParser.ParseFile(single));
        }
    }

    [Fact]
    public void Convert_MergeAFolder_EveryFileInOrder()
    {
        string folder = Path.Combine(_dir, "takes");
        Directory.CreateDirectory(folder);
        File.Copy(s_kneel, Path.Combine(folder, "b.bvh"));
        File.Copy(s_foot, Path.Combine(folder, "a.bvh"));
        string output = Path.Combine(_dir, "all.glb");

        CliResult result = CliRunner.Run("convert", folder, "-o", output, "--merge", "--no-mesh");

        Assert.Equal((0, ""), (result.ExitCode, result.Stderr));
        var gltf = GltfTestReader.Load(output);
        Assert.Equal(["a", "b"], gltf.AnimationNames);
        Assert.False(gltf.Root.TryGetProperty("meshes", out _));
    }

    [Fact]
    public void Convert_MergeOtherHierarchy_OneLineNamingBothAndTheOldFileKept()
    {
        string output = Path.Combine(_dir, "takes.glb");
        File.WriteAllText(output, "old");
        string pirouette = TestPaths.DataFile("threejs_pirouette.bvh");

        CliResult result = CliRunner.Run("convert", s_kneel, pirouette, "-o", output, "--merge");

        Assert.Equal(1, result.ExitCode);
        Assert.StartsWith($"{pirouette}: error: does not match {s_kneel}: ", result.Stderr, StringComparison.Ordinal);
        Assert.Single(result.Stderr.Split('\n', StringSplitOptions.RemoveEmptyEntries));
        Assert.Equal("old", File.ReadAllText(output));
        Assert.Single(Directory.GetFiles(_dir));
    }

    [Fact]
    public void Convert_MergeInputWithoutFramesInTheRange_ErrorNamingIt()
    {
        string output = Path.Combine(_dir, "takes.glb");
        string empty = TestBvh.ThreeJointArm().Frames().WriteTo(Path.Combine(_dir, "empty.bvh"));
        string arm = TestBvh.ThreeJointArm().Frames(new double[12]).WriteTo(Path.Combine(_dir, "arm.bvh"));

        CliResult result = CliRunner.Run("convert", arm, empty, "-o", output, "--merge");

        Assert.Equal(1, result.ExitCode);
        Assert.StartsWith($"{empty}: error: no frames;", result.Stderr, StringComparison.Ordinal);
        Assert.False(File.Exists(output));
    }

    [Theory]
    [InlineData("all.bvh", "--merge writes one glTF")]
    [InlineData("takes.glb --root-motion root.csv", "--root-motion writes one take's table")]
    [InlineData("takes.glb --report report.json", "--report lists one output per input")]
    [InlineData("takes.glb --shard 1/2", "--shard splits the inputs")]
    public void Convert_MergeWithWhatMakesSeveralOutputs_UsageErrorAndNothingWritten(string rest, string expected)
    {
        string[] words = rest.Split(' ');
        words[0] = Path.Combine(_dir, words[0]);

        CliResult result = CliRunner.Run(["convert", s_kneel, s_foot, "--merge", "-o", .. words]);

        Assert.Equal(2, result.ExitCode);
        Assert.Contains(expected, result.Stderr, StringComparison.Ordinal);
        Assert.Empty(Directory.GetFileSystemEntries(_dir));
    }

    [Fact]
    public void Convert_MergeIntoAFolder_UsageError()
    {
        CliResult result = CliRunner.Run("convert", s_kneel, s_foot, "-o", _dir, "--merge", "--format", "glb");

        Assert.Equal(2, result.ExitCode);
        Assert.Contains("is a folder; --merge writes one file", result.Stderr, StringComparison.Ordinal);
        Assert.Empty(Directory.GetFileSystemEntries(_dir));
    }

    /// <summary>The animation at up to 40 of the take's frames puts every node where the take's forward kinematics does.</summary>
    private static void CheckAnimation(GltfTestReader gltf, BvhData take)
    {
        var kinematics = new ForwardKinematics(take.Skeleton);
        var expected = new Vector3d[kinematics.NodeCount];
        for (int f = 0; f < take.FrameCount; f += Math.Max(1, take.FrameCount / 40))
        {
            kinematics.ComputePositions(take.GetFrame(f), expected);
            Vector3d[] actual = gltf.WorldPositions((float)(f * take.FrameTime));
            for (int i = 0; i < expected.Length; i++)
            {
                Approx.Equal(expected[i], actual[i], GltfExportTests.Tolerance, $"{Path.GetFileName(take.SourceName)} frame {f}, node {take.Skeleton.Joints[i].UniqueName}");
            }
        }
    }
}
