namespace BvhAnimator.Tests;

/// <summary>
/// <see cref="BvhEdit.Mirror"/> and <see cref="FrameSource.Mirror"/>: by hand on small rigs, and as properties on every file of
/// data/bvh and ../shared/data/bvh (mirroring once puts each node at its partner's reflected pose, twice gives the take back).
/// </summary>
public sealed class MirrorTests
{
    private const double Tolerance = 1e-9;

    public static TheoryData<string> RepositoryFiles => [.. BvhFiles(Path.Combine(TestPaths.DataDir, "bvh"))];

    public static TheoryData<string> SharedFiles =>
        TestPaths.HasSharedData ? [.. BvhFiles(Path.Combine(TestPaths.SharedDataDir, "bvh"))] : [];

    public static TheoryData<EulerOrder, EulerOrder> OrderPairs
    {
        get
        {
            var data = new TheoryData<EulerOrder, EulerOrder>();
            foreach (EulerOrder left in Enum.GetValues<EulerOrder>())
            {
                foreach (EulerOrder right in Enum.GetValues<EulerOrder>())
                {
                    data.Add(left, right);
                }
            }

            return data;
        }
    }

    /// <summary>
    /// Hips with positions at the origin; LeftArm 1 along +X, RightArm 1.2 along -X (an asymmetric rig), each with ZXY rotations
    /// and an End Site (0.5 along +X, 0.4 along -X). Nodes: 0 Hips, 1 LeftArm, 2 LeftArm_End, 3 RightArm, 4 RightArm_End.
    /// </summary>
    private static TestBvh AsymmetricArms(string leftChannels = TestBvh.Zxy) =>
        TestBvh.Root("Hips", (0, 0, 0), TestBvh.PositionsZxy,
            TestBvh.Joint("LeftArm", (1, 0, 0), leftChannels, TestBvh.EndSite(0.5, 0, 0)),
            TestBvh.Joint("RightArm", (-1.2, 0, 0), TestBvh.Zxy, TestBvh.EndSite(-0.4, 0, 0)));

    [Fact]
    public void Mirror_AsymmetricArms_PutsEachNodeAtItsPartnersReflection()
    {
        // Hips at (1,2,3); LeftArm turned 90 degrees about Z. Before: LeftArm (2,2,3), its End Site (2,2.5,3) (Rz(90) takes +X to +Y);
        // RightArm (-0.2,2,3), its End Site (-0.6,2,3).
        BvhData data = BvhParser.ParseText(AsymmetricArms().Frame(1, 2, 3, 0, 0, 0, 90, 0, 0, 0, 0, 0).ToString());

        BvhData mirrored = BvhEdit.Mirror(data);

        // After (x' = -x of the partner): Hips (-1,2,3); LeftArm (0.2,2,3) and its End Site (0.6,2,3); RightArm (-2,2,3), its End Site (-2,2.5,3).
        Vector3d[] p = new ForwardKinematics(mirrored.Skeleton).ComputePositions(mirrored.GetFrame(0));
        Approx.Equal(new Vector3d(-1, 2, 3), p[0], Tolerance, "Hips");
        Approx.Equal(new Vector3d(0.2, 2, 3), p[1], Tolerance, "LeftArm");
        Approx.Equal(new Vector3d(0.6, 2, 3), p[2], Tolerance, "LeftArm_End");
        Approx.Equal(new Vector3d(-2, 2, 3), p[3], Tolerance, "RightArm");
        Approx.Equal(new Vector3d(-2, 2.5, 3), p[4], Tolerance, "RightArm_End");

        // OFFSETs are the partners' reflected: LeftArm (1.2,0,0) with End Site (0.4,0,0); RightArm (-1,0,0) with (-0.5,0,0).
        Assert.Equal(new Vector3d(1.2, 0, 0), mirrored.Skeleton["LeftArm"].Offset);
        Assert.Equal(new Vector3d(0.4, 0, 0), mirrored.Skeleton["LeftArm_End"].Offset);
        Assert.Equal(new Vector3d(-1, 0, 0), mirrored.Skeleton["RightArm"].Offset);
        Assert.Equal(new Vector3d(-0.5, 0, 0), mirrored.Skeleton["RightArm_End"].Offset);

        // The channel values: the root's X negated; RightArm takes LeftArm's Z rotation, negated (Rz(90) mirrored across x is Rz(-90)).
        Assert.Equal([-1, 2, 3, 0, 0, 0, 0, 0, 0, -90, 0, 0], mirrored.GetFrame(0).ToArray().Select(v => v == 0 ? 0 : v));
        Assert.Equal(data.Skeleton.Joints.Select(j => (j.Name, string.Join(' ', j.Channels))), mirrored.Skeleton.Joints.Select(j => (j.Name, string.Join(' ', j.Channels))));
    }

