using BvhAnimator.Gltf;
using BvhAnimator.Internal;

namespace BvhAnimator.Tests;

/// <summary>
/// Many takes in one glTF (<see cref="GltfWriter.Write(IEnumerable{FrameSource}, Stream, GltfWriteOptions?)"/>,
/// <see cref="GltfStreamWriter.BeginAnimation"/>): one animation per take, named after it, each evaluating to its own
/// take's positions, also when the takes' OFFSETs differ.
/// </summary>
public sealed class GltfMergeTests
{
    public static TheoryData<string> Files => ConcatenateTests.Files;

    /// <summary>
    /// The property: a file, a rescaled copy of its second half (other OFFSETs, the same name) and every other file of its
    /// folder with its hierarchy go into one GLB; each animation, read back on its own, puts every node where forward
    /// kinematics puts the take's (to 1e-4, float32), at every sampled frame.
    /// </summary>
    [Theory]
    [MemberData(nameof(Files))]
    public void Write_EveryFileWithCopiesAndLikeFiles_EachAnimationEvaluatesToItsTake(string path)
    {
        BvhData first = BvhParser.ParseFile(path);
        BvhData[] takes = [first, BvhEdit.Scale(BvhEdit.Slice(first, first.FrameCount / 2, first.FrameCount), 1.5), .. LikeFiles(path, first)];

        byte[] glb = Merge(takes);

        string stem = Path.GetFileNameWithoutExtension(path);
        var gltf = GltfTestReader.Parse(glb);
        Assert.Equal([stem, stem + "~2", .. takes.Skip(2).Select(t => Path.GetFileNameWithoutExtension(t.SourceName))], gltf.AnimationNames);
        for (int a = 0; a < takes.Length; a++)
        {
            CheckAnimation(GltfTestReader.Parse(glb, animation: a), takes[a], first.Skeleton);
        }
    }

    [Fact]
    public void Write_RepeatedNames_NumberedWithTildeInOrder()
    {
        BvhData walk = BvhParser.ParseText(TestBvh.WalkingArm().ToString(), "a/walk.bvh");
        BvhData other = BvhParser.ParseText(TestBvh.WalkingArm().ToString(), "b/walk.bvh");
        BvhData taken = BvhParser.ParseText(TestBvh.WalkingArm().ToString(), "walk~2.bvh");

        var gltf = GltfTestReader.Parse(Merge([walk, taken, other, walk], new GltfWriteOptions { AnimationName = "ignored" }));

        Assert.Equal(["walk", "walk~2", "walk~3", "walk~4"], gltf.AnimationNames);
        Assert.Equal("walk", gltf.Root.GetProperty("scenes")[0].GetProperty("name").GetString());
    }

    [Fact]
    public void Write_SameOffsets_OnlyTheChannelsAnimated()
    {
        BvhData data = BvhParser.ParseFile(TestPaths.DataFile("threejs_pirouette.bvh"));
        int animated = data.Skeleton.Joints.Sum(j => (j.HasRotationChannels ? 1 : 0) + (j.HasPositionChannels ? 1 : 0));

        byte[] glb = Merge([data, BvhEdit.Slice(data, 0, 10)]);

        var first = GltfTestReader.Parse(glb);
        var second = GltfTestReader.Parse(glb, animation: 1);
        Assert.Equal(2, first.AnimationNames.Length);
        Assert.Equal(animated, first.Channels.Count);
        Assert.All(first.Channels, c => Assert.Equal(data.FrameCount, c.Times.Length));
        Assert.Equal(animated, second.Channels.Count);
        Assert.All(second.Channels, c => Assert.Equal(10, c.Times.Length));
    }

    [Fact]
    public void Write_OtherOffsets_EveryAnimationSetsThoseNodesTranslation()
    {
        BvhData walk = BvhParser.ParseText(TestBvh.WalkingArm().ToString(), "walk.bvh");
        BvhData longer = BvhEdit.Scale(walk, 2);

        byte[] glb = Merge([walk, longer]);

        int rotated = walk.Skeleton.Joints.Count(j => j.HasRotationChannels) + walk.Skeleton.Joints.Count(j => j.HasPositionChannels);
        int moved = walk.Skeleton.Joints.Count(j => !j.HasPositionChannels && j.Offset != Vector3d.Zero);
        for (int a = 0; a < 2; a++)
        {
            var gltf = GltfTestReader.Parse(glb, animation: a);
            Assert.Equal(rotated + moved, gltf.Channels.Count);
            Assert.All(gltf.Channels.Skip(rotated), c => Assert.Single(c.Times));
            CheckAnimation(gltf, a == 0 ? walk : longer, walk.Skeleton);
        }
    }

    [Fact]
    public void Write_OtherHierarchy_ThrowsNamingTheTakeAndTheDifference()
    {
        BvhData arm = BvhParser.ParseText(TestBvh.WalkingArm().ToString(), "arm.bvh");
        BvhData bone = BvhParser.ParseText(TestBvh.OneBone().Frame(0, 0, 0).ToString(), "bone.bvh");
        using var stream = new MemoryStream();

        ArgumentException e = Assert.Throws<ArgumentException>(() => GltfWriter.Write([FrameSource.FromData(arm), FrameSource.FromData(bone)], stream));

        Assert.StartsWith("bone.bvh: does not match arm.bvh: ", e.Message, StringComparison.Ordinal);
        Assert.Equal(0, stream.Length);
    }

    [Fact]
    public void Write_NoTakes_Throws()
    {
        using var stream = new MemoryStream();

        Assert.Throws<ArgumentException>(() => GltfWriter.Write(Array.Empty<FrameSource>(), stream));
        Assert.Equal(0, stream.Length);
    }

