namespace BvhAnimator.Internal;

/// <summary>Formats frames of an <see cref="IParallelFrameSink"/> into memory, on one worker thread at a time.</summary>
internal interface IFrameFormatter
{
    /// <summary>Evaluates and formats one frame into <paramref name="output"/>; on an error, nothing of the frame is written.</summary>
    void Format(int index, double time, ReadOnlySpan<double> values, Utf8Buffer output);
}
