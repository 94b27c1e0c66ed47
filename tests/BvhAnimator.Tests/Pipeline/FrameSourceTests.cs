using System.Text;

namespace BvhAnimator.Tests;

/// <summary>The frame source from each origin: a reader (range, trailer check), a take, a resampler and the per-frame edits.</summary>
public sealed class FrameSourceTests
{
    private static string Take =>
        TestBvh.Root("Hips", (1, 2, 3), TestBvh.PositionsZxy, TestBvh.Joint("Spine", (0, 10, 0), TestBvh.Xyz, TestBvh.EndSite(0, 5, 0)))
            .FrameTime(0.25)
            .Frames([0, 0, 0, 0, 0, 0, 0, 0, 0], [1, 2, 3, 10, 20, 30, 5, 6, 7], [2, 4, 6, 20, 40, 60, 10, 12, 14], [3, 6, 9, 30, 60, 90, 15, 18, 21])
            .ToString();

    [Fact]
    public void FromReader_Range_GivesTheFileIndicesTimesAndValues()
    {
        using BvhReader reader = Reader(Take);
        BvhData whole = BvhParser.ParseText(Take, "x.bvh");
        using var source = FrameSource.FromReader(reader, 1, 3);

        Assert.Equal(2, source.FrameCount);
        Assert.Equal(-1, source.Index);
        Assert.Same(reader.Skeleton, source.Skeleton);
        Assert.Equal(("x.bvh", 0.25), (source.SourceName, source.FrameTime));
        var seen = new List<(int, double, double[])>();
        while (source.MoveNext())
        {
            seen.Add((source.Index, source.Time, source.Values.ToArray()));
        }

        Assert.Equal([1, 2], seen.Select(s => s.Item1));
        Assert.Equal([0.25, 0.5], seen.Select(s => s.Item2));
        Assert.Equal(whole.GetFrame(1).ToArray(), seen[0].Item3);
        Assert.Equal(whole.GetFrame(2).ToArray(), seen[1].Item3);
        Assert.False(source.MoveNext());
    }

    [Fact]
    public void FromReader_RangeEndsAtTheLastFrame_WarnsAboutLinesAfterTheFrames()
    {
        using BvhReader reader = Reader(Take + "junk\nmore junk\n");
        using var source = FrameSource.FromReader(reader, 2, 4); // stops at its end: the reader itself never looks past frame 3

        while (source.MoveNext())
        {
        }

        BvhWarning warning = Assert.Single(reader.Warnings);
        Assert.Contains("2 more lines after the 4 frames", warning.Message, StringComparison.Ordinal);
    }

    [Fact]
    public void FromReader_RangeEndsBeforeTheLastFrame_LeavesTheRestUnread()
    {
        using BvhReader reader = Reader(Take + "junk\n");
        using var source = FrameSource.FromReader(reader, 0, 2);

        while (source.MoveNext())
        {
        }

        Assert.Empty(reader.Warnings);
        Assert.Equal(2, reader.FramesRead);
    }

    [Fact]
    public void FromReader_LenientReader_HasNoFrameCountAndCannotBeResampled()
    {
        using var reader = BvhReader.Create(new MemoryStream(Encoding.UTF8.GetBytes(Take)), "x.bvh", new BvhParseOptions { Lenient = true });
        using var source = FrameSource.FromReader(reader);

        Assert.Null(source.FrameCount);
        Assert.Throws<InvalidOperationException>(() => source.Resample(30.0));
    }

    [Fact]
    public void FromData_Range_ClampsToTheTake()
    {
        BvhData data = BvhParser.ParseText(Take, "x.bvh");
        using var source = FrameSource.FromData(data, 2, 99);

        Assert.Equal(2, source.FrameCount);
        Assert.True(source.MoveNext());
        Assert.Equal((2, 0.5), (source.Index, source.Time));
        Assert.Equal(data.GetFrame(2).ToArray(), source.Values.ToArray());
        Assert.True(source.MoveNext());
        Assert.Equal(3, source.Index);
        Assert.False(source.MoveNext());
    }

    [Theory]
    [InlineData(InterpolationMode.Slerp)]
    [InlineData(InterpolationMode.Nearest)]
    public void Resample_Reader_GivesBvhEditResampleValues(InterpolationMode interpolation)
    {
        BvhData data = BvhParser.ParseText(Take, "x.bvh");
        BvhData expected = BvhEdit.Resample(data, 7.0, interpolation);
        using BvhReader reader = Reader(Take + "junk\n");
        using FrameSource source = FrameSource.FromReader(reader).Resample(7.0, interpolation);

        Assert.Equal(expected.FrameCount, source.FrameCount);
        Assert.Equal(expected.FrameTime, source.FrameTime);
        Assert.Equal(expected.Motion.ToArray(), Collect(source));
        Assert.Single(reader.Warnings); // every input frame was read, so the trailer was checked
    }

    [Fact]
    public void Edits_Chained_GiveBvhEditValuesAndSkeleton()
    {
        BvhData data = BvhParser.ParseText(Take, "x.bvh");
        BvhData expected = BvhEdit.ConvertTranslation(
            BvhEdit.Scale(BvhEdit.ChangeRotationOrder(BvhEdit.ChangeBasis(data, BvhEdit.YUpToZUp, BvhTranslationMode.Add), EulerOrder.YXZ), 0.01),
            BvhTranslationMode.Replace,
            BvhTranslationMode.Add);
        using FrameSource source = FrameSource.FromData(data)
            .ChangeBasis(BvhEdit.YUpToZUp, BvhTranslationMode.Add)
            .ChangeRotationOrder(EulerOrder.YXZ)
            .Scale(0.01)
            .ConvertTranslation(BvhTranslationMode.Replace, BvhTranslationMode.Add);

        Assert.Equal(expected.Skeleton.Joints.Select(j => (j.Name, j.Offset, string.Join(' ', j.Channels))), source.Skeleton.Joints.Select(j => (j.Name, j.Offset, string.Join(' ', j.Channels))));
        Assert.Equal(expected.Motion.ToArray(), Collect(source));
    }

    [Fact]
    public void Edit_StartedSource_ThrowsInvalidOperationException()
    {
        using var source = FrameSource.FromData(BvhParser.ParseText(Take, "x.bvh"));
        source.MoveNext();

        Assert.Throws<InvalidOperationException>(() => source.Scale(2.0));
    }

    private static BvhReader Reader(string text) => BvhReader.Create(new MemoryStream(Encoding.UTF8.GetBytes(text)), "x.bvh");

    private static double[] Collect(FrameSource source)
    {
        var values = new List<double>();
        int expected = 0;
        while (source.MoveNext())
        {
            Assert.Equal(expected++, source.Index);
            values.AddRange(source.Values.ToArray());
        }

        return [.. values];
    }
}
