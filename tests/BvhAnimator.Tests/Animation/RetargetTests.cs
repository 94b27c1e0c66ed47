namespace BvhAnimator.Tests;

/// <summary>Retargeting (<see cref="BvhRetargeter"/>, <see cref="BvhEdit.Retarget"/>, <see cref="FrameSource.Retarget"/>): identity onto itself, k times onto a copy scaled by k, rest-pose correction, matching, map files.</summary>
public sealed class RetargetTests
{
    // Hips with a leg down and an arm up; 2 from the root down to the leg's End Site.
    private static TestBvh Source() => TestBvh.Root("Hips", (0, 0, 0), TestBvh.PositionsZxy,
        TestBvh.Joint("Leg", (0, -1, 0), TestBvh.Zxy, TestBvh.EndSite(0, -1, 0)),
        TestBvh.Joint("Arm", (0, 1, 0), TestBvh.Zxy, TestBvh.EndSite(0, 1, 0)));

    // Twice as tall (hip height 4), the arm's rest bone along +X (a T-pose arm), and a Tail the source lacks.
    private static TestBvh Target() => TestBvh.Root("Hips", (0, 0, 0), TestBvh.PositionsZxy,
        TestBvh.Joint("Leg", (0, -2, 0), TestBvh.Zxy, TestBvh.EndSite(0, -2, 0)),
        TestBvh.Joint("Arm", (0, 2, 0), TestBvh.Zxy, TestBvh.EndSite(2, 0, 0)),
        TestBvh.Joint("Tail", (0, 0, -1), TestBvh.Xyz, TestBvh.EndSite(0, 0, -1)));

    public static TheoryData<string> Files => new([.. Directory.GetFiles(Path.Combine(TestPaths.DataDir, "bvh"), "*.bvh").Order(StringComparer.Ordinal),
        .. TestPaths.HasSharedData ? Directory.GetFiles(Path.Combine(TestPaths.SharedDataDir, "bvh"), "*.bvh").Order(StringComparer.Ordinal).ToArray() : []]);

    [Theory]
    [MemberData(nameof(Files))]
    public void Retarget_OntoItself_IsTheIdentity(string path)
    {
        BvhData take = BvhParser.ParseFile(path);
        BvhSkeleton copy = BvhParser.ParseFile(path).Skeleton;

        BvhData result = BvhEdit.Retarget(take, copy);

        Assert.Same(copy, result.Skeleton);
        AssertPositions(take, result, 1.0);
    }

    [Theory]
    [MemberData(nameof(Files))]
    public void Retarget_OntoAScaledCopy_ScalesEveryPosition(string path)
    {
        BvhData take = BvhParser.ParseFile(path);
        foreach (double k in new[] { 2.5, 0.01 })
        {
            BvhSkeleton scaled = BvhEdit.Scale(take, k).Skeleton;
            var retargeter = new BvhRetargeter(take.Skeleton, scaled);

            using FrameSource streamed = FrameSource.FromData(take).Retarget(scaled);
            AssertPositions(take, Collect(streamed), k);
            if (retargeter.SourceHipHeight != 0)
            {
                Assert.Equal(k, retargeter.RootScale, 1e-12);
            }
        }
    }

