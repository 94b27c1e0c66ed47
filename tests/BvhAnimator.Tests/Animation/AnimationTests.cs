
namespace BvhAnimator.Tests;

/// <summary>Poses at any time, world-to-object transforms, and the edits that rewrite a take.</summary>
public sealed class AnimationTests
{
    // One joint chain: Root with Zrotation, Arm 10 up. Frame 0 at rest, frame 1 rotated 90 degrees
    // about Z and moved 2 along X.
    private static string TwoFrames => TwoFramesTake().ToString();

    private static TestBvh TwoFramesSkeleton() =>
        TestBvh.Root("Root", (0, 0, 0), TestBvh.Positions + " Zrotation", TestBvh.Joint("Arm", (0, 10, 0), "")).FrameTime(0.5);

    private static TestBvh TwoFramesTake() => TwoFramesSkeleton().Frames([0, 0, 0, 0], [2, 0, 0, 90]);

    public static TheoryData<string> RepositoryFiles => [.. Directory.EnumerateFiles(Path.Combine(TestPaths.DataDir, "bvh"), "*.bvh").Order(StringComparer.Ordinal)];

    [Fact]
    public void SamplePositions_Halfway_IsTheHandComputedPose()
    {
        // Halfway (t = 0.25 s): root translation lerps to (1,0,0); rotation slerps to Rz(45).
        // Arm = (1,0,0) + Rz(45)(0,10,0) = (1 - 10 sin 45, 10 cos 45, 0).
        var sampler = new PoseSampler(BvhParser.ParseText(TwoFrames));
        var positions = new Vector3d[sampler.NodeCount];
        sampler.SamplePositions(0.25, positions);
        Approx.Equal(new Vector3d(1, 0, 0), positions[0], 1e-12, "Root");
        Approx.Equal(new Vector3d(1 - (10 * Math.Sqrt(0.5)), 10 * Math.Sqrt(0.5), 0), positions[1], 1e-12, "Arm");
    }

    [Fact]
    public void SamplePositions_Nearest_TakesTheCloserFrame()
    {
        var sampler = new PoseSampler(BvhParser.ParseText(TwoFrames)) { Interpolation = InterpolationMode.Nearest };
        var positions = new Vector3d[sampler.NodeCount];
        sampler.SamplePositions(0.2, positions);
        Approx.Equal(new Vector3d(0, 10, 0), positions[1], 1e-12, "Arm at 0.2 s");
        sampler.SamplePositions(0.3, positions);
        Approx.Equal(new Vector3d(-8, 0, 0), positions[1], 1e-12, "Arm at 0.3 s"); // (2,0,0) + Rz(90)(0,10,0)
    }

    [Theory]
    [MemberData(nameof(RepositoryFiles))]
    public void SampleWorldMatrices_AtFrameTimes_EqualTheFramesExactly(string path)
    {
        BvhData data = BvhParser.ParseFile(path);
        var fk = new ForwardKinematics(data.Skeleton);
        var sampler = new PoseSampler(data);
        var expected = new Matrix4d[fk.NodeCount];
        var actual = new Matrix4d[fk.NodeCount];
        for (int f = 0; f < data.FrameCount; f += Math.Max(1, data.FrameCount / 25))
        {
            fk.ComputeWorldMatrices(data.GetFrame(f), expected);
            sampler.SampleWorldMatrices(f * data.FrameTime, actual);
            Assert.Equal(expected, actual);
        }
    }

    [Fact]
    public void SamplePositions_SpeedAndEnds_MapPlaybackTimeToTakeTime()
    {
        BvhData data = BvhParser.ParseText(TwoFrames);
        var positions = new Vector3d[2];
        new PoseSampler(data) { Speed = 2.0 }.SamplePositions(0.125, positions); // take time 0.25 s: halfway
        Approx.Equal(new Vector3d(1, 0, 0), positions[0], 1e-12, "speed 2");
        new PoseSampler(data).SamplePositions(5.0, positions); // clamped to the last frame
        Approx.Equal(new Vector3d(2, 0, 0), positions[0], 1e-12, "clamp");
        new PoseSampler(data) { End = PlaybackEnd.Loop }.SamplePositions(1.0, positions); // period 1 s: frame 0
        Approx.Equal(new Vector3d(0, 0, 0), positions[0], 1e-12, "loop");
        new PoseSampler(data) { End = PlaybackEnd.Loop }.SamplePositions(0.75, positions); // last frame blending into the first
        Approx.Equal(new Vector3d(1, 0, 0), positions[0], 1e-12, "loop wrap");
        Assert.Throws<ArgumentOutOfRangeException>(() => new PoseSampler(data) { End = PlaybackEnd.Error }.SamplePositions(0.6, positions));
    }

