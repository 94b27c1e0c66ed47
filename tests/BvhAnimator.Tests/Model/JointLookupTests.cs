namespace BvhAnimator.Tests;

/// <summary>Finding joints by name on <see cref="BvhSkeleton"/> and <see cref="BvhData"/>, and the course's joint data.</summary>
public sealed class JointLookupTests
{
    private static string Twins =>
        TestBvh.Root(
                "Hips",
                (0, 0, 0),
                TestBvh.PositionsZxy,
                TestBvh.Joint("head", (0, 1, 0), "Zrotation Xrotation", TestBvh.EndSite(0, 1, 0)),
                TestBvh.Joint("Head", (0, 2, 0), "Yrotation Xrotation Zrotation"),
                TestBvh.Joint("Head", (0, 3, 0), "Yposition"))
            .FrameTime(0.5)
            .Frames([1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12], [13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24])
            .ToString();

    private static BvhData Data() => BvhParser.ParseText(Twins, "twins.bvh");

    [Fact]
    public void Indexer_ExactName_ReturnsFirstInHierarchyOrder()
    {
        BvhData data = Data();

        Assert.Equal(3, data.Skeleton["Head"].Index);
        Assert.Same(data.Skeleton["Head"], data.Skeleton["Head"]);
        Assert.Equal(1, data.Skeleton["head"].Index);
    }

    [Fact]
    public void Indexer_EndSiteAndUniqueName_FindsThem()
    {
        BvhData data = Data();

        Assert.True(data.Skeleton["head_End"].IsEndSite);
        Assert.Equal(4, data.Skeleton["Head~2"].Index);
        Assert.Equal(new Vector3d(0, 3, 0), data.Skeleton["Head~2"].Offset);
    }

    [Fact]
    public void Indexer_Typo_ThrowsKeyNotFoundSuggestingClosest()
    {
        KeyNotFoundException e = Assert.Throws<KeyNotFoundException>(() => Data().Skeleton["Hps"]);

        Assert.Equal("no joint 'Hps'; did you mean 'Hips'?", e.Message);
    }

    [Fact]
    public void Indexer_WrongCase_SuggestsCaseInsensitiveMatchesFirst()
    {
        KeyNotFoundException e = Assert.Throws<KeyNotFoundException>(() => Data().Skeleton["HEAD"]);

        Assert.Equal("no joint 'HEAD'; did you mean 'head' or 'Head'?", e.Message);
    }

    [Theory]
    [InlineData("opencollar_kneel.bvh", "LeftHand", "lHand")]
    [InlineData("opencollar_kneel.bvh", "Hand_R", "rHand")]
    [InlineData("pymo_AV_8Walk_Meredith_HVHA_Rep1.bvh", "mixamorig:LeftHand", "LeftHand")]
    [InlineData("pymo_AV_8Walk_Meredith_HVHA_Rep1.bvh", "l_hand", "LeftHand")]
    public void Indexer_SameJointNamedAnotherWay_SuggestsIt(string file, string asked, string suggested)
    {
        BvhSkeleton skeleton = BvhParser.ParseFile(TestPaths.DataFile(file)).Skeleton;

        KeyNotFoundException e = Assert.Throws<KeyNotFoundException>(() => skeleton[asked]);

        Assert.Equal($"no joint '{asked}'; did you mean '{suggested}'?", e.Message);
    }

    [Fact]
    public void Indexer_NothingClose_SaysHowManyNodes()
    {
        KeyNotFoundException e = Assert.Throws<KeyNotFoundException>(() => Data().Skeleton["LeftFoot"]);

        Assert.Equal("no joint 'LeftFoot'; the skeleton has 5 nodes, the first 'Hips'", e.Message);
    }

    [Fact]
    public void Indexer_ControlCharacterInName_IsEscaped()
    {
        KeyNotFoundException e = Assert.Throws<KeyNotFoundException>(() => Data().Skeleton["\u001b[2J"]);

        Assert.DoesNotContain('\u001b', e.Message);
        Assert.Contains("\\x1b", e.Message, StringComparison.Ordinal);
    }

