namespace BvhAnimator.Tests;

/// <summary>The name rules, End Site places and overrides of <see cref="MirrorPairs.Find"/>, on small rigs built by hand.</summary>
public sealed class MirrorPairsTests
{
    /// <summary>
    /// A rig with a pair for every spelling the rules name: rule 1 (LeftArm, mixamorig:LeftHand, leftEye), rule 2 (L_Wrist,
    /// upper_arm.L, Bip01 L Thigh, Foot-l), rule 3 (lShldr, LHipJoint, lhand), and LowerBack, whose swapped names are missing.
    /// </summary>
    private static BvhSkeleton TwoArmRig()
    {
        string[] left = ["LeftArm", "mixamorig:LeftHand", "leftEye", "L_Wrist", "upper_arm.L", "Bip01 L Thigh", "Foot-l", "lShldr", "LHipJoint", "lhand"];
        string[] right = ["RightArm", "mixamorig:RightHand", "rightEye", "R_Wrist", "upper_arm.R", "Bip01 R Thigh", "Foot-r", "rShldr", "RHipJoint", "rhand"];
        TestJoint[] joints = [.. left.Select((n, i) => TestBvh.Joint(n, (1 + i, 0, 0), TestBvh.Zxy, TestBvh.EndSite(1, 0, 0))),
            .. right.Select((n, i) => TestBvh.Joint(n, (-1 - i, 0, 0), TestBvh.Zxy, TestBvh.EndSite(-1, 0, 0))),
            TestBvh.Joint("LowerBack", (0, 1, 0), TestBvh.Zxy, TestBvh.EndSite(0, 1, 0))];
        return BvhParser.ParseText(TestBvh.Root("Hips", (0, 0, 0), TestBvh.PositionsZxy, joints).ToString()).Skeleton;
    }

    private static string PartnerName(MirrorPairs pairs, string name) => pairs.PartnerOf(pairs.Skeleton[name]).UniqueName;

    [Theory]
    [InlineData("LeftArm", "RightArm")]
    [InlineData("mixamorig:LeftHand", "mixamorig:RightHand")]
    [InlineData("leftEye", "rightEye")]
    [InlineData("L_Wrist", "R_Wrist")]
    [InlineData("upper_arm.L", "upper_arm.R")]
    [InlineData("Bip01 L Thigh", "Bip01 R Thigh")]
    [InlineData("Foot-l", "Foot-r")]
    [InlineData("lShldr", "rShldr")]
    [InlineData("LHipJoint", "RHipJoint")]
    [InlineData("lhand", "rhand")]
    public void Find_NameRules_PairEachSideBothWays(string left, string right)
    {
        var pairs = MirrorPairs.Find(TwoArmRig());

        Assert.Equal(right, PartnerName(pairs, left));
        Assert.Equal(left, PartnerName(pairs, right));
        Assert.Equal(right + "_End", PartnerName(pairs, left + "_End"));
    }

    [Fact]
    public void Find_SwappedNameMissing_JointIsItsOwnPartner()
    {
        var pairs = MirrorPairs.Find(TwoArmRig());

        Assert.Equal("Hips", PartnerName(pairs, "Hips"));
        Assert.Equal("LowerBack", PartnerName(pairs, "LowerBack"));
        Assert.Equal("LowerBack_End", PartnerName(pairs, "LowerBack_End"));
        Assert.Equal(10, pairs.Pairs.Count);
        Assert.Equal(("LeftArm", "RightArm"), (pairs.Pairs[0].First.Name, pairs.Pairs[0].Second.Name));
    }

    [Fact]
    public void Find_SeveralRulesMatch_FirstRuleWins()
    {
        // Left_L: rule 1 gives Right_L, rule 2 Left_R; both exist, rule 1 wins. L_Lx: rule 2 gives R_Lx, rule 3 also R_Lx;
        // Lx_L: rule 2 gives Lx_R, rule 3 Rx_L; rule 2 wins.
        string text = TestBvh.Root("Hips", (0, 0, 0), TestBvh.Positions,
            TestBvh.Joint("Left_L", (1, 0, 0), TestBvh.Zxy, TestBvh.EndSite(1, 0, 0)),
            TestBvh.Joint("Right_L", (-1, 0, 0), TestBvh.Zxy, TestBvh.EndSite(-1, 0, 0)),
            TestBvh.Joint("Left_R", (2, 0, 0), TestBvh.Zxy, TestBvh.EndSite(1, 0, 0)),
            TestBvh.Joint("Lx_L", (3, 0, 0), TestBvh.Zxy, TestBvh.EndSite(1, 0, 0)),
            TestBvh.Joint("Lx_R", (-3, 0, 0), TestBvh.Zxy, TestBvh.EndSite(1, 0, 0)),
            TestBvh.Joint("Rx_L", (4, 0, 0), TestBvh.Zxy, TestBvh.EndSite(1, 0, 0))).ToString();

        var pairs = MirrorPairs.Find(BvhParser.ParseText(text).Skeleton);

        Assert.Equal("Right_L", PartnerName(pairs, "Left_L"));
        Assert.Equal("Left_L", PartnerName(pairs, "Right_L"));
        Assert.Equal("Lx_R", PartnerName(pairs, "Lx_L"));
    }