    [Fact]
    public void ComputeWorldToObject_JointPosition_MapsToOrigin()
    {
        BvhData data = BvhParser.ParseFile(TestPaths.DataFile("opencollar_kneel.bvh"));
        var fk = new ForwardKinematics(data.Skeleton);
        var positions = new Vector3d[fk.NodeCount];
        fk.ComputePositions(data.GetFrame(40), positions);
        for (int i = 0; i < fk.NodeCount; i++)
        {
            Matrix4d toObject = fk.ComputeWorldToObject(data.GetFrame(40), i);
            Approx.Equal(Vector3d.Zero, toObject.TransformPoint(positions[i]), 1e-9, data.Skeleton.Joints[i].Name);
        }
    }

    [Theory]
    [MemberData(nameof(RepositoryFiles))]
    public void ChangeRotationOrder_EveryOrder_KeepsWorldPositions(string path)
    {
        BvhData data = FirstFrames(BvhParser.ParseFile(path), 40);
        foreach (EulerOrder order in Enum.GetValues<EulerOrder>())
        {
            BvhData converted = BvhEdit.ChangeRotationOrder(data, order);
            Assert.All(converted.Skeleton.Joints.Where(j => j.HasRotationChannels), j => Assert.Equal(order, j.RotationOrder));
            AssertSamePositions(data, converted, p => p, 1e-6, $"{Path.GetFileName(path)} {order}");
        }
    }

    [Theory]
    [MemberData(nameof(RepositoryFiles))]
    public void ChangeBasis_YUpToZUpAndUnity_TransformsWorldPositions(string path)
    {
        BvhData data = FirstFrames(BvhParser.ParseFile(path), 40);
        AssertSamePositions(data, BvhEdit.ChangeBasis(data, BvhEdit.YUpToZUp), p => new Vector3d(p.X, -p.Z, p.Y), 1e-6, "y-up to z-up");
        AssertSamePositions(data, BvhEdit.ChangeBasis(data, BvhEdit.RightToLeftHanded), p => new Vector3d(-p.X, p.Y, p.Z), 1e-6, "unity");
        BvhData back = BvhEdit.ChangeBasis(BvhEdit.ChangeBasis(data, BvhEdit.YUpToZUp), BvhEdit.ZUpToYUp);
        AssertSamePositions(data, back, p => p, 1e-6, "there and back");
    }

    [Theory]
    [MemberData(nameof(RepositoryFiles))]
    public void ScaleAndTranslationConvention_KeepWorldPositions(string path)
    {
        BvhData data = FirstFrames(BvhParser.ParseFile(path), 40);
        AssertSamePositions(data, BvhEdit.Scale(data, 2.54), p => p * 2.54, 1e-6, "scale");
        BvhData asAdd = BvhEdit.ConvertTranslation(data, BvhTranslationMode.Replace, BvhTranslationMode.Add);
        AssertSamePositions(data, asAdd, p => p, 1e-9, "replace as add", BvhTranslationMode.Add);
        AssertSamePositions(data, BvhEdit.ConvertTranslation(asAdd, BvhTranslationMode.Add, BvhTranslationMode.Replace), p => p, 1e-9, "and back");
    }

    [Fact]
    public void Resample_TakeWithoutFrames_GivesAnEmptyTakeAtTheNewRate()
    {
        BvhData data = BvhParser.ParseText(TwoFramesSkeleton().ToString(), "empty.bvh");
        BvhData resampled = BvhEdit.Resample(data, 60.0);
        Assert.Equal(0, resampled.FrameCount);
        Assert.Equal(1.0 / 60.0, resampled.FrameTime);
        Assert.Equal(data.Skeleton.Joints.Select(j => j.Name), resampled.Skeleton.Joints.Select(j => j.Name));
    }

    [Fact]
    public void Resample_DoubleRate_KeepsOriginalFramesAndInterpolatesBetween()
    {
        BvhData data = FirstFrames(BvhParser.ParseFile(TestPaths.DataFile("opencollar_kneel.bvh")), 20);
        BvhData doubled = BvhEdit.Resample(data, 2.0 / data.FrameTime);
        Assert.Equal((2 * data.FrameCount) - 1, doubled.FrameCount);
        var sampler = new PoseSampler(data);
        var fk = new ForwardKinematics(doubled.Skeleton);
        var expected = new Vector3d[fk.NodeCount];
        var actual = new Vector3d[fk.NodeCount];
        for (int k = 0; k < doubled.FrameCount; k++)
        {
            sampler.SamplePositions(k * doubled.FrameTime, expected);
            fk.ComputePositions(doubled.GetFrame(k), actual);
            for (int i = 0; i < actual.Length; i++)
            {
                Approx.Equal(expected[i], actual[i], 1e-6, $"frame {k}, {doubled.Skeleton.Joints[i].Name}");
            }
        }
    }