    [Fact]
    public void Write_TakeWithoutFrames_MakesNoAnimation()
    {
        BvhData walk = BvhParser.ParseText(TestBvh.WalkingArm().ToString(), "walk.bvh");
        BvhData empty = BvhEdit.Slice(walk, 0, 0);
        BvhData run = BvhParser.ParseText(TestBvh.WalkingArm().ToString(), "run.bvh");

        var gltf = GltfTestReader.Parse(Merge([empty, walk, empty, run]));

        Assert.Equal(["walk", "run"], gltf.AnimationNames);
    }

    [Fact]
    public void Write_TakesLongerThanTheMemoryBlocks_SpillAndEachStillEvaluatesToItsTake()
    {
        BvhData pirouette = BvhParser.ParseFile(TestPaths.DataFile("threejs_pirouette.bvh"));
        long keyBytes = pirouette.Skeleton.Joints.Sum(j => (j.HasRotationChannels ? 16L : 0L) + (j.HasPositionChannels ? 12L : 0L));
        int repeats = (int)((GltfKeyStore.MemoryLimit / (keyBytes * pirouette.FrameCount)) + 1);
        double[] motion = [.. Enumerable.Repeat(pirouette.Motion.ToArray(), repeats).SelectMany(m => m)];
        var first = new BvhData(pirouette.Skeleton, pirouette.FrameCount * repeats, pirouette.FrameTime, motion, "long.bvh");
        BvhData second = BvhEdit.Scale(BvhEdit.Slice(first, 7, first.FrameCount), 0.5);
        Assert.True(keyBytes * (first.FrameCount + second.FrameCount) > 1.5 * GltfKeyStore.MemoryLimit, "the keys must outgrow the blocks kept in memory");

        byte[] glb = Merge([first, second, pirouette]);

        for (int a = 0; a < 3; a++)
        {
            CheckAnimation(GltfTestReader.Parse(glb, animation: a), a switch { 0 => first, 1 => second, _ => pirouette }, first.Skeleton);
        }
    }

    [Fact]
    public void BeginAnimation_Misuse_Throws()
    {
        BvhData arm = BvhParser.ParseText(TestBvh.WalkingArm().ToString(), "arm.bvh");
        BvhData bone = BvhParser.ParseText(TestBvh.OneBone().Frame(0, 0, 0).ToString(), "bone.bvh");
        using var writer = new GltfStreamWriter(arm.Skeleton, arm.FrameTime, arm.SourceName);
        writer.WriteFrame(arm.GetFrame(0));

        Assert.Throws<ArgumentException>(() => writer.BeginAnimation("", 0.1));
        Assert.Throws<ArgumentException>(() => writer.BeginAnimation("next", -1));
        ArgumentException e = Assert.Throws<ArgumentException>(() => writer.BeginAnimation("next", 0.1, bone.Skeleton));
        Assert.Contains("does not match", e.Message, StringComparison.Ordinal);
        Assert.Equal(1, writer.AnimationCount);
        Assert.Equal("arm", writer.AnimationName);

        Assert.Equal("arm~2", writer.BeginAnimation("arm", 0.5));
        Assert.Equal(2, writer.AnimationCount);
        Assert.Equal(0.5, writer.FrameTime);
        Assert.Equal(0, writer.FrameCount);
        Assert.Equal("other", writer.BeginAnimation("other", 0.25));
        Assert.Equal(2, writer.AnimationCount);
        writer.Complete(Stream.Null);
        Assert.Throws<InvalidOperationException>(() => writer.BeginAnimation("late", 0.1));
    }

    /// <summary>The files of <paramref name="path"/>'s folder, other than it, with its names, hierarchy and channels.</summary>
    private static IEnumerable<BvhData> LikeFiles(string path, BvhData first) =>
        Directory.GetFiles(Path.GetDirectoryName(path)!, "*.bvh").Order(StringComparer.Ordinal)
            .Where(other => other != path)
            .Select(other => BvhParser.ParseFile(other))
            .Where(other => BvhEdit.FindDifference(first.Skeleton, other.Skeleton, first.SourceName) is null);

    private static byte[] Merge(IEnumerable<BvhData> takes, GltfWriteOptions? options = null)
    {
        using var stream = new MemoryStream();
        GltfWriter.Write(Sources(takes), stream, options);
        return stream.ToArray();
    }

    /// <summary>One source per take, each disposed when the next is asked for.</summary>
    private static IEnumerable<FrameSource> Sources(IEnumerable<BvhData> takes)
    {
        foreach (BvhData take in takes)
        {
            using var source = FrameSource.FromData(take);
            yield return source;
        }
    }

    /// <summary>The animation, read on its own, at up to 60 of the take's frames: every node where the take's forward kinematics puts it; the nodes' rest translations are the first take's OFFSETs.</summary>
    private static void CheckAnimation(GltfTestReader gltf, BvhData take, BvhSkeleton nodes)
    {
        for (int i = 0; i < nodes.Joints.Count; i++)
        {
            Assert.Equal(nodes.Joints[i].Offset, gltf.Translations[i]);
        }

        var kinematics = new ForwardKinematics(take.Skeleton);
        var expected = new Vector3d[kinematics.NodeCount];
        int step = Math.Max(1, take.FrameCount / 60);
        for (int f = 0; f < take.FrameCount; f += step)
        {
            kinematics.ComputePositions(take.GetFrame(f), expected);
            Vector3d[] actual = gltf.WorldPositions((float)(f * take.FrameTime));
            for (int i = 0; i < expected.Length; i++)
            {
                Approx.Equal(expected[i], actual[i], GltfExportTests.Tolerance * Math.Max(1, expected[i].Length / 1000), $"{take.SourceName} frame {f}, node {take.Skeleton.Joints[i].UniqueName}");
            }
        }
    }
}