    [Fact]
    public void Retarget_HandComputed_ScalesTheRootTurnsTheArmKeepsTheTail()
    {
        // Root at (1, 2, 3); the arm turned 90 degrees about X, so that its bone points along +Z.
        BvhData take = BvhParser.ParseText(Source().Frames([1, 2, 3, 0, 0, 0, 0, 0, 0, 0, 90, 0]).ToString(), "source.bvh");
        BvhSkeleton target = BvhParser.ParseText(Target().ToString(), "target.bvh").Skeleton;

        var retargeter = new BvhRetargeter(take.Skeleton, target);
        BvhData result = retargeter.Retarget(take);

        Assert.Equal((2.0, 4.0, 2.0), (retargeter.SourceHipHeight, retargeter.TargetHipHeight, retargeter.RootScale));
        Assert.Equal(["Hips", "Leg", "Arm"], retargeter.Matches.Keys);
        double[] frame = result.GetFrame(0).ToArray();
        Assert.Equal([2, 4, 6, 0, 0, 0, 0, 0, 0], frame[..9]);
        Assert.Equal([0, 0, 0], frame[12..]); // the Tail, unmatched, keeps its rest pose
        var fk = new ForwardKinematics(target);
        Vector3d[] positions = fk.ComputePositions(result.GetFrame(0));
        // The arm's 2-long bone now points along +Z, where the source's points: (2, 4, 6) + (0, 2, 0) + (0, 0, 2).
        Approx.Equal(new Vector3d(2, 6, 8), positions[target["Arm_End"].Index], 1e-12, "Arm_End");
        // The world rotation is the source's (Rx 90) times the rest correction (+X onto +Y, Rz 90): no twist added.
        Matrix4d world = fk.ComputeWorldMatrices(result.GetFrame(0))[target["Arm"].Index];
        Matrix4d expected = MatrixUtils.RotateX(90) * MatrixUtils.RotateZ(90);
        Approx.Equal(expected, Matrix4d.CreateTranslation(-world.Translation) * world, 1e-12, "Arm rotation");
        Approx.Equal(new Vector3d(2, 4, 4), positions[target["Tail_End"].Index], 1e-12, "Tail_End");
    }

    [Fact]
    public void Retarget_TwistAboutTheBone_CarriedOver()
    {
        // The source arm twists 30 degrees about its own bone (+Y): the target arm (rest bone +X) twists 30 about its bone too.
        BvhData take = BvhParser.ParseText(Source().Frames([0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 30]).ToString(), "source.bvh");
        BvhSkeleton target = BvhParser.ParseText(Target().ToString(), "target.bvh").Skeleton;

        BvhData result = BvhEdit.Retarget(take, target);

        Matrix4d world = new ForwardKinematics(target).ComputeWorldMatrices(result.GetFrame(0))[target["Arm"].Index];
        Matrix4d rotation = Matrix4d.CreateTranslation(-world.Translation) * world;
        // Rz(90) takes the bone from +X to +Y; then Ry(30) turns about that bone: R = Ry(30) Rz(90).
        Approx.Equal(MatrixUtils.RotateY(30) * MatrixUtils.RotateZ(90), rotation, 1e-12, "Arm rotation");
        Approx.Equal(new Vector3d(0, 4, 0), rotation.TransformDirection(new Vector3d(2, 0, 0)) + new Vector3d(0, 2, 0), 1e-12, "bone");
    }

    [Fact]
    public void Retarget_MatchesByMapThenExactThenAnyCase()
    {
        BvhSkeleton source = BvhParser.ParseText(TestBvh.Root("pelvis", (0, 0, 0), TestBvh.PositionsZxy,
            TestBvh.Joint("LEG", (0, -1, 0), TestBvh.Zxy, TestBvh.EndSite(0, -1, 0)),
            TestBvh.Joint("Arm", (0, 1, 0), TestBvh.Zxy, TestBvh.EndSite(0, 1, 0)),
            TestBvh.Joint("arm", (0, 1, 0), TestBvh.Zxy, TestBvh.EndSite(0, 1, 0))).ToString(), "s.bvh").Skeleton;
        BvhSkeleton target = BvhParser.ParseText(Target().ToString(), "t.bvh").Skeleton;

        var retargeter = new BvhRetargeter(source, target, new RetargetOptions { Map = [("pelvis", "Hips"), ("arm", "Tail")] });

        Assert.Equal(new Dictionary<string, string> { ["Hips"] = "pelvis", ["Leg"] = "LEG", ["Arm"] = "Arm", ["Tail"] = "arm" }, retargeter.Matches);
    }

