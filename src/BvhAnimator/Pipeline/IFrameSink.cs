namespace BvhAnimator;

/// <summary>Takes the frames of a <see cref="FrameSource"/>, pushed by <see cref="FramePipeline.Run"/>: the end of every export.</summary>
/// <remarks>
/// The contract: <see cref="Begin"/> once, with the source's skeleton; <see cref="WriteFrame"/> for each frame, in order;
/// <see cref="Complete"/> once after the last frame; then <see cref="IDisposable.Dispose"/> (also after a failure, when
/// <see cref="Complete"/> is not called). A sink that evaluates poses does its own forward kinematics; a
/// <see cref="BvhOverflowException"/> it raises gets its file and frame from the driver.
/// </remarks>
public interface IFrameSink : IDisposable
{
    /// <summary>Starts the output.</summary>
    /// <param name="skeleton">The hierarchy the frames are of.</param>
    /// <param name="frameTime">Seconds per frame.</param>
    /// <param name="sourceName">The source's name, usually the file's.</param>
    /// <param name="frameCount">The number of frames that will be written, or null when it is not known in advance.</param>
    void Begin(BvhSkeleton skeleton, double frameTime, string sourceName, int? frameCount);

    /// <summary>Writes one frame.</summary>
    /// <param name="index">The frame's 0-based number (<see cref="FrameSource.Index"/>).</param>
    /// <param name="time">The frame's time in seconds (<see cref="FrameSource.Time"/>).</param>
    /// <param name="values">The frame's values in CHANNELS order; valid only during the call.</param>
    void WriteFrame(int index, double time, ReadOnlySpan<double> values);

    /// <summary>Writes what follows the last frame and flushes the output.</summary>
    void Complete();
}
