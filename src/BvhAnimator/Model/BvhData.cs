using System.Collections.ObjectModel;

namespace BvhAnimator;

/// <summary>A whole BVH file in memory: the hierarchy and every frame of motion data.</summary>
/// <remarks>
/// <para>
/// The motion values sit in one contiguous array, frame after frame; <see cref="GetFrame(int)"/>
/// returns frame <c>f</c> (0-based) as the <see cref="BvhSkeleton.ChannelCount"/> values starting at
/// <c>f * ChannelCount</c>. Positions are in the file's length unit, angles in degrees.
/// </para>
/// <para>This type holds data only; <see cref="BvhParser"/> reads it and <see cref="ForwardKinematics"/> evaluates it.</para>
/// </remarks>
public sealed class BvhData
{
    private readonly double[] _motion;

    /// <summary>Creates the data from a skeleton and its motion values.</summary>
    /// <param name="skeleton">The hierarchy.</param>
    /// <param name="frameCount">The number of frames.</param>
    /// <param name="frameTime">Seconds per frame.</param>
    /// <param name="motion">The values, <c>frameCount * skeleton.ChannelCount</c> of them, frame after frame. The array is used as it is, not copied.</param>
    /// <param name="sourceName">The file name or other name of the source, for messages.</param>
    /// <param name="warnings">Problems noticed while reading, if any.</param>
    /// <exception cref="ArgumentNullException"><paramref name="skeleton"/>, <paramref name="motion"/> or <paramref name="sourceName"/> is null.</exception>
    /// <exception cref="ArgumentException">The motion array has the wrong length, or the frame time is negative or not finite.</exception>
    public BvhData(
        BvhSkeleton skeleton,
        int frameCount,
        double frameTime,
        double[] motion,
        string sourceName = "<memory>",
        IEnumerable<BvhWarning>? warnings = null)
    {
        ArgumentNullException.ThrowIfNull(skeleton);
        ArgumentNullException.ThrowIfNull(motion);
        ArgumentNullException.ThrowIfNull(sourceName);
        ArgumentOutOfRangeException.ThrowIfNegative(frameCount);
        if (!double.IsFinite(frameTime) || frameTime < 0.0)
        {
            throw new ArgumentException("The frame time must be a finite, non-negative number of seconds.", nameof(frameTime));
        }

        if ((long)frameCount * skeleton.ChannelCount != motion.Length)
        {
            throw new ArgumentException(
                $"{frameCount} frames of {skeleton.ChannelCount} channels need {(long)frameCount * skeleton.ChannelCount} values, not {motion.Length}.",
                nameof(motion));
        }

        Skeleton = skeleton;
        FrameCount = frameCount;
        FrameTime = frameTime;
        _motion = motion;
        SourceName = sourceName;
        Warnings = new ReadOnlyCollection<BvhWarning>(warnings?.ToArray() ?? []);
    }

    /// <summary>The hierarchy: its joints, roots (the exercise's <c>rootJoint</c> is <c>Skeleton.Root</c>), lookup by name
    /// (<c>Skeleton["Hips"]</c>) and the number of values in one frame (<see cref="BvhSkeleton.ChannelCount"/>).</summary>
    public BvhSkeleton Skeleton { get; }

    /// <summary>The number of frames (the exercise's <c>numFrames</c>).</summary>
    public int FrameCount { get; }

    /// <summary>Seconds per frame, from <c>Frame Time:</c> (the exercise's <c>frameLength</c>).</summary>
    public double FrameTime { get; }

    /// <summary>The length of the take in seconds: <c>FrameCount * FrameTime</c>.</summary>
    public double Duration => FrameCount * FrameTime;

    /// <summary>The file name or other name of the source.</summary>
    public string SourceName { get; }

    /// <summary>Problems noticed while reading that did not stop it, in file order.</summary>
    public IReadOnlyList<BvhWarning> Warnings { get; }

    /// <summary>Every motion value, frame after frame (the exercise's <c>keyframes</c>, flattened).</summary>
    public ReadOnlyMemory<double> Motion => _motion;

    /// <summary>The values of one frame: <see cref="BvhSkeleton.ChannelCount"/> of them, each joint's channels in HIERARCHY order.</summary>
    /// <param name="frame">The 0-based frame index.</param>
    /// <returns>A view of the frame's values.</returns>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="frame"/> is not in <c>[0, FrameCount)</c>.</exception>
    public ReadOnlySpan<double> GetFrame(int frame)
    {
        if ((uint)frame >= (uint)FrameCount)
        {
            throw new ArgumentOutOfRangeException(nameof(frame), frame, $"The frame index must be in [0, {FrameCount}).");
        }

        return new ReadOnlySpan<double>(_motion, frame * Skeleton.ChannelCount, Skeleton.ChannelCount);
    }

    /// <summary>The time of a frame in seconds: <c>frame * FrameTime</c>.</summary>
    /// <param name="frame">The 0-based frame index.</param>
    /// <returns>The frame's time.</returns>
    public double TimeOf(int frame) => frame * FrameTime;
}
