namespace BvhAnimator.Internal;

/// <summary>
/// The default feet of the features export: on each side (left, right: the mirror partner rule of <see cref="MirrorPairs"/>),
/// the lowest node in the rest pose along the up axis among the End Sites of joints whose names contain <c>toe</c>,
/// <c>foot</c> or <c>ankle</c> (any case).
/// </summary>
internal static class FootFinder
{
    private static readonly string[] s_words = ["toe", "foot", "ankle"];

    /// <summary>The default feet of <paramref name="skeleton"/>, at most one per side, in HIERARCHY order; none when no End Site qualifies.</summary>
    public static NodeSelection Find(BvhSkeleton skeleton, UpAxis up)
    {
        var mirror = MirrorPairs.Find(skeleton);
        Vector3d[] rest = GltfBoneMesh.RestPositions(skeleton.Joints);
        BvhJoint? left = null;
        BvhJoint? right = null;
        foreach (BvhJoint end in skeleton.Joints.Where(j => j.IsEndSite))
        {
            BvhJoint parent = end.Parent!;
            if (!s_words.Any(w => parent.Name.Contains(w, StringComparison.OrdinalIgnoreCase)) || ReferenceEquals(mirror.PartnerOf(end), end))
            {
                continue;
            }

            switch (SideOf(parent.Name, mirror.PartnerOf(parent).Name))
            {
                case true when Lower(end, left):
                    left = end;
                    break;
                case false when Lower(end, right):
                    right = end;
                    break;
            }
        }

        return NodeSelection.All(skeleton).Where(j => ReferenceEquals(j, left) || ReferenceEquals(j, right));

        // Strictly lower wins, so of equal heights the first in HIERARCHY order stays.
        bool Lower(BvhJoint candidate, BvhJoint? best) => best is null || Height(rest[candidate.Index], up) < Height(rest[best.Index], up);
    }

    /// <summary>A position's coordinate along the up axis.</summary>
    public static double Height(Vector3d position, UpAxis up) => up == UpAxis.Y ? position.Y : position.Z;

    /// <summary>
    /// Whether <paramref name="name"/> is on the left (true) or the right (false), by the rule of <see cref="MirrorNames"/> that
    /// made its partner's name <paramref name="partner"/>: the first <c>Left</c>/<c>Right</c> word, the first side token, or the
    /// leading letter; null when no rule did.
    /// </summary>
    public static bool? SideOf(string name, string partner)
    {
        if (string.Equals(name, partner, StringComparison.Ordinal))
        {
            return null;
        }

        if (string.Equals(MirrorNames.SwapWords(name), partner, StringComparison.Ordinal))
        {
            int l = name.IndexOf("left", StringComparison.OrdinalIgnoreCase);
            int r = name.IndexOf("right", StringComparison.OrdinalIgnoreCase);
            return l >= 0 && (r < 0 || l < r);
        }

        string swapped = MirrorNames.SwapTokens(name);
        if (string.Equals(swapped, partner, StringComparison.Ordinal))
        {
            for (int i = 0; i < name.Length; i++)
            {
                if (name[i] != swapped[i])
                {
                    return name[i] is 'L' or 'l';
                }
            }
        }

        if (string.Equals(MirrorNames.SwapLeading(name), partner, StringComparison.Ordinal))
        {
            return name[0] is 'L' or 'l';
        }

        return null;
    }
}
