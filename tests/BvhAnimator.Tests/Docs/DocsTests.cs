using System.Text;
using System.Text.RegularExpressions;

namespace BvhAnimator.Tests;

/// <summary>The docs, one per audience: every README exists, the root one stays short, their links lead somewhere, and no example block goes untested.</summary>
public sealed partial class DocsTests
{
    /// <summary>How many example blocks the READMEs hold: 16 when the root README was split into the five guides, then the rotations guide's 6d and axis-angle examples, the machine-learning session and resampled rotations.</summary>
    private const int ExampleBlockCount = 21;

    public static TheoryData<string> ReadmePaths => [.. Readmes.Paths];

    [Theory]
    [MemberData(nameof(ReadmePaths))]
    public void Readme_OfEachAudience_Exists(string path) =>
        Assert.True(File.Exists(Readmes.FullPath(path)), $"{path} does not exist");

    [Fact]
    public void Readme_Root_IsAtMost300Lines()
    {
        int lines = Readmes.Text("README.md").TrimEnd('\n').Split('\n').Length;
        Assert.True(lines <= 300, $"README.md has {lines} lines; the root README holds at most 300 (the rest goes to the guides beside the projects)");
    }

    [Theory]
    [MemberData(nameof(ReadmePaths))]
    public void Readme_RelativeLinks_LeadToRepositoryFilesAndHeadings(string path)
    {
        string text = Readmes.Text(path);
        string folder = Path.GetDirectoryName(Readmes.FullPath(path))!;
        var broken = new List<string>();
        int checkedLinks = 0;
        foreach (Match link in MarkdownLink().Matches(Prose(text)))
        {
            string target = link.Groups["target"].Value;
            if (target.Contains("://", StringComparison.Ordinal) || target.StartsWith("mailto:", StringComparison.Ordinal))
            {
                continue;
            }

            checkedLinks++;
            int hash = target.IndexOf('#', StringComparison.Ordinal);
            string file = hash < 0 ? target : target[..hash];
            string? anchor = hash < 0 ? null : target[(hash + 1)..];
            string full = file.Length == 0 ? Readmes.FullPath(path) : Path.GetFullPath(Path.Combine(folder, file.Replace('/', Path.DirectorySeparatorChar)));
            if (!full.StartsWith(TestPaths.RepoRoot, StringComparison.Ordinal) || !(File.Exists(full) || Directory.Exists(full)))
            {
                broken.Add($"{target}: no such file in the repository");
            }
            else if (anchor is not null && (!full.EndsWith(".md", StringComparison.Ordinal) || !Anchors(File.ReadAllText(full)).Contains(anchor)))
            {
                broken.Add($"{target}: no heading '#{anchor}' there");
            }
        }

        Assert.True(broken.Count == 0, $"{path}: {string.Join("; ", broken)}");
        Assert.True(path != "README.md" || checkedLinks >= Readmes.Paths.Length - 1, "the root README links to every guide");
    }

    [Fact]
    public void Readme_ExampleBlocks_AreExactlyTheOnesTheTestsRun()
    {
        string[] found = [.. Readmes.Paths.SelectMany(p => ExampleMarker().Matches(Readmes.Text(p)).Select(m => m.Groups["name"].Value))];
        Assert.Equal(ExampleBlockCount, ReadmeTests.TestedBlocks.Length);
        Assert.Equal(ReadmeTests.TestedBlocks.Order(StringComparer.Ordinal), found.Order(StringComparer.Ordinal));
        Assert.All(ReadmeTests.TestedBlocks, name => Readmes.Holding(name));
    }

    [Fact]
    public void Readme_OptionsTable_IsInTheCliGuideOnly()
    {
        string[] holders = [.. Readmes.Paths.Where(p => Readmes.Text(p).Contains("<!-- options-table -->", StringComparison.Ordinal))];
        Assert.Equal([Readmes.CliGuide], holders);
    }

    /// <summary>The text outside fenced code blocks and inline code, where a link is a link.</summary>
    private static string Prose(string text) => Unfenced(text, dropInlineCode: true);

    /// <summary>The lines outside fenced code blocks (where '#' starts no heading), inline code dropped or kept.</summary>
    private static string Unfenced(string text, bool dropInlineCode)
    {
        var prose = new StringBuilder();
        bool fenced = false;
        foreach (string line in text.Split('\n'))
        {
            if (line.TrimStart().StartsWith("```", StringComparison.Ordinal))
            {
                fenced = !fenced;
                continue;
            }

            if (!fenced)
            {
                prose.Append(dropInlineCode ? InlineCode().Replace(line, "") : line).Append('\n');
            }
        }

        return prose.ToString();
    }

    /// <summary>The anchors GitHub gives the headings of a Markdown text: lower case, punctuation dropped, spaces as '-', repeats numbered.</summary>
    private static HashSet<string> Anchors(string text)
    {
        var anchors = new HashSet<string>(StringComparer.Ordinal);
        foreach (string line in Unfenced(text.ReplaceLineEndings("\n"), dropInlineCode: false).Split('\n'))
        {
            Match heading = Heading().Match(line);
            if (!heading.Success)
            {
                continue;
            }

            var slug = new StringBuilder();
            foreach (char c in heading.Groups["title"].Value.Trim().ToLowerInvariant())
            {
                if (char.IsLetterOrDigit(c) || c is '-' or '_')
                {
                    slug.Append(c);
                }
                else if (c == ' ')
                {
                    slug.Append('-');
                }
            }

            string anchor = slug.ToString();
            for (int n = 1; !anchors.Add(anchor); n++)
            {
                anchor = $"{slug}-{n}";
            }
        }

        return anchors;
    }

    [GeneratedRegex(@"!?\[[^\]\n]*\]\((?<target>[^)\s]+)\)")]
    private static partial Regex MarkdownLink();

    [GeneratedRegex(@"`[^`\n]*`")]
    private static partial Regex InlineCode();

    [GeneratedRegex(@"^#{1,6}\s+(?<title>.+)$")]
    private static partial Regex Heading();

    [GeneratedRegex(@"^<!-- readme-example: (?<name>\S+) -->$", RegexOptions.Multiline)]
    private static partial Regex ExampleMarker();
}
