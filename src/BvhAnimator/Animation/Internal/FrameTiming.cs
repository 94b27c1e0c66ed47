namespace BvhAnimator.Internal;

/// <summary>The one rule for time to frame: the fractional frame of a time, the two frames around it, and the resampled frame count.</summary>
/// <remarks>
/// Frame <c>k</c> (0-based) sits at <c>k * frameTime</c> seconds of take time. A fractional frame within
/// <see cref="SnapFrames"/> of a whole frame is that frame, so that times computed as <c>k / fps</c> hit
/// frames exactly. <see cref="PoseSampler"/>, <see cref="BvhEdit.Resample"/> and the CLI's resampling all use this.
/// </remarks>
internal static class FrameTiming
{
    /// <summary>How close, in frames, a fractional frame must be to a whole frame to snap to it.</summary>
    public const double SnapFrames = 1e-9;

    /// <summary>The time of resampled frame <paramref name="index"/> at <paramref name="fps"/>: <c>index / fps</c> seconds.</summary>
    public static double SampleTime(long index, double fps) => index / fps;

    /// <summary>The number of frames resampling to <paramref name="fps"/> gives: <c>floor(lastFrameTime * fps + 1e-9) + 1</c>, 0 without frames, <see cref="long.MaxValue"/> when it would not fit.</summary>
    /// <returns>The count, or -1 when the last frame's time is not finite.</returns>
    public static long ResampledFrameCount(int frameCount, double frameTime, double fps)
    {
        if (frameCount == 0)
        {
            return 0;
        }

        double last = (frameCount - 1) * frameTime;
        if (!double.IsFinite(last))
        {
            return -1;
        }

        double count = Math.Floor((last * fps) + SnapFrames) + 1.0;
        return count < 9e18 ? (long)count : long.MaxValue;
    }

    /// <summary>
    /// The fractional frame of playback time <paramref name="time"/> (seconds) at <paramref name="speed"/>:
    /// <c>time * speed / frameTime</c>, snapped, then clamped to <c>[0, frameCount - 1]</c>, looped into
    /// <c>[0, frameCount)</c>, or checked, as <paramref name="end"/> says.
    /// </summary>
    /// <exception cref="ArgumentOutOfRangeException">Outside the take with <see cref="PlaybackEnd.Error"/> (reported as <c>time</c>).</exception>
    public static double FrameAt(double time, double frameTime, int frameCount, double speed, PlaybackEnd end)
    {
        int last = frameCount - 1;
        if (end == PlaybackEnd.Loop && frameTime > 0.0)
        {
            // Wrap in seconds first (the remainder is exact), so that a huge time cannot overflow u.
            double periodSeconds = frameCount * frameTime / speed;
            if (double.IsFinite(periodSeconds) && periodSeconds > 0.0)
            {
                time %= periodSeconds;
                time = time < 0.0 ? time + periodSeconds : time;
            }
        }

        double u = Snap(frameTime > 0.0 ? time * speed / frameTime : 0.0);
        switch (end)
        {
            case PlaybackEnd.Clamp:
                return Math.Clamp(u, 0.0, last);
            case PlaybackEnd.Loop:
                double period = frameCount;
                double wrapped = u - (Math.Floor(u / period) * period);
                return wrapped >= period || !double.IsFinite(wrapped) ? 0.0 : wrapped;
            default:
                if (u < 0.0 || u > last)
                {
                    throw new ArgumentOutOfRangeException(nameof(time), time, $"The take runs from 0 to {last * frameTime / speed} s at this speed.");
                }

                return u;
        }
    }

    /// <summary>
    /// The frames on either side of fractional frame <paramref name="u"/> and the weight of the second:
    /// <c>First = floor(u)</c>, <c>Weight = u - First</c>, and <c>Second</c> the next frame, which after the
    /// last is the first with <paramref name="loop"/> and the last itself otherwise.
    /// </summary>
    public static (int First, int Second, double Weight) Bracket(double u, int frameCount, bool loop)
    {
        int first = (int)Math.Floor(u);
        int second = first + 1 < frameCount ? first + 1 : (loop ? 0 : first);
        return (first, second, u - first);
    }

    /// <summary>The nearest of the two frames of a bracket; halfway takes the later one.</summary>
    public static int Nearest((int First, int Second, double Weight) bracket) =>
        bracket.Weight >= 0.5 ? bracket.Second : bracket.First;

    /// <summary>Snaps a fractional frame within <see cref="SnapFrames"/> of a whole frame to it.</summary>
    private static double Snap(double u)
    {
        double nearest = Math.Round(u);
        return Math.Abs(u - nearest) < SnapFrames ? nearest : u;
    }
}
