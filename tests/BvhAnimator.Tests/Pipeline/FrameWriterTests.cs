using System.Text;
using BvhAnimator.Positions;
using BvhAnimator.Rotations;

namespace BvhAnimator.Tests;

/// <summary>The destinations written once for every format: a stream, a text writer, a file and a string give the same bytes.</summary>
public sealed class FrameWriterTests
{
    public static TheoryData<string> Outputs => ["positions-csv", "positions-json", "rotations-euler", "matrices-json", "bvh"];

    private static IFrameOutput Output(string name) => name switch
    {
        "positions-csv" => new PositionWriteOptions { Format = PositionFormat.Csv, Precision = 4 },
        "positions-json" => new PositionWriteOptions { Format = PositionFormat.Json },
        "rotations-euler" => new RotationWriteOptions { Format = RotationFormat.Csv, Representation = RotationRepresentation.Euler },
        "matrices-json" => new WorldMatrixWriteOptions { Format = MatrixFormat.Json },
        "bvh" => new BvhWriteOptions { Precision = 4, Indent = "  " },
        _ => throw new ArgumentOutOfRangeException(nameof(name)),
    };

    private static BvhData Take() => BvhParser.ParseFile(TestPaths.DataFile("opencollar_foot-top.bvh"));

    [Theory]
    [MemberData(nameof(Outputs))]
    public void Write_EveryDestination_GivesTheSameBytes(string name)
    {
        BvhData data = Take();
        var stream = new MemoryStream();
        int frames = FrameWriter.Write(FrameSource.FromData(data), stream, Output(name));
        string fromStream = Encoding.UTF8.GetString(stream.ToArray());

        var text = new StringWriter();
        FrameWriter.Write(FrameSource.FromData(data), text, Output(name));
        string fromString = FrameWriter.WriteToString(FrameSource.FromData(data), Output(name));
        string file = Path.Combine(Path.GetTempPath(), $"bvhanimator-fw-{Guid.NewGuid():N}.out");
        try
        {
            FrameWriter.WriteFile(FrameSource.FromData(data), file, Output(name));
            Assert.Equal(fromStream, File.ReadAllText(file));
        }
        finally
        {
            File.Delete(file);
        }

        Assert.Equal(data.FrameCount, frames);
        Assert.True(fromStream.Length > 100);
        Assert.Equal(fromStream, text.ToString());
        Assert.Equal(fromStream, fromString);
    }

    [Fact]
    public void WriteToString_BvhOptionsOnAnEditedSource_GivesBvhWriterBytesOfTheEditedTake()
    {
        BvhData data = Take();
        var options = new BvhWriteOptions { Precision = 3 };
        string viaSource = FrameWriter.WriteToString(FrameSource.FromData(data).Scale(2), options);
        Assert.Equal(BvhWriter.WriteToString(BvhEdit.Scale(data, 2), options), viaSource);
    }

    [Fact]
    public void WriteToString_BinaryOutput_ThrowsArgumentException()
    {
        var npz = new RotationWriteOptions { Format = RotationFormat.Npz };
        ArgumentException e = Assert.Throws<ArgumentException>(() => FrameWriter.WriteToString(FrameSource.FromData(Take()), npz));
        Assert.Equal("output", e.ParamName);
        Assert.Throws<ArgumentException>(() => FrameWriter.Write(FrameSource.FromData(Take()), new StringWriter(), npz));
    }

    [Fact]
    public void WriteFile_OverflowMidway_LeavesTheExistingFileAndNoTemporaryFile()
    {
        string folder = Path.Combine(Path.GetTempPath(), $"bvhanimator-fw-{Guid.NewGuid():N}");
        Directory.CreateDirectory(folder);
        try
        {
            string file = Path.Combine(folder, "out.csv");
            File.WriteAllText(file, "keep");
            string bvh = TestBvh.OneBone(TestBvh.PositionsZxy).Frames([0, 0, 0, 0, 0, 0], [1e308, 0, 0, 0, 0, 0]).ToString();
            BvhData data = BvhParser.ParseText(bvh, "huge.bvh");
            using FrameSource scaled = FrameSource.FromData(data).Scale(10);
            BvhOverflowException e = Assert.Throws<BvhOverflowException>(() => FrameWriter.WriteFile(scaled, file, new PositionWriteOptions()));
            Assert.Contains("huge.bvh", e.Message, StringComparison.Ordinal);
            Assert.Equal("keep", File.ReadAllText(file));
            Assert.Equal(["out.csv"], Directory.GetFileSystemEntries(folder).Select(Path.GetFileName));
        }
        finally
        {
            Directory.Delete(folder, recursive: true);
        }
    }
}
