using System.Globalization;
using System.Text;
using System.Text.Json;
using BvhAnimator.Internal;
using BvhAnimator.Rotations;

namespace BvhAnimator.Tests;

/// <summary>The rotations writer and sink (through FrameWriter): hand-computed rotations, Euler round trips, world = parent world * local, agreement with the world matrices.</summary>
public sealed class RotationWriterTests
{
    // Hips Zrotation 90; Arm Xrotation 90 (channels Zrotation Xrotation Yrotation); an End Site under Arm.
    private static string TwoJoints => TestBvh.Arm("Arm", (1, 0, 0), (0, 1, 0)).FrameTime(0.5).Frame(5, 6, 7, 90, 0, 0, 0, 90, 0).ToString();

    public static TheoryData<string> DataFiles => new(Directory.GetFiles(Path.Combine(TestPaths.DataDir, "bvh"), "*.bvh").Select(Path.GetFileName)!);

    public static TheoryData<EulerOrder> Orders => new(Enum.GetValues<EulerOrder>());

    [Fact]
    public void WriteToString_Zrotation90_GivesCos45AndSin45AndComposedWorld()
    {
        string csv = FrameWriter.WriteToString(FrameSource.FromData(BvhParser.ParseText(TwoJoints)), new RotationWriteOptions { Format = RotationFormat.Csv, Space = RotationSpace.Both });

        // Local Hips: (cos 45, 0, 0, sin 45). World Arm: Rz(90) Rx(90) = (0.5, 0.5, 0.5, 0.5) as (w, x, y, z).
        Assert.Equal(
            """
            frame,time,joint,space,qw,qx,qy,qz
            0,0.000000,Hips,local,0.707107,0.000000,0.000000,0.707107
            0,0.000000,Hips,world,0.707107,0.000000,0.000000,0.707107
            0,0.000000,Arm,local,0.707107,0.707107,0.000000,0.000000
            0,0.000000,Arm,world,0.500000,0.500000,0.500000,0.500000

            """.ReplaceLineEndings("\n"),
            csv);
    }

    [Fact]
    public void WriteToString_QuaternionXyzwAndNegativeW_ScalarLastAndMadeNonNegative()
    {
        // Zrotation 270: the product's quaternion is (0, 0, sin 135, cos 135), w < 0; written as -q, a -90 degree turn.
        BvhData data = BvhParser.ParseText(TwoJoints.Replace("5 6 7 90 0 0 0 90 0", "0 0 0 270 0 0 0 0 0", StringComparison.Ordinal));
        string csv = FrameWriter.WriteToString(FrameSource.FromData(data), new RotationWriteOptions { Format = RotationFormat.Csv, QuaternionOrder = QuaternionOrder.Xyzw, Nodes = NodeSelection.Parse(data.Skeleton, "Hips") });
        Assert.Equal("frame,time,joint,space,qx,qy,qz,qw\n0,0.000000,Hips,local,0.000000,0.000000,-0.707107,0.707107\n", csv);
    }

    [Fact]
    public void WriteToString_Text_LegendThenAlignedBlockPerFrame()
    {
        string text = FrameWriter.WriteToString(FrameSource.FromData(BvhParser.ParseText(TwoJoints)), new RotationWriteOptions { Representation = RotationRepresentation.Euler, Space = RotationSpace.World, Precision = 2 });
        Assert.Equal(
            """
              joint space order        rx        ry        rz
            Frame 0 (t = 0.000000 s)
              Hips  world   ZXY      0.00      0.00     90.00
              Arm   world   ZXY     90.00      0.00     90.00


            """.ReplaceLineEndings("\n"),
            text);
    }

    [Theory]
    [MemberData(nameof(Orders))]
    public void WriteToString_EulerInEveryChannelOrder_GivesTheChannelValuesBack(EulerOrder order)
    {
        string axes = order.ToString();
        double[] angles = [31.5, -42.25, 117.75]; // first, second, third: away from gimbal lock
        string channels = string.Join(' ', axes.Select(a => $"{a}rotation"));
        string bvh = TestBvh.Root("J", (0, 0, 0), channels, TestBvh.EndSite(0, 1, 0)).Frame(angles).ToString();

        string[] row = Rows(FrameWriter.WriteToString(FrameSource.FromData(BvhParser.ParseText(bvh)), new RotationWriteOptions { Format = RotationFormat.Csv, Representation = RotationRepresentation.Euler, Precision = 12 }))[0];

        Assert.Equal(axes, row[4]);
        for (int position = 0; position < 3; position++)
        {
            int axis = order.Axis(position);
            Approx.Equal(angles[position], double.Parse(row[5 + axis], CultureInfo.InvariantCulture), 1e-9, $"{order} r{"xyz"[axis]}");
        }
    }

