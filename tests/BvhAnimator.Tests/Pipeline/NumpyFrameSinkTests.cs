using System.IO.Compression;
using BvhAnimator.Numpy;
using BvhAnimator.Rotations;

namespace BvhAnimator.Tests;

/// <summary><see cref="NumpyFrameSink"/> fed by a <see cref="FrameSource"/>: the bytes of <see cref="NumpyExport"/>, an overflow named once by the driver.</summary>
public sealed class NumpyFrameSinkTests
{
    private static string Walk => TestBvh.WalkingArm().ToString();

    [Theory]
    [InlineData(false)]
    [InlineData(true)]
    public void Run_EditedSource_EqualsNumpyExportOfTheEditedTake(bool archive)
    {
        BvhData data = BvhParser.ParseText(Walk, "walk.bvh");
        var options = new NumpyExportOptions { QuaternionOrder = QuaternionOrder.Wxyz, Compression = CompressionLevel.Fastest };
        var expected = new MemoryStream();
        BvhData scaled = BvhEdit.Scale(data, 2.5);
        _ = archive ? NumpyExport.WriteArchive(scaled, expected, options) : NumpyExport.WritePositions(scaled, expected, options);

        using FrameSource source = FrameSource.FromData(data, 0).Scale(2.5);
        var output = new MemoryStream();
        using var sink = new NumpyFrameSink(output, archive, options);

        Assert.Equal(4, FramePipeline.Run(source, sink));
        Assert.Equal(4, sink.FramesWritten);
        Assert.Equal(expected.ToArray(), output.ToArray());
    }

    [Theory]
    [InlineData(false)]
    [InlineData(true)]
    public void WriteArchiveAndPositions_SampledSource_EqualTheWholeTakeWithFps(bool archive)
    {
        BvhData data = BvhParser.ParseText(Walk, "walk.bvh");
        var options = new NumpyExportOptions { Fps = 24.0, Interpolation = InterpolationMode.Slerp };
        var expected = new MemoryStream();
        _ = archive ? NumpyExport.WriteArchive(data, expected, options) : NumpyExport.WritePositions(data, expected, options);

        using var source = SampledFrameSource.AtRate(new PoseSampler(data), 24.0);
        var output = new MemoryStream();
        int written = archive ? NumpyExport.WriteArchive(source, output, options) : NumpyExport.WritePositions(source, output, options);

        Assert.Equal(5, written);
        Assert.Equal(expected.ToArray(), output.ToArray());
    }

    [Theory]
    [InlineData(false)]
    [InlineData(true)]
    public void Run_LenientShortFile_EqualsTheTakeLoadedWhole(bool archive)
    {
        string shortFile = Walk.Replace("Frames: 4", "Frames: 9", StringComparison.Ordinal);
        BvhData data = BvhParser.ParseText(shortFile, "walk.bvh", new BvhParseOptions { Lenient = true });
        var expected = new MemoryStream();
        _ = archive ? NumpyExport.WriteArchive(data, expected) : NumpyExport.WritePositions(data, expected);

        using var reader = BvhReader.Create(new MemoryStream(System.Text.Encoding.UTF8.GetBytes(shortFile)), "walk.bvh", new BvhParseOptions { Lenient = true });
        using var source = FrameSource.FromReader(reader);
        Assert.Null(source.FrameCount); // the rows wait in temporary files
        var output = new MemoryStream();
        using var sink = new NumpyFrameSink(output, archive);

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
        using var sink = new NumpyFrameSink(new MemoryStream(), archive);

        BvhOverflowException e = Assert.Throws<BvhOverflowException>(() => FramePipeline.Run(source, sink));

        Assert.Equal("walk.bvh: error: frame 3, joint 'Chest': the world position is not finite (it overflows a double)", e.Message);
        Assert.Equal(2, sink.FramesWritten);
    }
}
