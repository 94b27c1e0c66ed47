namespace BvhAnimator.Tests;

/// <summary>
/// The repository's READMEs, one per audience, read once. Example blocks (after <c>&lt;!-- readme-example: NAME --&gt;</c>)
/// are looked up in whichever README holds them, so a block can move between the guides without losing its test.
/// </summary>
internal static class Readmes
{
    /// <summary>Every README, as a path from the repository root with '/' separators: the root one first.</summary>
    public static readonly string[] Paths =
    [
        "README.md",
        "src/BvhAnimator/README.md",
        "src/BvhAnimator.Cli/README.md",
        "src/BvhAnimator.Benchmarks/README.md",
        "tests/BvhAnimator.Tests/README.md",
    ];

    /// <summary>The CLI guide, which holds the generated option table.</summary>
    public const string CliGuide = "src/BvhAnimator.Cli/README.md";

    private static readonly Lazy<Dictionary<string, string>> s_texts = new(() => Paths
        .Where(p => File.Exists(FullPath(p)))
        .ToDictionary(p => p, p => File.ReadAllText(FullPath(p)).ReplaceLineEndings("\n"), StringComparer.Ordinal));

    /// <summary>The absolute path of a README given from the repository root.</summary>
    public static string FullPath(string path) => Path.Combine(TestPaths.RepoRoot, path.Replace('/', Path.DirectorySeparatorChar));

    /// <summary>The text of a README (LF line ends); fails the test when it does not exist.</summary>
    public static string Text(string path)
    {
        Assert.True(s_texts.Value.TryGetValue(path, out string? text), $"{path} does not exist");
        return text;
    }

    /// <summary>The README holding the one block named <paramref name="name"/>; fails unless exactly one holds it, once.</summary>
    public static string Holding(string name)
    {
        string marker = Marker(name);
        string[] holders = [.. Paths.Where(p => s_texts.Value.TryGetValue(p, out string? t) && t.Contains(marker, StringComparison.Ordinal))];
        Assert.True(holders.Length == 1, $"'{marker.Trim()}' is in {holders.Length} READMEs ({string.Join(", ", holders)}); it must be in exactly one");
        string text = s_texts.Value[holders[0]];
        int first = text.IndexOf(marker, StringComparison.Ordinal);
        Assert.True(text.IndexOf(marker, first + 1, StringComparison.Ordinal) < 0, $"{holders[0]} holds '{marker.Trim()}' twice");
        return holders[0];
    }

    /// <summary>The lines of the fenced block after <c>&lt;!-- readme-example: name --&gt;</c>, in whichever README holds it.</summary>
    public static string[] Block(string name)
    {
        string text = Text(Holding(name));
        string marker = Marker(name);
        int at = text.IndexOf(marker, StringComparison.Ordinal);
        int open = text.IndexOf('\n', at + marker.Length) + 1;
        int close = text.IndexOf("\n```", open, StringComparison.Ordinal);
        return text[open..close].Split('\n');
    }

    private static string Marker(string name) => $"<!-- readme-example: {name} -->\n";
}
