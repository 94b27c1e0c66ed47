using System.Text;
using BvhAnimator.ChannelTables;

namespace BvhAnimator.Tests;

/// <summary>BVH as a sink: BvhWriter's bytes from any source; a count not known in advance spilled and stated right; overflows named by the driver.</summary>
public sealed class BvhFrameSinkTests
{
    private static string Take => TestBvh.OneBone(TestBvh.PositionsZxy).Frames([1, 2, 3, 0, 0, 0], [4, 5, 6, 0, 90, 0], [7, 8, 9, 0, 0, 0], [1e308, 2, 3, 0, 0, 0], [4, 5, 6, 0, 0, 0]).ToString();

    [Theory]
    [InlineData("opencollar_kneel.bvh", 6, "\n")]
    [InlineData("pymo_AV_8Walk_Meredith_HVHA_Rep1.bvh", 3, "\r\n")]
    public void Run_ReaderIntoSink_WritesBvhWritersBytes(string name, int decimals, string newLine)
    {
        var options = new BvhWriteOptions { Precision = decimals, NewLine = newLine, Indent = "  " };
        string path = TestPaths.DataFile(name);
        byte[] expected = Encoding.UTF8.GetBytes(BvhWriter.WriteToString(BvhParser.ParseFile(path, BvhParseOptions.Default), options));
        using var reader = BvhReader.Open(path);
        using var source = FrameSource.FromReader(reader);
        using var output = new MemoryStream();
        using var sink = new BvhFrameSink(output, options);

        int frames = FramePipeline.Run(source, sink);

        Assert.Equal(reader.DeclaredFrameCount, frames);
        Assert.Equal(expected, output.ToArray());
    }

    [Fact]
    public void Run_LenientReaderEndingEarly_StatesTheFramesItGave()
    {
        string truncated = Take.Replace("Frames: 5", "Frames: 9", StringComparison.Ordinal);
        using var reader = BvhReader.Create(new MemoryStream(Encoding.UTF8.GetBytes(truncated)), "short.bvh", new BvhParseOptions { Lenient = true });
        using var source = FrameSource.FromReader(reader);
        using var output = new MemoryStream();
        using var sink = new BvhFrameSink(output);

        int frames = FramePipeline.Run(source, sink);

        Assert.Null(source.FrameCount);
        Assert.Equal(5, frames);
        string expected = BvhWriter.WriteToString(BvhParser.ParseText(Take, "short.bvh"));
        Assert.Equal(expected, Encoding.UTF8.GetString(output.ToArray()));
        Assert.Contains("\nFrames: 5\n", expected, StringComparison.Ordinal);
    }

    [Fact]
    public void Run_ChannelTableOfUnknownLength_SpillsAndWritesTheTakeReadWhole()
    {
        // 2,655 frames of 132 channels: far more text than one spill chunk.
        BvhData take = BvhParser.ParseFile(TestPaths.DataFile("perfume_A_test.bvh"), BvhParseOptions.Default);
        string table = ChannelTableWriter.WriteToString(take);
        using FrameSource source = ChannelTableReader.Open(new StringReader(table), take.Skeleton, take.FrameTime, "perfume.csv");
        using var output = new MemoryStream();
        using var sink = new BvhFrameSink(output);

        int frames = FramePipeline.Run(source, sink);

        Assert.Equal(take.FrameCount, frames);
        Assert.Equal(BvhWriter.WriteToString(ChannelTableReader.ReadText(table, take.Skeleton, take.FrameTime)), Encoding.UTF8.GetString(output.ToArray()));
    }

    [Fact]
    public void Run_EditMakesAValueInfinite_DriverNamesFileFrameJointAndChannel()
    {
        using FrameSource source = FrameSource.FromData(BvhParser.ParseText(Take, "walk.bvh"), 1).Scale(10.0);
        using var output = new MemoryStream();
        using var sink = new BvhFrameSink(output);

        BvhOverflowException e = Assert.Throws<BvhOverflowException>(() => FramePipeline.Run(source, sink));

        Assert.Equal("walk.bvh: error: frame 3, joint 'Hips': the Xposition value is not finite (it overflows a double)", e.Message);
        Assert.Equal(2, sink.FrameCount);
    }

    [Fact]
    public void Complete_SourceGivesFewerFramesThanItAnnounced_RefusesAWrongFramesLine()
    {
        BvhData data = BvhParser.ParseText(Take, "walk.bvh");
        using var output = new MemoryStream();
        using var sink = new BvhFrameSink(output);
        sink.Begin(data.Skeleton, data.FrameTime, data.SourceName, frameCount: 3);
        sink.WriteFrame(0, 0.0, data.GetFrame(0));
        sink.WriteFrame(1, 0.1, data.GetFrame(1));

        InvalidOperationException e = Assert.Throws<InvalidOperationException>(sink.Complete);

        Assert.Equal("walk.bvh: the source announced 3 frames and gave 2; the BVH file's Frames line would be wrong.", e.Message);
    }

    [Fact]
    public void Begin_NameThatWouldNotReadBack_WritesNothing()
    {
        var root = new BvhJoint("Hips{", Vector3d.Zero, [BvhChannel.XPosition]);
        var skeleton = new BvhSkeleton([root]);
        using var output = new MemoryStream();
        using var sink = new BvhFrameSink(output);

        Assert.Throws<ArgumentException>(() => sink.Begin(skeleton, 0.1, "walk.bvh", 1));

        Assert.Equal(0, output.Length);
    }
}
