namespace BvhAnimator.Tests;

/// <summary>Joining takes (<see cref="BvhEdit.Concatenate"/>, <see cref="FrameSource.Concatenate(FrameSource[])"/>): every frame kept, in order; --align-root's rigid move; mismatches named.</summary>
public sealed class ConcatenateTests
{
    public static TheoryData<string> Files => new([.. Directory.GetFiles(Path.Combine(TestPaths.DataDir, "bvh"), "*.bvh").Order(StringComparer.Ordinal),
        .. TestPaths.HasSharedData ? Directory.GetFiles(Path.Combine(TestPaths.SharedDataDir, "bvh"), "*.bvh").Order(StringComparer.Ordinal).ToArray() : []]);

    [Theory]
    [MemberData(nameof(Files))]
    public void Concatenate_EveryFile_KeepsEveryFrameInOrderAndTheLength(string path)
    {
        BvhData a = BvhParser.ParseFile(path);
        BvhData b = BvhEdit.Slice(a, a.FrameCount / 2, a.FrameCount);

        BvhData joined = BvhEdit.Concatenate([a, b]);

        Assert.Equal(a.FrameCount + b.FrameCount, joined.FrameCount);
        Assert.Equal(a.FrameTime, joined.FrameTime);
        Assert.Equal([.. a.Motion.ToArray(), .. b.Motion.ToArray()], joined.Motion.ToArray());
        using var streamed = FrameSource.Concatenate(FrameSource.FromData(a), FrameSource.FromData(b));
        Assert.Equal(joined.FrameCount, streamed.FrameCount);
        int f = 0;
        while (streamed.MoveNext())
        {
            Assert.Equal(f, streamed.Index);
            Assert.True(joined.GetFrame(f++).SequenceEqual(streamed.Values), $"frame {f - 1}");
        }

        Assert.Equal(joined.FrameCount, f);
    }

    [Theory]
    [MemberData(nameof(Files))]
    public void Concatenate_AlignRootEveryFile_SecondTakeStartsWhereTheFirstEndedAndMovesRigidly(string path)
    {
        BvhData a = BvhParser.ParseFile(path);
        BvhJoint root = a.Skeleton.Root;
        if (a.FrameCount < 2 || root.RotationOrder is null || root.Channels.Count(c => c.IsPosition()) < 3)
        {
            return; // a root that cannot turn and move is left as it is
        }

        BvhData b = BvhEdit.Slice(a, 0, Math.Min(a.FrameCount, 50));
        BvhData joined = BvhEdit.Concatenate([a, b], alignRoot: true);

        var fk = new ForwardKinematics(a.Skeleton);
        Matrix4d end = fk.ComputeWorldMatrices(a.GetFrame(a.FrameCount - 1))[root.Index];
        Matrix4d start = fk.ComputeWorldMatrices(b.GetFrame(0))[root.Index];
        double turn = Math.Atan2(end.M13, end.M33) - Math.Atan2(start.M13, start.M33);
        var rotation = Matrix4d.CreateRotationY(turn);
        Vector3d turned = rotation.TransformPoint(start.Translation);
        Matrix4d move = Matrix4d.CreateTranslation(end.M14 - turned.X, 0, end.M34 - turned.Z) * rotation;
        Matrix4d first = fk.ComputeWorldMatrices(joined.GetFrame(a.FrameCount))[root.Index];
        Assert.Equal(end.M14, first.M14, 1e-9);
        Assert.Equal(end.M34, first.M34, 1e-9);
        Assert.Equal(start.M24, first.M24, 1e-9);
        Assert.Equal(0, Math.IEEERemainder(Math.Atan2(first.M13, first.M33) - Math.Atan2(end.M13, end.M33), 2 * Math.PI), 1e-9);
        for (int k = 0; k < b.FrameCount; k++)
        {
            Vector3d[] expected = fk.ComputePositions(b.GetFrame(k));
            Vector3d[] actual = fk.ComputePositions(joined.GetFrame(a.FrameCount + k));
            for (int n = 0; n < expected.Length; n++)
            {
                Approx.Equal(move.TransformPoint(expected[n]), actual[n], 1e-9 * Math.Max(1, expected[n].Length), $"frame {k} node {n}");
            }
        }

        Assert.Equal(a.Motion.ToArray(), joined.Motion.Span[..a.Motion.Length].ToArray());
    }

    [Fact]
    public void Concatenate_AlignRootHandComputed_TurnsAndMovesTheSecondTake()
    {
        // A walks from x=1 to x=5 and turns to face +X (ry 90); B walks one unit along +Z facing +Z.
        BvhData a = Parse(TestBvh.OneBone(TestBvh.PositionsZxy).Frames([1, 2, 3, 0, 0, 0], [5, 2, 3, 0, 0, 90]), "a.bvh");
        BvhData b = Parse(TestBvh.OneBone(TestBvh.PositionsZxy).Frames([0, 1, 0, 0, 0, 0], [0, 1, 1, 0, 0, 0]), "b.bvh");

        BvhData joined = BvhEdit.Concatenate([a, b], alignRoot: true);

        // B starts where A ended (x 5, z 3, facing +X), keeps its height 1, and its step along +Z becomes one along +X.
        double[][] expected = [[1, 2, 3, 0, 0, 0], [5, 2, 3, 0, 0, 90], [5, 1, 3, 0, 0, 90], [6, 1, 3, 0, 0, 90]];
        Assert.Equal(4, joined.FrameCount);
        for (int f = 0; f < 4; f++)
        {
            double[] frame = joined.GetFrame(f).ToArray();
            for (int c = 0; c < 6; c++)
            {
                Assert.Equal(expected[f][c], frame[c], 1e-9);
            }
        }
    }

