namespace BvhAnimator.Tests;

/// <summary>Forward kinematics on small skeletons whose poses are worked out by hand.</summary>
public sealed class KinematicsTests
{
    private const double Tolerance = 1e-12;

    // Root at OFFSET (1,2,3) with 6 channels (positions first, then Z X Y rotations);
    // Arm 10 up with XYZ rotations; Hand 5 up with no channels; End Site 2 along +Z.
    private static string Chain =>
        TestBvh.Root("Root", (1, 2, 3), TestBvh.PositionsZxy, TestBvh.Joint("Arm", (0, 10, 0), TestBvh.Xyz, TestBvh.Joint("Hand", (0, 5, 0), "", TestBvh.EndSite(0, 0, 2))))
            .Frame(0, 0, 0, 0, 0, 0, 0, 0, 0)
            .ToString();

    [Fact]
    public void ComputePositions_RestFrameReplace_ChannelsReplaceRootOffset()
    {
        // Replace: the root's position channels (0,0,0) take the place of OFFSET (1,2,3).
        // Arm = (0,10,0); Hand = Arm + (0,5,0) = (0,15,0); Hand_End = Hand + (0,0,2) = (0,15,2).
        Vector3d[] p = Positions(Chain, [0, 0, 0, 0, 0, 0, 0, 0, 0], BvhTranslationMode.Replace);
        Approx.Equal(new Vector3d(0, 0, 0), p[0], Tolerance, "Root");
        Approx.Equal(new Vector3d(0, 10, 0), p[1], Tolerance, "Arm");
        Approx.Equal(new Vector3d(0, 15, 0), p[2], Tolerance, "Hand");
        Approx.Equal(new Vector3d(0, 15, 2), p[3], Tolerance, "Hand_End");
    }

    [Fact]
    public void ComputePositions_RestFrameAdd_ChannelsAddToRootOffset()
    {
        // Add: root = OFFSET (1,2,3) + channels (0,0,0) = (1,2,3); everything else shifts by it.
        Vector3d[] p = Positions(Chain, [0, 0, 0, 0, 0, 0, 0, 0, 0], BvhTranslationMode.Add);
        Approx.Equal(new Vector3d(1, 2, 3), p[0], Tolerance, "Root");
        Approx.Equal(new Vector3d(1, 12, 3), p[1], Tolerance, "Arm");
        Approx.Equal(new Vector3d(1, 17, 3), p[2], Tolerance, "Hand");
        Approx.Equal(new Vector3d(1, 17, 5), p[3], Tolerance, "Hand_End");
    }

    [Fact]
    public void ComputePositions_RootTranslatedUnderBothModes_DiffersByOffset()
    {
        // Channels (5,0,-1). Replace: root (5,0,-1). Add: (1+5, 2+0, 3-1) = (6,2,2).
        double[] frame = [5, 0, -1, 0, 0, 0, 0, 0, 0];
        Approx.Equal(new Vector3d(5, 0, -1), Positions(Chain, frame, BvhTranslationMode.Replace)[0], Tolerance, "Root (replace)");
        Approx.Equal(new Vector3d(6, 2, 2), Positions(Chain, frame, BvhTranslationMode.Add)[0], Tolerance, "Root (add)");
    }

    [Fact]
    public void ComputePositions_RootZrotation90_RotatesChildrenAboutZ()
    {
        // Root at (5,0,0), Rz(90) maps (x,y,z) to (-y,x,z).
        // Arm = (5,0,0) + Rz(0,10,0) = (5,0,0) + (-10,0,0) = (-5,0,0).
        // Hand = (5,0,0) + Rz(0,15,0) = (-10,0,0); Hand_End = (5,0,0) + Rz(0,15,2) = (-10,0,2).
        Vector3d[] p = Positions(Chain, [5, 0, 0, 90, 0, 0, 0, 0, 0], BvhTranslationMode.Replace);
        Approx.Equal(new Vector3d(5, 0, 0), p[0], Tolerance, "Root");
        Approx.Equal(new Vector3d(-5, 0, 0), p[1], Tolerance, "Arm");
        Approx.Equal(new Vector3d(-10, 0, 0), p[2], Tolerance, "Hand");
        Approx.Equal(new Vector3d(-10, 0, 2), p[3], Tolerance, "Hand_End");
    }

