using System.Globalization;
using System.Text.Json;
using BvhAnimator.Gltf;
using BvhAnimator.Internal;
using Xunit.Sdk;

namespace BvhAnimator.Tests;

/// <summary>
/// glTF export read back by the tests' own reader (<see cref="GltfTestReader"/>): every node's world position from
/// the glTF's nodes and animation, at frame times and between them, against <see cref="ForwardKinematics"/> and
/// <see cref="PoseSampler"/>; the skin's inverse bind matrices; the three containers.
/// </summary>
public sealed class GltfExportTests
{
    /// <summary>The frames of <see cref="EveryOrder"/>.</summary>
    internal static readonly double[][] EveryOrderFrames =
    [
        [0, 90, 0, 10, 20, 30, 15, -40, 170, 5, 80, 4, 1, -2, 6, -150, 35, 100, -60, 30, 10, 20, 30, 45, 7, 170],
        [1, 91, 2, -170, 25, 35, 20, -45, 175, 4, -175, 5, 2, -3, 7, 170, 40, 110, -50, 40, 20, 30, -30, 50, 8, -170],
        [2, 92, 4, 100, 30, 40, 25, -50, -175, 3, 60, 6, 3, -4, 8, 120, 45, 120, -40, 50, 30, 40, 60, 55, 9, -120],
        [3, 93, 6, 20, 35, 45, 30, -55, -170, 2, -60, 7, 4, -5, 9, 60, 50, 130, -30, 60, 40, 50, 90, 60, 10, -60],
    ];

    /// <summary>Every rotation order, position channels on a non-root joint, and two roots; 4 frames.</summary>
    internal static string EveryOrder => EveryOrderTake().ToString();

    /// <summary><see cref="EveryOrder"/> as a builder.</summary>
    internal static TestBvh EveryOrderTake() => EveryOrderSkeleton().Frames(EveryOrderFrames);

    /// <summary>The hierarchy of <see cref="EveryOrder"/>, without frames.</summary>
    internal static TestBvh EveryOrderSkeleton() =>
        TestBvh.Root(
                "Hips",
                (1, 2, 3),
                "Xposition Yposition Zposition Xrotation Yrotation Zrotation",
                TestBvh.Joint(
                    "A",
                    (0, 10, 0),
                    "Xrotation Zrotation Yrotation",
                    TestBvh.Joint(
                        "B",
                        (0, 0, 10),
                        "Yrotation Xposition Xrotation Yposition Zrotation Zposition",
                        TestBvh.Joint("C", (10, 0, 0), "Yrotation Zrotation Xrotation", TestBvh.EndSite(0, 5, 0)))),
                TestBvh.Joint("D", (-5, 0, 0), TestBvh.Zxy, TestBvh.Joint("E", (0, -8, 0), "Zrotation", TestBvh.EndSite(0, -4, 0))))
            .AndRoot("Prop", (50, 0, 0), "Zposition Zrotation Yrotation Xrotation", TestBvh.EndSite(0, 0, 3));

    public static TheoryData<string> RepositoryFiles => [.. Files(Path.Combine(TestPaths.DataDir, "bvh"))];

    public static TheoryData<string> SharedFiles =>
        TestPaths.HasSharedData ? [.. Files(Path.Combine(TestPaths.SharedDataDir, "bvh"))] : [];

    [Theory]
    [MemberData(nameof(RepositoryFiles))]
    public void Write_RepositoryFile_WorldPositionsMatchForwardKinematics(string name)
    {
        string path = Path.Combine(TestPaths.DataDir, "bvh", name);
        CheckPositions(BvhParser.ParseFile(path), BvhTranslationMode.Replace);
        CheckPositions(BvhParser.ParseFile(path), BvhTranslationMode.Add);
    }

    [SharedDataTheory]
    [MemberData(nameof(SharedFiles))]
    public void Write_SharedFile_WorldPositionsMatchForwardKinematics(string name)
    {
        string path = Path.Combine(TestPaths.SharedDataDir, "bvh", name);
        CheckPositions(BvhParser.ParseFile(path), BvhTranslationMode.Replace);
        CheckPositions(BvhParser.ParseFile(path), BvhTranslationMode.Add);
    }

