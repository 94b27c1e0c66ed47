using System.Text;
using BvhAnimator.Internal;
using BvhAnimator.Positions;

namespace BvhAnimator.Tests;

/// <summary><see cref="SampledFrameSource"/>: the poses <see cref="PoseSampler"/> gives, as frames the driver feeds to a sink.</summary>
public sealed class SampledFrameSourceTests
{
    private static string Walk => TestBvh.WalkingArm().ToString();

    private static BvhData Data() => BvhParser.ParseText(Walk, "walk.bvh");

    [Fact]
    public void AtRate_EveryFrame_PositionsAndRotationsArePoseSamplersAtIndexOverFps()
    {
        BvhData data = Data();
        var sampler = new PoseSampler(data);
        var reference = new PoseSampler(data);
        using var source = SampledFrameSource.AtRate(sampler, 24.0, start: 2, end: 6);
        var positions = new Vector3d[sampler.NodeCount];
        var rotations = new Quaterniond[sampler.NodeCount];
        var indices = new List<int>();
        while (source.MoveNext())
        {
            indices.Add(source.Index);
            Assert.Equal(source.Index / 24.0, source.SampleTime);
            Assert.Equal(source.Index * (1.0 / 24.0), source.Time);
            source.ComputePositions(positions);
            source.ComputeLocalRotations(rotations);
            Assert.Equal(reference.SamplePositions(source.Index / 24.0), positions);
            Assert.Equal(reference.SampleLocalRotations(source.Index / 24.0), rotations);
        }

        Assert.Equal([2, 3, 4, 5], indices);
        Assert.Equal(4, source.FrameCount);
    }

    [Theory]
    [InlineData(InterpolationMode.Slerp)]
    [InlineData(InterpolationMode.Nearest)]
    public void AtRate_Values_EqualTheResampledSourcesValues(InterpolationMode interpolation)
    {
        BvhData data = Data();
        using var sampled = SampledFrameSource.AtRate(new PoseSampler(data) { Interpolation = interpolation }, 25.0);
        using FrameSource resampled = FrameSource.FromData(data).Resample(25.0, interpolation);
        Assert.Equal(resampled.FrameCount, sampled.FrameCount);
        while (resampled.MoveNext())
        {
            Assert.True(sampled.MoveNext());
            Assert.Equal(resampled.Index, sampled.Index);
            Assert.Equal(resampled.Values.ToArray(), sampled.Values.ToArray());
        }

        Assert.False(sampled.MoveNext());
    }

    [Fact]
    public void AtTimes_ThroughThePipeline_WritesTheListedTimesAndPoseSamplersPositions()
    {
        BvhData data = Data();
        double[] times = [0.25, 0.0, 0.3, 0.125];
        var sampler = new PoseSampler(data) { End = PlaybackEnd.Loop, Speed = 2.0 };
        using var source = SampledFrameSource.AtTimes(sampler, times);
        var output = new MemoryStream();

        Assert.Equal(4, FrameWriter.Write(source, output, new PositionWriteOptions { Format = PositionFormat.Csv }));

        var expectedOutput = new MemoryStream();
        var expected = BvhPositionWriter.Create(PositionFormat.Csv, expectedOutput, data.Skeleton, data.FrameTime, data.SourceName);
        var reference = new PoseSampler(data) { End = PlaybackEnd.Loop, Speed = 2.0 };
        for (int i = 0; i < times.Length; i++)
        {
            expected.WriteFrame(i, times[i], reference.SamplePositions(times[i]));
        }

        expected.Complete();
        Assert.Equal(Encoding.UTF8.GetString(expectedOutput.ToArray()), Encoding.UTF8.GetString(output.ToArray()));
    }

    [Fact]
    public void AtTimes_TimeOutsideTheTakeWithEndError_ThrowsAtThatFrame()
    {
        BvhData data = Data();
        using var source = SampledFrameSource.AtTimes(new PoseSampler(data) { End = PlaybackEnd.Error }, [0.1, 0.2, 5.0, 0.3]);
        var sink = new CountingSink(new PositionFrameSink(new MemoryStream(), new PositionWriteOptions { Format = PositionFormat.Csv }));

        Assert.Throws<ArgumentOutOfRangeException>(() => FramePipeline.Run(source, sink));

        Assert.Equal(2, source.Index);
        Assert.Equal(2, sink.Frames);
    }

    [Fact]
    public void Run_SampledPoseOverflows_NamesTheFileAndSampleOnce()
    {
        const string overflowing = """
            HIERARCHY
            ROOT Hips
            {
              OFFSET 0 0 0
              CHANNELS 3 Xposition Yposition Zposition
              End Site
              {
                OFFSET 0 1e308 0
              }
            }
            MOTION
            Frames: 2
            Frame Time: 0.1
            0 0 0
            0 1e308 0
            """;
        BvhData data = BvhParser.ParseText(overflowing, "jump.bvh");
        using var source = SampledFrameSource.AtRate(new PoseSampler(data), 20.0);
        using var sink = new PositionFrameSink(new MemoryStream(), new PositionWriteOptions { Format = PositionFormat.Csv });

        BvhOverflowException e = Assert.Throws<BvhOverflowException>(() => FramePipeline.Run(source, sink));

        Assert.Equal("jump.bvh: error: frame 2, joint 'Hips_End': the world position is not finite (it overflows a double)", e.Message);
    }

    /// <summary>Counts the frames it passes on.</summary>
    private sealed class CountingSink(IFrameSink inner) : IFrameSink
    {
        public int Frames { get; private set; }

        public void Begin(BvhSkeleton skeleton, double frameTime, string sourceName, int? frameCount) => inner.Begin(skeleton, frameTime, sourceName, frameCount);

        public void WriteFrame(int index, double time, ReadOnlySpan<double> values)
        {
            inner.WriteFrame(index, time, values);
            Frames++;
        }

        public void Complete() => inner.Complete();

        public void Dispose() => inner.Dispose();
    }
}
