using System.Text;
using BvhAnimator.ChannelTables;

namespace BvhAnimator.Tests;

/// <summary>A channel table as a frame source: ChannelTableReader's frames, one row at a time, numbered from 0; a bad row after the good ones.</summary>
public sealed class ChannelTableSourceTests
{
    [Fact]
    public void Open_TableOfASlice_GivesReadsFramesNumberedFromZero()
    {
        // Rows numbered 10 to 29, as `channels --frames 10:30` writes them.
        BvhData take = BvhParser.ParseFile(TestPaths.DataFile("opencollar_kneel.bvh"), BvhParseOptions.Default);
        using var text = new MemoryStream();
        using (var slice = FrameSource.FromData(take, 10, 30))
        {
            FramePipeline.Run(slice, new ChannelTableFrameSink(new ChannelTableWriter(text, take.Skeleton, take.FrameTime)));
        }

        string table = Encoding.UTF8.GetString(text.ToArray());
        Assert.StartsWith("10,", table.Split('\n')[1], StringComparison.Ordinal);
        BvhData expected = ChannelTableReader.ReadText(table, take.Skeleton, take.FrameTime, "kneel.csv");
        using FrameSource source = ChannelTableReader.Open(new StringReader(table), take.Skeleton, take.FrameTime, "kneel.csv");

        Assert.Null(source.FrameCount);
        var indices = new List<int>();
        while (source.MoveNext())
        {
            indices.Add(source.Index);
            Assert.Equal(expected.GetFrame(source.Index).ToArray(), source.Values.ToArray());
        }

        Assert.Equal(Enumerable.Range(0, 20), indices);
        Assert.Equal(("kneel.csv", take.FrameTime), (source.SourceName, source.FrameTime));
    }

    [Fact]
    public void Open_BadRowAfterGoodOnes_GivesThemThenReadsError()
    {
        BvhData take = BvhEdit.Slice(BvhParser.ParseFile(TestPaths.DataFile("opencollar_kneel.bvh"), BvhParseOptions.Default), 0, 5);
        string[] lines = ChannelTableWriter.WriteToString(take).Split('\n');
        lines[4] = lines[4].Replace(",", ",x", StringComparison.Ordinal); // the row of frame 3
        string table = string.Join('\n', lines);
        BvhFormatException whole = Assert.Throws<BvhFormatException>(() => ChannelTableReader.ReadText(table, take.Skeleton, take.FrameTime, "t.csv"));
        using FrameSource source = ChannelTableReader.Open(new StringReader(table), take.Skeleton, take.FrameTime, "t.csv");

        int given = 0;
        BvhFormatException streamed = Assert.Throws<BvhFormatException>(() =>
        {
            while (source.MoveNext())
            {
                given++;
            }
        });

        Assert.Equal(3, given);
        Assert.Equal(whole.Message, streamed.Message);
    }

    [Fact]
    public void OpenFile_HeaderOfAnotherHierarchy_FailsBeforeAnyFrame()
    {
        BvhData other = BvhParser.ParseFile(TestPaths.DataFile("threejs_pirouette.bvh"), BvhParseOptions.Default);
        BvhData foot = BvhParser.ParseFile(TestPaths.DataFile("opencollar_foot-top.bvh"), BvhParseOptions.Default);
        string path = Path.Combine(Path.GetTempPath(), $"bvhanimator-table-{Guid.NewGuid():N}.csv");
        try
        {
            ChannelTableWriter.WriteFile(foot, path);
            BvhFormatException expected = Assert.Throws<BvhFormatException>(() => ChannelTableReader.ReadFile(path, other.Skeleton, 0.1));

            BvhFormatException e = Assert.Throws<BvhFormatException>(() => ChannelTableReader.OpenFile(path, other.Skeleton, 0.1));

            Assert.Equal(expected.Message, e.Message);
        }
        finally
        {
            File.Delete(path);
        }
    }
}