    [Theory]
    [InlineData(BvhTranslationMode.Replace)]
    [InlineData(BvhTranslationMode.Add)]
    public void Write_EveryRotationOrderTwoRootsInnerPositions_WorldPositionsMatch(BvhTranslationMode mode)
    {
        BvhData data = BvhParser.ParseText(EveryOrder, "orders.bvh");

        GltfTestReader gltf = CheckPositions(data, mode);

        Assert.Equal([0, 8], gltf.Root.GetProperty("scenes")[0].GetProperty("nodes").EnumerateArray().Select(n => n.GetInt32()).Take(2));
        Assert.Equal(2, gltf.Root.GetProperty("skins").GetArrayLength());
        Assert.Equal(["Hips:rotation", "Hips:translation", "A:rotation", "B:rotation", "B:translation", "C:rotation", "D:rotation", "E:rotation", "Prop:rotation", "Prop:translation"],
            gltf.Channels.Select(c => gltf.Names[c.Node] + ":" + c.Path));
    }

    [Fact]
    public void Write_Nodes_AreJointsAndEndSitesInHierarchyOrderWithUniqueNamesAndOffsets()
    {
        BvhData data = BvhParser.ParseText(EveryOrder, "orders.bvh");

        GltfTestReader gltf = Read(data, new GltfWriteOptions());

        Assert.Equal(data.Skeleton.Joints.Select(j => j.UniqueName), gltf.Names.Take(data.Skeleton.Joints.Count));
        Assert.Equal(["Hips bones", "Prop bones"], gltf.Names.Skip(data.Skeleton.Joints.Count));
        foreach (BvhJoint joint in data.Skeleton.Joints)
        {
            Assert.Equal(joint.Parent?.Index ?? -1, gltf.ParentOf(joint.Index));
            Assert.Equal(joint.Offset, gltf.Translations[joint.Index]);
        }
    }

    [Fact]
    public void Write_Rotations_AreUnitAndSignContinuous()
    {
        BvhData data = BvhParser.ParseText(EveryOrder, "orders.bvh");

        GltfTestReader gltf = Read(data, new GltfWriteOptions());

        foreach ((int node, string path, float[] times, float[] q) in gltf.Channels.Where(c => c.Path == "rotation"))
        {
            for (int k = 0; k < times.Length; k++)
            {
                double length = Math.Sqrt((q[4 * k] * q[4 * k]) + (q[(4 * k) + 1] * q[(4 * k) + 1]) + (q[(4 * k) + 2] * q[(4 * k) + 2]) + (q[(4 * k) + 3] * q[(4 * k) + 3]));
                Approx.Equal(1.0, length, 1e-6, $"|q| of {gltf.Names[node]} at key {k}");
                if (k > 0)
                {
                    double dot = (q[4 * k] * q[4 * (k - 1)]) + (q[(4 * k) + 1] * q[(4 * k) - 3]) + (q[(4 * k) + 2] * q[(4 * k) - 2]) + (q[(4 * k) + 3] * q[(4 * k) - 1]);
                    Assert.True(dot >= 0.0, $"{gltf.Names[node]}: keys {k - 1} and {k} have a negative dot product {dot}");
                }
            }
        }
    }

    [Fact]
    public void Write_KeyTimes_AreFrameTimesWithMinAndMax()
    {
        BvhData data = BvhParser.ParseFile(TestPaths.DataFile("opencollar_kneel.bvh"));

        GltfTestReader gltf = Read(data, new GltfWriteOptions());

        int input = gltf.Root.GetProperty("animations")[0].GetProperty("samplers")[0].GetProperty("input").GetInt32();
        float[] times = gltf.ReadFloats(input);
        Assert.Equal(data.FrameCount, times.Length);
        Assert.Equal(Enumerable.Range(0, data.FrameCount).Select(f => (float)(f * data.FrameTime)), times);
        JsonElement accessor = gltf.Root.GetProperty("accessors")[input];
        Assert.Equal(0.0, accessor.GetProperty("min")[0].GetDouble());
        Assert.Equal((double)times[^1], accessor.GetProperty("max")[0].GetDouble());
        Assert.Equal("opencollar_kneel", gltf.Root.GetProperty("animations")[0].GetProperty("name").GetString());
    }