    [Fact]
    public void Concatenate_AlignRootYrotationOnly_AddsTheTurnToIt()
    {
        BvhData a = Parse(TestBvh.OneBone(TestBvh.Positions + " Yrotation").Frames([1, 2, 3, 0], [5, 2, 3, 90]), "a.bvh");
        BvhData b = Parse(TestBvh.OneBone(TestBvh.Positions + " Yrotation").Frames([0, 1, 0, 10], [0, 1, 1, 10]), "b.bvh");

        BvhData joined = BvhEdit.Concatenate([a, b], alignRoot: true);

        // B faces 10 degrees and is turned by 80 to face A's 90; its step (0, 0, 1) turns by 80 about +Y.
        double[] expected = [5 + Math.Sin(80 * Math.PI / 180), 1, 3 + Math.Cos(80 * Math.PI / 180), 90];
        double[] last = joined.GetFrame(3).ToArray();
        Assert.All(Enumerable.Range(0, 4), c => Assert.Equal(expected[c], last[c], 1e-9));
    }

    [Fact]
    public void Concatenate_RenamedJoint_NamesTheTakeTheJointAndTheFirst()
    {
        BvhData a = Parse(TestBvh.ThreeJointArm().Frames(new double[9 + 3]), "a.bvh");
        BvhData b = Parse(TestBvh.Root("Hips", (0, 0, 0), TestBvh.PositionsZxy, TestBvh.Joint("Spine", (0, 1, 0), TestBvh.Zxy, TestBvh.Joint("RightHand", (1, 0, 0), TestBvh.Zxy, TestBvh.EndSite(0.5, 0, 0)))).Frames(new double[12]), "b.bvh");

        ArgumentException e = Assert.Throws<ArgumentException>(() => BvhEdit.Concatenate([a, b]));

        Assert.Equal("b.bvh does not match a.bvh: node 3 in file order is the joint 'RightHand' here, the joint 'LeftHand' in a.bvh.", e.Message);
    }

    [Theory]
    [InlineData("Zrotation Xrotation", "the joint 'Spine' has the channels Zrotation Xrotation here, Zrotation Xrotation Yrotation in a.bvh")]
    [InlineData("", "the joint 'Spine' has the channels (none) here, Zrotation Xrotation Yrotation in a.bvh")]
    public void FindDifference_OtherChannels_NamesTheJointAndBothLayouts(string channels, string expected)
    {
        BvhSkeleton a = Parse(TestBvh.ThreeJointArm(), "a.bvh").Skeleton;
        BvhSkeleton b = Parse(TestBvh.Root("Hips", (0, 0, 0), TestBvh.PositionsZxy, TestBvh.Joint("Spine", (0, 1, 0), channels, TestBvh.Joint("LeftHand", (1, 0, 0), TestBvh.Zxy, TestBvh.EndSite(0.5, 0, 0)))), "b.bvh").Skeleton;

        Assert.Equal(expected, BvhEdit.FindDifference(a, b, "a.bvh"));
        Assert.Null(BvhEdit.FindDifference(a, a, "a.bvh"));
    }

    [Fact]
    public void FindDifference_MissingAndExtraNodes_SayWhichNode()
    {
        BvhSkeleton three = Parse(TestBvh.ThreeJointArm(), "a.bvh").Skeleton;
        BvhSkeleton two = Parse(TestBvh.Root("Hips", (0, 0, 0), TestBvh.PositionsZxy, TestBvh.Joint("Spine", (0, 1, 0), TestBvh.Zxy, TestBvh.EndSite(0, 1, 0))), "b.bvh").Skeleton;

        Assert.Equal("node 3 in file order is the End Site of 'Spine' here, the joint 'LeftHand' in a.bvh", BvhEdit.FindDifference(three, two, "a.bvh"));
        BvhSkeleton longer = Parse(TestBvh.ThreeJointArm().AndRoot("Prop", (0, 0, 0), "", TestBvh.EndSite(1, 0, 0)), "b.bvh").Skeleton;
        Assert.Equal("the joint 'Prop' is not in a.bvh (it has 4 nodes, this take 6)", BvhEdit.FindDifference(three, longer, "a.bvh"));
        Assert.Equal("the joint 'Prop' of b.bvh is missing here (it has 6 nodes, this take 4)", BvhEdit.FindDifference(longer, three, "b.bvh"));
    }

    [Fact]
    public void Concatenate_OtherFrameTime_RefusedUnlessResampled()
    {
        BvhData a = Parse(TestBvh.OneBone().FrameTime(0.1).Frames([0, 0, 0], [1, 0, 0]), "a.bvh");
        BvhData b = Parse(TestBvh.OneBone().FrameTime(0.05).Frames([0, 0, 0], [1, 0, 0], [2, 0, 0]), "b.bvh");
        BvhData close = Parse(TestBvh.OneBone().FrameTime(0.1 * (1 + 1e-12)).Frames([7, 0, 0]), "c.bvh");

        ArgumentException e = Assert.Throws<ArgumentException>(() => BvhEdit.Concatenate([a, b]));
        Assert.Contains("b.bvh has a frame time of 0.05 s and a.bvh 0.1 s", e.Message, StringComparison.Ordinal);
        Assert.Equal(3, BvhEdit.Concatenate([a, close]).FrameCount);

        BvhData resampled = BvhEdit.Concatenate([a, b], fps: 10);
        Assert.Equal(0.1, resampled.FrameTime, 1e-15);
        Assert.Equal([0, 0, 0, 1, 0, 0, 0, 0, 0, 2, 0, 0], resampled.Motion.ToArray());
    }

    private static BvhData Parse(TestBvh bvh, string name) => BvhParser.ParseText(bvh.ToString(), name);
}