    [Theory]
    [InlineData(MirrorAxis.X)]
    [InlineData(MirrorAxis.Y)]
    [InlineData(MirrorAxis.Z)]
    public void Mirror_EachAxis_NegatesThatCoordinateOfThePartners(MirrorAxis axis)
    {
        BvhData data = BvhParser.ParseText(AsymmetricArms().Frame(1, 2, 3, 10, 20, 30, 40, 50, 60, -15, 25, 35).ToString());

        BvhData mirrored = BvhEdit.Mirror(data, axis);

        Vector3d[] before = new ForwardKinematics(data.Skeleton).ComputePositions(data.GetFrame(0));
        Vector3d[] after = new ForwardKinematics(mirrored.Skeleton).ComputePositions(mirrored.GetFrame(0));
        int[] partner = [0, 3, 4, 1, 2];
        for (int i = 0; i < before.Length; i++)
        {
            Approx.Equal(Reflect(before[partner[i]], axis), after[i], Tolerance, $"{data.Skeleton.Joints[i].Name} ({axis})");
        }
    }

    [Fact]
    public void Mirror_PartnerHasPositionChannels_JointGainsThemAndFollows()
    {
        // LeftArm moves by position channels; RightArm, without them, gains LeftArm's (before its rotations) to follow it.
        BvhData data = BvhParser.ParseText(AsymmetricArms(TestBvh.Positions + " " + TestBvh.Zxy).Frame(0, 0, 0, 0, 0, 0, 3, 4, 5, 10, 20, 30, 0, 0, 0).ToString());

        BvhData mirrored = BvhEdit.Mirror(data);

        Assert.Equal(TestBvh.Positions + " " + TestBvh.Zxy, string.Join(' ', mirrored.Skeleton["RightArm"].Channels.Select(c => c.ToBvhName())));
        Assert.Equal(TestBvh.Positions + " " + TestBvh.Zxy, string.Join(' ', mirrored.Skeleton["LeftArm"].Channels.Select(c => c.ToBvhName())));
        Vector3d[] p = new ForwardKinematics(mirrored.Skeleton).ComputePositions(mirrored.GetFrame(0));
        Approx.Equal(new Vector3d(-3, 4, 5), p[mirrored.Skeleton["RightArm"].Index], Tolerance, "RightArm");
        Approx.Equal(new Vector3d(1.2, 0, 0), p[mirrored.Skeleton["LeftArm"].Index], Tolerance, "LeftArm");
        AssertMirrorsPartners(data, mirrored, MirrorAxis.X);
    }

    [Theory]
    [MemberData(nameof(OrderPairs))]
    public void Mirror_EveryRotationOrderOnEitherSide_MirrorsAndComesBack(EulerOrder left, EulerOrder right)
    {
        string text = TestBvh.Root("Hips", (0, 0, 0), TestBvh.Positions + " " + Channels(right),
                TestBvh.Joint("LeftArm", (1, 0.5, 0), Channels(left), TestBvh.Joint("LeftHand", (2, 0, 0.25), Channels(right), TestBvh.EndSite(1, 0, 0))),
                TestBvh.Joint("RightArm", (-1, 0.5, 0), Channels(right), TestBvh.Joint("RightHand", (-2, 0, 0.25), Channels(left), TestBvh.EndSite(-1, 0, 0))))
            .Frames([1, 2, 3, 10, -20, 30, 40, 50, -60, 70, 80, 10, -35, 15, 5, 25, -45, 65], [-4, 5, 6, 100, 89.5, -170, 5, -91, 30, 0, 0, 0, 90, 90, 90, -10, 20, -30])
            .ToString();
        BvhData data = BvhParser.ParseText(text);

        BvhData mirrored = BvhEdit.Mirror(data);

        AssertMirrorsPartners(data, mirrored, MirrorAxis.X);
        AssertSamePoses(data, BvhEdit.Mirror(mirrored), "twice");
        Assert.Equal(data.Skeleton.Joints.Select(j => string.Join(' ', j.Channels)), mirrored.Skeleton.Joints.Select(j => string.Join(' ', j.Channels)));
    }

