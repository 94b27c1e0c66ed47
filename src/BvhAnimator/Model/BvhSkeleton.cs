using System.Collections.ObjectModel;
using System.Diagnostics.CodeAnalysis;
using System.Globalization;
using BvhAnimator.Internal;

namespace BvhAnimator;

/// <summary>The HIERARCHY of a BVH file: one or more root joints and every node in file order.</summary>
/// <remarks>
/// <see cref="Joints"/> lists every node, End Sites included, depth-first in file order; a node's
/// <see cref="BvhJoint.Index"/> is its place there, and parents always come before their children.
/// A frame of motion data holds <see cref="ChannelCount"/> values: each joint's channels in turn, in
/// this order.
/// </remarks>
public sealed class BvhSkeleton
{
    private readonly Dictionary<string, BvhJoint> _byName = new(StringComparer.Ordinal);

    /// <summary>Builds the skeleton and freezes its joints.</summary>
    /// <param name="roots">The root joints in file order, with their descendants linked.</param>
    /// <exception cref="ArgumentNullException"><paramref name="roots"/> or one of its elements is null.</exception>
    /// <exception cref="ArgumentException">There is no root, a root has a parent, a joint appears twice, or a joint already belongs to another skeleton.</exception>
    public BvhSkeleton(IEnumerable<BvhJoint> roots)
    {
        ArgumentNullException.ThrowIfNull(roots);
        BvhJoint[] rootArray = [.. roots];
        if (rootArray.Length == 0)
        {
            throw new ArgumentException("A skeleton needs at least one root.", nameof(roots));
        }

        List<(BvhJoint Joint, int Depth)> walk = Walk(rootArray);
        var joints = new List<BvhJoint>(walk.Count);
        var parentIndices = new List<int>(walk.Count);
        int channel = 0;
        foreach ((BvhJoint joint, int depth) in walk)
        {
            joint.Freeze(joints.Count, depth, channel);
            joints.Add(joint);
            parentIndices.Add(joint.Parent?.Index ?? -1);
            channel += joint.ChannelArray.Length;
            _byName.TryAdd(joint.Name, joint);
        }

        AssignUniqueNames(joints);
        Roots = new ReadOnlyCollection<BvhJoint>(rootArray);
        Joints = joints.AsReadOnly();
        ParentIndices = [.. parentIndices];
        ChannelCount = channel;
    }

    /// <summary>The root joints in file order; most files have one.</summary>
    public IReadOnlyList<BvhJoint> Roots { get; }

    /// <summary>The first root.</summary>
    public BvhJoint Root => Roots[0];

    /// <summary>Every node, End Sites included, in HIERARCHY order (depth-first, file order).</summary>
    public IReadOnlyList<BvhJoint> Joints { get; }

    /// <summary>The number of values in one frame of motion data.</summary>
    public int ChannelCount { get; }

    /// <summary>The node with this exact (ordinal) name or <see cref="BvhJoint.UniqueName"/>; the first in HIERARCHY order when names repeat.</summary>
    /// <param name="name">The name, for example <c>Hips</c>, <c>Head_End</c> (an End Site) or <c>Leg~2</c> (a repeated name).</param>
    /// <returns>The node.</returns>
    /// <exception cref="ArgumentNullException"><paramref name="name"/> is null.</exception>
    /// <exception cref="KeyNotFoundException">No node has that name; the message suggests the closest names.</exception>
    public BvhJoint this[string name] => TryGetJoint(name, out BvhJoint? joint) ? joint : throw NotFound(name);

    /// <summary>Looks up a node by exact (ordinal) name or <see cref="BvhJoint.UniqueName"/>, as the indexer does, without throwing.</summary>
    /// <param name="name">The name.</param>
    /// <param name="joint">The node, or <see langword="null"/> when none has that name.</param>
    /// <returns>Whether a node has that name.</returns>
    /// <exception cref="ArgumentNullException"><paramref name="name"/> is null.</exception>
    public bool TryGetJoint(string name, [NotNullWhen(true)] out BvhJoint? joint)
    {
        ArgumentNullException.ThrowIfNull(name);
        return _byName.TryGetValue(name, out joint);
    }

