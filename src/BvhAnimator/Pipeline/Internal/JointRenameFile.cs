namespace BvhAnimator.Internal;

/// <summary>A rename table: a header line <c>old,new</c>, then one <c>OLD,NEW</c> pair a line (blank lines skipped).</summary>
internal static class JointRenameFile
{
    public static List<KeyValuePair<string, string>> Read(TextReader reader, string sourceName, BvhSkeleton skeleton)
    {
        var pairs = new List<KeyValuePair<string, string>>();
        var places = new List<(int Line, int OldColumn, int NewColumn)>();
        bool header = false;
        int number = 0;
        while (reader.ReadLine() is string line)
        {
            number++;
            if (number == 1 && line.StartsWith('\uFEFF'))
            {
                line = line[1..];
            }

            if (line.Trim().Length == 0)
            {
                continue;
            }

            int comma = line.IndexOf(',', StringComparison.Ordinal);
            if (!header)
            {
                if (comma < 0 || !line[..comma].Trim().Equals("old", StringComparison.OrdinalIgnoreCase) || !line[(comma + 1)..].Trim().Equals("new", StringComparison.OrdinalIgnoreCase))
                {
                    BvhFormatException.Throw(sourceName, number, 1, $"expected the header line 'old,new', found {BvhText.Quote(line)}");
                }

                header = true;
                continue;
            }

            if (comma < 0 || line.IndexOf(',', comma + 1) >= 0)
            {
                BvhFormatException.Throw(sourceName, number, comma < 0 ? 1 : line.IndexOf(',', comma + 1) + 1, $"expected OLD,NEW (two names and one comma), found {BvhText.Quote(line)}");
            }

            string old = line[..comma].Trim();
            string name = line[(comma + 1)..].Trim();
            int oldColumn = Column(line, 0);
            int newColumn = Column(line, comma + 1);
            if (old.Length == 0 || name.Length == 0)
            {
                BvhFormatException.Throw(sourceName, number, old.Length == 0 ? oldColumn : newColumn, $"an empty {(old.Length == 0 ? "old" : "new")} name");
            }

            pairs.Add(new(old, name));
            places.Add((number, oldColumn, newColumn));
        }

        if (!header)
        {
            BvhFormatException.Throw(sourceName, Math.Max(number, 1), 1, "expected the header line 'old,new', found an empty file");
        }

        if (RenameEdit.Problem(skeleton, pairs) is (int pair, bool atNew, string reason, _))
        {
            BvhFormatException.Throw(sourceName, places[pair].Line, atNew ? places[pair].NewColumn : places[pair].OldColumn, reason);
        }

        return pairs;
    }

    /// <summary>The 1-based column of the first non-blank character at or after <paramref name="start"/>.</summary>
    private static int Column(string line, int start)
    {
        int i = start;
        while (i < line.Length && char.IsWhiteSpace(line[i]) && line[i] != ',')
        {
            i++;
        }

        return i + 1;
    }
}
