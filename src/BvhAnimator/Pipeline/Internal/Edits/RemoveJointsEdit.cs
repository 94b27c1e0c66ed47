namespace BvhAnimator.Internal;

/// <summary>
/// Joints removed, each folded into its children so that every kept node's world position stays the same: a kept joint
/// below removed ones takes <c>(their local transforms, outermost first) * (its own)</c> as its local transform.
/// </summary>
/// <remarks>
/// A kept joint whose parent is removed (a folded joint) gets, as OFFSET, the sum of the removed joints' OFFSETs and its own;
/// all three position channels when a removed joint above it has any channel (else its own position channels); three
/// rotation channels when a removed joint above it has a rotation channel, in its own order, else the order of the nearest
/// removed joint above it with three, else XYZ (else its own rotation channels, values copied). Position channels come first.
/// Other kept nodes keep their OFFSETs, channels and values. A kept joint left without children gets one End Site at its
/// first removed child's OFFSET. A kept joint below removed roots becomes a root.
/// </remarks>
internal sealed class RemoveJointsEdit : FrameEdit
{
    private readonly ForwardKinematics _kinematics;
    private readonly bool _add;
    private readonly Fold[] _folds;
    private readonly int[] _copiedFrom;
    private readonly int[] _copiedTo;
    private readonly int[] _removed;
    private readonly int[] _removedParent;
    private readonly Matrix4d[] _composed;

    private RemoveJointsEdit(BvhSkeleton input, Plan plan, BvhTranslationMode mode)
        : base(input, plan.Output)
    {
        _kinematics = new ForwardKinematics(input, mode);
        _add = mode == BvhTranslationMode.Add;
        _folds = plan.Folds;
        _copiedFrom = plan.CopiedFrom;
        _copiedTo = plan.CopiedTo;
        _removed = plan.Removed;
        _removedParent = plan.RemovedParent;
        _composed = new Matrix4d[input.Joints.Count];
    }

    /// <summary>Removes the joints flagged in the flags that <paramref name="removedJoints"/> gives (by index; End Sites are never flagged).</summary>
    /// <exception cref="ArgumentException">Every joint would be removed.</exception>
    /// <param name="input">The skeleton.</param>
    /// <param name="removedJoints">Gives the flags, once <paramref name="mode"/> is checked.</param>
    /// <param name="mode">The translation convention of the frames (and of the edited ones).</param>
    /// <param name="parameter">The name of the argument that says which joints, for messages.</param>
    public static RemoveJointsEdit Create(BvhSkeleton input, Func<bool[]> removedJoints, BvhTranslationMode mode, string parameter)
    {
        Guard.Defined(mode);
        bool[] removed = removedJoints();
        if (input.Joints.All(j => j.IsEndSite || removed[j.Index]))
        {
            throw new ArgumentException("Every joint would be removed; keep at least one.", parameter);
        }

        return new RemoveJointsEdit(input, MakePlan(input, removed), mode);
    }

    public override void Apply(ReadOnlySpan<double> frame, Span<double> target)
    {
        for (int k = 0; k < _copiedFrom.Length; k++)
        {
            target[_copiedTo[k]] = frame[_copiedFrom[k]];
        }

        // Every removed joint's transform relative to its nearest kept ancestor, parents first.
        foreach (int r in _removed)
        {
            Matrix4d local = _kinematics.ComputeLocalMatrix(frame, r);
            _composed[r] = _removedParent[r] < 0 ? local : _composed[_removedParent[r]] * local;
        }

        foreach (Fold fold in _folds)
        {
            Matrix4d local = _composed[fold.RemovedParent] * _kinematics.ComputeLocalMatrix(frame, fold.Joint);
            int column = fold.Column;
            foreach (BvhChannel channel in fold.Positions)
            {
                int axis = channel.Axis();
                double t = axis == 0 ? local.M14 : axis == 1 ? local.M24 : local.M34;
                double offset = axis == 0 ? fold.Offset.X : axis == 1 ? fold.Offset.Y : fold.Offset.Z;
                target[column++] = _add ? t - offset : t;
            }

            if (fold.Order is EulerOrder order)
            {
                (double a, double b, double c) = EulerAngles.FromMatrix(local, order);
                target[column++] = a;
                target[column++] = b;
                target[column] = c;
            }
            else
            {
                foreach (int source in fold.RotationColumns)
                {
                    target[column++] = frame[source];
                }
            }
        }
    }