    [Fact]
    public void Retarget_ZeroHipHeight_NoScalingAndAWarning()
    {
        BvhSkeleton flat = BvhParser.ParseText(TestBvh.Root("Hips", (0, 0, 0), TestBvh.PositionsZxy, TestBvh.EndSite(1, 0, 0)).ToString(), "flat.bvh").Skeleton;
        BvhSkeleton tall = BvhParser.ParseText(TestBvh.Root("Hips", (0, 0, 0), TestBvh.PositionsZxy, TestBvh.EndSite(0, -3, 0)).ToString(), "tall.bvh").Skeleton;

        var retargeter = new BvhRetargeter(flat, tall);

        Assert.Equal((0.0, 3.0, 1.0), (retargeter.SourceHipHeight, retargeter.TargetHipHeight, retargeter.RootScale));
        Assert.Contains("source skeleton's rest hip height is zero", Assert.Single(retargeter.Warnings), StringComparison.Ordinal);
        Assert.Equal(1.0, new BvhRetargeter(tall, flat, new RetargetOptions { Up = UpAxis.Z }).RootScale);
    }

    [Theory]
    [InlineData("from,to\nHips,Hips\n", "map.csv(1,1): error: expected the header 'source,target', found 'from,to'")]
    [InlineData("source,target\nHips,Hips,Leg\n", "map.csv(2,1): error: expected two joint names, source and target, separated by a comma; found 3 fields")]
    [InlineData("source,target\n\nHips, Pelvis\n", "map.csv(3,7): error: 'Pelvis' is not a joint of the target skeleton")]
    [InlineData("source,target\nArm_End,Arm\n", "map.csv(2,1): error: 'Arm_End' is not a joint of the source skeleton")]
    [InlineData("source,target\nArm,Tail\nLeg,Tail\n", "map.csv(3,5): error: the target joint 'Tail' is already paired, on line 2")]
    [InlineData("", "map.csv(1,1): error: expected the header 'source,target'; the map is empty")]
    public void ReadMap_BadLine_PositionedError(string text, string message)
    {
        BvhSkeleton source = BvhParser.ParseText(Source().ToString(), "s.bvh").Skeleton;
        BvhSkeleton target = BvhParser.ParseText(Target().ToString(), "t.bvh").Skeleton;

        BvhFormatException e = Assert.Throws<BvhFormatException>(() => RetargetOptions.ReadMap(new StringReader(text), "map.csv", source, target));

        Assert.Equal(message, e.Message);
    }

    [Fact]
    public void ReadMap_Pairs_InFileOrder()
    {
        BvhSkeleton source = BvhParser.ParseText(Source().ToString(), "s.bvh").Skeleton;
        BvhSkeleton target = BvhParser.ParseText(Target().ToString(), "t.bvh").Skeleton;

        IReadOnlyList<(string Source, string Target)> pairs = RetargetOptions.ReadMap(new StringReader("Source , Target\r\nArm,Tail\n Leg , Arm \n"), "map.csv", source, target);

        Assert.Equal([("Arm", "Tail"), ("Leg", "Arm")], pairs);
    }

    private static BvhData Collect(FrameSource source)
    {
        var values = new List<double>();
        while (source.MoveNext())
        {
            values.AddRange(source.Values.ToArray());
        }

        return new BvhData(source.Skeleton, values.Count / Math.Max(1, source.Skeleton.ChannelCount), source.FrameTime, [.. values]);
    }

    /// <summary>Every node of <paramref name="result"/> is <paramref name="k"/> times its place in <paramref name="take"/>, every frame, to 1e-9 of the take's size.</summary>
    private static void AssertPositions(BvhData take, BvhData result, double k)
    {
        Assert.Equal(take.FrameCount, result.FrameCount);
        var a = new ForwardKinematics(take.Skeleton);
        var b = new ForwardKinematics(result.Skeleton);
        var pa = new Vector3d[a.NodeCount];
        var pb = new Vector3d[b.NodeCount];
        for (int f = 0; f < take.FrameCount; f++)
        {
            a.ComputePositions(take.GetFrame(f), pa);
            b.ComputePositions(result.GetFrame(f), pb);
            for (int n = 0; n < pa.Length; n++)
            {
                Approx.Equal(pa[n] * k, pb[n], 1e-9 * Math.Max(1, pa[n].Length) * k, $"frame {f} node {take.Skeleton.Joints[n].Name}");
            }
        }
    }
}
