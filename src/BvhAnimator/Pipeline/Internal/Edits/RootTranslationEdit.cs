namespace BvhAnimator.Internal;

/// <summary>
/// Moves a take so that its first root's world translation is exactly 0 along some axes in every frame, every other node with
/// it (every root moves by the first root's path): the horizontal axes for <see cref="FrameSource.InPlace"/>, all three for
/// <see cref="FrameSource.RootRelative"/>. Rotations and the other axes are kept.
/// </summary>
/// <remarks>
/// Along an axis where the first root has a position channel the path varies, so every root gets a channel on that axis (a
/// root without one gains it, before its other channels) and each is moved by the first root's value in that frame; the first
/// root's channel is set so that its translation is exactly 0 (0 when channels replace the OFFSET, minus the OFFSET when they
/// add to it). Along an axis without that channel the path is the first root's OFFSET, a constant: OFFSETs and channels of
/// every root are shifted by it once, and the first root's OFFSET becomes exactly 0.
/// </remarks>
internal sealed class RootTranslationEdit : FrameEdit
{
    private readonly BvhTranslationMode _mode;
    private readonly Vector3d _firstOffset;
    private readonly int[] _sourceColumn;   // output column -> input column, or -1 for a gained channel
    private readonly double[] _gainedValue; // initial value of a gained channel (the OFFSET when channels replace, else 0)
    private readonly (int Column, int Axis, bool First)[] _shifted; // root position channels moved by the path
    private readonly int[] _firstColumns;   // the first root's input position column per axis, or -1

    private RootTranslationEdit(BvhSkeleton input, BvhSkeleton output, BvhTranslationMode mode, int[] sourceColumn, double[] gainedValue, (int, int, bool)[] shifted)
        : base(input, output)
    {
        _mode = mode;
        _firstOffset = input.Root.Offset;
        _sourceColumn = sourceColumn;
        _gainedValue = gainedValue;
        _shifted = shifted;
        _firstColumns = [.. Enumerable.Range(0, 3).Select(a => PositionColumn(input.Root, a))];
    }

    /// <summary>The edit that zeroes the first root's translation along the axes marked in <paramref name="zeroed"/> (x, y, z).</summary>
    public static RootTranslationEdit Create(BvhSkeleton input, bool[] zeroed, BvhTranslationMode mode)
    {
        if (!Enum.IsDefined(mode))
        {
            throw new ArgumentOutOfRangeException(nameof(mode), mode, "Unknown translation mode.");
        }

        BvhJoint first = input.Root;
        bool[] varies = [.. Enumerable.Range(0, 3).Select(a => zeroed[a] && PositionColumn(first, a) >= 0)];
        bool IsRoot(BvhJoint j) => j.Parent is null && !j.IsEndSite;

        // The new channels: a root gains a position channel on each axis along which the path varies and it has none.
        BvhChannel[] Channels(BvhJoint joint)
        {
            if (!IsRoot(joint))
            {
                return [.. joint.Channels];
            }

            var gained = new List<BvhChannel>();
            for (int a = 0; a < 3; a++)
            {
                if (varies[a] && PositionColumn(joint, a) < 0)
                {
                    gained.Add(PositionChannel(a));
                }
            }

            return [.. gained, .. joint.Channels];
        }

        // Constant shifts go into the OFFSETs of roots that have no channel there (a channel there replaces or adds: shifted below).
        Vector3d Offset(BvhJoint joint, int index)
        {
            if (!IsRoot(joint))
            {
                return joint.Offset;
            }

            double[] o = [joint.Offset.X, joint.Offset.Y, joint.Offset.Z];
            for (int a = 0; a < 3; a++)
            {
                if (zeroed[a] && !varies[a] && PositionColumn(joint, a) < 0)
                {
                    o[a] = joint == first ? 0.0 : o[a] - first.Offset[a];
                }
            }

            return new Vector3d(o[0], o[1], o[2]);
        }

        BvhSkeleton output = BvhEdit.Clone(input, Offset, Channels);
        int[] sourceColumn = new int[output.ChannelCount];
        double[] gainedValue = new double[output.ChannelCount];
        var shifted = new List<(int, int, bool)>();
        foreach (BvhJoint joint in input.Joints.Where(j => !j.IsEndSite))
        {
            BvhJoint copy = output.Joints[joint.Index];
            for (int k = 0; k < copy.Channels.Count; k++)
            {
                BvhChannel channel = copy.Channels[k];
                int column = copy.ChannelOffset + k;
                int from = joint.Channels.Contains(channel) ? joint.ColumnOf(channel) : -1;
                sourceColumn[column] = from;
                if (from < 0)
                {
                    gainedValue[column] = mode == BvhTranslationMode.Replace ? joint.Offset[channel.Axis()] : 0.0;
                }

                if (IsRoot(joint) && channel.IsPosition() && zeroed[channel.Axis()])
                {
                    shifted.Add((column, channel.Axis(), joint == first));
                }
            }
        }

        return new RootTranslationEdit(input, output, mode, sourceColumn, gainedValue, [.. shifted]);
    }

    public override void Apply(ReadOnlySpan<double> frame, Span<double> target)
    {
        for (int c = 0; c < target.Length; c++)
        {
            int from = _sourceColumn[c];
            target[c] = from >= 0 ? frame[from] : _gainedValue[c];
        }

        // The first root's translation along each zeroed axis, in this frame (its OFFSET where it has no channel).
        Span<double> path = stackalloc double[3];
        for (int a = 0; a < 3; a++)
        {
            int column = _firstColumns[a];
            path[a] = column < 0 ? _firstOffset[a] : _mode == BvhTranslationMode.Replace ? frame[column] : _firstOffset[a] + frame[column];
        }

        foreach ((int column, int axis, bool first) in _shifted)
        {
            target[column] = first
                ? (_mode == BvhTranslationMode.Replace ? 0.0 : -_firstOffset[axis])
                : target[column] - path[axis];
        }
    }

    private static int PositionColumn(BvhJoint joint, int axis)
    {
        BvhChannel channel = PositionChannel(axis);
        return joint.Channels.Contains(channel) ? joint.ColumnOf(channel) : -1;
    }

    private static BvhChannel PositionChannel(int axis) => axis switch
    {
        0 => BvhChannel.XPosition,
        1 => BvhChannel.YPosition,
        _ => BvhChannel.ZPosition,
    };

    /// <summary>The axes zeroed: the two horizontal ones for <paramref name="up"/>.</summary>
    public static bool[] Horizontal(UpAxis up) => up switch
    {
        UpAxis.Y => [true, false, true],
        UpAxis.Z => [true, true, false],
        _ => throw new ArgumentOutOfRangeException(nameof(up), up, "Unknown up axis."),
    };
}
