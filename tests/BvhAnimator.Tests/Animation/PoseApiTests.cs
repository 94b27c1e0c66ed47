namespace BvhAnimator.Tests;

/// <summary>The evaluation API: frame-number overloads, local and world rotations as quaternions, local translations, from ForwardKinematics and PoseSampler.</summary>
public sealed class PoseApiTests
{
    private const double Tol = 1e-15;

    // Hips at OFFSET (1, 2, 3), position channels then Z X Y rotations; Arm 10 up with Z X Y rotations; End Site 5 up.
    // Frame 0: Hips Rz(90).  Frame 1: Hips at (4, 5, 6) with Rx(90), Arm Ry(90).  Frame 2: Arm Rz(90) Rx(90).
    private static string Tiny =>
        TestBvh.Root("Hips", (1, 2, 3), TestBvh.PositionsZxy, TestBvh.Joint("Arm", (0, 10, 0), TestBvh.Zxy, TestBvh.EndSite(0, 5, 0)))
            .FrameTime(0.5)
            .Frames([0, 0, 0, 90, 0, 0, 0, 0, 0], [4, 5, 6, 0, 90, 0, 0, 0, 90], [0, 0, 0, 0, 0, 0, 90, 90, 0])
            .ToString();

    private static readonly double s_half = Math.Sqrt(0.5);

    public static TheoryData<string> DataFiles => new(Directory.GetFiles(Path.Combine(TestPaths.DataDir, "bvh"), "*.bvh").Select(Path.GetFileName)!);

    [Fact]
    public void ComputeLocalRotations_FrameValues_AreProductsOfChannelQuaternionsInListedOrder()
    {
        BvhData data = BvhParser.ParseText(Tiny);
        var kinematics = new ForwardKinematics(data.Skeleton);

        Quaterniond[] frame0 = kinematics.ComputeLocalRotations(data.GetFrame(0));
        Quaterniond[] frame1 = kinematics.ComputeLocalRotations(data.GetFrame(1));
        Quaterniond[] frame2 = kinematics.ComputeLocalRotations(data.GetFrame(2));

        AssertQuaternion(new Quaterniond(0, 0, s_half, s_half), frame0[0], "frame 0 Hips: Rz(90)");
        Assert.Equal(Quaterniond.Identity, frame0[1]);
        Assert.Equal(Quaterniond.Identity, frame0[2]);
        AssertQuaternion(new Quaterniond(s_half, 0, 0, s_half), frame1[0], "frame 1 Hips: Rx(90)");
        AssertQuaternion(new Quaterniond(0, s_half, 0, s_half), frame1[1], "frame 1 Arm: Ry(90)");

        // qz(90) * qx(90) = (½, ½, ½, ½), 120° about (1, 1, 1); the other order would give (½, -½, ½, ½).
        AssertQuaternion(new Quaterniond(0.5, 0.5, 0.5, 0.5), frame2[1], "frame 2 Arm: Rz(90) Rx(90)");
    }

    [Fact]
    public void ComputeWorldRotations_Frame1_ChildIsParentWorldTimesLocal()
    {
        BvhData data = BvhParser.ParseText(Tiny);
        var kinematics = new ForwardKinematics(data.Skeleton);

        Quaterniond[] world = kinematics.ComputeWorldRotations(data.GetFrame(1));
        Quaterniond[] local = kinematics.ComputeLocalRotations(data.GetFrame(1));

        // qx(90) * qy(90) = (½, ½, ½, ½) by hand.
        AssertQuaternion(new Quaterniond(s_half, 0, 0, s_half), world[0], "Hips");
        AssertQuaternion(new Quaterniond(0.5, 0.5, 0.5, 0.5), world[1], "Arm");
        AssertQuaternion(world[0] * local[1], world[1], "Arm = Hips world * Arm local");
        AssertQuaternion(world[1], world[2], "End Site, no rotation channels");
    }

