using System.Globalization;
using BvhAnimator.Features;
using BvhAnimator.Rotations;

namespace BvhAnimator.Tests;

/// <summary>The features sink: differences by the formulas written out by hand, root-relative positions, contacts, default feet, mirror pairs, edges, the archive's rebuild and the CSV.</summary>
public sealed class FeaturesTests
{
    private const double Dt = 0.5;

    /// <summary>Every file of data/bvh and, when present, ../shared/data/bvh.</summary>
    public static TheoryData<string> Files => ConcatenateTests.Files;

    /// <summary>
    /// Hips (root, positions only) with LeftFoot (1, -1, 0) and RightFoot (-1, -1, 0), each with an End Site (0, -1, 0), and
    /// Head (0, 2, 0) with its End Site (0, 1, 0); no rotations, so every node moves with the root. Frame time 0.5.
    /// Nodes: 0 Hips, 1 LeftFoot, 2 LeftFoot_End, 3 RightFoot, 4 RightFoot_End, 5 Head, 6 Head_End. Rest height: 3 - (-2) = 5.
    /// </summary>
    private static TestBvh Biped() => TestBvh.Root(
            "Hips",
            (0, 0, 0),
            TestBvh.Positions,
            TestBvh.Joint("LeftFoot", (1, -1, 0), "", TestBvh.EndSite(0, -1, 0)),
            TestBvh.Joint("RightFoot", (-1, -1, 0), "", TestBvh.EndSite(0, -1, 0)),
            TestBvh.Joint("Head", (0, 2, 0), "", TestBvh.EndSite(0, 1, 0)))
        .FrameTime(Dt);

    private static Dictionary<string, NpyArray> Archive(BvhData data, FeaturesWriteOptions? options = null)
    {
        using var stream = new MemoryStream();
        FrameWriter.Write(FrameSource.FromData(data), stream, options ?? new FeaturesWriteOptions());
        return NpyReader.ReadArchive(stream.ToArray());
    }

    private static BvhData Parse(TestBvh bvh) => BvhParser.ParseText(bvh.ToString());

    /// <summary>The x coordinate of node <paramref name="node"/> in each frame of a [F, N, 3] array.</summary>
    private static double[] X(NpyArray array, int node)
    {
        double[] values = array.Doubles();
        long n = array.Shape[1];
        return [.. Enumerable.Range(0, (int)array.Shape[0]).Select(f => values[(3 * ((f * n) + node)) + 0])];
    }

    private static void Close(double[] expected, double[] actual, string what)
    {
        Assert.Equal(expected.Length, actual.Length);
        for (int i = 0; i < expected.Length; i++)
        {
            Approx.Equal(expected[i], actual[i], 1e-12, $"{what}, frame {i}");
        }
    }

    [Fact]
    public void Write_FiveFrames_VelocitiesAndAccelerationsFollowTheFormulasWrittenOutByHand()
    {
        // Root x = 0, 1, 4, 10, 11 at dt = 0.5.
        BvhData data = Parse(Biped().Frames([0, 0, 0], [1, 0, 0], [4, 0, 0], [10, 0, 0], [11, 0, 0]));
        Dictionary<string, NpyArray> npz = Archive(data);

        // v0 = (1 - 0) / 0.5; v1 = (4 - 0) / 1; v2 = (10 - 1) / 1; v3 = (11 - 4) / 1; v4 = (11 - 10) / 0.5.
        double[] velocities = [2, 4, 9, 7, 2];

        // a1 = (4 - 2 + 0) / 0.25; a2 = (10 - 8 + 1) / 0.25; a3 = (11 - 20 + 4) / 0.25; a0 = a1, a4 = a3.
        double[] accelerations = [8, 8, 12, -20, -20];
        for (int node = 0; node < 7; node++)
        {
            Close(velocities, X(npz["velocities"], node), $"velocity of node {node}");
            Close(accelerations, X(npz["accelerations"], node), $"acceleration of node {node}");
        }

        Assert.All(npz["velocities"].Doubles().Where((_, i) => i % 3 != 0), v => Assert.Equal(0.0, v));
        Assert.Equal([5, 7, 3], npz["velocities"].Shape);
        Assert.Equal([5, 7, 3], npz["accelerations"].Shape);
    }

