using System.Text;
using BvhAnimator.Internal;
using BvhAnimator.Positions;
using BvhAnimator.Rotations;

namespace BvhAnimator.Tests;

/// <summary>The whole-take entry points every writer shares: Stream, TextWriter, WriteFile and WriteToString give the same text.</summary>
public sealed class OutputTargetTests
{
    /// <summary>A root with its translation and a Z rotation, and an End Site one unit up; the root's OFFSET tells Replace from Add.</summary>
    private static string Small =>
        TestBvh.Root("Hips", (10, 0, 0), TestBvh.Positions + " Zrotation", TestBvh.EndSite(0, 1, 0))
            .FrameTime(0.5)
            .Frames([1, 2, 3, 0], [0, 0, 0, 90])
            .ToString();

    public static TheoryData<string> Writers =>
        ["bvh", "positions-text", "positions-csv", "positions-widecsv", "positions-json", "matrices-csv", "matrices-json"];

    [Theory]
    [MemberData(nameof(Writers))]
    public void Write_TextWriter_GivesTheStreamsText(string writer)
    {
        BvhData data = BvhParser.ParseText(Small, "small.bvh");
        string expected = Encoding.UTF8.GetString(ToStream(writer, data));
        using var text = new StringWriter();

        ToTextWriter(writer, data, text);

        Assert.Equal(expected, text.ToString());
        Assert.NotEmpty(expected);
    }

    [Theory]
    [MemberData(nameof(Writers))]
    public void WriteToString_AnyWriter_GivesTheStreamsText(string writer)
    {
        BvhData data = BvhParser.ParseText(Small, "small.bvh");

        Assert.Equal(Encoding.UTF8.GetString(ToStream(writer, data)), ToText(writer, data));
    }

    [Theory]
    [MemberData(nameof(Writers))]
    public void WriteFile_AnyWriter_WritesTheStreamsBytesAndNoTemporaryFile(string writer)
    {
        BvhData data = BvhParser.ParseText(Small, "small.bvh");
        string folder = Directory.CreateTempSubdirectory("bvh-targets-").FullName;
        try
        {
            string path = Path.Combine(folder, "out.txt");
            File.WriteAllText(path, "old");

            ToFile(writer, data, path);

            Assert.Equal(ToStream(writer, data), File.ReadAllBytes(path));
            Assert.Equal([path], Directory.EnumerateFileSystemEntries(folder));
        }
        finally
        {
            Directory.Delete(folder, recursive: true);
        }
    }

    [Fact]
    public void PositionExportWriteToString_CsvTwoDecimals_HandComputedPositions()
    {
        BvhData data = BvhParser.ParseText(Small, "small.bvh");

        string text = FrameWriter.WriteToString(FrameSource.FromData(data), new PositionWriteOptions { Format = PositionFormat.Csv, Precision = 2 });

        // Replace: the root sits at its channels; frame 1 turns (0, 1, 0) by 90 degrees about Z to (-1, 0, 0).
        Assert.Equal(
            """
            frame,time,joint,x,y,z
            0,0.000000,Hips,1.00,2.00,3.00
            0,0.000000,Hips_End,1.00,3.00,3.00
            1,0.500000,Hips,0.00,0.00,0.00
            1,0.500000,Hips_End,-1.00,0.00,0.00

            """.ReplaceLineEndings("\n"),
            text);
    }

    [Fact]
    public void PositionExportWriteToString_AddMode_AddsTheRootOffset()
    {
        BvhData data = BvhParser.ParseText(Small, "small.bvh");
        var options = new PositionWriteOptions { Format = PositionFormat.WideCsv, Precision = 1, TranslationMode = BvhTranslationMode.Add };

        string text = FrameWriter.WriteToString(FrameSource.FromData(data), options);

        Assert.Equal(
            """
            frame,time,Hips.x,Hips.y,Hips.z,Hips_End.x,Hips_End.y,Hips_End.z
            0,0.000000,11.0,2.0,3.0,11.0,3.0,3.0
            1,0.500000,10.0,0.0,0.0,9.0,0.0,0.0

            """.ReplaceLineEndings("\n"),
            text);
    }