    [Theory]
    [MemberData(nameof(Orders))]
    public void WriteToString_EulerOrderOption_ReproducesTheRotation(EulerOrder order)
    {
        BvhData data = BvhParser.ParseFile(TestPaths.DataFile("opencollar_kneel.bvh"));
        using var json = JsonDocument.Parse(FrameWriter.WriteToString(FrameSource.FromData(data), new RotationWriteOptions { Format = RotationFormat.Json, Representation = RotationRepresentation.Euler, Space = RotationSpace.World, EulerOrder = order, Precision = 12 }));
        var kinematics = new ForwardKinematics(data.Skeleton);
        Assert.All(json.RootElement.GetProperty("eulerOrders").EnumerateArray(), o => Assert.Equal(order.ToString(), o.GetString()));
        int frame = 40;
        Quaterniond[] world = kinematics.ComputeWorldRotations(data.GetFrame(frame));
        JsonElement rows = json.RootElement.GetProperty("frames")[frame].GetProperty("world");
        int k = 0;
        foreach (BvhJoint joint in data.Skeleton.Joints.Where(j => !j.IsEndSite))
        {
            double[] byAxis = [.. rows[k++].EnumerateArray().Select(v => v.GetDouble())];
            Matrix4d back = EulerAngles.ToMatrix(order, byAxis[order.Axis(0)], byAxis[order.Axis(1)], byAxis[order.Axis(2)]);
            Approx.Equal(world[joint.Index].ToMatrix(), back, 1e-9, $"{order} {joint.Name} frame {frame}");
        }
    }

    [Fact]
    public void WriteToString_GimbalLock_MiddleIs90ThirdIsZeroAndTheRotationIsKept()
    {
        // Zrotation 30, Xrotation 90, Yrotation 20: in gimbal lock only z + y is determined; it goes to the first angle.
        BvhData data = BvhParser.ParseText(TwoJoints.Replace("5 6 7 90 0 0 0 90 0", "0 0 0 30 90 20 0 0 0", StringComparison.Ordinal));
        string[] row = Rows(FrameWriter.WriteToString(FrameSource.FromData(data), new RotationWriteOptions { Format = RotationFormat.Csv, Representation = RotationRepresentation.Euler, Precision = 9 }))[0];
        Assert.Equal("ZXY", row[4]);
        Approx.Equal(90.0, double.Parse(row[5], CultureInfo.InvariantCulture), 1e-6, "rx (the middle angle)");
        Approx.Equal(0.0, double.Parse(row[6], CultureInfo.InvariantCulture), 1e-6, "ry (the third angle)");
        Approx.Equal(50.0, double.Parse(row[7], CultureInfo.InvariantCulture), 1e-6, "rz (the first angle, z + y)");
    }

    [Theory]
    [InlineData(RotationFormat.Csv, 6, "180.000000")]
    [InlineData(RotationFormat.Text, 3, "180.000")]
    [InlineData(RotationFormat.Json, 6, "180")]
    public void Write_AngleThatRoundsToMinus180_IsWrittenAs180InsideTheRange(RotationFormat format, int precision, string expected)
    {
        // Zrotation -179.9999999 is extracted as itself; at 3 or 6 decimals it would print as -180, outside (-180, 180].
        BvhData data = BvhParser.ParseText(TestBvh.OneBone(TestBvh.Zxy).Frame(-179.9999999, 0, 0).ToString());
        string text = FrameWriter.WriteToString(FrameSource.FromData(data), new RotationWriteOptions { Format = format, Representation = RotationRepresentation.Euler, Precision = precision });
        Assert.DoesNotContain("-180", text, StringComparison.Ordinal);
        Assert.Contains(expected, text, StringComparison.Ordinal);
    }

    [Fact]
    public void Write_AngleThatRoundsToMinus180InNpz_KeepsTheUnroundedValue()
    {
        BvhData data = BvhParser.ParseText(TestBvh.OneBone(TestBvh.Zxy).Frame(-179.9999999, 0, 0).ToString());
        using var output = new MemoryStream();
        FrameWriter.Write(FrameSource.FromData(data), output, new RotationWriteOptions { Format = RotationFormat.Npz, Representation = RotationRepresentation.Euler });
        double[] rz = NpyReader.ReadArchive(output.ToArray())["local_rotations"].Doubles();
        Approx.Equal(-179.9999999, rz[2], 1e-9, "rz");
    }

