namespace BvhAnimator.Internal;

/// <summary>Every length times a factor: OFFSETs (in the skeleton) and position channels (in each frame).</summary>
internal sealed class ScaleEdit(BvhSkeleton input, double factor) : FrameEdit(input, Scaled(input, factor))
{
    private readonly int[] _positionColumns =
        [.. input.Joints.SelectMany(j => Enumerable.Range(0, j.Channels.Count).Where(k => j.Channels[k].IsPosition()).Select(k => j.ChannelOffset + k))];

    public override void Apply(ReadOnlySpan<double> frame, Span<double> target)
    {
        frame.CopyTo(target);
        foreach (int column in _positionColumns)
        {
            target[column] *= factor;
        }
    }

    /// <summary>The scaled skeleton; an OFFSET that overflows throws <see cref="BvhOverflowException"/>.</summary>
    private static BvhSkeleton Scaled(BvhSkeleton input, double factor)
    {
        if (factor == 0.0 || !double.IsFinite(factor))
        {
            throw new ArgumentOutOfRangeException(nameof(factor), factor, "The scale factor must be finite and non-zero.");
        }

        return BvhEdit.Clone(input, (j, _) => j.Offset * factor, j => [.. j.Channels]);
    }
}