    [Theory]
    [InlineData(7.0)]
    [InlineData(1000.0)]
    public void BvhResampler_FramesOneAtATime_MatchPoseSamplerAtEveryNewFrame(double fps)
    {
        BvhData data = FirstFrames(BvhParser.ParseFile(TestPaths.DataFile("opencollar_kneel.bvh")), 20);
        var resampler = new BvhResampler(data.Skeleton, data.FrameCount, data.FrameTime, fps);
        var frames = new List<double[]>();
        double[] buffer = new double[data.Skeleton.ChannelCount];
        for (int f = 0; f < data.FrameCount; f++)
        {
            resampler.Add(data.GetFrame(f));
            while (resampler.TryRead(buffer))
            {
                frames.Add([.. buffer]);
            }
        }

        Assert.Equal(resampler.FrameCount, frames.Count);
        Assert.Equal(Math.Floor((data.FrameCount - 1) * data.FrameTime * fps) + 1, frames.Count);
        var sampler = new PoseSampler(data);
        var fk = new ForwardKinematics(data.Skeleton);
        var expected = new Vector3d[fk.NodeCount];
        var actual = new Vector3d[fk.NodeCount];
        for (int k = 0; k < frames.Count; k++)
        {
            sampler.SamplePositions(k / fps, expected);
            fk.ComputePositions(frames[k], actual);
            for (int i = 0; i < actual.Length; i++)
            {
                Approx.Equal(expected[i], actual[i], 1e-6, $"{fps} fps, frame {k}, {data.Skeleton.Joints[i].Name}");
            }
        }
    }

    [Fact]
    public void BvhResampler_Misuse_Throws()
    {
        BvhData data = FirstFrames(BvhParser.ParseFile(TestPaths.DataFile("opencollar_kneel.bvh")), 3);
        var resampler = new BvhResampler(data.Skeleton, data.FrameCount, data.FrameTime, 100.0);
        double[] buffer = new double[data.Skeleton.ChannelCount];

        Assert.Throws<ArgumentException>(() => resampler.Add(new double[data.Skeleton.ChannelCount + 1]));
        resampler.Add(data.GetFrame(0));
        Assert.False(resampler.TryRead(buffer)); // frame 0 at 0 s is known only with frame 1 beside it
        resampler.Add(data.GetFrame(1));
        Assert.Throws<InvalidOperationException>(() => resampler.Add(data.GetFrame(2))); // frames are ready: read them first
        while (resampler.TryRead(buffer))
        {
        }

        resampler.Add(data.GetFrame(2));
        Assert.Throws<InvalidOperationException>(() => resampler.Add(data.GetFrame(2)));
        Assert.Throws<ArgumentException>(() => resampler.TryRead(new double[data.Skeleton.ChannelCount - 1]));
    }

    [Fact]
    public void Slice_Range_KeepsThoseFrames()
    {
        BvhData data = BvhParser.ParseFile(TestPaths.DataFile("opencollar_kneel.bvh"));
        BvhData slice = BvhEdit.Slice(data, 10, 20);
        Assert.Equal(10, slice.FrameCount);
        Assert.Equal(data.GetFrame(15).ToArray(), slice.GetFrame(5).ToArray());
    }

    [Fact]
    public void Cli_SampleConvertMatrices_WorkEndToEnd()
    {
        string kneel = TestPaths.DataFile("opencollar_kneel.bvh");
        CliResult sample = CliRunner.Run("sample", kneel, "--time", "0,0.05", "-f", "csv");
        Assert.Equal(0, sample.ExitCode);
        string[] rows = sample.Stdout.Split('\n');
        Assert.StartsWith("0,0.000000,hip,", rows[1], StringComparison.Ordinal);
        Assert.Contains("\n1,0.050000,hip,", sample.Stdout, StringComparison.Ordinal);
        Assert.Equal(2, CliRunner.Run("sample", kneel, "--time", "100", "--end", "error").ExitCode);

        string output = Path.Combine(Path.GetTempPath(), $"bvhanimator-convert-{Guid.NewGuid():N}.bvh");
        try
        {
            CliResult convert = CliRunner.Run("convert", kneel, "-o", output, "--axes", "y-up-to-z-up", "--rotation-order", "zyx", "--scale", "2");
            Assert.True(convert.ExitCode == 0, convert.Stderr);
            BvhData original = BvhParser.ParseFile(kneel);
            AssertSamePositions(original, BvhParser.ParseFile(output), p => new Vector3d(p.X, -p.Z, p.Y) * 2.0, 1e-4, "convert");
        }
        finally
        {
            File.Delete(output);
        }

        CliResult matrices = CliRunner.Run("matrices", kneel, "--frames", "3");
        Assert.Equal(0, matrices.ExitCode);
        Assert.StartsWith("frame,time,joint,m11,m12,m13,m14,", matrices.Stdout, StringComparison.Ordinal);
        Assert.Equal(1 + OriginalNodes(), matrices.Stdout.Split('\n', StringSplitOptions.RemoveEmptyEntries).Length);

        static int OriginalNodes() => BvhParser.ParseFile(TestPaths.DataFile("opencollar_kneel.bvh")).Skeleton.Joints.Count;
    }