    [Fact]
    public void Constructor_PartialRotationChannels_OwnOrderIsListedAxesThenMissingOnes()
    {
        string bvh = TestBvh.Root("A", (0, 0, 0), "Yrotation Xrotation", TestBvh.Joint("B", (0, 1, 0), "Zrotation", TestBvh.Joint("C", (0, 1, 0), "", TestBvh.EndSite(0, 1, 0))))
            .Frame(25, -35, 45)
            .ToString();
        string[][] rows = Rows(FrameWriter.WriteToString(FrameSource.FromData(BvhParser.ParseText(bvh)), new RotationWriteOptions { Format = RotationFormat.Csv, Representation = RotationRepresentation.Euler }));
        Assert.Equal(["A,YXZ,-35.000000,25.000000,0.000000", "B,ZXY,0.000000,0.000000,45.000000", "C,XYZ,0.000000,0.000000,0.000000"], rows.Select(r => string.Join(',', r[2], r[4], r[5], r[6], r[7])));
    }

    [Theory]
    [MemberData(nameof(DataFiles))]
    public void Write_RealFiles_WorldIsParentWorldTimesLocalAndAgreesWithWorldMatrices(string file)
    {
        var options = new RotationWriteOptions { Format = RotationFormat.Json, Space = RotationSpace.Both, Representation = RotationRepresentation.Matrix, Precision = 15 };
        using var json = JsonDocument.Parse(Stream(file, options, 0, 40));
        JsonElement root = json.RootElement;
        int[] parents = [.. root.GetProperty("parents").EnumerateArray().Select(p => p.GetInt32())];
        string[] names = [.. root.GetProperty("joints").EnumerateArray().Select(n => n.GetString()!)];
        BvhData data = BvhParser.ParseFile(TestPaths.DataFile(file));
        var kinematics = new ForwardKinematics(data.Skeleton);
        Assert.Equal(data.Skeleton.Joints.Where(j => !j.IsEndSite).Select(j => j.UniqueName), names);
        foreach (JsonElement frame in root.GetProperty("frames").EnumerateArray())
        {
            int f = frame.GetProperty("frame").GetInt32();
            Matrix4d[] expected = kinematics.ComputeWorldMatrices(data.GetFrame(f));
            Matrix4d[] local = Matrices(frame.GetProperty("local"));
            Matrix4d[] world = Matrices(frame.GetProperty("world"));
            for (int k = 0; k < names.Length; k++)
            {
                Matrix4d composed = parents[k] < 0 ? local[k] : world[parents[k]] * local[k];
                Approx.Equal(composed, world[k], 1e-9, $"{file} frame {f} {names[k]}: parent world * local vs world");
                Approx.Equal(RotationBlock(expected[data.Skeleton[names[k]].Index]), world[k], 1e-9, $"{file} frame {f} {names[k]}: world vs ComputeWorldMatrices");
            }
        }
    }

    [Theory]
    [MemberData(nameof(DataFiles))]
    public void Write_RealFilesQuaternions_AreUnitWithNonNegativeWAndMatchComputeWorldRotations(string file)
    {
        var options = new RotationWriteOptions { Format = RotationFormat.Csv, Space = RotationSpace.World, Precision = 15 };
        BvhData data = BvhParser.ParseFile(TestPaths.DataFile(file));
        var kinematics = new ForwardKinematics(data.Skeleton);
        foreach (string[] row in Rows(Stream(file, options, 0, 25)))
        {
            string what = $"{file} frame {row[0]} {row[2]}";
            double[] q = [.. row[4..].Select(v => double.Parse(v, CultureInfo.InvariantCulture))];
            Quaterniond expected = kinematics.ComputeWorldRotations(data.GetFrame(int.Parse(row[0], CultureInfo.InvariantCulture)))[data.Skeleton[row[2]].Index];
            Assert.True(q[0] >= 0.0, $"{what}: w = {q[0]}");
            Approx.Equal(1.0, Math.Sqrt(q.Sum(c => c * c)), 1e-12, $"{what} |q|");
            Assert.True(new Quaterniond(q[1], q[2], q[3], q[0]).IsSameRotation(expected, 1e-12), $"{what}: {string.Join(',', q)} vs {expected}");
        }
    }

