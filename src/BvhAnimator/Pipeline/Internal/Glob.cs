namespace BvhAnimator.Internal;

/// <summary>Shell-style wildcards, ignoring case: <c>*</c> any run of characters, <c>?</c> one character.</summary>
internal static class Glob
{
    /// <summary>Whether <paramref name="text"/> matches <paramref name="pattern"/> as a whole.</summary>
    public static bool Matches(string pattern, string text)
    {
        int p = 0;
        int t = 0;
        int star = -1;
        int resume = 0;
        while (t < text.Length)
        {
            if (p < pattern.Length && (pattern[p] == '?' || SameLetter(pattern[p], text[t])))
            {
                p++;
                t++;
            }
            else if (p < pattern.Length && pattern[p] == '*')
            {
                star = p++;
                resume = t;
            }
            else if (star >= 0)
            {
                p = star + 1;
                t = ++resume;
            }
            else
            {
                return false;
            }
        }

        while (p < pattern.Length && pattern[p] == '*')
        {
            p++;
        }

        return p == pattern.Length;
    }

    private static bool SameLetter(char a, char b) => a == b || char.ToUpperInvariant(a) == char.ToUpperInvariant(b);

    /// <summary>
    /// The nodes of <paramref name="skeleton"/> that comma-separated <paramref name="patterns"/> match (by <see cref="BvhJoint.UniqueName"/>,
    /// any case, <c>*</c> and <c>?</c>), by index: the one matcher behind <c>--joints</c> and the joint edits.
    /// </summary>
    /// <param name="skeleton">The hierarchy.</param>
    /// <param name="patterns">The patterns.</param>
    /// <param name="endSites">Whether End Sites can be matched (for the edits they cannot: an End Site goes with its joint).</param>
    /// <exception cref="ArgumentException">A pattern is empty.</exception>
    /// <exception cref="KeyNotFoundException">A pattern matches nothing; the message names it and suggests the closest names.</exception>
    public static bool[] Select(BvhSkeleton skeleton, string patterns, bool endSites)
    {
        ArgumentNullException.ThrowIfNull(patterns);
        bool[] selected = new bool[skeleton.Joints.Count];
        foreach (string raw in patterns.Split(','))
        {
            string pattern = raw.Trim();
            if (pattern.Length == 0)
            {
                throw new ArgumentException($"an empty joint name in {BvhText.Quote(patterns)}", nameof(patterns));
            }

            bool any = false;
            foreach (BvhJoint joint in skeleton.Joints)
            {
                if ((endSites || !joint.IsEndSite) && Matches(pattern, joint.UniqueName))
                {
                    selected[joint.Index] = true;
                    any = true;
                }
            }

            if (!any)
            {
                if (!endSites && skeleton.Joints.Any(j => j.IsEndSite && Matches(pattern, j.UniqueName)))
                {
                    throw new KeyNotFoundException($"{BvhText.Quote(pattern)} matches only End Sites; an End Site goes with its joint, name the joint");
                }

                _ = skeleton[pattern]; // the indexer's message names the pattern and suggests the closest names
                throw new KeyNotFoundException($"no joint {BvhText.Quote(pattern)}");
            }
        }

        return selected;
    }
}
