using BvhAnimator.Internal;

namespace BvhAnimator;

/// <summary>
/// Each node's mirror partner in a skeleton (<c>LeftArm</c> and <c>RightArm</c>; <c>Hips</c> its own): the pairs
/// <see cref="BvhEdit.Mirror"/> and <see cref="FrameSource.Mirror"/> swap.
/// </summary>
/// <remarks>
/// <para>
/// <see cref="Find"/> gives each joint the first of these rules whose swapped name is another joint of the skeleton:
/// </para>
/// <list type="number">
/// <item>every occurrence of the word <c>Left</c> swapped with <c>Right</c>, in any case, keeping the case
/// (<c>LeftArm</c>, <c>mixamorig:LeftArm</c>, <c>leftEye</c>);</item>
/// <item>every token <c>L</c> swapped with <c>R</c> (or <c>l</c> with <c>r</c>) bounded by the start, the end, or one of
/// <c>_ . : -</c> or a space (<c>L_Wrist</c>, <c>upper_arm.L</c>, <c>Bip01 L Thigh</c>);</item>
/// <item>a leading <c>L</c>, <c>R</c>, <c>l</c> or <c>r</c> swapped (<c>LHipJoint</c>, <c>lShldr</c>, <c>lhand</c>).</item>
/// </list>
/// <para>
/// Otherwise the joint is its own partner. An End Site's partner is the End Site at the same place among its parent's
/// partner's End Sites, or itself. Overrides pair two joints both ways, and a joint they take from an earlier pair leaves
/// its old partner on its own.
/// </para>
/// </remarks>
public sealed class MirrorPairs
{
    private readonly BvhJoint[] _partners;

    private MirrorPairs(BvhSkeleton skeleton, BvhJoint[] partners)
    {
        Skeleton = skeleton;
        _partners = partners;
        Pairs = [.. skeleton.Joints.Where(j => !j.IsEndSite && partners[j.Index].Index > j.Index).Select(j => (j, partners[j.Index]))];
    }

    /// <summary>The skeleton the partners belong to.</summary>
    public BvhSkeleton Skeleton { get; }

    /// <summary>The joints (End Sites left out) with a partner other than themselves, each pair once, in HIERARCHY order of its first joint.</summary>
    public IReadOnlyList<(BvhJoint First, BvhJoint Second)> Pairs { get; }

    /// <summary>Finds every node's partner by the name rules, then applies <paramref name="overrides"/>.</summary>
    /// <param name="skeleton">The skeleton.</param>
    /// <param name="overrides">Pairs of joint names (a <see cref="BvhJoint.Name"/> or <see cref="BvhJoint.UniqueName"/>, not End Sites) that are partners both ways; a name paired with itself has no partner.</param>
    /// <returns>The partners.</returns>
    /// <exception cref="ArgumentNullException"><paramref name="skeleton"/> or a name is null.</exception>
    /// <exception cref="KeyNotFoundException">An override names no joint; the message names every such name.</exception>
    /// <exception cref="ArgumentException">An override names a joint that another one names too.</exception>
    public static MirrorPairs Find(BvhSkeleton skeleton, IEnumerable<(string First, string Second)>? overrides = null)
    {
        ArgumentNullException.ThrowIfNull(skeleton);
        (BvhJoint, BvhJoint)[] pairs = overrides is null ? [] : Resolve(skeleton, [.. overrides]);
        var byName = new Dictionary<string, BvhJoint>(StringComparer.Ordinal);
        foreach (BvhJoint joint in skeleton.Joints.Where(j => !j.IsEndSite))
        {
            byName.TryAdd(joint.Name, joint);
        }

        var partners = new BvhJoint[skeleton.Joints.Count];
        foreach (BvhJoint joint in skeleton.Joints.Where(j => !j.IsEndSite))
        {
            partners[joint.Index] = ByName(joint, byName);
        }

        foreach ((BvhJoint a, BvhJoint b) in pairs)
        {
            Leave(partners, a);
            Leave(partners, b);
            partners[a.Index] = b;
            partners[b.Index] = a;
        }

        foreach (BvhJoint end in skeleton.Joints.Where(j => j.IsEndSite))
        {
            BvhJoint parent = end.Parent!;
            int place = parent.Children.Where(c => c.IsEndSite).TakeWhile(c => !ReferenceEquals(c, end)).Count();
            BvhJoint? match = partners[parent.Index].Children.Where(c => c.IsEndSite).Skip(place).FirstOrDefault();
            partners[end.Index] = match ?? end;
        }

        return new MirrorPairs(skeleton, partners);
    }