    [Theory]
    [MemberData(nameof(RepositoryFiles))]
    public void Write_Skin_InverseBindMatricesTimesRestWorldAreIdentity(string name)
    {
        BvhData data = BvhParser.ParseFile(Path.Combine(TestPaths.DataDir, "bvh", name));

        GltfTestReader gltf = Read(data, new GltfWriteOptions());

        Matrix4d[] rest = RestWorld(gltf);
        JsonElement skins = gltf.Root.GetProperty("skins");
        Assert.Equal(data.Skeleton.Roots.Count, skins.GetArrayLength());
        foreach (JsonElement skin in skins.EnumerateArray())
        {
            int[] joints = [.. skin.GetProperty("joints").EnumerateArray().Select(j => j.GetInt32())];
            float[] ibm = gltf.ReadFloats(skin.GetProperty("inverseBindMatrices").GetInt32());
            Assert.Equal(16 * joints.Length, ibm.Length);
            double scale = Math.Max(1.0, rest.Max(m => Math.Abs(m[0, 3]) + Math.Abs(m[1, 3]) + Math.Abs(m[2, 3])));
            for (int k = 0; k < joints.Length; k++)
            {
                // Column-major: element (row r, column c) is ibm[16k + 4c + r].
                var inverse = new Matrix4d(
                    ibm[16 * k], ibm[(16 * k) + 4], ibm[(16 * k) + 8], ibm[(16 * k) + 12],
                    ibm[(16 * k) + 1], ibm[(16 * k) + 5], ibm[(16 * k) + 9], ibm[(16 * k) + 13],
                    ibm[(16 * k) + 2], ibm[(16 * k) + 6], ibm[(16 * k) + 10], ibm[(16 * k) + 14],
                    ibm[(16 * k) + 3], ibm[(16 * k) + 7], ibm[(16 * k) + 11], ibm[(16 * k) + 15]);
                Approx.Equal(Matrix4d.Identity, inverse * rest[joints[k]], 1e-7 * scale, $"{name}: IBM x rest world of {gltf.Names[joints[k]]}");
            }
        }
    }

    [Theory]
    [InlineData(GltfFormat.Embedded)]
    [InlineData(GltfFormat.SeparateBuffer)]
    public void WriteFile_JsonContainers_HoldTheSameAsTheBinary(GltfFormat format)
    {
        BvhData data = BvhParser.ParseText(EveryOrder, "orders.bvh");
        string folder = Directory.CreateTempSubdirectory("gltf-").FullName;
        try
        {
            string glb = Path.Combine(folder, "a.glb");
            string gltf = Path.Combine(folder, "a.gltf");
            GltfWriter.WriteFile(data, glb);
            GltfWriter.WriteFile(data, gltf, new GltfWriteOptions { Format = format });

            var binary = GltfTestReader.Load(glb);
            var json = GltfTestReader.Load(gltf);

            string uri = json.Root.GetProperty("buffers")[0].GetProperty("uri").GetString()!;
            Assert.Equal(format == GltfFormat.SeparateBuffer, uri == "a.bin");
            Assert.Equal(format == GltfFormat.SeparateBuffer, File.Exists(Path.Combine(folder, "a.bin")));
            Assert.Equal(binary.WorldPositions(0.15), json.WorldPositions(0.15));
            Assert.Empty(Directory.GetFiles(folder, "*.tmp"));
        }
        finally
        {
            Directory.Delete(folder, recursive: true);
        }
    }

    [Fact]
    public void Write_NoMesh_WritesNodesAndAnimationOnly()
    {
        BvhData data = BvhParser.ParseText(EveryOrder, "orders.bvh");

        GltfTestReader gltf = Read(data, new GltfWriteOptions { BoneMesh = false });

        Assert.Equal(data.Skeleton.Joints.Count, gltf.NodeCount);
        Assert.False(gltf.Root.TryGetProperty("skins", out _));
        Assert.False(gltf.Root.TryGetProperty("meshes", out _));
        Assert.Equal(10, gltf.Channels.Count);
    }