    [Fact]
    public void Write_TwoFrames_OneSidedVelocityAndZeroAcceleration()
    {
        BvhData data = Parse(Biped().Frames([0, 0, 0], [3, 1, 0]));
        Dictionary<string, NpyArray> npz = Archive(data);

        // (3 - 0) / 0.5 and (1 - 0) / 0.5 in both frames.
        double[] expected = [6, 2, 0];
        double[] velocities = npz["velocities"].Doubles();
        for (int r = 0; r < 2 * 7; r++)
        {
            Assert.Equal(expected, velocities.AsSpan(3 * r, 3).ToArray());
        }

        Assert.All(npz["accelerations"].Doubles(), a => Assert.Equal(0.0, a));
        Assert.Equal([2, 7, 3], npz["accelerations"].Shape);
    }

    [Fact]
    public void Write_OneFrame_VelocitiesAndAccelerationsAreZero()
    {
        BvhData data = Parse(Biped().Frames([5, 7, 9]));
        Dictionary<string, NpyArray> npz = Archive(data);
        Assert.Equal([1, 7, 3], npz["velocities"].Shape);
        Assert.All(npz["velocities"].Doubles(), v => Assert.Equal(0.0, v));
        Assert.All(npz["accelerations"].Doubles(), a => Assert.Equal(0.0, a));
        Assert.Equal([1, 4], npz["root_trajectory"].Shape);
        Assert.Equal(0.0, npz["root_trajectory"].Doubles()[3]);
    }

    /// <summary>
    /// Feet heights (root y - 2) 0.1, 0.1, 0.3, 0.1, 0.1, 1.0 and speeds 0, 0.2, 3, |(3, -0.2, 0)|, 0.9, 1.8 (by the differences
    /// at dt = 0.5): with height 0.5 and speed 2, frames 0, 1 and 4 are in contact; with 0.35 and 0.5, frames 0 and 1; with the
    /// defaults (0.05 and 0.25 per second of the rest height 5: 0.25 and 1.25), frames 0, 1 and 4.
    /// </summary>
    [Theory]
    [InlineData(0.5, 2.0, new byte[] { 1, 1, 0, 0, 1, 0 })]
    [InlineData(0.35, 0.5, new byte[] { 1, 1, 0, 0, 0, 0 })]
    [InlineData(null, null, new byte[] { 1, 1, 0, 0, 1, 0 })]
    public void Write_SyntheticWalk_ContactsWhereHeightAndSpeedAreBelowTheThresholds(double? height, double? speed, byte[] expected)
    {
        BvhData data = Parse(Biped().Frames([0, 2.1, 0], [0, 2.1, 0], [0, 2.3, 0], [3, 2.1, 0], [3, 2.1, 0], [3, 3, 0]));
        Dictionary<string, NpyArray> npz = Archive(data, new FeaturesWriteOptions { ContactHeight = height, ContactSpeed = speed });
        Assert.Equal(["LeftFoot_End", "RightFoot_End"], npz["contact_names"].Strings());
        Assert.Equal("|u1", npz["contacts"].Descr);
        Assert.Equal([6, 2], npz["contacts"].Shape);
        byte[] contacts = npz["contacts"].Bytes();
        Assert.Equal(expected, Enumerable.Range(0, 6).Select(f => contacts[2 * f]).ToArray());
        Assert.Equal(expected, Enumerable.Range(0, 6).Select(f => contacts[(2 * f) + 1]).ToArray());

        // Root x and z 0, 0, 0, 3, 3, 3: planar speeds 0, 0, 3 / 1, 3 / 1, 0, 0; heading 0 (no rotation).
        double[] trajectory = npz["root_trajectory"].Doubles();
        Assert.Equal([0.0, 0, 3, 3, 0, 0], [.. Enumerable.Range(0, 6).Select(f => trajectory[(4 * f) + 3])]);
        Assert.Equal([0.0, 0, 0, 3, 3, 3], [.. Enumerable.Range(0, 6).Select(f => trajectory[4 * f])]);
        Assert.All(Enumerable.Range(0, 6), f => Assert.Equal(0.0, trajectory[(4 * f) + 2]));
    }

