namespace BvhAnimator.Tests;

/// <summary>In place, root-relative and the root's path (<see cref="BvhEdit.InPlace"/>, <see cref="BvhEdit.RootRelative"/>, <see cref="RootMotion"/>).</summary>
public sealed class RootMotionTests
{
    private const double Tol = 1e-9;

    public static TheoryData<string> DataFiles => new(Directory.GetFiles(Path.Combine(TestPaths.DataDir, "bvh"), "*.bvh").Select(Path.GetFileName)!);

    [Theory]
    [MemberData(nameof(DataFiles))]
    public void InPlace_EveryDataFile_ZeroesTheHorizontalRootPathAndMovesEveryNodeWithIt(string file) =>
        CheckInPlace(BvhParser.ParseFile(TestPaths.DataFile(file)));

    [SharedDataFact]
    public void InPlace_EverySharedFile_ZeroesTheHorizontalRootPathAndMovesEveryNodeWithIt()
    {
        foreach (string path in Directory.GetFiles(Path.Combine(TestPaths.SharedDataDir, "bvh"), "*.bvh"))
        {
            BvhData data = BvhParser.ParseFile(path, new BvhParseOptions { Lenient = true });
            CheckInPlace(data.FrameCount > 300 ? BvhEdit.Slice(data, 0, 300) : data);
        }
    }

    [Theory]
    [MemberData(nameof(DataFiles))]
    public void RootRelative_EveryDataFile_IsEachPositionMinusTheRootsAndTheRootAtTheOrigin(string file)
    {
        BvhData data = BvhParser.ParseFile(TestPaths.DataFile(file));
        int root = data.Skeleton.Root.Index;
        ForEachFrame(data, BvhEdit.RootRelative(data), (f, m, n) =>
        {
            Assert.Equal(Vector3d.Zero, n[root].Translation);
            for (int i = 0; i < m.Length; i++)
            {
                Approx.Equal(m[i].Translation - m[root].Translation, n[i].Translation, Tol, $"{file} frame {f} node {i}");
            }
        });
    }

    [Fact]
    public void InPlace_UpZ_ZeroesXAndYAndKeepsZ()
    {
        BvhData data = BvhParser.ParseText(TestBvh.OneBone(TestBvh.PositionsZxy).Frame(3, 4, 5, 10, 20, 30).Frame(-1, 2, 7, 0, 0, 0).ToString());

        BvhData edited = BvhEdit.InPlace(data, UpAxis.Z);

        var kinematics = new ForwardKinematics(edited.Skeleton);
        Assert.Equal(new Vector3d(0, 0, 5), kinematics.ComputePositions(edited.GetFrame(0))[0]);
        Assert.Equal(new Vector3d(0, 0, 7), kinematics.ComputePositions(edited.GetFrame(1))[0]);
    }

    [Fact]
    public void InPlace_AddModeWithAnOffset_RootIsExactlyZero()
    {
        BvhData data = BvhParser.ParseText(TestBvh.Root("Hips", (0.1, 1, 0.7), TestBvh.PositionsZxy, TestBvh.EndSite(0, 1, 0)).Frame(0.2, 3, 0.3, 0, 0, 0).ToString());

        BvhData edited = BvhEdit.InPlace(data, UpAxis.Y, BvhTranslationMode.Add);

        Vector3d root = new ForwardKinematics(edited.Skeleton, BvhTranslationMode.Add).ComputePositions(edited.GetFrame(0))[0];
        Assert.Equal(0.0, root.X);
        Assert.Equal(4.0, root.Y);
        Assert.Equal(0.0, root.Z);
    }

    [Fact]
    public void InPlace_RootWithoutPositionChannels_ItsOffsetIsZeroedAndASecondRootMovesWithIt()
    {
        // The first root has no position channels: its path is its OFFSET (2, 1, 3). The second root has them and
        // moves by the same amount; a third without channels has its OFFSET shifted.
        BvhData data = BvhParser.ParseText(
            TestBvh.Root("A", (2, 1, 3), TestBvh.Zxy, TestBvh.EndSite(0, 1, 0))
                .AndRoot("B", (0, 0, 0), TestBvh.Positions, TestBvh.EndSite(1, 0, 0))
                .AndRoot("C", (5, 0, 5), "", TestBvh.EndSite(0, 0, 1))
                .Frame(90, 0, 0, 10, 20, 30)
                .ToString());

        BvhData edited = BvhEdit.InPlace(data);

        Vector3d[] p = new ForwardKinematics(edited.Skeleton).ComputePositions(edited.GetFrame(0));
        Assert.Equal(new Vector3d(0, 1, 0), p[edited.Skeleton["A"].Index]);
        Assert.Equal(new Vector3d(8, 20, 27), p[edited.Skeleton["B"].Index]);
        Assert.Equal(new Vector3d(3, 0, 2), p[edited.Skeleton["C"].Index]);
        Assert.Equal(edited.Skeleton.ChannelCount, data.Skeleton.ChannelCount); // a constant path needs no new channels
    }

