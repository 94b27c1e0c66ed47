namespace BvhAnimator.Cli;

/// <summary>A command's help: its usage lines, what it does and its examples, from <c>Help/commands.txt</c> (embedded).</summary>
/// <param name="Synopsis">The usage lines.</param>
/// <param name="Description">What the command does, in lines of at most 100 characters.</param>
/// <param name="Examples">The example command lines.</param>
internal sealed record CommandHelp(string[] Synopsis, string Description, string[] Examples)
{
    private const string Resource = "BvhAnimator.Cli.Help.commands.txt";

    private static readonly Lazy<Dictionary<string, CommandHelp>> s_all = new(Load);

    /// <summary>The help of <paramref name="command"/> (a programming error if <c>commands.txt</c> has none).</summary>
    public static CommandHelp For(string command) =>
        s_all.Value.TryGetValue(command, out CommandHelp? help) ? help : throw new InvalidOperationException($"commands.txt has no help for {command}");

    /// <summary>Reads every section of <c>commands.txt</c>: <c>== NAME</c>, then the usage lines, the description and the examples, each block after a blank line.</summary>
    private static Dictionary<string, CommandHelp> Load()
    {
        using Stream stream = typeof(CommandHelp).Assembly.GetManifestResourceStream(Resource)
            ?? throw new InvalidOperationException($"the resource {Resource} is missing");
        using var reader = new StreamReader(stream);
        string text = reader.ReadToEnd().ReplaceLineEndings("\n");
        var all = new Dictionary<string, CommandHelp>(StringComparer.Ordinal);
        foreach (string section in text.Split("\n== ")[1..])
        {
            int name = section.IndexOf('\n', StringComparison.Ordinal);
            string[] blocks = section[(name + 1)..].TrimEnd('\n').Split("\n\n");
            if (name < 0 || blocks.Length != 3)
            {
                throw new InvalidOperationException($"commands.txt: the section '{section[..Math.Max(name, 0)]}' is not usage, description and examples");
            }

            all.Add(section[..name], new CommandHelp(blocks[0].Split('\n'), blocks[1], blocks[2].Split('\n')));
        }

        return all;
    }
}