    [Fact]
    public void ComputePositions_ZxyOrder_ComposesRzRxRy()
    {
        // Root order Z X Y, Zrot 90 and Xrot 90: R = Rz(90) * Rx(90).
        // Arm offset (0,10,0): Rx(90) gives (0,0,10); Rz(90) leaves it (0,0,10). Arm = (0,0,10).
        Vector3d[] p = Positions(Chain, [0, 0, 0, 90, 90, 0, 0, 0, 0], BvhTranslationMode.Replace);
        Approx.Equal(new Vector3d(0, 0, 10), p[1], Tolerance, "Arm (ZXY)");
    }

    [Fact]
    public void ComputePositions_XzyOrder_ComposesRxRzRy()
    {
        // The same angles listed X Z Y: R = Rx(90) * Rz(90).
        // (0,10,0): Rz(90) gives (-10,0,0); Rx(90) leaves it (-10,0,0). Arm = (-10,0,0), not (0,0,10).
        string xzy = Chain.Replace("Zrotation Xrotation Yrotation", "Xrotation Zrotation Yrotation", StringComparison.Ordinal);
        Vector3d[] p = Positions(xzy, [0, 0, 0, 90, 90, 0, 0, 0, 0], BvhTranslationMode.Replace);
        Approx.Equal(new Vector3d(-10, 0, 0), p[1], Tolerance, "Arm (XZY)");
    }

    [Fact]
    public void ComputePositions_ChildRotationOrderXyz_RotatesHandAndEndSite()
    {
        // Arm order X Y Z with Xrot 90 and Yrot 90: R = Rx(90) * Ry(90).
        // Hand offset (0,5,0): Ry(90) leaves it; Rx(90) gives (0,0,5). Hand = (0,10,0) + (0,0,5) = (0,10,5).
        // End Site offset from Arm: (0,5,0) + (0,0,2) = (0,5,2): Ry(90) maps (x,y,z) to (z,y,-x) = (2,5,0);
        // Rx(90) maps (x,y,z) to (x,-z,y) = (2,0,5). Hand_End = (0,10,0) + (2,0,5) = (2,10,5).
        Vector3d[] p = Positions(Chain, [0, 0, 0, 0, 0, 0, 90, 90, 0], BvhTranslationMode.Replace);
        Approx.Equal(new Vector3d(0, 10, 0), p[1], Tolerance, "Arm");
        Approx.Equal(new Vector3d(0, 10, 5), p[2], Tolerance, "Hand");
        Approx.Equal(new Vector3d(2, 10, 5), p[3], Tolerance, "Hand_End");
    }

    [Fact]
    public void ComputePositions_PositionChannelsAfterRotations_TranslationAppliedAfterRotation()
    {
        // Rotations listed first, then positions: T is still applied after R, so the root sits at
        // the channel values (4,5,6) unrotated, and Arm = (4,5,6) + Rz(90)(0,10,0) = (4,5,6) + (-10,0,0).
        string text = TestBvh.Root("Root", (0, 0, 0), TestBvh.Zxy + " " + TestBvh.Positions, TestBvh.Joint("Arm", (0, 10, 0), ""))
            .Frame(90, 0, 0, 4, 5, 6)
            .ToString();
        Vector3d[] p = Positions(text, [90, 0, 0, 4, 5, 6], BvhTranslationMode.Replace);
        Approx.Equal(new Vector3d(4, 5, 6), p[0], Tolerance, "Root");
        Approx.Equal(new Vector3d(-6, 5, 6), p[1], Tolerance, "Arm");
    }

    [Fact]
    public void ComputePositions_TwoRotationChannels_UsesOnlyListedAxes()
    {
        // Arm has only "Zrotation Xrotation": R = Rz(a) * Rx(b). With a = 0, b = 90:
        // Hand offset (0,5,0) -> Rx(90) -> (0,0,5); Hand = (0,10,0) + (0,0,5) = (0,10,5).
        // With a = 90, b = 90: Rz(90)(0,0,5) = (0,0,5): the same; with a = 90, b = 0: Rz(90)(0,5,0) = (-5,0,0).
        string text = TestBvh.Root(
                "Root",
                (0, 0, 0),
                TestBvh.Positions,
                TestBvh.Joint("Arm", (0, 10, 0), "Zrotation Xrotation", TestBvh.Joint("Hand", (0, 5, 0), "")))
            .Frame(0, 0, 0, 0, 90)
            .ToString();
        Approx.Equal(new Vector3d(0, 10, 5), Positions(text, [0, 0, 0, 0, 90], BvhTranslationMode.Replace)[2], Tolerance, "Hand (0, 90)");
        Approx.Equal(new Vector3d(0, 10, 5), Positions(text, [0, 0, 0, 90, 90], BvhTranslationMode.Replace)[2], Tolerance, "Hand (90, 90)");
        Approx.Equal(new Vector3d(-5, 10, 0), Positions(text, [0, 0, 0, 90, 0], BvhTranslationMode.Replace)[2], Tolerance, "Hand (90, 0)");
    }