    [Fact]
    public void PositionExportWrite_Defaults_AreTextWithSixDecimals()
    {
        BvhData data = BvhParser.ParseText(Small, "small.bvh");
        using var expected = new MemoryStream();
        var writer = BvhPositionWriter.Create(PositionFormat.Text, expected, data, 6);
        var kinematics = new ForwardKinematics(data.Skeleton);
        var positions = new Vector3d[2];
        for (int frame = 0; frame < data.FrameCount; frame++)
        {
            kinematics.ComputePositions(data.GetFrame(frame), positions);
            writer.WriteFrame(frame, positions);
        }

        writer.Complete();

        Assert.Equal(Encoding.UTF8.GetString(expected.ToArray()), FrameWriter.WriteToString(FrameSource.FromData(data), new PositionWriteOptions()));
        Assert.StartsWith("Frame 0 (t = 0.000000 s)\n  Hips          1.000000      2.000000      3.000000\n", FrameWriter.WriteToString(FrameSource.FromData(data), new PositionWriteOptions()), StringComparison.Ordinal);
    }

    [Fact]
    public void WorldMatrixWriterWriteToString_CsvOneDecimal_HandComputedMatrices()
    {
        BvhData data = BvhParser.ParseText(Small, "small.bvh");

        string[] rows = FrameWriter.WriteToString(FrameSource.FromData(data), new WorldMatrixWriteOptions { Precision = 1 }).Split('\n');

        // Frame 0: no rotation, so M' of Hips is the translation (1, 2, 3) in the last column.
        Assert.Equal("0,0.000000,Hips,1.0,0.0,0.0,1.0,0.0,1.0,0.0,2.0,0.0,0.0,1.0,3.0,0.0,0.0,0.0,1.0", rows[1]);
        // Frame 1: 90 degrees about Z: the columns are (0, 1, 0) and (-1, 0, 0); the End Site sits at (-1, 0, 0).
        Assert.Equal("1,0.500000,Hips,0.0,-1.0,0.0,0.0,1.0,0.0,0.0,0.0,0.0,0.0,1.0,0.0,0.0,0.0,0.0,1.0", rows[3]);
        Assert.Equal("1,0.500000,Hips_End,0.0,-1.0,0.0,-1.0,1.0,0.0,0.0,0.0,0.0,0.0,1.0,0.0,0.0,0.0,0.0,1.0", rows[4]);
    }

    [Fact]
    public void WorldMatrixWriterWriteToString_JsonAddMode_StartsWithTheTakeAndAddsTheOffset()
    {
        BvhData data = BvhParser.ParseText(Small, "small.bvh");
        var options = new WorldMatrixWriteOptions { Format = MatrixFormat.Json, Precision = 3, TranslationMode = BvhTranslationMode.Add };

        string json = FrameWriter.WriteToString(FrameSource.FromData(data), options);

        Assert.StartsWith("""{"source":"small.bvh","frameTime":0.5,"joints":["Hips","Hips_End"],"parents":[-1,0],"frames":[{"frame":0,"time":0,"matrices":[[1,0,0,11,""", json, StringComparison.Ordinal);
        Assert.EndsWith("]]}]}\n", json, StringComparison.Ordinal);
    }

    [Fact]
    public void MotionWriteOptions_OutOfRange_Throw()
    {
        Assert.Throws<ArgumentOutOfRangeException>(() => new PositionWriteOptions { Precision = 16 });
        Assert.Throws<ArgumentOutOfRangeException>(() => new WorldMatrixWriteOptions { Precision = -1 });
        Assert.Throws<ArgumentOutOfRangeException>(() => new PositionWriteOptions { Format = (PositionFormat)9 });
        Assert.Throws<ArgumentOutOfRangeException>(() => new WorldMatrixWriteOptions { Format = (MatrixFormat)9 });
        Assert.Throws<ArgumentOutOfRangeException>(() => new PositionWriteOptions { TranslationMode = (BvhTranslationMode)9 });
    }

    [Fact]
    public void WorldMatrixWriter_UndefinedFormat_ThrowsArgumentOutOfRange()
    {
        BvhData data = BvhParser.ParseText(Small, "small.bvh");

        Assert.Throws<ArgumentOutOfRangeException>(() => new WorldMatrixWriter(new MemoryStream(), data.Skeleton, 0.5, "x", (MatrixFormat)2));
    }

