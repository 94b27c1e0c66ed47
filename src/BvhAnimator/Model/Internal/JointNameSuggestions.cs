namespace BvhAnimator.Internal;

/// <summary>The closest joint names to one that is not in a skeleton, for "did you mean" messages.</summary>
internal static class JointNameSuggestions
{
    private const int MaxSuggestions = 3;

    /// <summary>
    /// The names that differ from <paramref name="name"/> only in case; when there are none, the names at the
    /// smallest edit distance, if that is at most a third of the name's length (and at least 1, at most 3 edits).
    /// </summary>
    public static List<string> Closest(string name, IReadOnlyList<BvhJoint> joints)
    {
        var caseOnly = new List<string>();
        var close = new List<string>();
        int best = Math.Clamp(name.Length / 3, 1, 3);
        foreach (BvhJoint joint in joints)
        {
            foreach (string candidate in (ReadOnlySpan<string>)[joint.Name, joint.UniqueName])
            {
                if (caseOnly.Contains(candidate) || close.Contains(candidate))
                {
                    continue;
                }

                if (string.Equals(candidate, name, StringComparison.OrdinalIgnoreCase))
                {
                    caseOnly.Add(candidate);
                    continue;
                }

                int distance = EditDistance(name, candidate, best);
                if (distance < best)
                {
                    close.Clear();
                    best = distance;
                }

                if (distance <= best)
                {
                    close.Add(candidate);
                }
            }
        }

        List<string> found = caseOnly.Count > 0 ? caseOnly : close;
        return found.Count > MaxSuggestions ? found[..MaxSuggestions] : found;
    }

    /// <summary>The Levenshtein distance of two names, ignoring case, or <paramref name="limit"/> + 1 when it is more than <paramref name="limit"/>.</summary>
    internal static int EditDistance(string a, string b, int limit)
    {
        if (Math.Abs(a.Length - b.Length) > limit)
        {
            return limit + 1;
        }

        int[] previous = new int[b.Length + 1];
        int[] current = new int[b.Length + 1];
        for (int j = 0; j <= b.Length; j++)
        {
            previous[j] = j;
        }

        for (int i = 1; i <= a.Length; i++)
        {
            current[0] = i;
            int rowMin = i;
            for (int j = 1; j <= b.Length; j++)
            {
                int substitution = char.ToUpperInvariant(a[i - 1]) == char.ToUpperInvariant(b[j - 1]) ? 0 : 1;
                current[j] = Math.Min(Math.Min(previous[j] + 1, current[j - 1] + 1), previous[j - 1] + substitution);
                rowMin = Math.Min(rowMin, current[j]);
            }

            if (rowMin > limit)
            {
                return limit + 1;
            }

            (previous, current) = (current, previous);
        }

        return Math.Min(previous[b.Length], limit + 1);
    }
}