    [Fact]
    public void Write_ZeroFrameTime_ThrowsBeforeWriting()
    {
        BvhData data = BvhParser.ParseText(EveryOrderTake().FrameTime(0).ToString(), "zero.bvh");
        using var stream = new MemoryStream();

        ArgumentException e = Assert.Throws<ArgumentException>(() => GltfWriter.Write(data, stream));

        Assert.Contains("glTF needs increasing times", e.Message, StringComparison.Ordinal);
        Assert.Equal(0, stream.Length);
    }

    [Fact]
    public void Write_NoFrames_WritesNoAnimation()
    {
        BvhData data = BvhParser.ParseText(EveryOrderSkeleton().ToString(), "empty.bvh");

        GltfTestReader gltf = Read(data, new GltfWriteOptions());

        Assert.False(gltf.Root.TryGetProperty("animations", out _));
        Assert.Equal(2, gltf.Root.GetProperty("skins").GetArrayLength());
    }

    /// <summary>Takes with nothing to animate: a skeleton without channels (3 frames), and a take of 0 frames.</summary>
    internal static readonly string[] DegenerateTakes =
    [
        TestBvh.Root("Hips", (0, 0, 0), "", TestBvh.Joint("Spine", (0, 1, 0), "", TestBvh.EndSite(0, 1, 0))).Frames([], [], []).ToString(),
        TestBvh.OneBone(TestBvh.Zxy).ToString(),
    ];

    /// <summary>Every degenerate take, with and without the bone mesh, in each container.</summary>
    public static TheoryData<int, bool, GltfFormat> DegenerateCases()
    {
        var cases = new TheoryData<int, bool, GltfFormat>();
        for (int take = 0; take < DegenerateTakes.Length; take++)
        {
            foreach (bool mesh in new[] { true, false })
            {
                foreach (GltfFormat format in Enum.GetValues<GltfFormat>())
                {
                    cases.Add(take, mesh, format);
                }
            }
        }

        return cases;
    }

    [Theory]
    [MemberData(nameof(DegenerateCases))]
    public void WriteFile_DegenerateTake_NoEmptyAccessorBufferViewBufferOrBinChunk(int take, bool mesh, GltfFormat format)
    {
        BvhData data = BvhParser.ParseText(DegenerateTakes[take], "take.bvh");
        string folder = Directory.CreateTempSubdirectory("gltf-degenerate-").FullName;
        try
        {
            string path = Path.Combine(folder, format == GltfFormat.Binary ? "take.glb" : "take.gltf");
            GltfWriter.WriteFile(data, path, new GltfWriteOptions { Format = format, BoneMesh = mesh });

            byte[] bytes = File.ReadAllBytes(path);
            JsonElement root;
            if (format == GltfFormat.Binary)
            {
                int jsonLength = BitConverter.ToInt32(bytes, 12);
                root = JsonDocument.Parse(bytes.AsMemory(20, jsonLength)).RootElement;
                bool hasBin = bytes.Length > 20 + jsonLength;
                Assert.Equal(root.TryGetProperty("buffers", out _), hasBin);
                Assert.True(!hasBin || BitConverter.ToInt32(bytes, 20 + jsonLength) > 0, "an empty BIN chunk");
            }
            else
            {
                root = JsonDocument.Parse(bytes).RootElement;
            }

            foreach (JsonProperty property in root.EnumerateObject().Where(p => p.Value.ValueKind == JsonValueKind.Array))
            {
                Assert.True(property.Value.GetArrayLength() > 0, $"an empty '{property.Name}' array");
            }

            foreach ((string array, string field) in new[] { ("accessors", "count"), ("bufferViews", "byteLength"), ("buffers", "byteLength") })
            {
                if (root.TryGetProperty(array, out JsonElement items))
                {
                    Assert.All(items.EnumerateArray(), item => Assert.True(item.GetProperty(field).GetInt64() > 0, $"a '{array}' entry with {field} 0"));
                }
            }

            Assert.Equal(root.TryGetProperty("buffers", out _), mesh);
            Assert.Equal(format == GltfFormat.SeparateBuffer && mesh, File.Exists(Path.Combine(folder, "take.bin")));
            Assert.Equal(data.Skeleton.Joints.Count + (mesh ? 1 : 0), GltfTestReader.Load(path).NodeCount);
        }
        finally
        {
            Directory.Delete(folder, recursive: true);
        }
    }