    [Fact]
    public void Write_ReaderWithFrameRange_WritesThoseFramesLikeTheWholeTake()
    {
        BvhData data = BvhParser.ParseFile(TestPaths.DataFile("opencollar_kneel.bvh"));
        var options = new RotationWriteOptions { Format = RotationFormat.Csv, Representation = RotationRepresentation.Euler, Space = RotationSpace.Both };
        string[] whole = FrameWriter.WriteToString(FrameSource.FromData(data), options).Split('\n');
        int perFrame = 2 * data.Skeleton.Joints.Count(j => !j.IsEndSite);
        string streamed = Stream("opencollar_kneel.bvh", options, 10, 13);
        Assert.Equal([whole[0], .. whole[(1 + (10 * perFrame))..(1 + (13 * perFrame))], ""], streamed.Split('\n'));
    }

    [Fact]
    public void Constructor_SelectionWithEndSites_WritesOnlyJointsWithParentsAmongThem()
    {
        BvhData data = BvhParser.ParseText(TwoJoints);
        using var json = JsonDocument.Parse(FrameWriter.WriteToString(FrameSource.FromData(data), new RotationWriteOptions { Format = RotationFormat.Json, Nodes = NodeSelection.Parse(data.Skeleton, "hips,arm*") }));
        JsonElement root = json.RootElement;
        Assert.Equal(["Hips", "Arm"], root.GetProperty("joints").EnumerateArray().Select(j => j.GetString()));
        Assert.Equal([-1, 0], root.GetProperty("parents").EnumerateArray().Select(p => p.GetInt32()));
        Assert.Equal("quaternion", root.GetProperty("representation").GetString());
        Assert.Equal(["qw", "qx", "qy", "qz"], root.GetProperty("components").EnumerateArray().Select(c => c.GetString()));
        Assert.Equal(["local"], root.GetProperty("spaces").EnumerateArray().Select(c => c.GetString()));
        Assert.False(root.TryGetProperty("eulerOrders", out _));
        JsonElement frame = root.GetProperty("frames")[0];
        Assert.Equal(0.0, frame.GetProperty("time").GetDouble());
        Assert.False(frame.TryGetProperty("world", out _));
        Assert.Equal([0.707107, 0.707107, 0.0, 0.0], frame.GetProperty("local")[1].EnumerateArray().Select(v => v.GetDouble()));
    }

    [Fact]
    public void Constructor_OnlyEndSites_ThrowsArgumentException()
    {
        BvhData data = BvhParser.ParseText(TwoJoints);
        Assert.Throws<ArgumentException>(() => new RotationWriter(new MemoryStream(), data.Skeleton, 0.1, "x", null, NodeSelection.Parse(data.Skeleton, "Arm_End")));
    }

    [Fact]
    public void WriteFrame_TooFewRotations_ThrowsArgumentException()
    {
        BvhData data = BvhParser.ParseText(TwoJoints);
        var writer = new RotationWriter(new MemoryStream(), data.Skeleton, 0.1, "x");
        Assert.Throws<ArgumentException>(() => writer.WriteFrame(0, 0.0, new Quaterniond[2], []));
    }

    [Fact]
    public void Write_NpzToStream_HoldsEveryEntryAndTheRotationsOfForwardKinematics()
    {
        BvhData data = BvhParser.ParseFile(TestPaths.DataFile("threejs_pirouette.bvh"));
        using var output = new MemoryStream();
        FrameWriter.Write(FrameSource.FromData(data), output, new RotationWriteOptions { Format = RotationFormat.Npz });
        RotationNpzChecks.Check(data, NpyReader.ReadArchive(output.ToArray()), new RotationNpzExpectation("quaternion", "local"), "pirouette");
    }

    [Theory]
    [InlineData(RotationRepresentation.Euler, RotationSpace.Both)]
    [InlineData(RotationRepresentation.Matrix, RotationSpace.World)]
    [InlineData(RotationRepresentation.SixD, RotationSpace.Both)]
    [InlineData(RotationRepresentation.AxisAngle, RotationSpace.Local)]
    public void Write_NpzReaderWithFrameRange_WritesThoseFramesNumberedAsInTheTake(RotationRepresentation representation, RotationSpace space)
    {
        var options = new RotationWriteOptions { Format = RotationFormat.Npz, Representation = representation, Space = space };
        using var reader = BvhReader.Open(TestPaths.DataFile("opencollar_kneel.bvh"));
        using var output = new MemoryStream();
        using (var source = FrameSource.FromReader(reader, 30, 50))
        {
            Assert.Equal(20, FrameWriter.Write(source, output, options));
        }

        var expected = new RotationNpzExpectation(RotationNpzExpectation.Word(representation), space.ToString().ToLowerInvariant()) { Start = 30, End = 50 };
        RotationNpzChecks.Check(BvhParser.ParseFile(TestPaths.DataFile("opencollar_kneel.bvh")), NpyReader.ReadArchive(output.ToArray()), expected, "kneel 30:50");
    }

