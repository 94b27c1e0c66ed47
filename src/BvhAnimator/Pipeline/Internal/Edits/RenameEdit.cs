namespace BvhAnimator.Internal;

/// <summary>Joints renamed (End Sites follow their joint's name); OFFSETs, channels and values unchanged.</summary>
internal sealed class RenameEdit(BvhSkeleton input, string[] names) : FrameEdit(input, Renamed(input, names))
{
    public override void Apply(ReadOnlySpan<double> frame, Span<double> target) => frame.CopyTo(target);

    /// <summary>
    /// The edit for <paramref name="renames"/> (old name, new name), checked as <see cref="Problem"/> says.
    /// </summary>
    /// <exception cref="KeyNotFoundException">An old name is not a joint's.</exception>
    /// <exception cref="ArgumentException">A joint is renamed twice, a new name cannot be written, or two nodes would have one name.</exception>
    public static RenameEdit Create(BvhSkeleton input, IEnumerable<KeyValuePair<string, string>> renames, string parameter)
    {
        ArgumentNullException.ThrowIfNull(renames, parameter);
        KeyValuePair<string, string>[] pairs = [.. renames];
        if (Problem(input, pairs) is (int pair, _, string reason, bool unknown))
        {
            string text = $"{BvhText.Quote(pairs[pair].Key)}={BvhText.Quote(pairs[pair].Value)}: {reason}";
            throw unknown ? new KeyNotFoundException(text) : new ArgumentException(text, parameter);
        }

        return new RenameEdit(input, FinalNames(input, pairs));
    }

    /// <summary>
    /// The first problem with <paramref name="pairs"/> on <paramref name="skeleton"/>, or null: the pair (its index), whether
    /// the problem is in its new name, the reason, and whether it is an unknown old name. The old name is a joint's
    /// <see cref="BvhJoint.UniqueName"/> (or name), exactly, never an End Site's; each joint is renamed at most once; the new
    /// name is one a BVH file can hold; and no node renamed (a joint, or an End Site named after it) ends with the name of
    /// another node, renamed or not.
    /// </summary>
    public static (int Pair, bool AtNew, string Reason, bool Unknown)? Problem(BvhSkeleton skeleton, IReadOnlyList<KeyValuePair<string, string>> pairs)
    {
        var renamed = new Dictionary<BvhJoint, int>();
        for (int k = 0; k < pairs.Count; k++)
        {
            (string old, string name) = (pairs[k].Key ?? throw new ArgumentException("A name is null."), pairs[k].Value ?? throw new ArgumentException("A name is null."));
            if (!skeleton.TryGetJoint(old, out BvhJoint? joint))
            {
                try
                {
                    _ = skeleton[old];
                }
                catch (KeyNotFoundException e)
                {
                    return (k, false, e.Message, true);
                }
            }

            if (joint!.IsEndSite)
            {
                return (k, false, $"{BvhText.Quote(old)} is an End Site, named after its joint: rename the joint", true);
            }

            if (!renamed.TryAdd(joint, k))
            {
                return (k, false, $"{BvhText.Quote(old)} is renamed twice", false);
            }

            if (BvhText.NameProblem(name) is string problem)
            {
                return (k, true, $"the new name {problem}", false);
            }
        }

        string[] final = FinalNames(skeleton, pairs);
        var holders = new Dictionary<string, List<BvhJoint>>(StringComparer.Ordinal);
        foreach (BvhJoint node in skeleton.Joints)
        {
            if (!holders.TryGetValue(final[node.Index], out List<BvhJoint>? list))
            {
                holders[final[node.Index]] = list = [];
            }

            list.Add(node);
        }

        foreach ((BvhJoint joint, int k) in renamed.OrderBy(r => r.Value))
        {
            foreach (BvhJoint node in joint.Children.Where(c => c.IsEndSite).Prepend(joint))
            {
                if (holders[final[node.Index]].FirstOrDefault(n => n != node) is BvhJoint other)
                {
                    string them = renamed.ContainsKey(other.IsEndSite ? other.Parent! : other)
                        ? $"another renamed {(other.IsEndSite ? "End Site" : "joint")}"
                        : $"the {(other.IsEndSite ? "End Site" : "joint")} {BvhText.Quote(other.UniqueName)}";
                    return (k, true, $"{BvhText.Quote(final[node.Index])} would be the name of two nodes: {(node.IsEndSite ? "its End Site" : "this joint")} and {them}", false);
                }
            }
        }

        return null;
    }

    /// <summary>Every node's name after the renames: a renamed joint's new name, its End Sites' <c>NEW_End</c>, the others' <see cref="BvhJoint.Name"/>.</summary>
    private static string[] FinalNames(BvhSkeleton skeleton, IReadOnlyList<KeyValuePair<string, string>> pairs)
    {
        string[] names = [.. skeleton.Joints.Select(j => j.Name)];
        foreach ((string old, string name) in pairs)
        {
            if (skeleton.TryGetJoint(old, out BvhJoint? joint) && !joint.IsEndSite)
            {
                names[joint.Index] = name;
                foreach (BvhJoint end in joint.Children.Where(c => c.IsEndSite))
                {
                    names[end.Index] = name + "_End";
                }
            }
        }

        return names;
    }

    private static BvhSkeleton Renamed(BvhSkeleton input, string[] names) =>
        BvhEdit.Clone(input, (j, _) => j.Offset, j => [.. j.Channels], j => names[j.Index]);
}