    [Fact]
    public void Write_SeparateBufferToOneStream_Throws()
    {
        BvhData data = BvhParser.ParseText(EveryOrder, "orders.bvh");
        using var stream = new MemoryStream();

        Assert.Throws<ArgumentException>(() => GltfWriter.Write(data, stream, new GltfWriteOptions { Format = GltfFormat.SeparateBuffer }));
    }

    [Theory]
    [MemberData(nameof(RepositoryFiles))]
    public void WriteReader_FrameRange_IsTheSlicedTakesGlb(string name)
    {
        string path = Path.Combine(TestPaths.DataDir, "bvh", name);
        BvhData data = BvhParser.ParseFile(path);
        int start = Math.Min(3, data.FrameCount);
        int end = Math.Min(start + 500, data.FrameCount);
        using var expected = new MemoryStream();
        GltfWriter.Write(BvhEdit.Slice(data, start, end), expected);
        using var reader = BvhReader.Open(path);
        using var actual = new MemoryStream();

        using var source = FrameSource.FromReader(reader, start, end);
        int frames = FrameWriter.Write(source, actual, new GltfWriteOptions());

        Assert.Equal(end - start, frames);
        Assert.Equal(expected.ToArray(), actual.ToArray());
    }

    [Fact]
    public void Write_TakeLongerThanTheMemoryBlocks_SpillsAndStillMatchesForwardKinematics()
    {
        BvhData pirouette = BvhParser.ParseFile(TestPaths.DataFile("threejs_pirouette.bvh"));
        long keyBytes = pirouette.Skeleton.Joints.Sum(j => (j.HasRotationChannels ? 16L : 0L) + (j.HasPositionChannels ? 12L : 0L));
        int repeats = (int)((3 * GltfKeyStore.MemoryLimit / (keyBytes * pirouette.FrameCount)) + 1);
        double[] motion = [.. Enumerable.Repeat(pirouette.Motion.ToArray(), repeats).SelectMany(m => m)];
        var data = new BvhData(pirouette.Skeleton, pirouette.FrameCount * repeats, pirouette.FrameTime, motion, "long.bvh");
        Assert.True(keyBytes * data.FrameCount > 2 * GltfKeyStore.MemoryLimit, "the keys must outgrow the blocks kept in memory");

        GltfTestReader gltf = CheckPositions(data, BvhTranslationMode.Replace);

        Assert.Equal(data.FrameCount, gltf.Channels[0].Times.Length);
    }

    [Fact]
    public void StreamWriter_Misuse_ThrowsAndWritesNothing()
    {
        BvhData data = BvhParser.ParseText(EveryOrder, "orders.bvh");
        var writer = new GltfStreamWriter(data.Skeleton, data.FrameTime, data.SourceName);
        using var stream = new MemoryStream();

        Assert.Throws<ArgumentException>(() => writer.WriteFrame(new double[data.Skeleton.ChannelCount - 1]));
        writer.WriteFrame(data.GetFrame(0));
        writer.Complete(stream);
        long written = stream.Length;
        Assert.Throws<InvalidOperationException>(() => writer.WriteFrame(data.GetFrame(1)));
        Assert.Throws<InvalidOperationException>(() => writer.Complete(stream));
        writer.Dispose();
        Assert.Throws<ObjectDisposedException>(() => writer.WriteFrame(data.GetFrame(1)));
        Assert.Single(GltfTestReader.Parse(stream.ToArray()).Channels[0].Times);
        Assert.Equal(written, stream.Length);
    }

