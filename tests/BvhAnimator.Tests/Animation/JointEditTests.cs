namespace BvhAnimator.Tests;

/// <summary>BvhEdit.RemoveJoints, KeepJoints and RenameJoints (and their FrameSource twins): kept world positions, names, refusals.</summary>
public sealed class JointEditTests
{
    /// <summary>Every file of data/bvh and, when present, ../shared/data/bvh.</summary>
    public static TheoryData<string> Files =>
    [
        .. Directory.EnumerateFiles(Path.Combine(TestPaths.DataDir, "bvh"), "*.bvh").Order(StringComparer.Ordinal),
        .. TestPaths.HasSharedData ? Directory.EnumerateFiles(Path.Combine(TestPaths.SharedDataDir, "bvh"), "*.bvh").Order(StringComparer.Ordinal) : Enumerable.Empty<string>(),
    ];

    [Theory]
    [MemberData(nameof(Files))]
    public void RemoveJoints_EachJointInTurnOrRandomSubsets_KeepEveryKeptNodesWorldPosition(string path)
    {
        BvhData data = SpreadFrames(BvhParser.ParseFile(path), 8);
        BvhJoint[] joints = [.. data.Skeleton.Joints.Where(j => !j.IsEndSite)];
        var sets = new List<BvhJoint[]>();
        if (joints.Length <= 80)
        {
            sets.AddRange(joints.Select(j => new[] { j })); // each joint in turn, the root included
        }

        var random = new Random(22);
        for (int k = 0; k < 12; k++)
        {
            BvhJoint[] subset = [.. joints.Where(_ => random.NextDouble() < 0.3)];
            if (subset.Length > 0 && subset.Length < joints.Length)
            {
                sets.Add(subset);
            }
        }

        foreach (BvhJoint[] removed in sets)
        {
            BvhData edited = BvhEdit.RemoveJoints(data, removed);
            AssertKeptPositions(data, edited, removed, $"{Path.GetFileName(path)} without {string.Join(",", removed.Select(j => j.UniqueName))}");
        }
    }

    [Theory]
    [MemberData(nameof(Files))]
    public void KeepJoints_SomeJoints_IsRemoveJointsOfTheRest(string path)
    {
        BvhData data = SpreadFrames(BvhParser.ParseFile(path), 4);
        BvhJoint[] joints = [.. data.Skeleton.Joints.Where(j => !j.IsEndSite)];
        BvhJoint[] kept = [.. joints.Where((_, k) => k % 3 != 1)];
        BvhData keep = BvhEdit.KeepJoints(data, kept);
        BvhData remove = BvhEdit.RemoveJoints(data, joints.Except(kept));
        Assert.Equal(BvhWriter.WriteToString(remove), BvhWriter.WriteToString(keep));
        Assert.Equal(kept.Select(j => j.Name), keep.Skeleton.Joints.Where(j => !j.IsEndSite).Select(j => j.Name));
        AssertKeptPositions(data, keep, [.. joints.Except(kept)], Path.GetFileName(path));

        string globs = string.Join(",", kept.Select(j => j.UniqueName));
        Assert.Equal(BvhWriter.WriteToString(keep), BvhWriter.WriteToString(BvhEdit.KeepJoints(data, globs)));
    }

    [Theory]
    [MemberData(nameof(Files))]
    public void RenameJoints_EveryJointAndBack_GivesTheTakeBack(string path)
    {
        BvhData data = SpreadFrames(BvhParser.ParseFile(path), 3);
        BvhJoint[] joints = [.. data.Skeleton.Joints.Where(j => !j.IsEndSite)];
        KeyValuePair<string, string>[] there = [.. joints.Select(j => new KeyValuePair<string, string>(j.UniqueName, "rig:" + j.UniqueName))];
        BvhData renamed = BvhEdit.RenameJoints(data, there);
        Assert.Equal(joints.Select(j => "rig:" + j.UniqueName), renamed.Skeleton.Joints.Where(j => !j.IsEndSite).Select(j => j.Name));
        Assert.Equal(data.Motion.ToArray(), renamed.Motion.ToArray());

        BvhData back = BvhEdit.RenameJoints(renamed, [.. there.Select(p => new KeyValuePair<string, string>(p.Value, p.Key))]);
        Assert.Equal(Names(data), Names(back));
        Assert.Equal(data.Motion.ToArray(), back.Motion.ToArray());
    }