    [Fact]
    public void Begin_DefaultThresholds_AreFractionsOfTheRestHeight()
    {
        BvhData data = Parse(Biped().Frames([0, 0, 0]));
        using var sink = new FeaturesFrameSink(Stream.Null);
        sink.Begin(data.Skeleton, data.FrameTime, "biped", 1);
        Assert.Equal(5.0, sink.RestHeight);
        Assert.Equal(0.05 * 5.0, sink.ContactHeight);
        Assert.Equal(0.25 * 5.0, sink.ContactSpeed);
    }

    [Fact]
    public void Write_UpZ_HeightsAlongZ()
    {
        // Up Z: the feet are at z = root z - 0 (their offsets are along -Y), so root z decides; frame 0 low, frame 1 high.
        BvhData data = Parse(Biped().Frames([0, 0, 0.1], [0, 0, 0.1], [0, 0, 5]));
        Dictionary<string, NpyArray> npz = Archive(data, new FeaturesWriteOptions { Up = UpAxis.Z, ContactHeight = 0.2, ContactSpeed = 100 });
        byte[] contacts = npz["contacts"].Bytes();
        Assert.Equal([1, 1, 1, 1, 0, 0], contacts);

        // Root trajectory along x and y when up is Z.
        Assert.Equal([0.0, 0, 0, 0, 0, 0], [.. Enumerable.Range(0, 3).SelectMany(f => npz["root_trajectory"].Doubles().AsSpan(4 * f, 2).ToArray())]);
    }

    [Fact]
    public void Write_FeetPatterns_NameEndSitesAndJoints()
    {
        BvhData data = Parse(Biped().Frames([0, 0, 0]));
        Dictionary<string, NpyArray> npz = Archive(data, new FeaturesWriteOptions { FeetPatterns = "head_end,Left*" });
        Assert.Equal(["LeftFoot", "LeftFoot_End", "Head_End"], npz["contact_names"].Strings());
        Assert.Equal([1, 3], npz["contacts"].Shape);
    }

    [Fact]
    public void DefaultFeet_SidesByTheMirrorRule_LowestEndSiteOfToeFootOrAnkleJoints()
    {
        // Left: LeftToe_End at y -4.7, LeftFootTip_End at -4.9 (lowest); right: RightToe_End -4.7 (lowest), RightFootTip_End -4.6.
        // ToeCenter_End (y -6) is its own partner: no side. LeftKnee_End (y -7) is not of a toe, foot or ankle joint.
        TestBvh bvh = TestBvh.Root(
            "Hips",
            (0, 0, 0),
            TestBvh.Positions,
            TestBvh.Joint(
                "LeftFoot",
                (1, -4, 0),
                "",
                TestBvh.Joint("LeftToe", (0, -0.5, 1), "", TestBvh.EndSite(0, -0.2, 0.5)),
                TestBvh.Joint("LeftFootTip", (0, -0.5, 1), "", TestBvh.EndSite(0, -0.4, 0))),
            TestBvh.Joint(
                "RightFoot",
                (-1, -4, 0),
                "",
                TestBvh.Joint("RightToe", (0, -0.5, 1), "", TestBvh.EndSite(0, -0.2, 0.5)),
                TestBvh.Joint("RightFootTip", (0, -0.5, 1), "", TestBvh.EndSite(0, -0.1, 0))),
            TestBvh.Joint("ToeCenter", (0, -6, 0), "", TestBvh.EndSite(0, 0, 0)),
            TestBvh.Joint("LeftKnee", (1, -6, 0), "", TestBvh.EndSite(0, -1, 0)),
            TestBvh.Joint("RightKnee", (-1, -6, 0), "", TestBvh.EndSite(0, -1, 0))).Frame(0, 0, 0);
        BvhSkeleton skeleton = Parse(bvh).Skeleton;
        NodeSelection feet = FeaturesFrameSink.DefaultFeet(skeleton);
        Assert.Equal(["LeftFootTip_End", "RightToe_End"], feet.Indices.Select(i => skeleton.Joints[i].UniqueName));
    }

