using System.Text;

namespace BvhAnimator.Cli;

/// <summary>The --help texts and the CLI guide's option table, made from <see cref="CommandTable"/> and <see cref="OptionTable"/>.</summary>
internal static class HelpText
{
    public const string TryHelp = "Try 'bvhanimator --help' for more information.";

    private const int Column = 34;

    private const int Width = 100;

    public static string Main
    {
        get
        {
            var text = new StringBuilder();
            text.Append("bvhanimator: world positions and structure of BVH motion-capture files\n\n");
            text.Append("Usage: bvhanimator [COMMAND] FILE|FOLDER... [options]\n\nCommands:\n");
            foreach (CommandSpec command in CommandTable.All)
            {
                text.Append("  ").Append(command.Name.PadRight(12)).Append(command.Summary).Append('\n');
            }

            text.Append("  ").Append("help".PadRight(12)).Append("help for one command: bvhanimator help COMMAND (or COMMAND --help)\n\n");
            text.Append("FILE may be '-' for standard input; '--' ends the options. Several inputs or a folder\n");
            text.Append("need -o DIR (one output each; -r walks subfolders, --shard K/N takes a share).\n\n");
            text.Append("  -h, --help                      this help\n");
            text.Append("      --version                   the version\n\n");
            text.Append("Exit codes: 0 success, 1 bad input, 2 bad usage.\n\n");
            text.Append("Example:\n  bvhanimator data/bvh/opencollar_foot-top.bvh --format csv --frames 0 -o pose.csv\n\n");
            return text.ToString();
        }
    }

    public static string ForCommand(string name)
    {
        CommandSpec command = CommandTable.Find(name)
            ?? throw new UsageException($"no help for {BvhText.Quote(name)}; the commands are {Suggest.JoinAnd([.. CommandTable.All.Select(c => c.Name)])}");
        CommandHelp help = command.Help;
        var text = new StringBuilder();
        text.Append("Usage: ").AppendJoin("\n       ", help.Synopsis).Append("\n\n");
        text.Append(help.Description).Append("\n\nOptions:\n");
        foreach (OptionSpec option in OptionTable.For(name))
        {
            string synopsis = "  " + option.Synopsis(name);
            text.Append(synopsis.Length < Column ? synopsis.PadRight(Column) : synopsis + "\n" + new string(' ', Column));
            text.AppendJoin("\n" + new string(' ', Column), Wrap(Meaning(option, name), Width - Column)).Append('\n');
        }

        text.Append("\nExamples:\n");
        foreach (string example in help.Examples)
        {
            text.Append("  ").Append(example).Append('\n');
        }

        return text.Append('\n').ToString();
    }

    /// <summary>The CLI guide's option table (src/BvhAnimator.Cli/README.md) (between its <c>&lt;!-- options-table --&gt;</c> markers).</summary>
    public static string MarkdownTable()
    {
        var text = new StringBuilder();
        text.Append("| option | commands | meaning |\n|---|---|---|\n");
        foreach (OptionSpec option in OptionTable.All)
        {
            string names = option.Short is null ? $"`{option.Name}" : $"`{option.Short}`, `{option.Name}";
            string value = option.Kind == OptionKind.Choice && option.Variants.Count > 0 ? "WORD" : option.ValueFor(option.Commands[0]);
            text.Append("| ").Append((names + (value.Length > 0 ? " " + value : "") + "`").Replace("|", "\\|", StringComparison.Ordinal)).Append(" | ");
            text.Append(string.Join(", ", option.Commands)).Append(" | ");
            text.Append(Cell(option)).Append(" |\n");
        }

        return text.ToString();
    }

    /// <summary>The help line with the default and the range: "decimals per number (default 6; whole number, 0 to 15)".</summary>
    private static string Meaning(OptionSpec option, string command)
    {
        string? def = option.DefaultFor(command);
        string? range = option.RangeText;
        string extra = def is null && range is null ? "" : def is null ? $" ({range})" : range is null ? $" (default {def})" : $" (default {def}; {range})";
        return option.HelpFor(command) + extra;
    }

    /// <summary>Words in lines of at most <paramref name="width"/> characters (a longer word gets a line of its own).</summary>
    private static List<string> Wrap(string text, int width)
    {
        var lines = new List<string>();
        var line = new StringBuilder();
        foreach (string word in text.Split(' '))
        {
            if (line.Length > 0 && line.Length + 1 + word.Length > width)
            {
                lines.Add(line.ToString());
                line.Clear();
            }

            line.Append(line.Length > 0 ? " " : "").Append(word);
        }

        lines.Add(line.ToString());
        return lines;
    }

    private static string Cell(OptionSpec option)
    {
        string cell = option.Variants.Count == 0 ? Meaning(option, option.Commands[0])
            : $"{option.Help}: " + string.Join("; ", option.Commands.Select(c => $"{c} `{option.ValueFor(c)}`{(option.DefaultFor(c) is string d ? $" (default `{d}`)" : "")}"));
        return cell.Replace("|", "\\|", StringComparison.Ordinal);
    }
}