    [Fact]
    public void PositionExportWriteFile_OverflowingTake_LeavesTheOldFile()
    {
        string overflowing = Small.Replace("OFFSET 10 0 0", "OFFSET 1.7e308 0 0", StringComparison.Ordinal).Replace("0 0 0 90", "1.7e308 0 0 0", StringComparison.Ordinal);
        BvhData data = BvhParser.ParseText(overflowing, "small.bvh");
        var options = new PositionWriteOptions { TranslationMode = BvhTranslationMode.Add };
        string folder = Directory.CreateTempSubdirectory("bvh-targets-").FullName;
        try
        {
            string path = Path.Combine(folder, "out.txt");
            File.WriteAllText(path, "old");

            BvhOverflowException e = Assert.Throws<BvhOverflowException>(() => FrameWriter.WriteFile(FrameSource.FromData(data), path, options));

            Assert.Contains("frame 1", e.Message, StringComparison.Ordinal);

            Assert.Equal("old", File.ReadAllText(path));
            Assert.Equal([path], Directory.EnumerateFileSystemEntries(folder));
        }
        finally
        {
            Directory.Delete(folder, recursive: true);
        }
    }

    [Fact]
    public void TextWriterStream_CharacterSplitAcrossWrites_IsDecodedWhole()
    {
        byte[] bytes = Encoding.UTF8.GetBytes("Ä€😀x");
        using var text = new StringWriter();
        using var stream = new TextWriterStream(text);

        foreach (byte b in bytes)
        {
            stream.Write([b]);
        }

        Assert.Equal("Ä€😀x", text.ToString());
    }

    [Fact]
    public void TextWriterStream_WriteLongerThanItsBuffer_WritesEverything()
    {
        string expected = string.Concat(Enumerable.Repeat("Ärm ", 5000));
        using var text = new StringWriter();
        using var stream = new TextWriterStream(text);

        stream.Write(Encoding.UTF8.GetBytes(expected));

        Assert.Equal(expected, text.ToString());
    }

    private static byte[] ToStream(string writer, BvhData data)
    {
        using var stream = new MemoryStream();
        switch (writer)
        {
            case "bvh": BvhWriter.Write(data, stream); break;
            case "matrices-csv" or "matrices-json": FrameWriter.Write(FrameSource.FromData(data), stream, MatrixOptions(writer)); break;
            default: FrameWriter.Write(FrameSource.FromData(data), stream, PositionOptions(writer)); break;
        }

        return stream.ToArray();
    }

    private static void ToTextWriter(string writer, BvhData data, TextWriter destination)
    {
        switch (writer)
        {
            case "bvh": BvhWriter.Write(data, destination); break;
            case "matrices-csv" or "matrices-json": FrameWriter.Write(FrameSource.FromData(data), destination, MatrixOptions(writer)); break;
            default: FrameWriter.Write(FrameSource.FromData(data), destination, PositionOptions(writer)); break;
        }
    }

    private static void ToFile(string writer, BvhData data, string path)
    {
        switch (writer)
        {
            case "bvh": BvhWriter.WriteFile(data, path); break;
            case "matrices-csv" or "matrices-json": FrameWriter.WriteFile(FrameSource.FromData(data), path, MatrixOptions(writer)); break;
            default: FrameWriter.WriteFile(FrameSource.FromData(data), path, PositionOptions(writer)); break;
        }
    }

    private static string ToText(string writer, BvhData data) => writer switch
    {
        "bvh" => BvhWriter.WriteToString(data),
        "matrices-csv" or "matrices-json" => FrameWriter.WriteToString(FrameSource.FromData(data), MatrixOptions(writer)),
        _ => FrameWriter.WriteToString(FrameSource.FromData(data), PositionOptions(writer)),
    };

    private static PositionWriteOptions PositionOptions(string writer) => new()
    {
        Precision = 3,
        Format = writer switch
        {
            "positions-csv" => PositionFormat.Csv,
            "positions-widecsv" => PositionFormat.WideCsv,
            "positions-json" => PositionFormat.Json,
            _ => PositionFormat.Text,
        },
    };

    private static WorldMatrixWriteOptions MatrixOptions(string writer) =>
        new() { Format = writer == "matrices-json" ? MatrixFormat.Json : MatrixFormat.Csv, Precision = 3 };
}
