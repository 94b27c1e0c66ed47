namespace BvhAnimator.Cli;

/// <summary>convert's --remove-joints, --keep-joints and --rename: joints named by the input's names.</summary>
internal static class JointEditOptions
{
    /// <summary>What can be checked before a file is read: one of --remove-joints and --keep-joints, no empty name, and OLD=NEW pairs.</summary>
    public static void Validate(ParsedArgs args)
    {
        if (args.Has("--remove-joints") && args.Has("--keep-joints"))
        {
            throw new UsageException("--remove-joints and --keep-joints cannot be combined: --keep-joints removes every joint it does not name");
        }

        foreach (string option in (string[])["--remove-joints", "--keep-joints"])
        {
            if (args.Text(option) is string list && list.Split(',').Any(name => name.Trim().Length == 0))
            {
                throw new UsageException($"{option} {BvhText.Quote(list)} has an empty name");
            }
        }

        if (args.Text("--rename") is string rename)
        {
            if (rename.Length == 0)
            {
                throw new UsageException("--rename needs OLD=NEW pairs or a FILE.csv, not an empty string");
            }

            if (rename.Contains('=', StringComparison.Ordinal))
            {
                _ = InlinePairs(rename);
            }
        }
    }

    /// <summary>The source without the joints --remove-joints names, or with only those --keep-joints names; the source itself without either.</summary>
    public static FrameSource RemoveOrKeep(FrameSource source, ParsedArgs args, BvhTranslationMode mode)
    {
        string option = args.Has("--keep-joints") ? "--keep-joints" : "--remove-joints";
        if (args.Text(option) is not string patterns)
        {
            return source;
        }

        try
        {
            return option == "--keep-joints" ? source.KeepJoints(patterns, mode) : source.RemoveJoints(patterns, mode);
        }
        catch (Exception e) when (e is KeyNotFoundException or ArgumentException)
        {
            throw new UsageException($"{option}: {Reason(e)}");
        }
    }

    /// <summary>
    /// The pairs of --rename (OLD=NEW,... or a FILE.csv: header old,new, one pair a line), checked against the input's skeleton:
    /// an unknown name or a collision is a usage error for pairs, a positioned error in the file; null without --rename.
    /// </summary>
    public static IReadOnlyList<KeyValuePair<string, string>>? Renames(ParsedArgs args, BvhSkeleton input)
    {
        if (args.Text("--rename") is not string rename)
        {
            return null;
        }

        if (rename.Contains('=', StringComparison.Ordinal))
        {
            List<KeyValuePair<string, string>> pairs = InlinePairs(rename);
            try
            {
                // Checked on the input's joints (the options name joints by the input's names), on a take without frames.
                _ = BvhEdit.RenameJoints(new BvhData(input, 0, 1.0, []), pairs);
            }
            catch (Exception e) when (e is KeyNotFoundException or ArgumentException)
            {
                throw new UsageException($"--rename: {Reason(e)}");
            }

            return pairs;
        }

        return CliApp.WithFileErrors(rename, () =>
        {
            using var reader = new StreamReader(rename, detectEncodingFromByteOrderMarks: true);
            return BvhEdit.ReadJointRenames(reader, rename, input);
        });
    }

    /// <summary>The source renamed; pairs whose joint an earlier edit removed are dropped.</summary>
    public static FrameSource Rename(FrameSource source, IReadOnlyList<KeyValuePair<string, string>> pairs)
    {
        KeyValuePair<string, string>[] present = [.. pairs.Where(p => source.Skeleton.TryGetJoint(p.Key, out BvhJoint? joint) && !joint.IsEndSite)];
        try
        {
            return source.RenameJoints(present);
        }
        catch (Exception e) when (e is KeyNotFoundException or ArgumentException)
        {
            throw new UsageException($"--rename: {Reason(e)}");
        }
    }

    private static List<KeyValuePair<string, string>> InlinePairs(string text)
    {
        var pairs = new List<KeyValuePair<string, string>>();
        foreach (string raw in text.Split(','))
        {
            string[] sides = raw.Split('=');
            if (sides.Length != 2 || sides[0].Trim().Length == 0 || sides[1].Trim().Length == 0)
            {
                throw new UsageException($"--rename takes OLD=NEW pairs separated by commas (or a FILE.csv), not {BvhText.Quote(raw)}");
            }

            pairs.Add(new(sides[0].Trim(), sides[1].Trim()));
        }

        return pairs;
    }

    /// <summary>An exception's message without the parameter name .NET appends to an <see cref="ArgumentException"/>'s.</summary>
    private static string Reason(Exception e) => e is ArgumentException a && a.ParamName is string name
        ? a.Message.Replace($" (Parameter '{name}')", "", StringComparison.Ordinal)
        : e.Message;
}