    [Theory]
    [InlineData("Foot_L", "Foot_R", "Foot_L_End", "Foot_R_End")]
    [InlineData("lAnkle", "rAnkle", "lAnkle_End", "rAnkle_End")]
    [InlineData("Bip01 R Toe0", "Bip01 L Toe0", "Bip01 R Toe0_End", "Bip01 L Toe0_End")]
    public void DefaultFeet_TokenAndLeadingLetterSides_OneFootPerSide(string first, string second, string firstEnd, string secondEnd)
    {
        // Two End Sites per side at different heights: the lower of each side is taken.
        TestBvh bvh = TestBvh.Root(
            "Hips",
            (0, 0, 0),
            TestBvh.Positions,
            TestBvh.Joint(first, (1, -4, 0), "", TestBvh.EndSite(0, -1, 0)),
            TestBvh.Joint(second, (-1, -4, 0), "", TestBvh.EndSite(0, -1, 0))).Frame(0, 0, 0);
        BvhSkeleton skeleton = Parse(bvh).Skeleton;
        Assert.Equal([firstEnd, secondEnd], FeaturesFrameSink.DefaultFeet(skeleton).Indices.Select(i => skeleton.Joints[i].UniqueName));
    }

    [Fact]
    public void DefaultFeet_NoneQualifies_ContactsAreEmpty()
    {
        BvhData data = Parse(TestBvh.ThreeJointArm().Frames([0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]));
        Assert.Empty(FeaturesFrameSink.DefaultFeet(data.Skeleton).Indices);
        Dictionary<string, NpyArray> npz = Archive(data);
        Assert.Equal([2, 0], npz["contacts"].Shape);
        Assert.Equal([0], npz["contact_names"].Shape);
    }

    [Theory]
    [InlineData("dme_cmu_rest_1frame.bvh", "LeftToeBase_End", "RightToeBase_End")]
    [InlineData("opencollar_foot-top.bvh", "lFoot_End", "rFoot_End")]
    [InlineData("opencollar_kneel.bvh", "lFoot_End", "rFoot_End")]
    [InlineData("perfume_A_test.bvh", "RightToe_End", "LeftToe_End")]
    [InlineData("pymo_AV_8Walk_Meredith_HVHA_Rep1.bvh", "LeftToeBase_End", "RightToeBase_End")]
    [InlineData("threejs_pirouette.bvh", "rFoot_End", "lFoot_End")]
    public void DefaultFeet_RepositoryFiles_TheToeEndSitesOfBothSides(string file, string first, string second)
    {
        BvhData data = BvhParser.ParseFile(TestPaths.DataFile(file));
        Assert.Equal([first, second], FeaturesFrameSink.DefaultFeet(data.Skeleton).Indices.Select(i => data.Skeleton.Joints[i].UniqueName));
    }

    [Fact]
    public void Write_Biped_EdgesAndMirrorPairs()
    {
        Dictionary<string, NpyArray> npz = Archive(Parse(Biped().Frames([0, 0, 0])));
        Assert.Equal([6, 2], npz["edges"].Shape);
        Assert.Equal([0L, 1, 1, 2, 0, 3, 3, 4, 0, 5, 5, 6], npz["edges"].Int64s());
        Assert.Equal([2, 2], npz["mirror_pairs"].Shape);
        Assert.Equal([1L, 3, 2, 4], npz["mirror_pairs"].Int64s());
    }