    [Fact]
    public void Cli_MatricesOnFileWithExtraLines_Warns()
    {
        string path = Path.Combine(Path.GetTempPath(), $"bvhanimator-extra-{Guid.NewGuid():N}.bvh");
        try
        {
            File.WriteAllText(path, TwoFramesTake().Frame(3, 0, 0, 0).Declaring(2).ToString());
            CliResult result = CliRunner.Run("matrices", path);
            Assert.Equal(0, result.ExitCode);
            Assert.Equal($"{path}(17,1): warning: 1 more line after the 2 frames that Frames: declares; ignored", result.Stderr.Trim());
        }
        finally
        {
            File.Delete(path);
        }
    }

    [Fact]
    public void Cli_PositionsFps_ResamplesTheTake()
    {
        string kneel = TestPaths.DataFile("opencollar_kneel.bvh");
        CliResult result = CliRunner.Run(kneel, "-f", "csv", "--fps", "20", "--frames", "0:3");
        Assert.Equal(0, result.ExitCode);
        string[] hip = [.. result.Stdout.Split('\n').Where(l => l.Contains(",hip,", StringComparison.Ordinal))];
        Assert.Equal(3, hip.Length);
        Assert.StartsWith("1,0.050000,hip,", hip[1], StringComparison.Ordinal);
    }

    [Fact]
    public void ComputePositions_TwoRoots_EachIsItsOwnSkeletonWithChannelsInFileOrder()
    {
        string text = TestBvh.Root("A", (0, 0, 0), TestBvh.Positions, TestBvh.EndSite(0, 1, 0))
            .AndRoot("B", (5, 0, 0), "Zrotation", TestBvh.EndSite(0, 2, 0))
            .Frame(1, 2, 3, 90)
            .ToString();
        BvhData data = BvhParser.ParseText(text);
        var fk = new ForwardKinematics(data.Skeleton);
        var p = new Vector3d[fk.NodeCount];
        fk.ComputePositions(data.GetFrame(0), p);
        Approx.Equal(new Vector3d(1, 2, 3), p[0], 1e-12, "A");
        Approx.Equal(new Vector3d(1, 3, 3), p[1], 1e-12, "A_End");
        Approx.Equal(new Vector3d(5, 0, 0), p[2], 1e-12, "B (OFFSET, no position channels)");
        Approx.Equal(new Vector3d(3, 0, 0), p[3], 1e-12, "B_End: (5,0,0) + Rz(90)(0,2,0)");
        BvhData back = BvhParser.ParseText(BvhWriter.WriteToString(data));
        Assert.Equal(2, back.Skeleton.Roots.Count);
        Assert.Equal(data.Motion.ToArray(), back.Motion.ToArray());
    }

    private static BvhData FirstFrames(BvhData data, int count) => BvhEdit.Slice(data, 0, Math.Min(count, data.FrameCount));

    private static void AssertSamePositions(BvhData expected, BvhData actual, Func<Vector3d, Vector3d> map, double tolerance, string what, BvhTranslationMode actualMode = BvhTranslationMode.Replace)
    {
        Assert.Equal(expected.FrameCount, actual.FrameCount);
        var a = new ForwardKinematics(expected.Skeleton);
        var b = new ForwardKinematics(actual.Skeleton, actualMode);
        var pa = new Vector3d[a.NodeCount];
        var pb = new Vector3d[b.NodeCount];
        Assert.Equal(pa.Length, pb.Length);
        for (int f = 0; f < expected.FrameCount; f++)
        {
            a.ComputePositions(expected.GetFrame(f), pa);
            b.ComputePositions(actual.GetFrame(f), pb);
            for (int i = 0; i < pa.Length; i++)
            {
                Approx.Equal(map(pa[i]), pb[i], tolerance * Math.Max(1.0, pa[i].Length), $"{what}: frame {f}, {expected.Skeleton.Joints[i].Name}");
            }
        }
    }
}
