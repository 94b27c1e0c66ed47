namespace BvhAnimator.Cli;

/// <summary>"Did you mean ...?" for mistyped options and commands.</summary>
internal static class Suggest
{
    public static readonly string[] Commands = ["positions", "info", "sample", "matrices", "rotations", "channels", "convert", "render", "completion", "help"];

    /// <summary>"a", "a and b", "a, b and c".</summary>
    public static string JoinAnd(IReadOnlyList<string> words) => Join(words, "and");

    /// <summary>"a", "a or b", "a, b or c".</summary>
    public static string JoinOr(IReadOnlyList<string> words) => Join(words, "or");

    private static string Join(IReadOnlyList<string> words, string last) =>
        words.Count <= 1 ? string.Concat(words) : $"{string.Join(", ", words.Take(words.Count - 1))} {last} {words[^1]}";

    /// <summary>A usage error for an unknown option, naming the closest valid one when there is a close one.</summary>
    public static UsageException UnknownOption(string option, IEnumerable<string> valid)
    {
        string? closest = Closest(option, valid);
        return new UsageException(closest is null ? $"unknown option {BvhText.Quote(option)}" : $"unknown option {BvhText.Quote(option)}; did you mean '{closest}'?");
    }

    /// <summary>The candidate within a small edit distance (a third of the word, at least 2), or null.</summary>
    public static string? Closest(string word, IEnumerable<string> candidates)
    {
        string? best = null;
        int bestDistance = int.MaxValue;
        foreach (string candidate in candidates)
        {
            int distance = Distance(word, candidate);
            if (distance < bestDistance)
            {
                bestDistance = distance;
                best = candidate;
            }
        }

        return bestDistance <= Math.Max(2, word.Length / 3) ? best : null;
    }

    /// <summary>Levenshtein distance, ordinal.</summary>
    private static int Distance(string a, string b)
    {
        int[] previous = new int[b.Length + 1];
        int[] current = new int[b.Length + 1];
        for (int j = 0; j <= b.Length; j++)
        {
            previous[j] = j;
        }

        for (int i = 1; i <= a.Length; i++)
        {
            current[0] = i;
            for (int j = 1; j <= b.Length; j++)
            {
                int cost = a[i - 1] == b[j - 1] ? 0 : 1;
                current[j] = Math.Min(Math.Min(current[j - 1] + 1, previous[j] + 1), previous[j - 1] + cost);
            }

            (previous, current) = (current, previous);
        }

        return previous[b.Length];
    }
}
