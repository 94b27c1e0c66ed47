using BvhAnimator.Internal;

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

    /// <summary>Options renamed before 1.0, old name to new: an old name is unknown, and its error names the new one.</summary>
    private static readonly Dictionary<string, string> s_renamed = new(StringComparer.Ordinal)
    {
        ["--decimals"] = "--precision",
    };

    /// <summary>The new name of <paramref name="option"/> when it was renamed and <paramref name="command"/> takes the new one, else null.</summary>
    public static string? Renamed(string option, string command) =>
        s_renamed.TryGetValue(option, out string? renamed) && OptionTable.Find(renamed)?.Commands.Contains(command) == true ? renamed : null;

    /// <summary>The candidate within a small edit distance (a third of the word, at least 2), case counting, or null: the library's one search (<see cref="NameSuggestions"/>).</summary>
    public static string? Closest(string word, IEnumerable<string> candidates) => BvhText.ClosestWord(word, candidates);
}
