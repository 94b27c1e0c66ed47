namespace BvhAnimator;

/// <summary>How <see cref="BvhRetargeter"/> matches joints and measures hip heights.</summary>
public sealed class RetargetOptions
{
    /// <summary>
    /// Pairs of joint names matched before any other rule: a source joint's name and the target joint it drives. A target joint
    /// appears at most once; a source joint may drive several. Read from a CSV file with <see cref="ReadMapFile"/>.
    /// </summary>
    public IReadOnlyList<(string Source, string Target)> Map { get; init; } = [];

    /// <summary>The up axis the rest hip heights are measured along (<see cref="UpAxis.Y"/> by default), as for <see cref="FrameSource.InPlace"/>.</summary>
    public UpAxis Up { get; init; } = UpAxis.Y;

    /// <summary>Reads a joint map: a header line <c>source,target</c>, then one pair a line (blank lines are skipped; names are trimmed and hold no comma).</summary>
    /// <param name="path">The CSV file.</param>
    /// <param name="source">The skeleton the source names are of.</param>
    /// <param name="target">The skeleton the target names are of.</param>
    /// <returns>The pairs, in file order.</returns>
    /// <exception cref="BvhFormatException">The header is not <c>source,target</c>; a line is not two names; a name is not a joint (End Sites are not) of its skeleton; a target joint is paired twice. The message gives the file, line and column.</exception>
    public static IReadOnlyList<(string Source, string Target)> ReadMapFile(string path, BvhSkeleton source, BvhSkeleton target)
    {
        ArgumentNullException.ThrowIfNull(path);
        ArgumentNullException.ThrowIfNull(source);
        ArgumentNullException.ThrowIfNull(target);
        using var reader = new StreamReader(path);
        return ReadMap(reader, path, source, target);
    }

    /// <summary>Reads a joint map from text, as <see cref="ReadMapFile"/>.</summary>
    /// <param name="reader">The CSV text.</param>
    /// <param name="sourceName">The name errors give for the text, usually its file's.</param>
    /// <param name="source">The skeleton the source names are of.</param>
    /// <param name="target">The skeleton the target names are of.</param>
    /// <returns>The pairs, in file order.</returns>
    /// <exception cref="BvhFormatException">As <see cref="ReadMapFile"/>.</exception>
    public static IReadOnlyList<(string Source, string Target)> ReadMap(TextReader reader, string sourceName, BvhSkeleton source, BvhSkeleton target)
    {
        ArgumentNullException.ThrowIfNull(reader);
        ArgumentNullException.ThrowIfNull(sourceName);
        ArgumentNullException.ThrowIfNull(source);
        ArgumentNullException.ThrowIfNull(target);
        var pairs = new List<(string Source, string Target)>();
        var lines = new Dictionary<string, int>(StringComparer.Ordinal);
        int number = 0;
        bool header = false;
        for (string? line = reader.ReadLine(); line is not null; line = reader.ReadLine())
        {
            number++;
            if (line.Trim().Length == 0)
            {
                continue;
            }

            string[] fields = line.Split(',');
            if (!header)
            {
                if (fields.Length != 2 || !fields[0].Trim().Equals("source", StringComparison.OrdinalIgnoreCase) || !fields[1].Trim().Equals("target", StringComparison.OrdinalIgnoreCase))
                {
                    BvhFormatException.Throw(sourceName, number, 1, $"expected the header 'source,target', found '{line.Trim()}'");
                }

                header = true;
                continue;
            }

            if (fields.Length != 2)
            {
                BvhFormatException.Throw(sourceName, number, 1, $"expected two joint names, source and target, separated by a comma; found {fields.Length} field{(fields.Length == 1 ? "" : "s")}");
            }

            string from = Name(fields[0], source, "source", sourceName, number, 1);
            string to = Name(fields[1], target, "target", sourceName, number, fields[0].Length + 2);
            if (lines.TryGetValue(to, out int first))
            {
                BvhFormatException.Throw(sourceName, number, fields[0].Length + 2, $"the target joint '{to}' is already paired, on line {first}");
            }

            lines.Add(to, number);
            pairs.Add((from, to));
        }

        if (!header)
        {
            BvhFormatException.Throw(sourceName, Math.Max(number, 1), 1, "expected the header 'source,target'; the map is empty");
        }

        return pairs;
    }

    private static string Name(string field, BvhSkeleton skeleton, string side, string sourceName, int line, int column)
    {
        string name = field.Trim();
        int at = column + (field.Length - field.TrimStart().Length);
        if (name.Length == 0)
        {
            BvhFormatException.Throw(sourceName, line, at, $"the {side} joint name is empty");
        }

        if (!skeleton.TryGetJoint(name, out BvhJoint? joint) || joint.IsEndSite)
        {
            BvhFormatException.Throw(sourceName, line, at, $"'{name}' is not a joint of the {side} skeleton");
        }

        return name;
    }
}
