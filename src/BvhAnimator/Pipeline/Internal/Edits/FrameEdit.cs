namespace BvhAnimator.Internal;

/// <summary>
/// An edit that changes each frame on its own, from one skeleton to another: the one implementation behind
/// <see cref="BvhEdit"/>'s whole-take functions and the edit sources of <see cref="FrameSource"/>.
/// </summary>
internal abstract class FrameEdit(BvhSkeleton input, BvhSkeleton output)
{
    /// <summary>The skeleton of the frames edited.</summary>
    public BvhSkeleton Input { get; } = input;

    /// <summary>The skeleton of the edited frames.</summary>
    public BvhSkeleton Output { get; } = output;

    /// <summary>Edits one frame.</summary>
    /// <param name="frame">The <see cref="Input"/>'s channel values.</param>
    /// <param name="target">Receives the <see cref="Output"/>'s channel values (every one of them is written).</param>
    public abstract void Apply(ReadOnlySpan<double> frame, Span<double> target);

    /// <summary>Edits every frame of a take of <see cref="Input"/>.</summary>
    public BvhData ApplyToTake(BvhData data)
    {
        int channelsIn = Input.ChannelCount;
        int channelsOut = Output.ChannelCount;
        double[] motion = new double[(long)data.FrameCount * channelsOut];
        ReadOnlySpan<double> all = data.Motion.Span;
        for (int f = 0; f < data.FrameCount; f++)
        {
            Apply(all.Slice(f * channelsIn, channelsIn), motion.AsSpan(f * channelsOut, channelsOut));
        }

        return new BvhData(Output, data.FrameCount, data.FrameTime, motion, data.SourceName);
    }
}