    [Theory]
    [MemberData(nameof(Files))]
    public void Write_EveryFile_ArraysFollowTheirRules(string path)
    {
        BvhData data = BvhParser.ParseFile(path);
        Dictionary<string, NpyArray> npz = Archive(data);
        string what = Path.GetFileName(path);
        BvhSkeleton skeleton = data.Skeleton;
        int n = skeleton.Joints.Count;
        int frames = data.FrameCount;

        // Edges: (parent, child) for every node with a parent, once.
        long[] edges = npz["edges"].Int64s();
        Assert.Equal(
            skeleton.Joints.Where(j => j.Parent is not null).Select(j => (j.Parent!.Index, j.Index)).Order(),
            Enumerable.Range(0, edges.Length / 2).Select(e => ((int)edges[2 * e], (int)edges[(2 * e) + 1])).Order());

        // Mirror pairs: lower first, each pair once, no self pairs, End Sites included, the partners of MirrorPairs.
        long[] pairs = npz["mirror_pairs"].Int64s();
        var rows = Enumerable.Range(0, pairs.Length / 2).Select(p => ((int)pairs[2 * p], (int)pairs[(2 * p) + 1])).ToList();
        Assert.All(rows, r => Assert.True(r.Item1 < r.Item2, $"{what}: pair {r} not lower first"));
        Assert.Equal(rows.Count, rows.Distinct().Count());
        Assert.Equal(2 * rows.Count, rows.SelectMany(r => new[] { r.Item1, r.Item2 }).Distinct().Count());
        var mirror = MirrorPairs.Find(skeleton);
        Assert.Equal(
            skeleton.Joints.Where(j => !ReferenceEquals(mirror.PartnerOf(j), j)).Select(j => j.Index).Order(),
            rows.SelectMany(r => new[] { r.Item1, r.Item2 }).Order());
        Assert.All(rows, r => Assert.Equal(r.Item2, mirror.PartnerOf(skeleton.Joints[r.Item1]).Index));

        // Positions against forward kinematics; root-relative is minus the first root's; differences by the formulas.
        double[] positions = npz["positions"].Doubles();
        double[] relative = npz["root_relative_positions"].Doubles();
        double[] velocities = npz["velocities"].Doubles();
        double[] accelerations = npz["accelerations"].Doubles();
        Assert.Equal([frames, n, 3], npz["positions"].Shape);
        var kinematics = new ForwardKinematics(skeleton);
        double dt = data.FrameTime;
        double P(int f, int i, int c) => positions[(3 * ((f * n) + i)) + c];
        for (int f = 0; f < frames; f++)
        {
            Vector3d[] expected = kinematics.ComputePositions(data.GetFrame(f));
            for (int i = 0; i < n; i++)
            {
                for (int c = 0; c < 3; c++)
                {
                    int at = (3 * ((f * n) + i)) + c;
                    double scale = Math.Max(1.0, Math.Abs(P(f, i, c)));
                    Assert.Equal(expected[i][c], P(f, i, c), 1e-9 * scale);
                    Assert.Equal(P(f, i, c) - P(f, skeleton.Root.Index, c), relative[at], 1e-9 * scale);
                    double v = frames == 1 ? 0.0
                        : f == 0 ? (P(1, i, c) - P(0, i, c)) / dt
                        : f == frames - 1 ? (P(f, i, c) - P(f - 1, i, c)) / dt
                        : (P(f + 1, i, c) - P(f - 1, i, c)) / (2 * dt);
                    int g = frames < 3 ? -1 : Math.Clamp(f, 1, frames - 2);
                    double a = g < 0 ? 0.0 : (P(g + 1, i, c) - (2 * P(g, i, c)) + P(g - 1, i, c)) / (dt * dt);
                    Assert.True(Math.Abs(v - velocities[at]) <= 1e-9 * Math.Max(1, Math.Abs(v)), string.Create(CultureInfo.InvariantCulture, $"{what}: velocity frame {f} node {i}: {v} vs {velocities[at]}"));
                    Assert.True(Math.Abs(a - accelerations[at]) <= 1e-9 * Math.Max(1, Math.Abs(a)), string.Create(CultureInfo.InvariantCulture, $"{what}: acceleration frame {f} node {i}: {a} vs {accelerations[at]}"));
                }
            }
        }

        // Contacts against the thresholds the sink reports, from the archive's own heights and speeds.
        string[] feet = npz["contact_names"].Strings();
        string[] names = npz["names"].Strings();
        double rest = FeaturesFrameSink.RestHeightOf(skeleton);
        byte[] contacts = npz["contacts"].Bytes();
        Assert.Equal([frames, feet.Length], npz["contacts"].Shape);
        for (int f = 0; f < frames; f++)
        {
            for (int k = 0; k < feet.Length; k++)
            {
                int i = Array.IndexOf(names, feet[k]);
                int at = 3 * ((f * n) + i);
                double speed = Math.Sqrt((velocities[at] * velocities[at]) + (velocities[at + 1] * velocities[at + 1]) + (velocities[at + 2] * velocities[at + 2]));
                bool contact = P(f, i, 1) < 0.05 * rest && speed < 0.25 * rest;
                Assert.Equal(contact ? 1 : 0, contacts[(f * feet.Length) + k]);
            }
        }

        // Root trajectory: RootMotion's coordinates and heading, and the planar speed by the same differences.
        double[] trajectory = npz["root_trajectory"].Doubles();
        var motion = new RootMotion(skeleton);
        RootMotionSample[] samples = [.. Enumerable.Range(0, frames).Select(f => motion.Measure(data.GetFrame(f)))];
        for (int f = 0; f < frames; f++)
        {
            (int from, int to, double span) = frames == 1 ? (0, 0, 1.0) : f == 0 ? (0, 1, dt) : f == frames - 1 ? (f - 1, f, dt) : (f - 1, f + 1, 2 * dt);
            double speed = Math.Sqrt(Math.Pow((samples[to].First - samples[from].First) / span, 2) + Math.Pow((samples[to].Second - samples[from].Second) / span, 2));
            Assert.Equal(samples[f].First, trajectory[4 * f]);
            Assert.Equal(samples[f].Second, trajectory[(4 * f) + 1]);
            Assert.Equal(samples[f].HeadingDegrees, trajectory[(4 * f) + 2]);
            Assert.Equal(speed, trajectory[(4 * f) + 3], 1e-9 * Math.Max(1, speed));
        }

        // The skeleton arrays and dtypes every archive has.
        Assert.Equal("<i8", npz["edges"].Descr);
        Assert.Equal("<i8", npz["mirror_pairs"].Descr);
        Assert.Equal("<f8", npz["velocities"].Descr);
        Assert.Equal("|u1", npz["is_end_site"].Descr);
        Assert.Equal("wxyz", npz["quaternion_order"].Strings()[0]);
        Assert.Equal([frames], npz["times"].Shape);
    }

