using System.Collections.ObjectModel;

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
    /// <exception cref="ArgumentException">There is no root, a root has a parent, or a joint appears twice.</exception>
    public BvhSkeleton(IEnumerable<BvhJoint> roots)
    {
        ArgumentNullException.ThrowIfNull(roots);
        BvhJoint[] rootArray = [.. roots];
        if (rootArray.Length == 0)
        {
            throw new ArgumentException("A skeleton needs at least one root.", nameof(roots));
        }

        var joints = new List<BvhJoint>();
        var seen = new HashSet<BvhJoint>(ReferenceEqualityComparer.Instance);
        var parentIndices = new List<int>();
        int channel = 0;

        // Iterative depth-first walk: input depth must not be able to overflow the stack.
        var stack = new Stack<(BvhJoint Joint, int Depth)>();
        foreach (BvhJoint root in rootArray)
        {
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

                joint.Freeze(joints.Count, depth, channel);
                joints.Add(joint);
                parentIndices.Add(joint.Parent?.Index ?? -1);
                channel += joint.ChannelArray.Length;
                _byName.TryAdd(joint.Name, joint);
                for (int i = joint.Children.Count - 1; i >= 0; i--)
                {
                    stack.Push((joint.Children[i], depth + 1));
                }
            }
        }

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

    /// <summary>Finds a node by exact (ordinal) name; the first one in file order when names repeat.</summary>
    /// <param name="name">The name, for example <c>Hips</c> or <c>Head_End</c>.</param>
    /// <returns>The node, or <see langword="null"/>.</returns>
    public BvhJoint? FindJoint(string name) => _byName.GetValueOrDefault(name);

    internal int[] ParentIndices { get; }
}