    [Fact]
    public void Find_EndSites_PairByPlaceAmongTheParentsPartnersEndSites()
    {
        // LeftHand has two End Sites, RightHand one: the first ones pair, the second is its own partner.
        string text = TestBvh.Root("Hips", (0, 0, 0), TestBvh.Positions,
            TestBvh.Joint("LeftHand", (1, 0, 0), TestBvh.Zxy, TestBvh.EndSite(1, 0, 0), TestBvh.Joint("LeftFinger", (0, 1, 0), TestBvh.Zxy, TestBvh.EndSite(0, 1, 0)), TestBvh.EndSite(0, 0, 1)),
            TestBvh.Joint("RightHand", (-1, 0, 0), TestBvh.Zxy, TestBvh.Joint("RightFinger", (0, 1, 0), TestBvh.Zxy, TestBvh.EndSite(0, 1, 0)), TestBvh.EndSite(-1, 0, 0))).ToString();
        BvhSkeleton skeleton = BvhParser.ParseText(text).Skeleton;
        BvhJoint[] leftEnds = [.. skeleton["LeftHand"].Children.Where(c => c.IsEndSite)];
        BvhJoint rightEnd = skeleton["RightHand"].Children.Single(c => c.IsEndSite);

        var pairs = MirrorPairs.Find(skeleton);

        Assert.Same(rightEnd, pairs.PartnerOf(leftEnds[0]));
        Assert.Same(leftEnds[0], pairs.PartnerOf(rightEnd));
        Assert.Same(leftEnds[1], pairs.PartnerOf(leftEnds[1]));
        Assert.Same(skeleton["RightFinger_End"], pairs.PartnerOf(skeleton["LeftFinger_End"]));
    }

    [Fact]
    public void Find_Overrides_PairBothWaysAndLeaveOldPartnersAlone()
    {
        BvhSkeleton skeleton = TwoArmRig();

        var pairs = MirrorPairs.Find(skeleton, [("LeftArm", "rShldr"), ("LowerBack", "Hips")]);

        Assert.Equal("rShldr", PartnerName(pairs, "LeftArm"));
        Assert.Equal("LeftArm", PartnerName(pairs, "rShldr"));
        Assert.Equal("RightArm", PartnerName(pairs, "RightArm"));
        Assert.Equal("lShldr", PartnerName(pairs, "lShldr"));
        Assert.Equal("Hips", PartnerName(pairs, "LowerBack"));
        Assert.Equal("LowerBack", PartnerName(pairs, "Hips"));
    }

    [Fact]
    public void Find_UnknownOverrideNames_ThrowNamingEveryOne()
    {
        KeyNotFoundException e = Assert.Throws<KeyNotFoundException>(() => MirrorPairs.Find(TwoArmRig(), [("LeftArm", "Nope"), ("Other", "LeftArm_End")]));

        Assert.Contains("'Nope'", e.Message, StringComparison.Ordinal);
        Assert.Contains("'Other'", e.Message, StringComparison.Ordinal);
        Assert.Contains("'LeftArm_End'", e.Message, StringComparison.Ordinal);
        Assert.DoesNotContain("'LeftArm'", e.Message, StringComparison.Ordinal);
    }

    [Fact]
    public void Find_JointInTwoOverrides_Throws()
    {
        ArgumentException e = Assert.Throws<ArgumentException>(() => MirrorPairs.Find(TwoArmRig(), [("LeftArm", "RightArm"), ("lhand", "LeftArm")]));

        Assert.Contains("'LeftArm'", e.Message, StringComparison.Ordinal);
    }
}
