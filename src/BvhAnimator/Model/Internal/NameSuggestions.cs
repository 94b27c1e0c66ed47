namespace BvhAnimator.Internal;

/// <summary>
/// "Did you mean ...?": the names closest to one that is not there, for joints (the library's messages) and for the
/// CLI's options and commands. One implementation, linear in the number of names: a banded Levenshtein distance that
/// stops past the distance that could still matter (so each name costs its length times a small band), a length
/// pre-filter, a fixed number of results kept, and at most <see cref="MaxCandidates"/> names examined.
/// </summary>
internal static class NameSuggestions
{
    /// <summary>The most names examined; a skeleton with more is searched in its first ones.</summary>
    public const int MaxCandidates = 1 << 20;

    private const int MaxJointSuggestions = 3;

    /// <summary>
    /// The joint names (each node's name and unique name) that differ from <paramref name="name"/> only in case; when
    /// there are none, the names at the smallest edit distance, ignoring case, if that is at most a third of the name's
    /// length (and at least 1, at most 3 edits). At most 3, the first in HIERARCHY order.
    /// </summary>
    /// <remarks>
    /// When spelling finds nothing, the names are compared by what they say: without a rig prefix (<c>mixamorig:</c>), case,
    /// separators, and with the side written one way (<c>LeftHand</c>, <c>lHand</c>, <c>Hand_L</c> and <c>mixamorig:LeftHand</c>
    /// are all <c>l</c> + <c>hand</c>), so <c>data.Skeleton["LeftHand"]</c> in a file that says <c>lHand</c> offers it.
    /// </remarks>
    public static List<string> Closest(string name, IReadOnlyList<BvhJoint> joints)
    {
        List<string> spelled = Closest(name, JointNames(joints), Math.Clamp(name.Length / 3, 1, 3), MaxJointSuggestions, ignoreCase: true, preferCaseVariants: true);
        if (spelled.Count > 0)
        {
            return spelled;
        }

        string key = MeaningKey(name);
        if (key.Length < 2)
        {
            return spelled;
        }

        var meant = new List<string>();
        int examined = 0;
        foreach (string candidate in JointNames(joints))
        {
            if (++examined > MaxCandidates || meant.Count == MaxJointSuggestions)
            {
                break;
            }

            if (string.Equals(MeaningKey(candidate), key, StringComparison.Ordinal) && !meant.Contains(candidate))
            {
                meant.Add(candidate);
            }
        }

        return meant;
    }

    /// <summary>
    /// A joint name reduced to what it says: the part after the last <c>:</c> or <c>|</c> (a rig or namespace prefix), lower
    /// case, letters and digits only, with a side word (<c>left</c>/<c>right</c> or a lone <c>l</c>/<c>r</c>, at the start or at
    /// the end after a separator) written as one leading <c>l</c> or <c>r</c>.
    /// </summary>
    internal static string MeaningKey(string name)
    {
        ReadOnlySpan<char> rest = name.AsSpan();
        int prefix = rest.LastIndexOfAny(':', '|');
        rest = rest[(prefix + 1)..];
        var words = new List<string>();
        var word = new System.Text.StringBuilder();
        for (int i = 0; i < rest.Length; i++)
        {
            char c = rest[i];
            bool boundary = !char.IsLetterOrDigit(c) || (i > 0 && char.IsUpper(c) && char.IsLower(rest[i - 1]));
            if (boundary && word.Length > 0)
            {
                words.Add(word.ToString());
                word.Clear();
            }

            if (char.IsLetterOrDigit(c))
            {
                word.Append(char.ToLowerInvariant(c));
            }
        }

        if (word.Length > 0)
        {
            words.Add(word.ToString());
        }

        string side = "";
        if (words.Count > 1 && Side(words[0]) is string first)
        {
            side = first;
            words.RemoveAt(0);
        }
        else if (words.Count > 1 && Side(words[^1]) is string last)
        {
            side = last;
            words.RemoveAt(words.Count - 1);
        }

        return side + string.Concat(words);
    }

    private static string? Side(string word) => word switch
    {
        "l" or "left" => "l",
        "r" or "right" => "r",
        _ => null,
    };

    /// <summary>The first of the words at the smallest edit distance, case counting, if that is at most a third of the word's length (at least 2); or null.</summary>
    public static string? ClosestWord(string word, IEnumerable<string> candidates) =>
        Closest(word, candidates, Math.Max(2, word.Length / 3), 1, ignoreCase: false, preferCaseVariants: false) is [string best] ? best : null;

