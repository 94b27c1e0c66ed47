using System.Text;
using System.Text.Json;
using BvhAnimator.Internal;
using BvhAnimator.Positions;
using BvhAnimator.Rotations;

namespace BvhAnimator.Tests;

/// <summary>NodeSelection: which nodes the position and matrix writers write, and what each format then holds.</summary>
public sealed class NodeSelectionTests
{
    // Nodes: 0 Hips, 1 Spine, 2 LeftHand, 3 LeftHand_End, 4 Spine~2, 5 Spine_End.
    private static string Branchy =>
        TestBvh.Root(
                "Hips",
                (0, 0, 0),
                TestBvh.PositionsZxy,
                TestBvh.Joint("Spine", (0, 1, 0), TestBvh.Zxy, TestBvh.Joint("LeftHand", (1, 0, 0), TestBvh.Zxy, TestBvh.EndSite(0.5, 0, 0))),
                TestBvh.Joint("Spine", (0, -1, 0), TestBvh.Zxy, TestBvh.EndSite(0, -1, 0)))
            .FrameTime(0.5)
            .Frames([0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [1, 2, 3, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0])
            .ToString();

    private static BvhData Data() => BvhParser.ParseText(Branchy, "branchy.bvh");

    [Fact]
    public void Parse_GlobsInAnyCase_SelectsInHierarchyOrder()
    {
        BvhSkeleton skeleton = Data().Skeleton;
        Assert.Equal([0, 3, 5], NodeSelection.Parse(skeleton, "*END, HIPS").Indices);
        Assert.Equal([1, 4, 5], NodeSelection.Parse(skeleton, "spine*").Indices);
        Assert.Equal([2], NodeSelection.Parse(skeleton, "?eft*and").Indices);
    }

    [Fact]
    public void Parse_EndSiteAndUniqueNames_SelectThatNodeOnly()
    {
        BvhSkeleton skeleton = Data().Skeleton;
        Assert.Equal([3], NodeSelection.Parse(skeleton, "LeftHand_End").Indices);
        Assert.Equal([4], NodeSelection.Parse(skeleton, "spine~2").Indices);
        Assert.Equal([1], NodeSelection.Parse(skeleton, "Spine").Indices);
        Assert.Equal([1, 4], NodeSelection.Parse(skeleton, "Spine~?,Spine,Spine").Indices);
    }

    [Fact]
    public void Parse_Star_SelectsEveryNode()
    {
        var all = NodeSelection.Parse(Data().Skeleton, "*");
        Assert.True(all.IsAll);
        Assert.Equal([0, 1, 2, 3, 4, 5], all.Indices);
        Assert.Equal([-1, 0, 1, 2, 0, 4], all.ParentIndices);
    }

    [Fact]
    public void Parse_NoMatch_ThrowsKeyNotFoundNamingItWithSuggestion()
    {
        BvhSkeleton skeleton = Data().Skeleton;
        KeyNotFoundException e = Assert.Throws<KeyNotFoundException>(() => NodeSelection.Parse(skeleton, "Hips,LeftHnad"));
        Assert.Contains("'LeftHnad'", e.Message, StringComparison.Ordinal);
        Assert.Contains("did you mean 'LeftHand'?", e.Message, StringComparison.Ordinal);
        Assert.Contains("'Head*'", Assert.Throws<KeyNotFoundException>(() => NodeSelection.Parse(skeleton, "Head*")).Message, StringComparison.Ordinal);
    }

    [Theory]
    [InlineData("")]
    [InlineData("Hips,")]
    [InlineData("Hips, ,Spine")]
    public void Parse_EmptyPattern_ThrowsArgumentException(string patterns)
    {
        Assert.Throws<ArgumentException>(() => NodeSelection.Parse(Data().Skeleton, patterns));
    }

    [Fact]
    public void ParentIndices_Subset_NearestSelectedAncestorOrMinusOne()
    {
        BvhSkeleton skeleton = Data().Skeleton;
        var some = NodeSelection.Parse(skeleton, "Hips,LeftHand,LeftHand_End,Spine_End");
        Assert.Equal([0, 2, 3, 5], some.Indices);
        Assert.Equal([-1, 0, 1, 0], some.ParentIndices);
        Assert.Equal([-1, 0, -1], NodeSelection.Parse(skeleton, "LeftHand,LeftHand_End,Spine~2").ParentIndices);
    }

    [Fact]
    public void Create_SelectionOfAnotherSkeleton_ThrowsArgumentException()
    {
        var other = NodeSelection.All(Data().Skeleton);
        BvhData data = Data();
        Assert.Throws<ArgumentException>(() => BvhPositionWriter.Create(PositionFormat.Csv, new MemoryStream(), data.Skeleton, 0.5, "x", 6, other));
        Assert.Throws<ArgumentException>(() => new WorldMatrixWriter(new MemoryStream(), data.Skeleton, 0.5, "x", MatrixFormat.Csv, 6, other));
    }

    [Fact]
    public void WriteFrame_CsvSubset_OneRowPerSelectedNode()
    {
        Assert.Equal(
            """
            frame,time,joint,x,y,z
            0,0.000000,Hips,0.0,0.0,0.0
            0,0.000000,LeftHand_End,1.5,1.0,0.0
            1,0.500000,Hips,1.0,2.0,3.0
            1,0.500000,LeftHand_End,2.5,3.0,3.0

            """,
            Positions(PositionFormat.Csv, "lefthand_end,hips"));
    }

    [Fact]
    public void WriteFrame_WideCsvSubset_ThreeColumnsPerSelectedNode()
    {
        Assert.Equal(
            """
            frame,time,Spine~2.x,Spine~2.y,Spine~2.z,Spine_End.x,Spine_End.y,Spine_End.z
            0,0.000000,0.0,-1.0,0.0,0.0,-2.0,0.0
            1,0.500000,1.0,1.0,3.0,1.0,0.0,3.0

            """,
            Positions(PositionFormat.WideCsv, "Spine?*"));
    }

    [Fact]
    public void WriteFrame_TextSubset_PadsToTheSelectedNames()
    {
        Assert.Equal(
            """
            Frame 0 (t = 0.000000 s)
              Hips       0.0      0.0      0.0
              Spine      0.0      1.0      0.0

            Frame 1 (t = 0.500000 s)
              Hips       1.0      2.0      3.0
              Spine      1.0      3.0      3.0


            """,
            Positions(PositionFormat.Text, "Hips,Spine"));
    }

    [Fact]
    public void WriteFrame_JsonSubset_RemapsParents()
    {
        using var json = JsonDocument.Parse(Positions(PositionFormat.Json, "Hips,LeftHand,Spine_End"));
        JsonElement root = json.RootElement;
        Assert.Equal(["Hips", "LeftHand", "Spine_End"], root.GetProperty("joints").EnumerateArray().Select(j => j.GetString()));
        Assert.Equal([-1, 0, 0], root.GetProperty("parents").EnumerateArray().Select(p => p.GetInt32()));
        JsonElement frame1 = root.GetProperty("frames")[1].GetProperty("positions");
        Assert.Equal(3, frame1.GetArrayLength());
        Assert.Equal([2.0, 3.0, 3.0], frame1[1].EnumerateArray().Select(v => v.GetDouble()));
        Assert.Equal([1.0, 0.0, 3.0], frame1[2].EnumerateArray().Select(v => v.GetDouble()));
    }

    [Fact]
    public void WriteFrame_MatrixCsvSubset_OneRowPerSelectedNode()
    {
        BvhData data = Data();
        string csv = Matrices(data, MatrixFormat.Csv, NodeSelection.Parse(data.Skeleton, "spine~2"));
        Assert.Equal(
            """
            frame,time,joint,m11,m12,m13,m14,m21,m22,m23,m24,m31,m32,m33,m34,m41,m42,m43,m44
            0,0.000000,Spine~2,1.0,0.0,0.0,0.0,0.0,1.0,0.0,-1.0,0.0,0.0,1.0,0.0,0.0,0.0,0.0,1.0
            1,0.500000,Spine~2,1.0,0.0,0.0,1.0,0.0,1.0,0.0,1.0,0.0,0.0,1.0,3.0,0.0,0.0,0.0,1.0

            """,
            csv);
    }

    [Fact]
    public void WriteFrame_MatrixJsonSubset_RemapsParents()
    {
        BvhData data = Data();
        using var json = JsonDocument.Parse(Matrices(data, MatrixFormat.Json, NodeSelection.Parse(data.Skeleton, "LeftHand_End,Spine")));
        Assert.Equal(["Spine", "LeftHand_End"], json.RootElement.GetProperty("joints").EnumerateArray().Select(j => j.GetString()));
        Assert.Equal([-1, 0], json.RootElement.GetProperty("parents").EnumerateArray().Select(p => p.GetInt32()));
        Assert.Equal(2, json.RootElement.GetProperty("frames")[0].GetProperty("matrices").GetArrayLength());
    }

    [Theory]
    [InlineData(PositionFormat.Text)]
    [InlineData(PositionFormat.Csv)]
    [InlineData(PositionFormat.WideCsv)]
    [InlineData(PositionFormat.Json)]
    public void Write_EverySelected_BytesAsWithoutSelection(PositionFormat format)
    {
        Assert.Equal(Positions(format, null), Positions(format, "*"));
        BvhData data = Data();
        Assert.Equal(Matrices(data, MatrixFormat.Json, null), Matrices(data, MatrixFormat.Json, NodeSelection.All(data.Skeleton)));
        Assert.Equal(Matrices(data, MatrixFormat.Csv, null), Matrices(data, MatrixFormat.Csv, NodeSelection.Parse(data.Skeleton, "*")));
    }

    [Theory]
    [InlineData(PositionFormat.Csv)]
    [InlineData(PositionFormat.Text)]
    public void FrameWriterWrite_PositionsSubsetInParallel_SameBytesAsSequential(PositionFormat format)
    {
        string file = TestPaths.DataFile("opencollar_kneel.bvh");
        Assert.Equal(Export(file, format, 1), Export(file, format, 4));
        Assert.NotEqual(Export(file, format, 1, "*"), Export(file, format, 1));
        Assert.Equal(Export(file, format, 4, "*"), Export(file, format, 4, null));
    }

    private static byte[] Export(string file, PositionFormat format, int threads, string? patterns = "*Hand*,H?P")
    {
        using var reader = BvhReader.Open(file);
        NodeSelection? nodes = patterns is null ? null : NodeSelection.Parse(reader.Skeleton, patterns);
        using var output = new MemoryStream();
        using var source = FrameSource.FromReader(reader);
        FrameWriter.Write(source, output, new PositionWriteOptions { Format = format, Nodes = nodes }, threads);
        return output.ToArray();
    }

    private static string Positions(PositionFormat format, string? patterns)
    {
        BvhData data = Data();
        NodeSelection? nodes = patterns is null ? null : NodeSelection.Parse(data.Skeleton, patterns);
        using var output = new MemoryStream();
        var writer = BvhPositionWriter.Create(format, output, data.Skeleton, data.FrameTime, data.SourceName, 1, nodes);
        var kinematics = new ForwardKinematics(data.Skeleton);
        var positions = new Vector3d[data.Skeleton.Joints.Count];
        for (int frame = 0; frame < data.FrameCount; frame++)
        {
            kinematics.ComputePositions(data.GetFrame(frame), positions);
            writer.WriteFrame(frame, positions);
        }

        writer.Complete();
        return Encoding.UTF8.GetString(output.ToArray());
    }

    private static string Matrices(BvhData data, MatrixFormat format, NodeSelection? nodes)
    {
        using var output = new MemoryStream();
        var writer = new WorldMatrixWriter(output, data.Skeleton, data.FrameTime, data.SourceName, format, 1, nodes);
        var kinematics = new ForwardKinematics(data.Skeleton);
        var world = new Matrix4d[data.Skeleton.Joints.Count];
        for (int frame = 0; frame < data.FrameCount; frame++)
        {
            kinematics.ComputeWorldMatrices(data.GetFrame(frame), world);
            writer.WriteFrame(frame, frame * data.FrameTime, world);
        }

        writer.Complete();
        return Encoding.UTF8.GetString(output.ToArray());
    }
}