    [Fact]
    public void RemoveJoints_MiddleJoint_ChildGainsPositionsAndTheFoldedRotation()
    {
        // Spine (1 up) turned 90 degrees about Z; LeftHand 1 along its +X: LeftHand is at (0, 2, 0), its End Site at (0, 2.5, 0).
        BvhData data = Parse(TestBvh.ThreeJointArm().Frame(0, 0, 0, 0, 0, 0, 90, 0, 0, 0, 0, 0));
        BvhData edited = BvhEdit.RemoveJoints(data, "spine");

        BvhJoint hand = edited.Skeleton["LeftHand"];
        Assert.Same(edited.Skeleton.Root, hand.Parent);
        Assert.Equal(new Vector3d(1, 1, 0), hand.Offset);
        Assert.Equal([BvhChannel.XPosition, BvhChannel.YPosition, BvhChannel.ZPosition, BvhChannel.ZRotation, BvhChannel.XRotation, BvhChannel.YRotation], hand.Channels);
        double[] values = edited.GetFrame(0).ToArray();
        Assert.Equal(12, values.Length);
        Assert.Equal([0, 0, 0, 0, 0, 0], values[..6]);
        Assert.Equal(0, values[6], 12);
        Assert.Equal(2, values[7], 12);
        Assert.Equal(0, values[8], 12);
        Assert.Equal(90, values[9], 9);
        Assert.Equal(0, values[10], 9);
        Assert.Equal(0, values[11], 9);
        Vector3d[] p = new ForwardKinematics(edited.Skeleton).ComputePositions(edited.GetFrame(0));
        Assert.True(p[2].ApproximatelyEquals(new Vector3d(0, 2.5, 0), 1e-12), p[2].ToString());
    }

    [Fact]
    public void RemoveJoints_FingerGlobs_HandGetsAnEndSiteAtItsFirstFingersOffset()
    {
        string text = TestBvh.Root(
                "Hips", (0, 0, 0), TestBvh.PositionsZxy,
                TestBvh.Joint(
                    "RightHand", (-10, 0, 0), TestBvh.Zxy,
                    TestBvh.Joint("RightHandThumb1", (-1, 0, 1), TestBvh.Zxy, TestBvh.Joint("RightHandThumb2", (-1, 0, 0), TestBvh.Zxy, TestBvh.EndSite(-1, 0, 0))),
                    TestBvh.Joint("RightHandIndex1", (-2, 0, 0), TestBvh.Zxy, TestBvh.EndSite(-1, 0, 0))),
                TestBvh.Joint("Head", (0, 10, 0), TestBvh.Zxy, TestBvh.EndSite(0, 2, 0)))
            .Frame(1, 2, 3, 0, 0, 0, 30, 0, 0, 5, 6, 7, 8, 9, 10, 11, 12, 13, 0, 0, 45)
            .ToString();
        BvhData data = BvhParser.ParseText(text, "hand.bvh");
        BvhData edited = BvhEdit.RemoveJoints(data, "*Thumb*,*Index*");

        Assert.Equal(["Hips", "RightHand", "RightHand_End", "Head", "Head_End"], edited.Skeleton.Joints.Select(j => j.Name));
        Assert.Equal(new Vector3d(-1, 0, 1), edited.Skeleton["RightHand_End"].Offset);
        Assert.Equal([1, 2, 3, 0, 0, 0, 30, 0, 0, 0, 0, 45], edited.GetFrame(0).ToArray());
        Assert.Equal(data.Skeleton["Head_End"].Offset, edited.Skeleton["Head_End"].Offset);
    }