    /// <summary>
    /// The distinct candidates at the smallest edit distance from <paramref name="word"/>, if that is at most
    /// <paramref name="maxDistance"/>: the first <paramref name="maxResults"/> of them, in the candidates' order. With
    /// <paramref name="preferCaseVariants"/>, candidates equal to the word but for case come first and alone.
    /// </summary>
    public static List<string> Closest(string word, IEnumerable<string> candidates, int maxDistance, int maxResults, bool ignoreCase, bool preferCaseVariants)
    {
        var caseVariants = new List<string>();
        var close = new List<string>();
        int best = maxDistance;
        int examined = 0;
        foreach (string candidate in candidates)
        {
            if (++examined > MaxCandidates || caseVariants.Count == maxResults)
            {
                break;
            }

            if (preferCaseVariants && string.Equals(candidate, word, StringComparison.OrdinalIgnoreCase))
            {
                if (!caseVariants.Contains(candidate))
                {
                    caseVariants.Add(candidate);
                }

                continue;
            }

            if (caseVariants.Count > 0)
            {
                continue; // case variants win: distances no longer matter
            }

            int distance = EditDistance(word, candidate, best, ignoreCase);
            if (distance > best)
            {
                continue;
            }

            if (distance < best)
            {
                close.Clear();
                best = distance;
            }

            if (close.Count < maxResults && !close.Contains(candidate))
            {
                close.Add(candidate);
            }
        }

        return caseVariants.Count > 0 ? caseVariants : close;
    }

    /// <summary>
    /// The Levenshtein distance of two strings, ordinal or ignoring case, or <paramref name="limit"/> + 1 when it is
    /// more than <paramref name="limit"/>. Only the cells within <paramref name="limit"/> of the diagonal are computed,
    /// and it stops at the first row past the limit: O(length × limit) time.
    /// </summary>
    public static int EditDistance(ReadOnlySpan<char> a, ReadOnlySpan<char> b, int limit, bool ignoreCase = true)
    {
        limit = Math.Max(limit, 0);
        if (a.Length > b.Length)
        {
            ReadOnlySpan<char> longer = a; // the distance is symmetric; rows over the shorter
            a = b;
            b = longer;
        }

        int beyond = limit + 1;
        if (b.Length - a.Length > limit)
        {
            return beyond;
        }

        if (a.Length == 0)
        {
            return Math.Min(b.Length, beyond);
        }

        Span<int> previous = b.Length < 256 ? stackalloc int[b.Length + 1] : new int[b.Length + 1];
        Span<int> current = b.Length < 256 ? stackalloc int[b.Length + 1] : new int[b.Length + 1];
        for (int j = 0; j <= b.Length; j++)
        {
            previous[j] = Math.Min(j, beyond);
        }

        for (int i = 1; i <= a.Length; i++)
        {
            int low = Math.Max(1, i - limit);
            int high = (int)Math.Min(b.Length, (long)i + limit);
            current[low - 1] = low == 1 ? Math.Min(i, beyond) : beyond;
            int rowMin = current[low - 1];
            char ca = ignoreCase ? char.ToUpperInvariant(a[i - 1]) : a[i - 1];
            for (int j = low; j <= high; j++)
            {
                char cb = ignoreCase ? char.ToUpperInvariant(b[j - 1]) : b[j - 1];
                int value = previous[j - 1] + (ca == cb ? 0 : 1);
                value = Math.Min(value, current[j - 1] + 1);
                if (j <= i - 1 + limit)
                {
                    value = Math.Min(value, previous[j] + 1); // previous[j] lies in the previous row's band
                }

                current[j] = Math.Min(value, beyond);
                rowMin = Math.Min(rowMin, current[j]);
            }

            if (rowMin > limit)
            {
                return beyond;
            }

            Span<int> swap = previous;
            previous = current;
            current = swap;
        }

        return Math.Min(previous[b.Length], beyond);
    }

    /// <summary>Each node's name, then its unique name when that differs, in HIERARCHY order.</summary>
    private static IEnumerable<string> JointNames(IReadOnlyList<BvhJoint> joints)
    {
        foreach (BvhJoint joint in joints)
        {
            yield return joint.Name;
            if (!string.Equals(joint.UniqueName, joint.Name, StringComparison.Ordinal))
            {
                yield return joint.UniqueName;
            }
        }
    }
}
