using System.Text;
using BvhAnimator.Gltf;

namespace BvhAnimator.Tests;

/// <summary>glTF as a sink: GltfWriter's bytes from an edited source; an edit that overflows a translation named by the driver.</summary>
public sealed class GltfFrameSinkTests
{
    private static string Take => TestBvh.OneBone(TestBvh.PositionsZxy).Frames([1, 2, 3, 0, 0, 0], [4, 5, 6, 0, 90, 0], [7, 8, 9, 0, 0, 0], [1e308, 2, 3, 0, 0, 0]).ToString();

    [Theory]
    [InlineData(GltfFormat.Binary)]
    [InlineData(GltfFormat.Embedded)]
    public void Run_EditedReaderIntoSink_WritesGltfWritersBytesForTheEditedTake(GltfFormat format)
    {
        var options = new GltfWriteOptions { Format = format };
        string path = TestPaths.DataFile("opencollar_kneel.bvh");
        BvhData edited = BvhEdit.Scale(BvhEdit.ChangeRotationOrder(BvhEdit.Slice(BvhParser.ParseFile(path, BvhParseOptions.Default), 5, 40), EulerOrder.XYZ), 0.01);
        using var expected = new MemoryStream();
        GltfWriter.Write(edited, expected, options);
        using var reader = BvhReader.Open(path);
        using FrameSource source = FrameSource.FromReader(reader, 5, 40).ChangeRotationOrder(EulerOrder.XYZ).Scale(0.01);
        using var writer = new GltfStreamWriter(source.Skeleton, source.FrameTime, source.SourceName, options);
        using var output = new MemoryStream();

        int frames = FramePipeline.Run(source, new GltfFrameSink(writer, output));

        Assert.Equal(35, frames);
        Assert.Equal(expected.ToArray(), output.ToArray());
    }

    [Fact]
    public void Write_TakeWhoseTranslationAnEditMadeInfinite_NamesFileFrameAndJoint()
    {
        BvhData scaled = BvhEdit.Scale(BvhParser.ParseText(Take, "walk.bvh"), 10.0);
        using var output = new MemoryStream();

        BvhOverflowException e = Assert.Throws<BvhOverflowException>(() => GltfWriter.Write(scaled, output));

        Assert.Equal("walk.bvh: error: frame 3, joint 'Hips': the local translation is not finite (it overflows a double)", e.Message);
        Assert.Equal(0, output.Length);
    }

    [Fact]
    public void Run_SourceFromFrameOneOverflowing_DriverNamesTheSourcesFrame()
    {
        using FrameSource source = FrameSource.FromData(BvhParser.ParseText(Take, "walk.bvh"), 1).Scale(10.0);
        using var writer = new GltfStreamWriter(source.Skeleton, source.FrameTime, source.SourceName);
        using var output = new MemoryStream();

        BvhOverflowException e = Assert.Throws<BvhOverflowException>(() => FramePipeline.Run(source, new GltfFrameSink(writer, output)));

        Assert.Equal(("walk.bvh", 3, "Hips"), (e.SourceName, e.Frame, e.JointName));
        Assert.Equal(2, writer.FrameCount);
        Assert.Equal(0, output.Length);
    }

    [Fact]
    public void Begin_WriterMadeForAnotherFrameTime_IsRefused()
    {
        using FrameSource source = FrameSource.FromData(BvhParser.ParseText(Take, "walk.bvh")).Resample(30.0);
        using var writer = new GltfStreamWriter(source.Skeleton, 0.1, source.SourceName);

        ArgumentException e = Assert.Throws<ArgumentException>(() => FramePipeline.Run(source, new GltfFrameSink(writer, Stream.Null)));

        Assert.Equal("frameTime", e.ParamName);
    }

    [Fact]
    public void Complete_GivenCompletion_WritesTheSeparateBufferThroughIt()
    {
        BvhData data = BvhParser.ParseFile(TestPaths.DataFile("opencollar_foot-top.bvh"), BvhParseOptions.Default);
        using var expectedJson = new MemoryStream();
        using var expectedBin = new MemoryStream();
        GltfWriter.Write(data, expectedJson, expectedBin, "foot.bin");
        using var source = FrameSource.FromData(data);
        using var writer = new GltfStreamWriter(data.Skeleton, data.FrameTime, data.SourceName, new GltfWriteOptions { Format = GltfFormat.SeparateBuffer });
        using var json = new MemoryStream();
        using var bin = new MemoryStream();

        FramePipeline.Run(source, new GltfFrameSink(writer, w => w.Complete(json, bin, "foot.bin")));

        Assert.Equal(Encoding.UTF8.GetString(expectedJson.ToArray()), Encoding.UTF8.GetString(json.ToArray()));
        Assert.Equal(expectedBin.ToArray(), bin.ToArray());
    }
}