    [Fact]
    public void StreamWriter_TranslationBeyondFloat_ThrowsAtThatFrameBeforeWriting()
    {
        BvhData data = BvhParser.ParseText(EveryOrder, "orders.bvh");
        using var writer = new GltfStreamWriter(data.Skeleton, data.FrameTime, data.SourceName);
        double[] frame = data.GetFrame(1).ToArray();
        frame[0] = 1e39;
        writer.WriteFrame(data.GetFrame(0));

        ArgumentException e = Assert.Throws<ArgumentException>(() => writer.WriteFrame(frame));

        Assert.Equal("orders.bvh: frame 1, joint 'Hips': a translation does not fit glTF's float32 (its magnitude exceeds 3.4e38)", e.Message);
        Assert.Equal(1, writer.FrameCount);
    }

    /// <summary>Writes a GLB and reads it back.</summary>
    internal static GltfTestReader Read(BvhData data, GltfWriteOptions options)
    {
        using var stream = new MemoryStream();
        GltfWriter.Write(data, stream, options);
        return GltfTestReader.Parse(stream.ToArray());
    }

    /// <summary>
    /// World positions read back from float32 agree with double-precision forward kinematics to this, in the file's
    /// unit: measured at most 3.8e-5 on every file of data/ and ../shared/data (LAFAN1 in add mode, coordinates to 1007).
    /// </summary>
    internal const double Tolerance = 1e-4;

    /// <summary>
    /// Every node's world position from the glTF, at every frame's time (against ForwardKinematics) and at times
    /// between frames (against PoseSampler's SLERP, which glTF's LINEAR rotation interpolation is).
    /// </summary>
    private static GltfTestReader CheckPositions(BvhData data, BvhTranslationMode mode)
    {
        GltfTestReader gltf = Read(data, new GltfWriteOptions { TranslationMode = mode });
        var kinematics = new ForwardKinematics(data.Skeleton, mode);
        const double tolerance = Tolerance;
        string file = Path.GetFileName(data.SourceName);
        var expected = new Vector3d[kinematics.NodeCount];
        int step = Math.Max(1, data.FrameCount / 400);
        for (int f = 0; f < data.FrameCount; f += step)
        {
            kinematics.ComputePositions(data.GetFrame(f), expected);
            Compare(expected, gltf.WorldPositions((float)(f * data.FrameTime)), data, tolerance, $"{file} ({mode}) frame {f}");
        }

        if (data.FrameCount > 1)
        {
            // Between keys k and k+1 at the fraction u of the way: float32 key times at t seconds are off by up to
            // half a float32 unit of t (2e-6 s at 30 s), so the glTF is sampled at tk + u (tk+1 - tk) of its own keys.
            var sampler = new PoseSampler(data, mode);
            for (int n = 0; n < 25; n++)
            {
                double frame = (n + 0.37) / 25.0 * (data.FrameCount - 1);
                sampler.SamplePositions(frame * data.FrameTime, expected);
                Compare(expected, gltf.WorldPositionsBetweenKeys(frame), data, tolerance, string.Create(CultureInfo.InvariantCulture, $"{file} ({mode}) frame {frame:R}"));
            }
        }

        return gltf;
    }

    private static void Compare(Vector3d[] expected, Vector3d[] actual, BvhData data, double tolerance, string what)
    {
        for (int i = 0; i < expected.Length; i++)
        {
            Approx.Equal(expected[i], actual[i], tolerance, $"{what}, node {data.Skeleton.Joints[i].UniqueName}");
        }
    }

    private static Matrix4d[] RestWorld(GltfTestReader gltf)
    {
        var world = new Matrix4d[gltf.NodeCount];
        for (int i = 0; i < gltf.NodeCount; i++)
        {
            Matrix4d local = Matrix4d.CreateTranslation(gltf.Translations[i]) * Matrix4d.CreateFromQuaternion(gltf.Rotations[i]);
            world[i] = gltf.ParentOf(i) < 0 ? local : world[gltf.ParentOf(i)] * local;
        }

        return world;
    }

    internal static IEnumerable<string> Files(string folder) => Directory.GetFiles(folder, "*.bvh").Select(f => Path.GetFileName(f)).Order(StringComparer.Ordinal);
}