    [Fact]
    public void InPlace_SecondRootWithoutPositionChannels_GainsThemAndFollowsTheFirstRootsPath()
    {
        BvhData data = BvhParser.ParseText(
            TestBvh.Root("A", (0, 0, 0), TestBvh.Positions, TestBvh.EndSite(0, 1, 0))
                .AndRoot("B", (1, 2, 3), TestBvh.Zxy, TestBvh.EndSite(1, 0, 0))
                .Frame(4, 5, 6, 0, 0, 0)
                .Frame(-4, 5, 2, 0, 0, 0)
                .ToString());

        BvhData edited = BvhEdit.InPlace(data);

        BvhJoint b = edited.Skeleton["B"];
        Assert.Equal(["Xposition", "Zposition", "Zrotation", "Xrotation", "Yrotation"], b.Channels.Select(c => c.ToBvhName()));
        var kinematics = new ForwardKinematics(edited.Skeleton);
        Assert.Equal(new Vector3d(-3, 2, -3), kinematics.ComputePositions(edited.GetFrame(0))[b.Index]);
        Assert.Equal(new Vector3d(5, 2, 1), kinematics.ComputePositions(edited.GetFrame(1))[b.Index]);
    }

    [Fact]
    public void Measure_TurningRoot_GivesPositionAndUnwrappedHeading()
    {
        // Yrotation 90 turns +Z to +X: heading 90. From 170 to -170 degrees the heading goes on to 190.
        BvhData data = BvhParser.ParseText(TestBvh.OneBone(TestBvh.PositionsZxy)
            .Frame(1, 2, 3, 0, 0, 90)
            .Frame(4, 5, 6, 0, 0, 170)
            .Frame(7, 8, 9, 0, 0, -170)
            .Frame(0, 0, 0, 0, 0, 0)
            .ToString());
        var motion = new RootMotion(data.Skeleton);

        RootMotionSample[] samples = [.. Enumerable.Range(0, data.FrameCount).Select(f => motion.Measure(data.GetFrame(f)))];

        Assert.Equal((1.0, 3.0), (samples[0].First, samples[0].Second));
        Approx.Equal(90.0, samples[0].HeadingDegrees, Tol, "frame 0");
        Approx.Equal(170.0, samples[1].HeadingDegrees, Tol, "frame 1");
        Approx.Equal(190.0, samples[2].HeadingDegrees, Tol, "frame 2");
        Approx.Equal(360.0, samples[3].HeadingDegrees, Tol, "frame 3: back to facing +Z, one turn on");
        Assert.Equal((7.0, 9.0), (samples[2].First, samples[2].Second));
    }

    [Fact]
    public void Measure_UpZ_HeadingIsAboutZFromPlusY()
    {
        // Zrotation 90 takes +Y to -X: seen from above (+Z), counter-clockwise by 90.
        BvhData data = BvhParser.ParseText(TestBvh.OneBone(TestBvh.PositionsZxy).Frame(1, 2, 3, 90, 0, 0).ToString());

        RootMotionSample sample = new RootMotion(data.Skeleton, UpAxis.Z).Measure(data.GetFrame(0));

        Assert.Equal((1.0, 2.0), (sample.First, sample.Second));
        Approx.Equal(90.0, sample.HeadingDegrees, Tol, "heading");
    }

    private static void CheckInPlace(BvhData data)
    {
        int root = data.Skeleton.Root.Index;
        ForEachFrame(data, BvhEdit.InPlace(data), (f, m, n) =>
        {
            Vector3d r = n[root].Translation;
            Assert.True(r.X == 0.0 && r.Z == 0.0, $"{data.SourceName} frame {f}: the root is at {r}");
            Vector3d shift = new(m[root].Translation.X, 0.0, m[root].Translation.Z);
            for (int i = 0; i < m.Length; i++)
            {
                Approx.Equal(m[i].Translation - shift, n[i].Translation, Tol * Math.Max(1.0, shift.Length), $"{data.SourceName} frame {f} node {i}: position");
                Approx.Equal(Matrix4d.CreateTranslation(-m[i].Translation) * m[i], Matrix4d.CreateTranslation(-n[i].Translation) * n[i], Tol, $"{data.SourceName} frame {f} node {i}: rotation");
            }
        });
    }

    /// <summary>Calls <paramref name="check"/> with each frame's world matrices before and after an edit.</summary>
    private static void ForEachFrame(BvhData data, BvhData edited, Action<int, Matrix4d[], Matrix4d[]> check)
    {
        var before = new ForwardKinematics(data.Skeleton);
        var after = new ForwardKinematics(edited.Skeleton);
        for (int f = 0; f < data.FrameCount; f++)
        {
            check(f, before.ComputeWorldMatrices(data.GetFrame(f)), after.ComputeWorldMatrices(edited.GetFrame(f)));
        }
    }
}