    [Fact]
    public void RemoveJoints_Root_ItsChildrenBecomeRootsAtTheirWorldPlaces()
    {
        string text = TestBvh.Root(
                "Hips", (0, 0, 0), TestBvh.PositionsZxy,
                TestBvh.Joint("LeftLeg", (1, 0, 0), TestBvh.Zxy, TestBvh.EndSite(0, -1, 0)),
                TestBvh.Joint("RightLeg", (-1, 0, 0), "", TestBvh.EndSite(0, -1, 0)))
            .Frames([5, 6, 7, 0, 0, 90, 10, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0])
            .ToString();
        BvhData data = BvhParser.ParseText(text, "legs.bvh");
        BvhData edited = BvhEdit.RemoveJoints(data, "Hips");

        Assert.Equal(["LeftLeg", "RightLeg"], edited.Skeleton.Roots.Select(r => r.Name));
        BvhJoint right = edited.Skeleton["RightLeg"];
        Assert.Equal(6, right.Channels.Count); // no rotation of its own: it gains three, in the removed root's order
        Assert.Equal(EulerOrder.ZXY, right.RotationOrder);
        Vector3d[] p = new ForwardKinematics(edited.Skeleton).ComputePositions(edited.GetFrame(0));
        Assert.True(p[right.Index].ApproximatelyEquals(new Vector3d(5, 6, 7 + 1), 1e-12), p[right.Index].ToString()); // Hips' Y turn of 90 takes -X to +Z
        AssertKeptPositions(data, edited, [data.Skeleton.Root], "legs");
    }

    [Fact]
    public void RemoveJoints_ChainWithoutChannels_FoldsIntoTheOffsetAndKeepsTheChildsChannels()
    {
        string text = TestBvh.Root("Hips", (0, 0, 0), TestBvh.PositionsZxy, TestBvh.Joint("Dummy", (0, 2, 0), "", TestBvh.Joint("Head", (0, 3, 0), TestBvh.Zxy, TestBvh.EndSite(0, 1, 0))))
            .Frame(1, 1, 1, 10, 20, 30, 40, 50, 60)
            .ToString();
        BvhData data = BvhParser.ParseText(text, "dummy.bvh");
        BvhData edited = BvhEdit.RemoveJoints(data, "Dummy");
        Assert.Equal(new Vector3d(0, 5, 0), edited.Skeleton["Head"].Offset);
        Assert.Equal(data.Skeleton["Head"].Channels, edited.Skeleton["Head"].Channels);
        Assert.Equal(data.GetFrame(0).ToArray(), edited.GetFrame(0).ToArray());
    }

    [Fact]
    public void RemoveJoints_AddTranslationMode_KeepsWorldPositionsInThatMode()
    {
        BvhData data = Parse(TestBvh.Root("Hips", (0, 1, 0), TestBvh.PositionsZxy, TestBvh.Joint("Spine", (0, 1, 0), TestBvh.PositionsZxy, TestBvh.Joint("Head", (0, 2, 0), TestBvh.Zxy, TestBvh.EndSite(0, 1, 0))))
            .Frame(1, 2, 3, 10, 20, 30, 0.5, 0.25, 0, 40, 50, 60, 70, 80, 90));
        BvhData edited = BvhEdit.RemoveJoints(data, "Spine", BvhTranslationMode.Add);
        AssertKeptPositions(data, edited, [data.Skeleton["Spine"]], "add", BvhTranslationMode.Add);
    }

    [Fact]
    public void RemoveJoints_FrameSource_GivesTheWholeTakeValues()
    {
        BvhData data = SpreadFrames(BvhParser.ParseFile(TestPaths.DataFile("opencollar_kneel.bvh")), 5);
        BvhData whole = BvhEdit.RemoveJoints(data, "chest,*Shin");
        using FrameSource source = FrameSource.FromData(data).RemoveJoints("chest,*Shin");
        Assert.Equal(BvhWriter.WriteToString(whole).Split("MOTION")[0], BvhWriter.WriteToString(new BvhData(source.Skeleton, 0, data.FrameTime, [])).Split("MOTION")[0]);
        int f = 0;
        while (source.MoveNext())
        {
            Assert.Equal(whole.GetFrame(f++).ToArray(), source.Values.ToArray());
        }

        Assert.Equal(5, f);
        using FrameSource kept = FrameSource.FromData(data).KeepJoints("hip,abdomen");
        Assert.Equal(["hip", "abdomen"], kept.Skeleton.Joints.Where(j => !j.IsEndSite).Select(j => j.Name));
    }

