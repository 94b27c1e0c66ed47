namespace BvhAnimator.Internal;

/// <summary>The joints (never End Sites) that <c>--remove-joints</c> and <c>--keep-joints</c> name: by globs, or as a set.</summary>
internal static class JointSets
{
    /// <summary>
    /// The joints whose <see cref="BvhJoint.UniqueName"/> matches any of the comma-separated patterns (as
    /// <see cref="NodeSelection.Parse"/>: any case, <c>*</c> and <c>?</c>), by <see cref="BvhJoint.Index"/>; End Sites never match.
    /// </summary>
    /// <exception cref="ArgumentException">A pattern is empty.</exception>
    /// <exception cref="KeyNotFoundException">A pattern matches no joint; the message names it and suggests the closest names.</exception>
    public static bool[] Match(BvhSkeleton skeleton, string patterns) => Glob.Select(skeleton, patterns, endSites: false);

    /// <summary>The given joints of <paramref name="skeleton"/>, by <see cref="BvhJoint.Index"/>.</summary>
    /// <exception cref="ArgumentException">A joint is null, an End Site, or not a node of this skeleton.</exception>
    public static bool[] Of(BvhSkeleton skeleton, IEnumerable<BvhJoint> joints, string parameter)
    {
        ArgumentNullException.ThrowIfNull(joints, parameter);
        bool[] selected = new bool[skeleton.Joints.Count];
        foreach (BvhJoint joint in joints)
        {
            if (joint is null || joint.Index < 0 || joint.Index >= skeleton.Joints.Count || !ReferenceEquals(skeleton.Joints[joint.Index], joint))
            {
                throw new ArgumentException($"{(joint is null ? "A null joint" : $"The joint {BvhText.Quote(joint.Name)}")} is not a node of this skeleton.", parameter);
            }

            if (joint.IsEndSite)
            {
                throw new ArgumentException($"{BvhText.Quote(joint.UniqueName)} is an End Site; an End Site goes with its joint.", parameter);
            }

            selected[joint.Index] = true;
        }

        return selected;
    }

    /// <summary>The joints not in <paramref name="selected"/> (End Sites stay unselected): what keeping <paramref name="selected"/> removes.</summary>
    public static bool[] Complement(BvhSkeleton skeleton, bool[] selected)
    {
        bool[] rest = new bool[selected.Length];
        for (int i = 0; i < rest.Length; i++)
        {
            rest[i] = !selected[i] && !skeleton.Joints[i].IsEndSite;
        }

        return rest;
    }
}