    [Fact]
    public void Mirror_AddTranslation_KeepsTheConvention()
    {
        // In the add convention the root's channels add to its OFFSET (1,0,0): the mirror's add to (-1,0,0).
        string text = TestBvh.Root("Hips", (1, 0, 0), TestBvh.PositionsZxy,
            TestBvh.Joint("LeftLeg", (1, -1, 0), TestBvh.PositionsZxy, TestBvh.EndSite(0, -1, 0)),
            TestBvh.Joint("RightLeg", (-1, -1, 0), TestBvh.Zxy, TestBvh.EndSite(0, -1, 0))).Frame(2, 3, 4, 10, 20, 30, 0.5, 0.25, 0, 5, 6, 7, 8, 9, 10).ToString();
        BvhData data = BvhParser.ParseText(text);

        BvhData mirrored = BvhEdit.Mirror(data, translationMode: BvhTranslationMode.Add);

        AssertMirrorsPartners(data, mirrored, MirrorAxis.X, BvhTranslationMode.Add);
        Approx.Equal(new Vector3d(-3, 3, 4), new ForwardKinematics(mirrored.Skeleton, BvhTranslationMode.Add).ComputePositions(mirrored.GetFrame(0))[0], Tolerance, "Hips");
    }

    [Fact]
    public void Mirror_FrameSource_GivesTheWholeTakeEditsValues()
    {
        BvhData data = BvhParser.ParseFile(TestPaths.DataFile("pymo_AV_8Walk_Meredith_HVHA_Rep1.bvh"));
        BvhData whole = BvhEdit.Mirror(data, MirrorAxis.Z);

        using FrameSource source = FrameSource.FromData(data).Mirror(MirrorAxis.Z);

        Assert.Equal(whole.Skeleton.ChannelCount, source.Skeleton.ChannelCount);
        int frames = 0;
        while (source.MoveNext())
        {
            Assert.Equal(whole.GetFrame(source.Index).ToArray(), source.Values.ToArray());
            frames++;
        }

        Assert.Equal(data.FrameCount, frames);
    }

    [Fact]
    public void Mirror_PairsOfAnotherSkeleton_Throws()
    {
        BvhData data = BvhParser.ParseText(AsymmetricArms().Frame(new double[12]).ToString());
        var other = MirrorPairs.Find(BvhParser.ParseText(AsymmetricArms().Frame(new double[12]).ToString()).Skeleton);

        Assert.Throws<ArgumentException>(() => BvhEdit.Mirror(data, pairs: other));
        using var source = FrameSource.FromData(data);
        Assert.Throws<ArgumentException>(() => source.Mirror(pairs: other));
    }

    [Theory]
    [MemberData(nameof(RepositoryFiles))]
    public void Mirror_RepositoryFile_ReflectsPartnersAndTwiceIsTheIdentity(string name) =>
        CheckFile(Path.Combine(TestPaths.DataDir, "bvh", name));

    [SharedDataTheory]
    [MemberData(nameof(SharedFiles))]
    public void Mirror_SharedFile_ReflectsPartnersAndTwiceIsTheIdentity(string name) =>
        CheckFile(Path.Combine(TestPaths.SharedDataDir, "bvh", name));

    /// <summary>Mirroring once reflects every node's partner (poses and rest OFFSETs), along each axis; mirroring twice gives the take back.</summary>
    private static void CheckFile(string path)
    {
        BvhData data = BvhParser.ParseFile(path);
        var pairs = MirrorPairs.Find(data.Skeleton);
        Assert.All(data.Skeleton.Joints, j => Assert.Same(j, pairs.PartnerOf(pairs.PartnerOf(j))));
        Assert.NotEmpty(pairs.Pairs);
        foreach (MirrorAxis axis in Enum.GetValues<MirrorAxis>())
        {
            BvhData mirrored = BvhEdit.Mirror(data, axis);
            AssertMirrorsPartners(data, mirrored, axis);
            foreach (BvhJoint joint in data.Skeleton.Joints)
            {
                Approx.Equal(Reflect(pairs.PartnerOf(joint).Offset, axis), mirrored.Skeleton.Joints[joint.Index].Offset, 0.0, $"{joint.UniqueName} OFFSET ({axis})");
            }

            AssertSamePoses(data, BvhEdit.Mirror(mirrored, axis), $"mirrored twice ({axis})");
        }
    }