    private static Plan MakePlan(BvhSkeleton input, bool[] removed)
    {
        int count = input.Joints.Count;
        var copies = new BvhJoint?[count];
        var roots = new List<BvhJoint>();
        var offsets = new Vector3d[count];      // removed joints: the sum of OFFSETs from the nearest kept ancestor down
        bool[] channelsAbove = new bool[count]; // removed joints: whether it or a removed joint above it has a channel
        bool[] rotationAbove = new bool[count];
        var orderAbove = new EulerOrder?[count];
        int[] removedParent = new int[count];
        var firstRemovedChild = new Dictionary<int, Vector3d>();
        var folded = new List<(BvhJoint Source, BvhJoint Copy, Vector3d Offset, BvhChannel[] Positions, EulerOrder? Order, int[] RotationColumns, int RemovedParent)>();
        var copied = new List<(BvhJoint Source, BvhJoint Copy, int[] Columns)>();
        var removedJoints = new List<int>();
        foreach (BvhJoint joint in input.Joints)
        {
            int i = joint.Index;
            BvhJoint? parent = joint.Parent;
            bool parentRemoved = parent is not null && removed[parent.Index];
            if (joint.IsEndSite)
            {
                if (!removed[parent!.Index])
                {
                    copies[i] = copies[parent.Index]!.AddEndSite(joint.Offset);
                }

                continue;
            }

            if (removed[i])
            {
                offsets[i] = Sum(parentRemoved ? offsets[parent!.Index] : Vector3d.Zero, joint.Offset);
                channelsAbove[i] = (parentRemoved && channelsAbove[parent!.Index]) || joint.Channels.Count > 0;
                rotationAbove[i] = (parentRemoved && rotationAbove[parent!.Index]) || joint.HasRotationChannels;
                orderAbove[i] = joint.RotationOrder ?? (parentRemoved ? orderAbove[parent!.Index] : null);
                removedParent[i] = parentRemoved ? parent!.Index : -1;
                removedJoints.Add(i);
                if (parent is not null && !parentRemoved)
                {
                    firstRemovedChild.TryAdd(parent.Index, joint.Offset);
                }

                continue;
            }

            BvhJoint? newParent = parent;
            while (newParent is not null && removed[newParent.Index])
            {
                newParent = newParent.Parent;
            }

            BvhJoint copy;
            if (parentRemoved)
            {
                int p = parent!.Index;
                Vector3d offset = Sum(offsets[p], joint.Offset);
                BvhChannel[] positions = channelsAbove[p]
                    ? [BvhChannel.XPosition, BvhChannel.YPosition, BvhChannel.ZPosition]
                    : [.. joint.Channels.Where(c => c.IsPosition())];
                EulerOrder? order = rotationAbove[p] ? joint.RotationOrder ?? orderAbove[p] ?? EulerOrder.XYZ : null;
                int[] rotationColumns = order is null
                    ? [.. Enumerable.Range(0, joint.Channels.Count).Where(k => joint.Channels[k].IsRotation()).Select(k => joint.ChannelOffset + k)]
                    : [];
                BvhChannel[] rotations = order is EulerOrder o
                    ? [.. Enumerable.Range(0, 3).Select(k => (BvhChannel)(3 + o.Axis(k)))]
                    : [.. joint.Channels.Where(c => c.IsRotation())];
                copy = new BvhJoint(joint.Name, offset, [.. positions, .. rotations]);
                folded.Add((joint, copy, offset, positions, order, rotationColumns, p));
            }
            else
            {
                copy = new BvhJoint(joint.Name, joint.Offset, joint.Channels);
                copied.Add((joint, copy, [.. Enumerable.Range(joint.ChannelOffset, joint.Channels.Count)]));
            }

            copies[i] = copy;
            if (newParent is null)
            {
                roots.Add(copy);
            }
            else
            {
                copies[newParent.Index]!.AddChild(copy);
            }
        }

        foreach ((int keptIndex, Vector3d offset) in firstRemovedChild)
        {
            if (copies[keptIndex]!.Children.Count == 0)
            {
                copies[keptIndex]!.AddEndSite(offset);
            }
        }

        var output = new BvhSkeleton(roots);
        var from = new List<int>();
        var to = new List<int>();
        foreach ((BvhJoint source, BvhJoint copy, int[] columns) in copied)
        {
            for (int k = 0; k < columns.Length; k++)
            {
                from.Add(columns[k]);
                to.Add(copy.ChannelOffset + k);
            }
        }

        Fold[] folds = [.. folded.Select(f => new Fold(f.Source.Index, f.Copy.ChannelOffset, f.Offset, f.Positions, f.Order, f.RotationColumns, f.RemovedParent))];
        return new Plan(output, folds, [.. from], [.. to], [.. removedJoints], removedParent);
    }

    /// <summary>
    /// <c>a + b</c>, added as decimals where they fit: OFFSETs read from a file (8.486693 and 3.42205) then add up to the number
    /// they print as (11.908743, not 11.908743000000001), within a few units in the last place of the double sum.
    /// </summary>
    private static Vector3d Sum(Vector3d a, Vector3d b) => new(Sum(a.X, b.X), Sum(a.Y, b.Y), Sum(a.Z, b.Z));

    private static double Sum(double a, double b) =>
        Math.Abs(a) < 1e15 && Math.Abs(b) < 1e15 ? (double)((decimal)a + (decimal)b) : a + b;

    /// <summary>What is computed for one folded joint: its input index, its first output column, its new OFFSET, the position channels it writes, its rebuilt order (or the input columns of the rotations it copies) and its removed parent.</summary>
    private sealed record Fold(int Joint, int Column, Vector3d Offset, BvhChannel[] Positions, EulerOrder? Order, int[] RotationColumns, int RemovedParent);

    private sealed record Plan(BvhSkeleton Output, Fold[] Folds, int[] CopiedFrom, int[] CopiedTo, int[] Removed, int[] RemovedParent);
}