    [Fact]
    public void WriteFrame_Npz_RowsWaitOnDiskNotInTheOutputOrInMemory()
    {
        BvhData data = BvhParser.ParseFile(TestPaths.DataFile("opencollar_kneel.bvh"));
        var kinematics = new ForwardKinematics(data.Skeleton);
        Quaterniond[] local = kinematics.ComputeLocalRotations(data.GetFrame(12));
        Vector3d[] translations = kinematics.ComputeLocalTranslations(data.GetFrame(12));
        using var output = new MemoryStream();
        using var writer = new RotationWriter(output, data.Skeleton, data.FrameTime, "kneel", new RotationWriteOptions { Format = RotationFormat.Npz, Space = RotationSpace.Both, Representation = RotationRepresentation.Euler });
        for (int frame = 0; frame < 100; frame++)
        {
            writer.WriteFrame(frame, frame * data.FrameTime, local, translations); // warm up: buffers, lazily made objects
        }

        long head = output.Length;
        const int frames = 20_000;
        long before = GC.GetAllocatedBytesForCurrentThread();
        for (int frame = 100; frame < 100 + frames; frame++)
        {
            writer.WriteFrame(frame, frame * data.FrameTime, local, translations);
        }

        long allocated = GC.GetAllocatedBytesForCurrentThread() - before;

        // Each frame's rows are 8 + 2 * 19 * 3 * 8 + 8 + 19 * 3 * 8 = 1384 bytes; keeping them (in a list, a memory stream, the archive's
        // buffers) would allocate at least that per frame. They go to temporary files: no output, and no allocation per frame.
        Assert.Equal(head, output.Length);
        Assert.True(allocated < frames, $"{allocated} bytes allocated over {frames} frames");
        writer.Complete();
        Dictionary<string, NpyArray> npz = NpyReader.ReadArchive(output.ToArray());
        Assert.Equal([100 + frames, 19, 3], npz["world_rotations"].Shape);
        Assert.Equal(Enumerable.Range(0, 100 + frames).Select(f => (long)f), npz["frames"].Int64s());
    }

    [Fact]
    public void WriteToString_Npz_ThrowsArgumentExceptionForTheBinaryFormat()
    {
        BvhData data = BvhParser.ParseText(TwoJoints);
        var options = new RotationWriteOptions { Format = RotationFormat.Npz };
        Assert.Equal("output", Assert.Throws<ArgumentException>(() => FrameWriter.WriteToString(FrameSource.FromData(data), options)).ParamName);
        Assert.Equal("output", Assert.Throws<ArgumentException>(() => FrameWriter.Write(FrameSource.FromData(data), new StringWriter(), options)).ParamName);
    }

    private static string Stream(string file, RotationWriteOptions options, int start, int end)
    {
        using var reader = BvhReader.Open(TestPaths.DataFile(file));
        using var output = new MemoryStream();
        using var source = FrameSource.FromReader(reader, start, end);
        FrameWriter.Write(source, output, options);
        return Encoding.UTF8.GetString(output.ToArray());
    }

    private static string[][] Rows(string csv) =>
        [.. csv.Split('\n', StringSplitOptions.RemoveEmptyEntries).Skip(1).Select(l => l.Split(','))];

    private static Matrix4d[] Matrices(JsonElement rows) =>
        [.. rows.EnumerateArray().Select(r =>
        {
            double[] e = [.. r.EnumerateArray().Select(v => v.GetDouble())];
            return new Matrix4d(e[0], e[1], e[2], 0, e[3], e[4], e[5], 0, e[6], e[7], e[8], 0, 0, 0, 0, 1);
        })];

    private static Matrix4d RotationBlock(Matrix4d m) =>
        new(m[0, 0], m[0, 1], m[0, 2], 0, m[1, 0], m[1, 1], m[1, 2], 0, m[2, 0], m[2, 1], m[2, 2], 0, 0, 0, 0, 1);
}