    /// <summary>Every node of <paramref name="mirrored"/> has the world transform <c>S * W_partner * S</c> of the original, in every frame and at rest.</summary>
    private static void AssertMirrorsPartners(BvhData data, BvhData mirrored, MirrorAxis axis, BvhTranslationMode mode = BvhTranslationMode.Replace)
    {
        var pairs = MirrorPairs.Find(data.Skeleton);
        var s = Matrix4d.CreateScale(Reflect(new Vector3d(1, 1, 1), axis));
        Assert.Equal(data.Skeleton.Joints.Select(j => j.Name), mirrored.Skeleton.Joints.Select(j => j.Name));
        Assert.Equal(data.Skeleton.Joints.Select(j => j.Parent?.Index ?? -1), mirrored.Skeleton.Joints.Select(j => j.Parent?.Index ?? -1));
        var before = new ForwardKinematics(data.Skeleton, mode);
        var after = new ForwardKinematics(mirrored.Skeleton, mode);
        var w = new Matrix4d[data.Skeleton.Joints.Count];
        var m = new Matrix4d[data.Skeleton.Joints.Count];
        for (int f = 0; f < data.FrameCount; f++)
        {
            before.ComputeWorldMatrices(data.GetFrame(f), w);
            after.ComputeWorldMatrices(mirrored.GetFrame(f), m);
            foreach (BvhJoint joint in data.Skeleton.Joints)
            {
                Approx.Equal(s * w[pairs.PartnerOf(joint).Index] * s, m[joint.Index], Tolerance, $"frame {f}, {joint.UniqueName} ({axis})");
            }
        }

        Vector3d[] rest = RestPositions(data.Skeleton);
        Vector3d[] mirroredRest = RestPositions(mirrored.Skeleton);
        foreach (BvhJoint joint in data.Skeleton.Joints)
        {
            Approx.Equal(Reflect(rest[pairs.PartnerOf(joint).Index], axis), mirroredRest[joint.Index], Tolerance, $"rest {joint.UniqueName} ({axis})");
        }
    }

    /// <summary>The same world positions and rotations in every frame (the Euler values may differ).</summary>
    private static void AssertSamePoses(BvhData expected, BvhData actual, string what)
    {
        Assert.Equal(expected.FrameCount, actual.FrameCount);
        var a = new ForwardKinematics(expected.Skeleton);
        var b = new ForwardKinematics(actual.Skeleton);
        var wa = new Matrix4d[expected.Skeleton.Joints.Count];
        var wb = new Matrix4d[expected.Skeleton.Joints.Count];
        for (int f = 0; f < expected.FrameCount; f++)
        {
            a.ComputeWorldMatrices(expected.GetFrame(f), wa);
            b.ComputeWorldMatrices(actual.GetFrame(f), wb);
            for (int i = 0; i < wa.Length; i++)
            {
                Approx.Equal(wa[i], wb[i], Tolerance, $"{what}: frame {f}, {expected.Skeleton.Joints[i].UniqueName}");
            }
        }
    }

    private static Vector3d[] RestPositions(BvhSkeleton skeleton)
    {
        var rest = new Vector3d[skeleton.Joints.Count];
        foreach (BvhJoint joint in skeleton.Joints)
        {
            rest[joint.Index] = joint.Parent is null ? joint.Offset : rest[joint.Parent.Index] + joint.Offset;
        }

        return rest;
    }

    private static Vector3d Reflect(Vector3d v, MirrorAxis axis) => axis switch
    {
        MirrorAxis.X => new(-v.X, v.Y, v.Z),
        MirrorAxis.Y => new(v.X, -v.Y, v.Z),
        _ => new(v.X, v.Y, -v.Z),
    };

    private static string Channels(EulerOrder order) => string.Join(' ', order.ToString().Select(c => c + "rotation"));

    private static IEnumerable<string> BvhFiles(string dir) =>
        Directory.EnumerateFiles(dir, "*.bvh").Select(Path.GetFileName).Order(StringComparer.Ordinal)!;
}
