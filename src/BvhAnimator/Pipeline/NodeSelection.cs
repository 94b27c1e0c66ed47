using BvhAnimator.Internal;

namespace BvhAnimator;

/// <summary>
/// The nodes of a skeleton that the position and matrix writers write: 0-based node indices
/// (<see cref="BvhJoint.Index"/>), always in HIERARCHY order and without repeats.
/// </summary>
/// <remarks>
/// Positions are still computed for every node (forward kinematics needs the parents); a selection only
/// decides which are written. The JSON formats write, for each selected node, its nearest selected
/// ancestor's index in the selection as its parent, or -1 when no ancestor is selected
/// (<see cref="ParentIndices"/>).
/// </remarks>
public sealed class NodeSelection
{
    private readonly int[] _indices;
    private readonly int[] _parents;

    private NodeSelection(BvhSkeleton skeleton, int[] indices)
    {
        Skeleton = skeleton;
        _indices = indices;
        _parents = new int[indices.Length];
        int[] position = new int[skeleton.Joints.Count];
        Array.Fill(position, -1);
        for (int k = 0; k < indices.Length; k++)
        {
            position[indices[k]] = k;
            BvhJoint? ancestor = skeleton.Joints[indices[k]].Parent;
            while (ancestor is not null && position[ancestor.Index] < 0)
            {
                ancestor = ancestor.Parent;
            }

            _parents[k] = ancestor is null ? -1 : position[ancestor.Index];
        }
    }

    /// <summary>The skeleton the indices refer to.</summary>
    public BvhSkeleton Skeleton { get; }

    /// <summary>The selected nodes' indices, ascending (HIERARCHY order).</summary>
    public IReadOnlyList<int> Indices => _indices;

    /// <summary>For each selected node, the position in <see cref="Indices"/> of its nearest selected ancestor, or -1.</summary>
    public IReadOnlyList<int> ParentIndices => _parents;

    /// <summary>Whether every node of the skeleton is selected.</summary>
    public bool IsAll => _indices.Length == Skeleton.Joints.Count;

    /// <summary>The selected indices, for the writers' loops.</summary>
    internal int[] IndexArray => _indices;

    /// <summary>The selected parents, for the JSON writers.</summary>
    internal int[] ParentArray => _parents;

    /// <summary>The selected nodes that satisfy <paramref name="keep"/>, parents recomputed among them.</summary>
    internal NodeSelection Where(Func<BvhJoint, bool> keep) =>
        new(Skeleton, [.. _indices.Where(i => keep(Skeleton.Joints[i]))]);

    /// <summary>Every node of <paramref name="skeleton"/>.</summary>
    /// <param name="skeleton">The skeleton.</param>
    /// <returns>The selection of all its nodes.</returns>
    /// <exception cref="ArgumentNullException"><paramref name="skeleton"/> is null.</exception>
    public static NodeSelection All(BvhSkeleton skeleton)
    {
        ArgumentNullException.ThrowIfNull(skeleton);
        return new NodeSelection(skeleton, [.. Enumerable.Range(0, skeleton.Joints.Count)]);
    }

    /// <summary>
    /// The nodes whose output name (<see cref="BvhJoint.UniqueName"/>: the joint's name, <c>&lt;Parent&gt;_End</c> for an
    /// End Site, <c>Leg~2</c> for a repeated name) matches any of the comma-separated patterns, for example
    /// <c>Hips,*Hand*,Head_End,Leg~2</c>. Patterns compare ignoring
    /// case; <c>*</c> stands for any run of characters, <c>?</c> for one; spaces around a pattern are dropped.
    /// </summary>
    /// <param name="skeleton">The skeleton.</param>
    /// <param name="patterns">The patterns, comma-separated.</param>
    /// <returns>The matching nodes, in HIERARCHY order.</returns>
    /// <exception cref="ArgumentNullException">An argument is null.</exception>
    /// <exception cref="ArgumentException">A pattern is empty.</exception>
    /// <exception cref="KeyNotFoundException">A pattern matches no node; the message names it and suggests the closest names.</exception>
    public static NodeSelection Parse(BvhSkeleton skeleton, string patterns)
    {
        ArgumentNullException.ThrowIfNull(skeleton);
        ArgumentNullException.ThrowIfNull(patterns);
        bool[] selected = Glob.Select(skeleton, patterns, endSites: true);
        return new NodeSelection(skeleton, [.. Enumerable.Range(0, selected.Length).Where(i => selected[i])]);
    }
}