    /// <summary>
    /// On two threads the sink's frames are evaluated apart, on workers, and written in frame order: the archive and the CSV are
    /// byte for byte those of one thread, and of the automatic thread count.
    /// </summary>
    [Theory]
    [MemberData(nameof(Files))]
    public void Run_EveryFileOnTwoThreads_FormatsApartAndWritesTheBytesOfOneThread(string path)
    {
        foreach (FeaturesFormat format in new[] { FeaturesFormat.Npz, FeaturesFormat.Csv })
        {
            byte[] Written(int threads)
            {
                using var reader = BvhReader.Open(path);
                using var source = FrameSource.FromReader(reader);
                using var output = new MemoryStream();
                using IFrameSink sink = new FeaturesFrameSink(output, new FeaturesWriteOptions { Format = format });
                Assert.Equal(reader.DeclaredFrameCount, FramePipeline.Run(source, sink, threads));
                Assert.True(sink is Internal.IParallelFrameSink { CanFormatFramesApart: true }, $"{format}: the frames are not evaluated apart");
                return output.ToArray();
            }

            byte[] one = Written(1);
            Assert.True(one.Length > 0);
            Assert.True(one.AsSpan().SequenceEqual(Written(2)), $"{Path.GetFileName(path)} {format}: two threads wrote other bytes than one");
            Assert.True(one.AsSpan().SequenceEqual(Written(0)), $"{Path.GetFileName(path)} {format}: the automatic thread count wrote other bytes than one");
        }
    }

    [Theory]
    [MemberData(nameof(Files))]
    public void Write_EveryFile_PositionsRebuildFromTheArchive(string path)
    {
        BvhData data = BvhParser.ParseFile(path);
        NumpyChecks.Rebuild(Archive(data), QuaternionOrder.Wxyz, Path.GetFileName(path));
    }

