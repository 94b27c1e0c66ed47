using BvhAnimator.Internal;

namespace BvhAnimator.Tests;

/// <summary>The one time-to-frame rule: snapping, clamping, looping, the frames around a time and the resampled count.</summary>
public sealed class FrameTimingTests
{
    [Fact]
    public void FrameAt_TimeJustOffAFrame_SnapsToIt()
    {
        // 0.3 / 0.1 is 2.9999999999999996 in doubles.
        Assert.Equal(3.0, FrameTiming.FrameAt(0.3, 0.1, 5, 1.0, PlaybackEnd.Clamp));
        Assert.Equal(2.5, FrameTiming.FrameAt(0.5, 0.2, 5, 1.0, PlaybackEnd.Clamp));
    }

    [Fact]
    public void FrameAt_OutsideTake_ClampsLoopsOrThrows()
    {
        Assert.Equal(4.0, FrameTiming.FrameAt(9.0, 0.1, 5, 1.0, PlaybackEnd.Clamp));
        Assert.Equal(0.0, FrameTiming.FrameAt(-1.0, 0.1, 5, 1.0, PlaybackEnd.Clamp));
        Approx.Equal(4.5, FrameTiming.FrameAt(-0.05, 0.1, 5, 1.0, PlaybackEnd.Loop), 1e-9, "loop before the start");
        Approx.Equal(1.0, FrameTiming.FrameAt(0.6, 0.1, 5, 1.0, PlaybackEnd.Loop), 1e-9, "loop after the end");
        Assert.Throws<ArgumentOutOfRangeException>(() => FrameTiming.FrameAt(0.41, 0.1, 5, 1.0, PlaybackEnd.Error));
    }

    [Fact]
    public void FrameAt_DoubleSpeed_HalvesTheTime()
    {
        Assert.Equal(4.0, FrameTiming.FrameAt(0.2, 0.1, 5, 2.0, PlaybackEnd.Error));
    }

    [Fact]
    public void Bracket_LastFrame_NextIsItselfOrFirstWhenLooping()
    {
        Assert.Equal((1, 2, 0.25), FrameTiming.Bracket(1.25, 5, loop: false));
        Assert.Equal((4, 4, 0.5), FrameTiming.Bracket(4.5, 5, loop: false));
        Assert.Equal((4, 0, 0.5), FrameTiming.Bracket(4.5, 5, loop: true));
        Assert.Equal(2, FrameTiming.Nearest((1, 2, 0.5)));
        Assert.Equal(1, FrameTiming.Nearest((1, 2, 0.49)));
    }

    [Fact]
    public void ResampledFrameCount_Rates_CountFramesUpToLastFrameTime()
    {
        // 3 frames at 0.1 s end at 0.2 s: at 30 fps frames 0..6 (0.2 * 30 = 6.000000000000001), at 25 fps 0..5.
        Assert.Equal(7, FrameTiming.ResampledFrameCount(3, 0.1, 30.0));
        Assert.Equal(6, FrameTiming.ResampledFrameCount(3, 0.1, 25.0));
        Assert.Equal(0, FrameTiming.ResampledFrameCount(0, 0.1, 30.0));
        Assert.Equal(-1, FrameTiming.ResampledFrameCount(3, double.MaxValue, 30.0));
        Assert.Equal(long.MaxValue, FrameTiming.ResampledFrameCount(3, 0.1, 1e300));
    }

    [Fact]
    public void SampleTime_ResampledFrames_LandOnSourceFrames()
    {
        // At 30 fps frame 3 is 0.1 s, the source's frame 1 at 10 fps.
        Assert.Equal(1.0, FrameTiming.FrameAt(FrameTiming.SampleTime(3, 30.0), 0.1, 3, 1.0, PlaybackEnd.Clamp));
    }
}
