namespace BvhAnimator.Tests;

/// <summary><see cref="TestBvh"/>: its text is the hierarchy and frames it was given, as the parser reads them.</summary>
public sealed class TestBvhTests
{
    [Fact]
    public void ToString_SmallTake_IsTheExactLayout()
    {
        string text = TestBvh.Root("Hips", (1, -2.5, 0), TestBvh.Positions, TestBvh.EndSite(0, 1e-7, 0))
            .FrameTime(0.0333333)
            .Frame(1, -0.0, 1e308)
            .ToString();

        Assert.Equal(
            "HIERARCHY\nROOT Hips\n{\n  OFFSET 1 -2.5 0\n  CHANNELS 3 Xposition Yposition Zposition\n  End Site\n  {\n    OFFSET 0 1E-07 0\n  }\n}\n"
            + "MOTION\nFrames: 1\nFrame Time: 0.0333333\n1 -0 1E+308\n",
            text);
    }

    [Fact]
    public void ToString_Arm_ParsesToTheGivenSkeletonAndFrames()
    {
        string text = TestBvh.Arm("Chest", (0, 5.5, 0), (0, 3, 0))
            .FrameTime(0.04)
            .Frames([0, 0, 0, 0, 0, 0, 0, 0, 0], [1, 2, 3, 4, 5, 6, 7, 8, 9.25])
            .ToString();

        BvhData data = BvhParser.ParseText(text, "arm.bvh");

        Assert.Equal(["Hips", "Chest", "Chest_End"], data.Skeleton.Joints.Select(j => j.Name));
        Assert.Equal([null, "Hips", "Chest"], data.Skeleton.Joints.Select(j => j.Parent?.Name));
        Assert.Equal([new Vector3d(0, 0, 0), new Vector3d(0, 5.5, 0), new Vector3d(0, 3, 0)], data.Skeleton.Joints.Select(j => j.Offset));
        Assert.Equal(
            [BvhChannel.XPosition, BvhChannel.YPosition, BvhChannel.ZPosition, BvhChannel.ZRotation, BvhChannel.XRotation, BvhChannel.YRotation],
            data.Skeleton.Root.Channels);
        Assert.Equal([BvhChannel.ZRotation, BvhChannel.XRotation, BvhChannel.YRotation], data.Skeleton["Chest"].Channels);
        Assert.True(data.Skeleton.Joints[2].IsEndSite);
        Assert.Equal((2, 0.04), (data.FrameCount, data.FrameTime));
        Assert.Equal([1, 2, 3, 4, 5, 6, 7, 8, 9.25], data.GetFrame(1).ToArray());
        Assert.Empty(data.Warnings);
    }

    [Fact]
    public void ToString_TwoRootsWithBranches_ParsesInHierarchyOrderWithEndSitesNamedAfterTheirJoints()
    {
        string text = TestBvh.Root(
                "A",
                (0, 0, 0),
                TestBvh.Positions,
                TestBvh.Joint("B", (0, 1, 0), "Zrotation Xrotation", TestBvh.EndSite(0, 1, 0)),
                TestBvh.Joint("C", (1, 0, 0), "", TestBvh.Joint("D", (1, 0, 0), "Yrotation")),
                TestBvh.EndSite(0, 0, 1))
            .AndRoot("E", (5, 0, 0), "Zrotation", TestBvh.EndSite(0, 2, 0))
            .Frame(1, 2, 3, 4, 5, 6, 7)
            .ToString();

        BvhData data = BvhParser.ParseText(text);

        Assert.Equal(["A", "B", "B_End", "C", "D", "A_End", "E", "E_End"], data.Skeleton.Joints.Select(j => j.Name));
        Assert.Equal(["A", "E"], data.Skeleton.Roots.Select(r => r.Name));
        Assert.Empty(data.Skeleton["C"].Channels);
        Assert.Equal([BvhChannel.YRotation], data.Skeleton["D"].Channels);
        Assert.Equal(new Vector3d(5, 0, 0), data.Skeleton["E"].Offset);
        Assert.Equal([1.0, 2, 3, 4, 5, 6, 7], data.GetFrame(0).ToArray());
    }

    [Theory]
    [InlineData(0)]
    [InlineData(1)]
    [InlineData(3)]
    public void ToString_Rows_FramesLineCountsThem(int rows)
    {
        var bvh = TestBvh.OneBone();
        for (int i = 0; i < rows; i++)
        {
            bvh.Frame(i, 2 * i, 3 * i);
        }

        string text = bvh.ToString();

        Assert.Contains($"\nFrames: {rows}\n", text, StringComparison.Ordinal);
        BvhData data = BvhParser.ParseText(text);
        Assert.Equal(rows, data.FrameCount);
        Assert.Equal(rows == 0 ? [] : [rows - 1.0, 2 * (rows - 1.0), 3 * (rows - 1.0)], rows == 0 ? [] : data.GetFrame(rows - 1).ToArray());
    }

    [Fact]
    public void Declaring_MoreFramesThanRows_IsAFileThatEndsEarly()
    {
        string text = TestBvh.OneBone().Frame(1, 2, 3).Frame(4, 5, 6).Declaring(4).ToString();

        Assert.Contains("\nFrames: 4\n", text, StringComparison.Ordinal);
        Assert.Throws<BvhFormatException>(() => BvhParser.ParseText(text));
        BvhData data = BvhParser.ParseText(text, "short.bvh", new BvhParseOptions { Lenient = true });
        Assert.Equal(2, data.FrameCount);
        Assert.Contains("the file ends after 2 frames", Assert.Single(data.Warnings).ToString(), StringComparison.Ordinal);
    }

    [Fact]
    public void WithLineEndingIndentAndNoFinalNewLine_ChangeOnlyTheLayout()
    {
        TestBvh Take() => TestBvh.ThreeJointArm().FrameTime(0.5).Frame(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12);
        string plain = Take().ToString();

        string text = Take().WithLineEnding("\r\n").WithIndent("\t").WithoutFinalNewLine().ToString();

        Assert.Equal(plain.Replace("  ", "\t", StringComparison.Ordinal).Replace("\n", "\r\n", StringComparison.Ordinal)[..^2], text);
        Assert.Contains("\r\n\t\tJOINT LeftHand\r\n", text, StringComparison.Ordinal);
        Assert.EndsWith("\r\n1 2 3 4 5 6 7 8 9 10 11 12", text, StringComparison.Ordinal);
        BvhData data = BvhParser.ParseText(text);
        Assert.Equal(["Hips", "Spine", "LeftHand", "LeftHand_End"], data.Skeleton.Joints.Select(j => j.Name));
        Assert.Equal(BvhParser.ParseText(plain).GetFrame(0).ToArray(), data.GetFrame(0).ToArray());
    }

    [Fact]
    public void HierarchyText_EndsWithMotionAndIsTheStartOfTheWholeText()
    {
        TestBvh bvh = TestBvh.Arm().Frame(1, 2, 3, 4, 5, 6, 7, 8, 9);

        string hierarchy = bvh.HierarchyText();

        Assert.EndsWith("}\nMOTION\n", hierarchy, StringComparison.Ordinal);
        Assert.Equal(hierarchy + "Frames: 1\nFrame Time: 0.1\n1 2 3 4 5 6 7 8 9\n", bvh.ToString());
    }

    [Fact]
    public void Frame_WrongNumberOfValues_Throws()
    {
        ArgumentException e = Assert.Throws<ArgumentException>(() => TestBvh.Arm().Frame(1, 2, 3));

        Assert.StartsWith("a frame of this hierarchy has 9 values, not 3", e.Message, StringComparison.Ordinal);
    }
}