    [Fact]
    public void TryGetJoint_KnownAndUnknown_ReturnsWhetherFound()
    {
        BvhData data = Data();

        Assert.True(data.Skeleton.TryGetJoint("Hips", out BvhJoint? hips));
        Assert.Equal(0, hips.Index);
        Assert.False(data.Skeleton.TryGetJoint("hips", out BvhJoint? none));
        Assert.Null(none);
    }

    [Fact]
    public void FindJoint_DefaultComparison_IsCaseSensitive()
    {
        BvhData data = Data();

        Assert.Null(data.Skeleton.FindJoint("HIPS"));
        Assert.Equal(0, data.Skeleton.FindJoint("Hips")?.Index);
    }

    [Fact]
    public void FindJoint_OrdinalIgnoreCase_ReturnsFirstMatchInHierarchyOrder()
    {
        BvhData data = Data();

        Assert.Equal(0, data.Skeleton.FindJoint("HIPS", StringComparison.OrdinalIgnoreCase)?.Index);
        Assert.Equal(1, data.Skeleton.FindJoint("HEAD", StringComparison.OrdinalIgnoreCase)?.Index);
        Assert.Equal(4, data.Skeleton.FindJoint("head~2", StringComparison.OrdinalIgnoreCase)?.Index);
        Assert.Equal(2, data.Skeleton.FindJoint("HEAD_end", StringComparison.OrdinalIgnoreCase)?.Index);
        Assert.Null(data.Skeleton.FindJoint("Neck", StringComparison.OrdinalIgnoreCase));
    }

    [Fact]
    public void FindJoint_UndefinedComparison_ThrowsArgumentOutOfRange()
    {
        Assert.Throws<ArgumentOutOfRangeException>(() => Data().Skeleton.FindJoint("Hips", (StringComparison)42));
    }

    [Fact]
    public void RotationOrder_ThreeRotationChannels_IsListedOrder()
    {
        BvhData data = Data();

        Assert.Equal(EulerOrder.ZXY, data.Skeleton["Hips"].RotationOrder);
        Assert.Equal(EulerOrder.YXZ, data.Skeleton["Head"].RotationOrder);
        Assert.Null(data.Skeleton["head"].RotationOrder);
        Assert.True(data.Skeleton["head"].HasRotationChannels);
        Assert.Null(data.Skeleton["Head~2"].RotationOrder);
        Assert.False(data.Skeleton["Head~2"].HasRotationChannels);
        Assert.True(data.Skeleton["Head~2"].HasPositionChannels);
        Assert.Null(data.Skeleton["head_End"].RotationOrder);
    }

    [Fact]
    public void ColumnOf_EachChannel_IsItsColumnInTheFrame()
    {
        BvhData data = Data();

        Assert.Equal(0, data.Skeleton.Root.ColumnOf(BvhChannel.XPosition));
        Assert.Equal(3, data.Skeleton.Root.ColumnOf(BvhChannel.ZRotation));
        Assert.Equal(5, data.Skeleton.Root.ColumnOf(BvhChannel.YRotation));
        Assert.Equal(7, data.Skeleton["head"].ColumnOf(BvhChannel.XRotation));
        Assert.Equal(-1, data.Skeleton["head"].ColumnOf(BvhChannel.YRotation));
        Assert.Equal(8, data.Skeleton["Head"].ColumnOf(BvhChannel.YRotation));
        Assert.Equal(11, data.Skeleton["Head~2"].ColumnOf(BvhChannel.YPosition));
        Assert.Equal(-1, data.Skeleton["head_End"].ColumnOf(BvhChannel.XPosition));
        Assert.Equal(20.0, data.GetFrame(1)[data.Skeleton["head"].ColumnOf(BvhChannel.XRotation)]);
    }

    [Fact]
    public void ColumnOf_JointNotInSkeleton_IsMinusOne()
    {
        var joint = new BvhJoint("Loose", Vector3d.Zero, [BvhChannel.XRotation]);

        Assert.Equal(-1, joint.ColumnOf(BvhChannel.XRotation));
    }
}
