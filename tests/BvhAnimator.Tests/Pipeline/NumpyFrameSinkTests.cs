using System.IO.Compression;
using BvhAnimator.Numpy;
using BvhAnimator.Rotations;

namespace BvhAnimator.Tests;

/// <summary><see cref="NumpyFrameSink"/> fed by a <see cref="FrameSource"/>: the bytes of the whole-take export, <see cref="NumpyWriteOptions"/> through <see cref="FrameWriter"/>, an overflow named once by the driver.</summary>
public sealed class NumpyFrameSinkTests
{
    private static string Walk => TestBvh.WalkingArm().ToString();

    [Theory]
    [InlineData(false)]
    [InlineData(true)]
    public void Run_EditedSource_EqualsNumpyExportOfTheEditedTake(bool archive)
    {
        BvhData data = BvhParser.ParseText(Walk, "walk.bvh");
        var options = new NumpyWriteOptions { QuaternionOrder = QuaternionOrder.Wxyz, Compression = CompressionLevel.Fastest };
        var expected = new MemoryStream();
        BvhData scaled = BvhEdit.Scale(data, 2.5);
        _ = archive ? NumpyWrites.Npz(scaled, expected, options) : NumpyWrites.Npy(scaled, expected, options);

        using FrameSource source = FrameSource.FromData(data, 0).Scale(2.5);
        var output = new MemoryStream();
        using var sink = new NumpyFrameSink(output, new NumpyWriteOptions { Archive = archive, QuaternionOrder = options.QuaternionOrder, Compression = options.Compression });

        Assert.Equal(4, FramePipeline.Run(source, sink));
        Assert.Equal(4, sink.FramesWritten);
        Assert.Equal(expected.ToArray(), output.ToArray());
    }

    [Theory]
    [InlineData(false)]
    [InlineData(true)]
    public void FrameWriterWriteFile_NumpyWriteOptions_WritesWhatTheSinkWrites(bool archive)
    {
        BvhData data = BvhParser.ParseText(Walk, "walk.bvh");
        var expected = new MemoryStream();
        using (var source = FrameSource.FromData(data))
        using (var sink = new NumpyFrameSink(expected, new NumpyWriteOptions { Archive = archive }))
        {
            Assert.Equal(4, FramePipeline.Run(source, sink));
        }

        string folder = Directory.CreateTempSubdirectory("bvhanimator-npz-").FullName;
        try
        {
            string path = Path.Combine(folder, archive ? "walk.npz" : "walk.npy");
            Assert.Equal(4, FrameWriter.WriteFile(FrameSource.FromData(data), path, new NumpyWriteOptions { Archive = archive }));
            byte[] written = File.ReadAllBytes(path);
            if (archive)
            {
                // The zip's local headers may differ with the stream (a file seeks back, a memory stream too): compare the arrays.
                Dictionary<string, NpyArray> expectedArrays = NpyReader.ReadArchive(expected.ToArray());
                Dictionary<string, NpyArray> arrays = NpyReader.ReadArchive(written);
                Assert.Equal(expectedArrays.Keys, arrays.Keys);
                Assert.All(expectedArrays, entry => Assert.Equal(entry.Value.Data, arrays[entry.Key].Data));
                Assert.Equal([4, data.Skeleton.Joints.Count, 3], arrays["positions"].Shape);
            }
            else
            {
                Assert.Equal(expected.ToArray(), written);
                Assert.Equal([4, data.Skeleton.Joints.Count, 3], NpyReader.Read(written).Shape);
            }

            Assert.Throws<ArgumentException>(() => FrameWriter.WriteToString(FrameSource.FromData(data), new NumpyWriteOptions { Archive = archive }));
        }
        finally
        {
            Directory.Delete(folder, recursive: true);
        }
    }

    [Theory]
    [InlineData(false)]
    [InlineData(true)]
    public void Run_LenientShortFile_EqualsTheTakeLoadedWhole(bool archive)
    {
        string shortFile = Walk.Replace("Frames: 4", "Frames: 9", StringComparison.Ordinal);
        BvhData data = BvhParser.ParseText(shortFile, "walk.bvh", new BvhParseOptions { Lenient = true });
        var expected = new MemoryStream();
        _ = archive ? NumpyWrites.Npz(data, expected) : NumpyWrites.Npy(data, expected);

        using var reader = BvhReader.Create(new MemoryStream(System.Text.Encoding.UTF8.GetBytes(shortFile)), "walk.bvh", new BvhParseOptions { Lenient = true });
        using var source = FrameSource.FromReader(reader);
        Assert.Null(source.FrameCount); // the rows wait in temporary files
        var output = new MemoryStream();
        using var sink = new NumpyFrameSink(output, new NumpyWriteOptions { Archive = archive });

        Assert.Equal(4, FramePipeline.Run(source, sink));
        Assert.Equal(expected.ToArray(), output.ToArray());
    }

    [Theory]
    [InlineData(false)]
    [InlineData(true)]
    public void Run_PositionOverflows_NamesTheFileAndFrameOnce(bool archive)
    {
        string overflowing = Walk.Replace("3 11 1 10 20 30 40 50 60", "1.7e308 11 1 0 0 0 0 0 0", StringComparison.Ordinal)
            .Replace("OFFSET 0 5 0", "OFFSET 1.7e308 5 0", StringComparison.Ordinal);
        BvhData data = BvhParser.ParseText(overflowing, "walk.bvh");
        using var source = FrameSource.FromData(data, 1);
        using var sink = new NumpyFrameSink(new MemoryStream(), new NumpyWriteOptions { Archive = archive });

        BvhOverflowException e = Assert.Throws<BvhOverflowException>(() => FramePipeline.Run(source, sink));

        Assert.Equal("walk.bvh: error: frame 3, joint 'Chest': the world position is not finite (it overflows a double)", e.Message);
        Assert.Equal(2, sink.FramesWritten);
    }
}