    /// <summary>The partner of a node of <see cref="Skeleton"/> (itself when it has none).</summary>
    /// <param name="node">A joint or End Site of <see cref="Skeleton"/>.</param>
    /// <returns>The partner, a node of <see cref="Skeleton"/>.</returns>
    /// <exception cref="ArgumentNullException"><paramref name="node"/> is null.</exception>
    /// <exception cref="ArgumentException"><paramref name="node"/> is not a node of <see cref="Skeleton"/>.</exception>
    public BvhJoint PartnerOf(BvhJoint node)
    {
        ArgumentNullException.ThrowIfNull(node);
        if (node.Index < 0 || node.Index >= _partners.Length || !ReferenceEquals(Skeleton.Joints[node.Index], node))
        {
            throw new ArgumentException($"'{node.Name}' is not a node of this skeleton.", nameof(node));
        }

        return _partners[node.Index];
    }

    /// <summary>The partner's index of every node, by <see cref="BvhJoint.Index"/>.</summary>
    internal int[] Indices() => [.. _partners.Select(p => p.Index)];

    /// <summary>The first rule whose swapped name is another joint gives the partner; else the joint itself.</summary>
    private static BvhJoint ByName(BvhJoint joint, Dictionary<string, BvhJoint> byName)
    {
        foreach (string swapped in MirrorNames.Candidates(joint.Name))
        {
            if (!string.Equals(swapped, joint.Name, StringComparison.Ordinal) && byName.TryGetValue(swapped, out BvhJoint? partner) && !ReferenceEquals(partner, joint))
            {
                return partner;
            }
        }

        return joint;
    }

    /// <summary>Takes <paramref name="joint"/> out of its pair: its old partner is left on its own.</summary>
    private static void Leave(BvhJoint[] partners, BvhJoint joint)
    {
        BvhJoint old = partners[joint.Index];
        if (ReferenceEquals(partners[old.Index], joint))
        {
            partners[old.Index] = old;
        }

        partners[joint.Index] = joint;
    }

    /// <summary>The overrides' joints, every name checked: unknown names all named at once, a joint in two overrides refused.</summary>
    private static (BvhJoint, BvhJoint)[] Resolve(BvhSkeleton skeleton, (string First, string Second)[] overrides)
    {
        var unknown = new List<string>();
        BvhJoint? Lookup(string name)
        {
            ArgumentNullException.ThrowIfNull(name, nameof(overrides));
            if (skeleton.TryGetJoint(name, out BvhJoint? joint) && !joint.IsEndSite)
            {
                return joint;
            }

            if (!unknown.Contains(name, StringComparer.Ordinal))
            {
                unknown.Add(name);
            }

            return null;
        }

        var resolved = overrides.Select(o => (A: Lookup(o.First), B: Lookup(o.Second))).ToList();
        if (unknown.Count > 0)
        {
            throw new KeyNotFoundException($"no joint {string.Join(" or ", unknown.Select(n => BvhText.Quote(n)))} (mirror pairs name joints, not End Sites)");
        }

        var seen = new HashSet<BvhJoint>(ReferenceEqualityComparer.Instance);
        foreach ((BvhJoint? a, BvhJoint? b) in resolved)
        {
            BvhJoint? twice = !seen.Add(a!) ? a : !ReferenceEquals(a, b) && !seen.Add(b!) ? b : null;
            if (twice is not null)
            {
                throw new ArgumentException($"the joint {BvhText.Quote(twice.UniqueName)} is in two mirror pairs");
            }
        }

        return [.. resolved.Select(r => (r.A!, r.B!))];
    }
}