    [Fact]
    public void ComputeLocalTranslations_ReplaceAndAdd_AreOffsetsWithPositionChannels()
    {
        BvhData data = BvhParser.ParseText(Tiny);

        Vector3d[] replace = new ForwardKinematics(data.Skeleton).ComputeLocalTranslations(data.GetFrame(1));
        Vector3d[] add = new ForwardKinematics(data.Skeleton, BvhTranslationMode.Add).ComputeLocalTranslations(data.GetFrame(1));

        Assert.Equal(new Vector3d(4, 5, 6), replace[0]);
        Assert.Equal(new Vector3d(5, 7, 9), add[0]);
        Assert.Equal(new Vector3d(0, 10, 0), replace[1]);
        Assert.Equal(new Vector3d(0, 5, 0), replace[2]);
    }

    [Fact]
    public void ComputePositions_FrameValues_MatchHandComputedPositions()
    {
        BvhData data = BvhParser.ParseText(Tiny);
        var kinematics = new ForwardKinematics(data.Skeleton);

        Vector3d[] frame0 = kinematics.ComputePositions(data.GetFrame(0));
        Vector3d[] frame1 = kinematics.ComputePositions(data.GetFrame(1));

        // Frame 0: Rz(90) turns +Y to -X.  Frame 1: Rx(90) turns the arm to +Z; 120° about (1, 1, 1) turns the End Site's +Y to +Z.
        Approx.Equal(new Vector3d(-10, 0, 0), frame0[1], Tol, "frame 0 Arm");
        Approx.Equal(new Vector3d(-15, 0, 0), frame0[2], Tol, "frame 0 End Site");
        Approx.Equal(new Vector3d(4, 5, 16), frame1[1], 1e-14, "frame 1 Arm");
        Approx.Equal(new Vector3d(4, 5, 21), frame1[2], 1e-14, "frame 1 End Site");
        Assert.Equal(frame1[2], kinematics.ComputeWorldMatrices(data.GetFrame(1))[2].Translation);
    }

    [Fact]
    public void ArrayOverloads_TooFewValuesOrTooShortBuffer_Throw()
    {
        BvhData data = BvhParser.ParseText(Tiny);
        var kinematics = new ForwardKinematics(data.Skeleton);

        Assert.Throws<ArgumentException>(() => kinematics.ComputePositions(data.GetFrame(0)[..^1]));
        Assert.Throws<ArgumentException>(() => kinematics.ComputeWorldMatrices(ReadOnlySpan<double>.Empty));
        Assert.Throws<ArgumentException>(() => kinematics.ComputeLocalRotations(data.GetFrame(0)[1..]));
        Assert.Throws<ArgumentException>(() => kinematics.ComputeWorldRotations(data.GetFrame(0), new Quaterniond[2]));
    }

    [Fact]
    public void SampleLocalPose_HalfwayBetweenFrames_SlerpsRotationsAndLerpsTranslations()
    {
        var sampler = new PoseSampler(BvhParser.ParseText(Tiny));

        Quaterniond[] local = sampler.SampleLocalRotations(0.25);
        Vector3d[] translations = sampler.SampleLocalTranslations(0.25);
        Quaterniond[] world = sampler.SampleWorldRotations(0.25);

        // Halfway between qz(90) and qx(90) (60° apart in 4D) is their normalized sum (1, 0, 1, 2) / √6.
        double k = 1.0 / Math.Sqrt(6.0);
        AssertQuaternion(new Quaterniond(k, 0, k, 2 * k), local[0], "Hips");
        AssertQuaternion(Quaterniond.CreateFromAxisAngle(Vector3d.UnitY, double.DegreesToRadians(45)), local[1], "Arm: half of Ry(90)");
        Approx.Equal(new Vector3d(2, 2.5, 3), translations[0], Tol, "Hips translation");
        AssertQuaternion(local[0] * local[1], world[1], "Arm world");
    }