    [Fact]
    public void ComputePositions_NonRootPositionChannel_ReplacesOnlyItsAxis()
    {
        // Arm OFFSET (1,10,2) with a Yposition channel of 7. Replace: (1,7,2). Add: (1,17,2).
        string text = TestBvh.Root("Root", (0, 0, 0), "", TestBvh.Joint("Arm", (1, 10, 2), "Yposition Zrotation")).Frame(7, 0).ToString();
        Approx.Equal(new Vector3d(1, 7, 2), Positions(text, [7, 0], BvhTranslationMode.Replace)[1], Tolerance, "Arm (replace)");
        Approx.Equal(new Vector3d(1, 17, 2), Positions(text, [7, 0], BvhTranslationMode.Add)[1], Tolerance, "Arm (add)");
    }

    [Fact]
    public void ComputeWorldMatrices_RandomPoses_EqualExerciseComposition()
    {
        // The exercise's recipe, built independently: local M = T * R (R in CHANNELS order), M' = parent M' * M.
        BvhData data = BvhParser.ParseFile(TestPaths.DataFile("opencollar_kneel.bvh"));
        var fk = new ForwardKinematics(data.Skeleton);
        var world = new Matrix4d[fk.NodeCount];
        var random = new Random(1234);
        double[] frame = new double[data.Skeleton.ChannelCount];
        for (int trial = 0; trial < 20; trial++)
        {
            for (int i = 0; i < frame.Length; i++)
            {
                frame[i] = (random.NextDouble() * 360.0) - 180.0;
            }

            fk.ComputeWorldMatrices(frame, world);
            var expected = new Matrix4d[data.Skeleton.Joints.Count];
            foreach (BvhJoint joint in data.Skeleton.Joints)
            {
                Matrix4d local = Local(joint, frame);
                expected[joint.Index] = joint.Parent is null ? local : expected[joint.Parent.Index] * local;
                Approx.Equal(expected[joint.Index], world[joint.Index], 1e-9, $"trial {trial}, {joint.Name}");
            }
        }
    }

    [Fact]
    public void ComputeLocalMatrix_JointWithChannels_IsTranslationTimesRotation()
    {
        BvhData data = BvhParser.ParseText(Chain);
        var fk = new ForwardKinematics(data.Skeleton);
        double[] frame = [1, 2, 3, 10, 20, 30, 40, 50, 60];
        Matrix4d expectedRoot = MatrixUtils.Translate(1, 2, 3) * MatrixUtils.RotateZ(10) * MatrixUtils.RotateX(20) * MatrixUtils.RotateY(30);
        Matrix4d expectedArm = MatrixUtils.Translate(0, 10, 0) * MatrixUtils.RotateX(40) * MatrixUtils.RotateY(50) * MatrixUtils.RotateZ(60);
        Approx.Equal(expectedRoot, fk.ComputeLocalMatrix(frame, 0), Tolerance, "Root");
        Approx.Equal(expectedArm, fk.ComputeLocalMatrix(frame, 1), Tolerance, "Arm");
    }

    [Fact]
    public void ComputePositions_ManyFrames_AllocatesNothing()
    {
        BvhData data = BvhParser.ParseFile(TestPaths.DataFile("opencollar_kneel.bvh"));
        var fk = new ForwardKinematics(data.Skeleton);
        var positions = new Vector3d[fk.NodeCount];
        var world = new Matrix4d[fk.NodeCount];
        fk.ComputePositions(data.GetFrame(0), positions);
        fk.ComputeWorldMatrices(data.GetFrame(0), world);
        long before = GC.GetAllocatedBytesForCurrentThread();
        for (int f = 0; f < data.FrameCount; f++)
        {
            fk.ComputePositions(data.GetFrame(f), positions);
            fk.ComputeWorldMatrices(data.GetFrame(f), world);
        }

        Assert.Equal(0, GC.GetAllocatedBytesForCurrentThread() - before);
    }

    [Fact]
    public void ComputePositions_ShortBuffers_Throw()
    {
        BvhData data = BvhParser.ParseText(Chain);
        var fk = new ForwardKinematics(data.Skeleton);
        Assert.Throws<ArgumentException>(() => fk.ComputePositions(new double[8], new Vector3d[4]));
        Assert.Throws<ArgumentException>(() => fk.ComputePositions(new double[9], new Vector3d[3]));
        Assert.Throws<ArgumentException>(() => fk.ComputeWorldMatrices(new double[9], new Matrix4d[3]));
    }

