namespace BvhAnimator.Internal;

/// <summary>
/// A sink that writes poses and can take them from a <see cref="SampledFrameSource"/> (exactly the sampler's) rather than
/// evaluate the channel values it is given: <see cref="FramePipeline.Run"/> hands it the source before it begins.
/// </summary>
internal interface ISampledPoseSink
{
    /// <summary>Takes each frame's pose from <paramref name="poses"/>, the source that feeds the sink.</summary>
    void UsePoses(SampledFrameSource poses);
}
