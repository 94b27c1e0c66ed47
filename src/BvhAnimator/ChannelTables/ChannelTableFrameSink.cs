namespace BvhAnimator.ChannelTables;

/// <summary>The channel table sink: each frame's raw values, written through a <see cref="ChannelTableWriter"/>.</summary>
/// <remarks>
/// Feed it with <see cref="FramePipeline.Run"/>. The writer numbers each row with the frame's index and computes its time as
/// <c>index * frameTime</c> from its own frame time, which is the source's when the writer is made for it.
/// </remarks>
public sealed class ChannelTableFrameSink : IFrameSink
{
    /// <summary>Creates the sink.</summary>
    /// <param name="writer">The writer, made for the source's skeleton and frame time; <see cref="ChannelTableWriter.Complete"/> is called by <see cref="Complete"/>.</param>
    /// <exception cref="ArgumentNullException"><paramref name="writer"/> is null.</exception>
    public ChannelTableFrameSink(ChannelTableWriter writer)
    {
        ArgumentNullException.ThrowIfNull(writer);
        Writer = writer;
    }

    /// <summary>The writer the rows go to.</summary>
    public ChannelTableWriter Writer { get; }

    /// <inheritdoc/>
    /// <exception cref="ArgumentNullException"><paramref name="skeleton"/> or <paramref name="sourceName"/> is null.</exception>
    public void Begin(BvhSkeleton skeleton, double frameTime, string sourceName, int? frameCount)
    {
        ArgumentNullException.ThrowIfNull(skeleton);
        ArgumentNullException.ThrowIfNull(sourceName);
    }

    /// <inheritdoc/>
    /// <exception cref="ArgumentException">A value is not finite, or the frame has another channel count than the writer's skeleton.</exception>
    /// <exception cref="BvhOverflowException">The time is not finite.</exception>
    public void WriteFrame(int index, double time, ReadOnlySpan<double> values) => Writer.WriteFrame(index, values);

    /// <inheritdoc/>
    public void Complete() => Writer.Complete();

    /// <summary>Does nothing: the writer's stream belongs to the caller.</summary>
    public void Dispose()
    {
    }
}