    [Fact]
    public void ComputePositions_DeepChain_DoesNotOverflowTheStack()
    {
        // 100,000 nested joints, each 1 up: the last End Site is at y = 100,000 + 1.
        const int Depth = 100_000;
        var text = new System.Text.StringBuilder("HIERARCHY\nROOT J0\n{\nOFFSET 0 0 0\nCHANNELS 1 Zrotation\n");
        for (int i = 1; i < Depth; i++)
        {
            text.Append("JOINT J").Append(i).Append("\n{\nOFFSET 0 1 0\n");
        }

        text.Append("End Site\n{\nOFFSET 0 1 0\n}\n");
        // Half the closing braces glued on one line ("}}}}"), half one per line.
        text.Append('}', Depth / 2).Append('\n');
        for (int i = Depth / 2; i < Depth; i++)
        {
            text.Append("}\n");
        }

        text.Append("MOTION\nFrames: 1\nFrame Time: 0.1\n0\n");
        BvhData data = BvhParser.ParseText(text.ToString());
        var fk = new ForwardKinematics(data.Skeleton);
        var positions = new Vector3d[fk.NodeCount];
        fk.ComputePositions(data.GetFrame(0), positions);
        Approx.Equal(new Vector3d(0, Depth, 0), positions[^1], Tolerance, "deepest End Site");
    }

    private static Vector3d[] Positions(string text, double[] frame, BvhTranslationMode mode)
    {
        BvhData data = BvhParser.ParseText(text, "test.bvh");
        var fk = new ForwardKinematics(data.Skeleton, mode);
        var positions = new Vector3d[fk.NodeCount];
        fk.ComputePositions(frame, positions);
        return positions;
    }

    private static Matrix4d Local(BvhJoint joint, double[] frame)
    {
        double[] t = [joint.Offset.X, joint.Offset.Y, joint.Offset.Z];
        Matrix4d r = Matrix4d.Identity;
        for (int k = 0; k < joint.Channels.Count; k++)
        {
            double v = frame[joint.ChannelOffset + k];
            r = joint.Channels[k] switch
            {
                BvhChannel.XRotation => r * MatrixUtils.RotateX(v),
                BvhChannel.YRotation => r * MatrixUtils.RotateY(v),
                BvhChannel.ZRotation => r * MatrixUtils.RotateZ(v),
                _ => r,
            };
            if (joint.Channels[k].IsPosition())
            {
                t[joint.Channels[k].Axis()] = v;
            }
        }

        return MatrixUtils.Translate(t[0], t[1], t[2]) * r;
    }

    public static TheoryData<string> RepositoryFiles => [.. Directory.EnumerateFiles(Path.Combine(TestPaths.DataDir, "bvh"), "*.bvh").Order(StringComparer.Ordinal)];

    [Theory]
    [MemberData(nameof(RepositoryFiles))]
    public void ComputePositionsAndLocalRotations_EveryFrame_AreTheBitsOfEachAlone(string path)
    {
        // Both from one sine and cosine per rotation channel (the half angle's), where each alone takes its own.
        BvhData data = BvhParser.ParseFile(path);
        foreach (BvhTranslationMode mode in new[] { BvhTranslationMode.Replace, BvhTranslationMode.Add })
        {
            var both = new ForwardKinematics(data.Skeleton, mode);
            var alone = new ForwardKinematics(data.Skeleton, mode);
            var positions = new Vector3d[both.NodeCount];
            var rotations = new Quaterniond[both.NodeCount];
            var expectedPositions = new Vector3d[both.NodeCount];
            var expectedRotations = new Quaterniond[both.NodeCount];
            for (int f = 0; f < data.FrameCount; f++)
            {
                both.ComputePositionsAndLocalRotations(data.GetFrame(f), positions, rotations);
                alone.ComputePositions(data.GetFrame(f), expectedPositions);
                alone.ComputeLocalRotations(data.GetFrame(f), expectedRotations);
                Assert.Equal(Bits(expectedPositions.SelectMany(p => new[] { p.X, p.Y, p.Z })), Bits(positions.SelectMany(p => new[] { p.X, p.Y, p.Z })));
                Assert.Equal(Bits(expectedRotations.SelectMany(q => new[] { q.X, q.Y, q.Z, q.W })), Bits(rotations.SelectMany(q => new[] { q.X, q.Y, q.Z, q.W })));
            }
        }

        static long[] Bits(IEnumerable<double> values) => [.. values.Select(BitConverter.DoubleToInt64Bits)];
    }
}
