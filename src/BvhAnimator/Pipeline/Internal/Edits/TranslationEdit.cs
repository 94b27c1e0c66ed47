namespace BvhAnimator.Internal;

/// <summary>Position channels from one translation convention to the other: <c>Replace</c> to <c>Add</c> subtracts the OFFSET axis, the other way adds it.</summary>
internal sealed class TranslationEdit : FrameEdit
{
    private readonly int[] _columns;
    private readonly double[] _offsets;

    public TranslationEdit(BvhSkeleton input, BvhTranslationMode from, BvhTranslationMode to)
        : base(input, BvhEdit.Clone(input, (j, _) => j.Offset, j => [.. j.Channels]))
    {
        Guard.Defined(from);
        Guard.Defined(to);
        var columns = new List<int>();
        var offsets = new List<double>();
        if (from != to)
        {
            double sign = to == BvhTranslationMode.Add ? -1.0 : 1.0;
            foreach (BvhJoint joint in input.Joints)
            {
                for (int k = 0; k < joint.Channels.Count; k++)
                {
                    BvhChannel channel = joint.Channels[k];
                    if (channel.IsPosition())
                    {
                        columns.Add(joint.ChannelOffset + k);
                        offsets.Add(joint.Offset[channel.Axis()] * sign);
                    }
                }
            }
        }

        _columns = [.. columns];
        _offsets = [.. offsets];
    }

    public override void Apply(ReadOnlySpan<double> frame, Span<double> target)
    {
        frame.CopyTo(target);
        for (int i = 0; i < _columns.Length; i++)
        {
            target[_columns[i]] += _offsets[i];
        }
    }
}