    [Fact]
    public void RemoveJoints_BadPatterns_AreRefused()
    {
        BvhData data = Parse(TestBvh.ThreeJointArm().Frame(0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0));
        Assert.Contains("did you mean 'Spine'", Assert.Throws<KeyNotFoundException>(() => BvhEdit.RemoveJoints(data, "Spin")).Message, StringComparison.Ordinal);
        Assert.Contains("only End Sites", Assert.Throws<KeyNotFoundException>(() => BvhEdit.RemoveJoints(data, "*_End")).Message, StringComparison.Ordinal);
        Assert.Contains("Every joint", Assert.Throws<ArgumentException>(() => BvhEdit.RemoveJoints(data, "*")).Message, StringComparison.Ordinal);
        Assert.Throws<ArgumentException>(() => BvhEdit.RemoveJoints(data, "Spine,,Hips"));
        Assert.Throws<ArgumentException>(() => BvhEdit.RemoveJoints(data, [data.Skeleton["LeftHand_End"]]));
        Assert.Throws<ArgumentException>(() => BvhEdit.KeepJoints(data, Array.Empty<BvhJoint>()));
    }

    [Fact]
    public void RenameJoints_SwapAndEndSites_FollowTheNewNames()
    {
        BvhData data = Parse(TestBvh.ThreeJointArm().Frame(0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0));
        BvhData renamed = BvhEdit.RenameJoints(data, [new("Spine", "LeftHand"), new("LeftHand", "Spine")]);
        Assert.Equal(["Hips", "LeftHand", "Spine", "Spine_End"], renamed.Skeleton.Joints.Select(j => j.Name));
    }

    [Fact]
    public void RenameJoints_CollisionsAndUnknownNames_AreRefused()
    {
        BvhData data = Parse(TestBvh.ThreeJointArm().Frame(0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0));
        Assert.Contains("'Spine' would be the name of two nodes", Assert.Throws<ArgumentException>(() => BvhEdit.RenameJoints(data, [new("Hips", "Spine")])).Message, StringComparison.Ordinal);
        Assert.Contains("two nodes", Assert.Throws<ArgumentException>(() => BvhEdit.RenameJoints(data, [new("Hips", "Root"), new("Spine", "Root")])).Message, StringComparison.Ordinal);
        Assert.Contains("two nodes", Assert.Throws<ArgumentException>(() => BvhEdit.RenameJoints(data, [new("Hips", "LeftHand_End")])).Message, StringComparison.Ordinal);
        Assert.Contains("did you mean 'Spine'", Assert.Throws<KeyNotFoundException>(() => BvhEdit.RenameJoints(data, [new("spine", "Chest")])).Message, StringComparison.Ordinal);
        Assert.Contains("End Site", Assert.Throws<KeyNotFoundException>(() => BvhEdit.RenameJoints(data, [new("LeftHand_End", "Tip")])).Message, StringComparison.Ordinal);
        Assert.Contains("renamed twice", Assert.Throws<ArgumentException>(() => BvhEdit.RenameJoints(data, [new("Spine", "A"), new("Spine", "B")])).Message, StringComparison.Ordinal);
        Assert.Contains("line break", Assert.Throws<ArgumentException>(() => BvhEdit.RenameJoints(data, [new("Spine", "A\nB")])).Message, StringComparison.Ordinal);
    }

