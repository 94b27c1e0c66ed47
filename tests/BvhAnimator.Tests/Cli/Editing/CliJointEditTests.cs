namespace BvhAnimator.Tests;

/// <summary><c>convert --remove-joints</c>, <c>--keep-joints</c> and <c>--rename</c>: the library's edits, by the input's names, and their refusals.</summary>
public sealed class CliJointEditTests : IDisposable
{
    private static readonly string s_kneel = TestPaths.DataFile("opencollar_kneel.bvh");
    private readonly string _dir = Directory.CreateTempSubdirectory("bvhanimator-joints-").FullName;

    public void Dispose() => Directory.Delete(_dir, recursive: true);

    [Fact]
    public void Convert_RemoveJoints_WritesTheLibrarysEditedTake()
    {
        string output = Path.Combine(_dir, "out.bvh");
        CliResult result = CliRunner.Run("convert", s_kneel, "-o", output, "--remove-joints", "CHEST,*Shin");
        Assert.True(result.ExitCode == 0, result.Stderr);
        BvhData expected = BvhEdit.RemoveJoints(BvhParser.ParseFile(s_kneel), "chest,*Shin");
        Assert.Equal(BvhWriter.WriteToString(expected), File.ReadAllText(output));
    }

    [Fact]
    public void Convert_KeepJoints_KeepsOnlyTheNamedJoints()
    {
        string output = Path.Combine(_dir, "out.bvh");
        CliResult result = CliRunner.Run("convert", s_kneel, "-o", output, "--keep-joints", "hip,abdomen,chest,neck,head,lCollar");
        Assert.True(result.ExitCode == 0, result.Stderr);
        BvhData kept = BvhParser.ParseFile(output);
        Assert.Equal(["hip", "abdomen", "chest", "neck", "head", "head_End", "lCollar", "lCollar_End"], kept.Skeleton.Joints.Select(j => j.Name));
        Assert.Equal(BvhParser.ParseFile(s_kneel).Skeleton["lShldr"].Offset, kept.Skeleton["lCollar_End"].Offset); // its first removed child's place
    }

    [Fact]
    public void Convert_RenamePairsAndFile_RenameByTheInputsNamesAfterRemoval()
    {
        string arm = TestBvh.ThreeJointArm().Frame(1, 2, 3, 10, 20, 30, 40, 50, 60, 70, 80, 90).WriteTo(Path.Combine(_dir, "arm.bvh"));
        string output = Path.Combine(_dir, "out.bvh");
        CliResult inline = CliRunner.Run("convert", arm, "-o", output, "--remove-joints", "Spine", "--rename", "Hips=pelvis,LeftHand=hand_l,Spine=chest");
        Assert.True(inline.ExitCode == 0, inline.Stderr);
        Assert.Equal(["pelvis", "hand_l", "hand_l_End"], BvhParser.ParseFile(output).Skeleton.Joints.Select(j => j.Name));

        string table = Path.Combine(_dir, "names.csv");
        File.WriteAllText(table, "old,new\nHips,pelvis\nSpine , spine_01\n");
        CliResult file = CliRunner.Run("convert", arm, "-o", output, "--rename", table);
        Assert.True(file.ExitCode == 0, file.Stderr);
        Assert.Equal(["pelvis", "spine_01", "LeftHand", "LeftHand_End"], BvhParser.ParseFile(output).Skeleton.Joints.Select(j => j.Name));
    }

    [Fact]
    public void Convert_RenameFileWithAnUnknownName_PositionedErrorAndExitOne()
    {
        string arm = TestBvh.ThreeJointArm().Frame(1, 2, 3, 10, 20, 30, 40, 50, 60, 70, 80, 90).WriteTo(Path.Combine(_dir, "arm.bvh"));
        string table = Path.Combine(_dir, "names.csv");
        File.WriteAllText(table, "old,new\nHips,pelvis\nLeftHnd,hand_l\n");
        CliResult result = CliRunner.Run("convert", arm, "-o", Path.Combine(_dir, "out.bvh"), "--rename", table);
        Assert.Equal(1, result.ExitCode);
        Assert.Equal($"{table}(3,1): error: no joint 'LeftHnd'; did you mean 'LeftHand'?\n", result.Stderr);
        Assert.False(File.Exists(Path.Combine(_dir, "out.bvh")));
    }

    [Theory]
    [InlineData("--rename", "Hips=Spine", "'Spine' would be the name of two nodes")]
    [InlineData("--rename", "Hips=Root,Spine=Root", "would be the name of two nodes")]
    [InlineData("--rename", "Hip=Root", "no joint 'Hip'; did you mean 'Hips'?")]
    [InlineData("--rename", "Hips", "no such file")]
    [InlineData("--rename", "Hips=", "OLD=NEW pairs")]
    [InlineData("--remove-joints", "Hips,,Spine", "has an empty name")]
    [InlineData("--remove-joints", "Neck*", "no joint 'Neck*'")]
    [InlineData("--remove-joints", "*_End", "matches only End Sites")]
    [InlineData("--keep-joints", "Neck", "no joint 'Neck'")]
    public void Convert_BadJointOptions_OneLineErrorAndNoOutput(string option, string value, string message)
    {
        string arm = TestBvh.ThreeJointArm().Frame(1, 2, 3, 10, 20, 30, 40, 50, 60, 70, 80, 90).WriteTo(Path.Combine(_dir, "arm.bvh"));
        CliResult result = CliRunner.Run("convert", arm, "-o", Path.Combine(_dir, "out.bvh"), option, value);
        Assert.Equal(value == "Hips" ? 1 : 2, result.ExitCode);
        Assert.Contains(message, result.Stderr, StringComparison.Ordinal);
        Assert.DoesNotContain("   at ", result.Stderr, StringComparison.Ordinal);
        Assert.False(File.Exists(Path.Combine(_dir, "out.bvh")));
    }

    [Fact]
    public void Convert_RemoveAndKeepTogether_UsageError()
    {
        CliResult result = CliRunner.Run("convert", s_kneel, "-o", Path.Combine(_dir, "out.bvh"), "--remove-joints", "chest", "--keep-joints", "hip");
        Assert.Equal(2, result.ExitCode);
        Assert.Contains("--remove-joints and --keep-joints cannot be combined", result.Stderr, StringComparison.Ordinal);
    }
}
