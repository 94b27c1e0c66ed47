using System.Text.RegularExpressions;

namespace BvhAnimator.Tests;

/// <summary>
/// The folder maps of the root README and the library guide name exactly the library's parts: every top folder of
/// <c>src/BvhAnimator</c> that holds sources, none that does not exist, and (in the guide) each part's namespace.
/// </summary>
public sealed partial class FolderMapTests
{
    private const string LibraryGuide = "src/BvhAnimator/README.md";

    public static TheoryData<string> MapHolders => ["README.md", LibraryGuide];

    [Theory]
    [MemberData(nameof(MapHolders))]
    public void FolderMap_OfTheLibrary_NamesEveryPartAndNoOther(string readme)
    {
        string[] named = [.. MapRows(readme).SelectMany(row => row.Folders).Distinct(StringComparer.Ordinal).Order(StringComparer.Ordinal)];
        Assert.Equal(Parts(), named);
    }

    [Fact]
    public void FolderMap_LibraryGuide_GivesEachPartsNamespace()
    {
        var wrong = new List<string>();
        foreach ((string[] folders, string ns) in MapRows(LibraryGuide))
        {
            foreach (string folder in folders)
            {
                string[] actual = [.. Directory.EnumerateFiles(Path.Combine(Library, folder), "*.cs")
                    .Select(f => FileNamespace().Match(File.ReadAllText(f)).Groups["ns"].Value)
                    .Distinct(StringComparer.Ordinal)];
                if (actual.Length != 1 || actual[0] != ns)
                {
                    wrong.Add($"{folder} says {ns}, its files say {string.Join(", ", actual)}");
                }
            }
        }

        Assert.True(wrong.Count == 0, string.Join("; ", wrong));
    }

    private static string Library => Path.Combine(TestPaths.RepoRoot, "src", "BvhAnimator");

    /// <summary>The library's top folders that hold C# sources directly, with a trailing '/'.</summary>
    private static string[] Parts() =>
    [
        .. Directory.EnumerateDirectories(Library)
            .Where(d => Directory.EnumerateFiles(d, "*.cs").Any())
            .Select(d => Path.GetFileName(d) + "/")
            .Order(StringComparer.Ordinal),
    ];

    /// <summary>The rows of the table under the README's "Architecture" heading whose first cell names folders: the folders and the namespace cell.</summary>
    private static IEnumerable<(string[] Folders, string Namespace)> MapRows(string readme)
    {
        string text = Readmes.Text(readme);
        int section = text.IndexOf("\n## Architecture\n", StringComparison.Ordinal);
        Assert.True(section >= 0, $"{readme} has no Architecture section");
        int next = text.IndexOf("\n## ", section + 1, StringComparison.Ordinal);
        string body = next < 0 ? text[section..] : text[section..next];
        bool any = false;
        foreach (Match row in TableRow().Matches(body))
        {
            string[] folders = [.. Folder().Matches(row.Groups["first"].Value).Select(m => m.Groups["name"].Value)];
            if (folders.Length > 0)
            {
                any = true;
                yield return (folders, row.Groups["second"].Value.Trim().Trim('`'));
            }
        }

        Assert.True(any, $"{readme}'s Architecture section has no folder table");
    }

    [GeneratedRegex(@"^\|(?<first>[^|\n]*)\|(?<second>[^|\n]*)\|", RegexOptions.Multiline)]
    private static partial Regex TableRow();

    [GeneratedRegex(@"`(?<name>[A-Za-z]+/)`")]
    private static partial Regex Folder();

    [GeneratedRegex(@"^namespace (?<ns>[A-Za-z.]+);", RegexOptions.Multiline)]
    private static partial Regex FileNamespace();
}
