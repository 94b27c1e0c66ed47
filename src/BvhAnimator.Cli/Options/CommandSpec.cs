namespace BvhAnimator.Cli;

/// <summary>One command: its name, one line for the command list, and its run step.</summary>
internal sealed record CommandSpec(string Name, string Summary)
{
    /// <summary>Its synopsis, what it does and its examples.</summary>
    public CommandHelp Help => CommandHelp.For(Name);

    /// <summary>Runs the command on one input (null for completion, which reads no files).</summary>
    public Action<ParsedArgs, FileJob>? RunFile { get; init; }

    /// <summary>Runs the command on all its inputs at once, for a command whose inputs make one output (concat); null for the others, which <see cref="BatchRunner"/> runs file by file.</summary>
    public Func<ParsedArgs, Stream, Stream, TextWriter, ExitCode>? RunAll { get; init; }

    /// <summary>Checks what the table cannot (options that go together) before any work.</summary>
    public Action<ParsedArgs>? Validate { get; init; }

    /// <summary>The usage error when the command is run without <c>-o</c>; null when it writes to standard output by default.</summary>
    /// <remarks>Checked before <see cref="Validate"/>.</remarks>
    public string? NeedsOutput { get; init; }

    /// <summary>The extension of each output in a folder (<c>-o DIR</c>), from the options: by default the --format word's.</summary>
    public Func<ParsedArgs, string> Extension { get; init; } = a => OptionValues.Extension(a.Choice("--format"));
}