    [Fact]
    public void Write_XyzwAndAddMode_PositionsRebuildFromTheArchive()
    {
        BvhData data = BvhParser.ParseFile(TestPaths.DataFile("perfume_A_test.bvh"));
        Dictionary<string, NpyArray> npz = Archive(data, new FeaturesWriteOptions { QuaternionOrder = QuaternionOrder.Xyzw, TranslationMode = BvhTranslationMode.Add });
        Assert.Equal("xyzw", npz["quaternion_order"].Strings()[0]);
        NumpyChecks.Rebuild(npz, QuaternionOrder.Xyzw, "perfume, xyzw, add");
    }

    [Fact]
    public void Write_Csv_HeaderAndOneRowPerFrameAndNode_ValuesAsTheArchive()
    {
        BvhData data = BvhParser.ParseFile(TestPaths.DataFile("opencollar_kneel.bvh"));
        Dictionary<string, NpyArray> npz = Archive(data);
        string csv = FrameWriter.WriteToString(FrameSource.FromData(data), new FeaturesWriteOptions { Format = FeaturesFormat.Csv, Precision = 9 });
        string[] lines = csv.Split('\n', StringSplitOptions.RemoveEmptyEntries);
        Assert.Equal("frame,time,node,x,y,z,rel_x,rel_y,rel_z,vx,vy,vz,ax,ay,az,contact", lines[0]);
        string[] names = npz["names"].Strings();
        int n = names.Length;
        Assert.Equal(data.FrameCount * n, lines.Length - 1);
        string[] feet = npz["contact_names"].Strings();
        byte[] contacts = npz["contacts"].Bytes();
        string[] arrays = ["positions", "root_relative_positions", "velocities", "accelerations"];
        double[][] values = [.. arrays.Select(a => npz[a].Doubles())];
        for (int r = 0; r < lines.Length - 1; r++)
        {
            string[] row = lines[r + 1].Split(',');
            int f = r / n;
            int i = r % n;
            Assert.Equal(16, row.Length);
            Assert.Equal(f.ToString(CultureInfo.InvariantCulture), row[0]);
            Assert.Equal(f * data.FrameTime, double.Parse(row[1], CultureInfo.InvariantCulture), 1e-9);
            Assert.Equal(names[i], row[2]);
            for (int c = 0; c < 12; c++)
            {
                double expected = values[c / 3][(3 * r) + (c % 3)];
                Assert.Equal(expected, double.Parse(row[3 + c], CultureInfo.InvariantCulture), 1e-9 * Math.Max(1, Math.Abs(expected)));
            }

            int k = Array.IndexOf(feet, names[i]);
            Assert.Equal(k < 0 ? "" : contacts[(f * feet.Length) + k].ToString(CultureInfo.InvariantCulture), row[15]);
        }
    }

    [Fact]
    public void Options_BadThresholds_AreRefusedWhenSet()
    {
        Assert.Throws<ArgumentOutOfRangeException>(() => new FeaturesWriteOptions { ContactHeight = -1 });
        Assert.Throws<ArgumentOutOfRangeException>(() => new FeaturesWriteOptions { ContactSpeed = double.NaN });
        Assert.Throws<ArgumentOutOfRangeException>(() => new FeaturesWriteOptions { Up = (UpAxis)7 });
    }

    [Fact]
    public void Begin_FeetOfAnotherSkeletonOrGivenTwice_IsRefused()
    {
        BvhData data = Parse(Biped().Frames([0, 0, 0]));
        BvhData other = Parse(Biped().Frames([0, 0, 0]));
        using var foreign = new FeaturesFrameSink(Stream.Null, new FeaturesWriteOptions { Feet = NodeSelection.All(other.Skeleton) });
        Assert.Throws<ArgumentException>(() => foreign.Begin(data.Skeleton, 0.5, "x", 1));
        using var twice = new FeaturesFrameSink(Stream.Null, new FeaturesWriteOptions { Feet = NodeSelection.All(data.Skeleton), FeetPatterns = "Hips" });
        Assert.Throws<ArgumentException>(() => twice.Begin(data.Skeleton, 0.5, "x", 1));
        using var unknown = new FeaturesFrameSink(Stream.Null, new FeaturesWriteOptions { FeetPatterns = "Tail" });
        Assert.Throws<KeyNotFoundException>(() => unknown.Begin(data.Skeleton, 0.5, "x", 1));
    }
}