    [Fact]
    public void ReadJointRenames_Table_GivesThePairsOrPositionedErrors()
    {
        BvhSkeleton skeleton = Parse(TestBvh.ThreeJointArm().Frame(0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0)).Skeleton;
        IReadOnlyList<KeyValuePair<string, string>> pairs = BvhEdit.ReadJointRenames(new StringReader("old,new\nHips, Root\n\nSpine,Chest\n"), "map.csv", skeleton);
        Assert.Equal([new("Hips", "Root"), new("Spine", "Chest")], pairs);

        Assert.Equal("map.csv(1,1): error: expected the header line 'old,new', found 'Hips,Root'", Read("Hips,Root\n").Message);
        Assert.Equal("map.csv(3,1): error: no joint 'Spin'; did you mean 'Spine'?", Read("old,new\nHips,Root\nSpin,Chest\n").Message);
        Assert.StartsWith("map.csv(2,7): error: 'Spine' would be the name of two nodes", Read("old,new\nHips, Spine\n").Message, StringComparison.Ordinal);
        Assert.StartsWith("map.csv(2,10): error: expected OLD,NEW", Read("old,new\nHips,Root,X\n").Message, StringComparison.Ordinal);

        BvhFormatException Read(string text) => Assert.Throws<BvhFormatException>(() => BvhEdit.ReadJointRenames(new StringReader(text), "map.csv", skeleton));
    }

    private static string[] Names(BvhData data) => [.. data.Skeleton.Joints.Select(j => j.Name)];

    private static BvhData Parse(TestBvh bvh) => BvhParser.ParseText(bvh.ToString(), "test.bvh");

    /// <summary><paramref name="count"/> frames spread over the take (all of them when it has fewer).</summary>
    private static BvhData SpreadFrames(BvhData data, int count)
    {
        int n = Math.Min(count, data.FrameCount);
        int channels = data.Skeleton.ChannelCount;
        double[] motion = new double[n * channels];
        for (int k = 0; k < n; k++)
        {
            int f = n == 1 ? 0 : (int)((long)k * (data.FrameCount - 1) / (n - 1));
            data.GetFrame(f).CopyTo(motion.AsSpan(k * channels, channels));
        }

        return new BvhData(data.Skeleton, n, data.FrameTime, motion, data.SourceName);
    }

    /// <summary>
    /// Every node of <paramref name="original"/> that <paramref name="removed"/> keeps (the other joints and their End Sites) is,
    /// in order, a node of <paramref name="edited"/> of the same name at the same world position in every frame (1e-9); the
    /// edited take's other nodes are End Sites of kept joints left without children.
    /// </summary>
    private static void AssertKeptPositions(BvhData original, BvhData edited, IReadOnlyCollection<BvhJoint> removed, string what, BvhTranslationMode mode = BvhTranslationMode.Replace)
    {
        var gone = new HashSet<BvhJoint>(removed);
        BvhJoint[] kept = [.. original.Skeleton.Joints.Where(j => j.IsEndSite ? !gone.Contains(j.Parent!) : !gone.Contains(j))];
        int[] match = new int[kept.Length];
        int next = 0;
        foreach (BvhJoint node in edited.Skeleton.Joints)
        {
            if (next < kept.Length && kept[next].Name == node.Name && kept[next].IsEndSite == node.IsEndSite)
            {
                match[next++] = node.Index;
            }
            else
            {
                Assert.True(node.IsEndSite && node.Parent!.Children.Count == 1, $"{what}: unexpected node {node.UniqueName}");
                BvhJoint source = original.Skeleton.Joints.First(j => !gone.Contains(j) && !j.IsEndSite && j.Name == node.Parent.Name);
                Assert.Equal(source.Children.First(c => gone.Contains(c)).Offset, node.Offset);
            }
        }

        Assert.True(next == kept.Length, $"{what}: {kept.Length - next} kept nodes missing, the first {(next < kept.Length ? kept[next].UniqueName : "")}");
        var before = new ForwardKinematics(original.Skeleton, mode);
        var after = new ForwardKinematics(edited.Skeleton, mode);
        for (int f = 0; f < original.FrameCount; f++)
        {
            Vector3d[] p = before.ComputePositions(original.GetFrame(f));
            Vector3d[] q = after.ComputePositions(edited.GetFrame(f));
            for (int k = 0; k < kept.Length; k++)
            {
                Vector3d d = q[match[k]] - p[kept[k].Index];
                double error = Math.Max(Math.Abs(d.X), Math.Max(Math.Abs(d.Y), Math.Abs(d.Z)));
                Assert.True(error <= 1e-9, $"{what}: frame {f}, {kept[k].UniqueName} moved by {error:R}");
            }
        }
    }
}