    [Fact]
    public void SampleLocalRotations_AtFrameAndNearest_AreThatFramesRotations()
    {
        BvhData data = BvhParser.ParseText(Tiny);
        var kinematics = new ForwardKinematics(data.Skeleton);
        var nearest = new PoseSampler(data) { Interpolation = InterpolationMode.Nearest };

        Assert.Equal(kinematics.ComputeLocalRotations(data.GetFrame(1)), new PoseSampler(data).SampleLocalRotations(0.5));
        Assert.Equal(kinematics.ComputeLocalRotations(data.GetFrame(1)), nearest.SampleLocalRotations(0.3));
        Assert.Equal(kinematics.ComputeLocalTranslations(data.GetFrame(2)), nearest.SampleLocalTranslations(99.0));
        Assert.Equal(kinematics.ComputeWorldRotations(data.GetFrame(0)), nearest.SampleWorldRotations(0.2));
    }

    [Fact]
    public void SampleArrays_EqualSpanForms()
    {
        var sampler = new PoseSampler(BvhParser.ParseText(Tiny));
        var positions = new Vector3d[sampler.NodeCount];
        var matrices = new Matrix4d[sampler.NodeCount];

        sampler.SamplePositions(0.7, positions);
        sampler.SampleWorldMatrices(0.7, matrices);

        Assert.Equal(positions, sampler.SamplePositions(0.7));
        Assert.Equal(matrices, sampler.SampleWorldMatrices(0.7));
        Assert.Throws<ArgumentException>(() => sampler.SampleLocalRotations(0.7, new Quaterniond[1]));
    }

    [Theory]
    [MemberData(nameof(DataFiles))]
    public void ComputeRotations_RealFiles_AgreeWithWorldAndLocalMatrices(string file)
    {
        BvhData data = BvhParser.ParseFile(TestPaths.DataFile(file));
        var kinematics = new ForwardKinematics(data.Skeleton);
        for (int frame = 0; frame < data.FrameCount; frame += Math.Max(1, data.FrameCount / 4))
        {
            Matrix4d[] world = kinematics.ComputeWorldMatrices(data.GetFrame(frame));
            Quaterniond[] worldRotations = kinematics.ComputeWorldRotations(data.GetFrame(frame));
            Quaterniond[] localRotations = kinematics.ComputeLocalRotations(data.GetFrame(frame));
            Vector3d[] translations = kinematics.ComputeLocalTranslations(data.GetFrame(frame));
            Vector3d[] positions = kinematics.ComputePositions(data.GetFrame(frame));
            for (int i = 0; i < kinematics.NodeCount; i++)
            {
                Matrix4d local = kinematics.ComputeLocalMatrix(data.GetFrame(frame), i);
                AssertRotationBlock(world[i], worldRotations[i].ToMatrix(), $"{file} frame {frame} node {i} world");
                AssertRotationBlock(local, localRotations[i].ToMatrix(), $"{file} frame {frame} node {i} local");
                Assert.Equal(local.Translation, translations[i]);
                Assert.Equal(world[i].Translation, positions[i]);
            }
        }
    }

    [Theory]
    [MemberData(nameof(DataFiles))]
    public void SampleWorldRotations_RealFilesBetweenFrames_AgreeWithWorldMatrices(string file)
    {
        BvhData data = BvhParser.ParseFile(TestPaths.DataFile(file));
        var sampler = new PoseSampler(data);
        for (int k = 0; k < 4; k++)
        {
            double time = (k + 0.37) * Math.Max(1, data.FrameCount / 4) * data.FrameTime;
            Matrix4d[] world = sampler.SampleWorldMatrices(time);
            Quaterniond[] rotations = sampler.SampleWorldRotations(time);
            for (int i = 0; i < sampler.NodeCount; i++)
            {
                AssertRotationBlock(world[i], rotations[i].ToMatrix(), $"{file} t={time} node {i}");
            }
        }
    }

    private static void AssertQuaternion(Quaterniond expected, Quaterniond actual, string what) =>
        Assert.True(expected.ApproximatelyEquals(actual, Tol), $"{what}: expected {expected}, got {actual}");

    private static void AssertRotationBlock(in Matrix4d expected, in Matrix4d actual, string what)
    {
        for (int r = 0; r < 3; r++)
        {
            for (int c = 0; c < 3; c++)
            {
                Approx.Equal(expected[r, c], actual[r, c], 1e-9, $"{what} R{r + 1}{c + 1}");
            }
        }
    }
}