    /// <summary>Finds a node by name or by its <see cref="BvhJoint.UniqueName"/>; the first in HIERARCHY order when several match.</summary>
    /// <param name="name">The name, for example <c>Hips</c>, <c>Head_End</c> (an End Site) or <c>Leg~2</c> (a repeated name).</param>
    /// <param name="comparison">How names compare: ordinal (exact) by default; <see cref="StringComparison.OrdinalIgnoreCase"/> finds <c>Head</c> for <c>head</c>.</param>
    /// <returns>The node, or <see langword="null"/>.</returns>
    /// <exception cref="ArgumentNullException"><paramref name="name"/> is null.</exception>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="comparison"/> is not a defined value.</exception>
    public BvhJoint? FindJoint(string name, StringComparison comparison = StringComparison.Ordinal)
    {
        ArgumentNullException.ThrowIfNull(name);
        if (Guard.Defined(comparison) == StringComparison.Ordinal)
        {
            return _byName.GetValueOrDefault(name);
        }

        foreach (BvhJoint joint in Joints)
        {
            if (string.Equals(joint.Name, name, comparison) || string.Equals(joint.UniqueName, name, comparison))
            {
                return joint;
            }
        }

        return null;
    }

    internal int[] ParentIndices { get; }

    /// <summary>Every node under the roots, depth-first in file order, checked before anything is frozen.</summary>
    private static List<(BvhJoint Joint, int Depth)> Walk(BvhJoint[] roots)
    {
        var walk = new List<(BvhJoint Joint, int Depth)>();
        var seen = new HashSet<BvhJoint>(ReferenceEqualityComparer.Instance);

        // Iterative depth-first walk: input depth must not be able to overflow the stack.
        var stack = new Stack<(BvhJoint Joint, int Depth)>();
        foreach (BvhJoint root in roots)
        {
            ArgumentNullException.ThrowIfNull(root, nameof(roots));
            if (root.Parent is not null)
            {
                throw new ArgumentException($"The root '{root.Name}' has a parent.", nameof(roots));
            }

            stack.Push((root, 0));
            while (stack.Count > 0)
            {
                (BvhJoint joint, int depth) = stack.Pop();
                if (!seen.Add(joint))
                {
                    throw new ArgumentException($"The joint '{joint.Name}' appears twice.", nameof(roots));
                }

                if (joint.Index >= 0)
                {
                    throw new ArgumentException($"The joint '{joint.Name}' already belongs to another skeleton; a joint belongs to one.", nameof(roots));
                }

                walk.Add((joint, depth));
                for (int i = joint.Children.Count - 1; i >= 0; i--)
                {
                    stack.Push((joint.Children[i], depth + 1));
                }
            }
        }

        return walk;
    }

    /// <summary>
    /// Gives every node a distinct <see cref="BvhJoint.UniqueName"/>: the first node (in HIERARCHY order) with a name
    /// keeps it; each later one is <c>name~2</c>, <c>name~3</c>, ..., skipping any that some node is already called.
    /// </summary>
    private void AssignUniqueNames(List<BvhJoint> joints)
    {
        var taken = new HashSet<string>(joints.Select(j => j.Name), StringComparer.Ordinal);
        var kept = new HashSet<string>(StringComparer.Ordinal);
        var next = new Dictionary<string, int>(StringComparer.Ordinal);
        foreach (BvhJoint joint in joints)
        {
            if (kept.Add(joint.Name))
            {
                continue;
            }

            int k = next.GetValueOrDefault(joint.Name, 2);
            string unique;
            while (!taken.Add(unique = string.Create(CultureInfo.InvariantCulture, $"{joint.Name}~{k}")))
            {
                k++;
            }

            next[joint.Name] = k + 1;
            joint.UniqueName = unique;
            _byName.TryAdd(unique, joint);
        }
    }

    private KeyNotFoundException NotFound(string name)
    {
        List<string> closest = NameSuggestions.Closest(name, Joints);
        string hint = closest.Count == 0
            ? $"; the skeleton has {Joints.Count} nodes, the first '{Root.UniqueName}'"
            : $"; did you mean {string.Join(" or ", closest.Select(n => $"'{n}'"))}?";
        return new KeyNotFoundException(BvhText.EscapeControls($"no joint {BvhText.Quote(name)}{hint}"));
    }
}
