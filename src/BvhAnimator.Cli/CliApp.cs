using System.Reflection;

namespace BvhAnimator.Cli;

/// <summary>The command-line program: parses the arguments, runs a command, maps failures to exit codes.</summary>
/// <remarks>Exit codes: <see cref="ExitCode"/>.</remarks>
internal static class CliApp
{
    public static string Version
    {
        get
        {
            string? version = typeof(CliApp).Assembly.GetCustomAttribute<AssemblyInformationalVersionAttribute>()?.InformationalVersion;
            version ??= typeof(CliApp).Assembly.GetName().Version?.ToString() ?? "0.0.0";
            int plus = version.IndexOf('+', StringComparison.Ordinal);
            return plus < 0 ? version : version[..plus];
        }
    }

    public static ExitCode Run(string[] args, Stream stdin, Stream stdout, TextWriter stderr)
    {
        try
        {
            return Dispatch(args, stdin, stdout, stderr);
        }
        catch (UsageException e)
        {
            WriteError(stderr, $"bvhanimator: error: {e.Message}");
            stderr.WriteLine(HelpText.TryHelp);
            return ExitCode.BadUsage;
        }
        catch (Exception e) when (e is BvhFormatException or CliErrorException or BvhOverflowException)
        {
            // Bad input: the messages already name the file (and line and column, or frame and joint).
            WriteError(stderr, e.Message);
            return ExitCode.BadInput;
        }
        catch (IOException e) when (IsBrokenPipe(e))
        {
            // The reader went away (for example "| head -1"): stop quietly.
            return ExitCode.Success;
        }
        catch (IOException e)
        {
            // Writing failed (a full disk, a quota): the output file, if any, was left untouched.
            WriteError(stderr, $"bvhanimator: error: {e.Message}");
            return ExitCode.BadInput;
        }
        catch (UnauthorizedAccessException e)
        {
            WriteError(stderr, $"bvhanimator: error: {e.Message}");
            return ExitCode.BadInput;
        }
    }

    /// <summary>Picks the command (or help, version, completion) for the arguments and runs it.</summary>
    private static ExitCode Dispatch(string[] args, Stream stdin, Stream stdout, TextWriter stderr)
    {
        if (args.Length == 0)
        {
            stderr.WriteLine("bvhanimator: error: no input file");
            stderr.WriteLine(HelpText.TryHelp);
            return ExitCode.BadUsage;
        }

        string first = args[0];
        string[] rest = args[1..];
        switch (first)
        {
            case "-h" or "--help" or "help":
                WriteText(stdout, rest.Length == 0 ? HelpText.Main : rest[0] == OptionsTableArgument ? HelpText.MarkdownTable() : HelpText.ForCommand(rest[0]));
                return ExitCode.Success;
            case "--version":
                WriteText(stdout, $"bvhanimator {Version}\n");
                return ExitCode.Success;
            case OptionTable.Completion:
                return RunCompletion(rest, stdout);
            default:
                if (CommandTable.Find(first) is CommandSpec command)
                {
                    return RunCommand(command, rest, stdin, stdout, stderr);
                }

                // Not a command: a file. A word close to a command name that is no file is a typo.
                if (!File.Exists(first) && !Directory.Exists(first) && first != "-" && !first.Contains('.', StringComparison.Ordinal)
                    && Suggest.Closest(first, Suggest.Commands) is string closest)
                {
                    throw new UsageException($"unknown command {BvhText.Quote(first)}; did you mean '{closest}'?");
                }

                return RunCommand(CommandTable.Find(OptionTable.Positions)!, args, stdin, stdout, stderr);
        }
    }

    /// <summary>The hidden argument of <c>help</c> that prints the CLI guide's option table (src/BvhAnimator.Cli/README.md).</summary>
    public const string OptionsTableArgument = "--options-table";

    private static ExitCode RunCommand(CommandSpec command, string[] args, Stream stdin, Stream stdout, TextWriter stderr)
    {
        ParsedArgs parsed = OptionParser.Parse(command.Name, args);
        if (parsed.Help)
        {
            WriteText(stdout, HelpText.ForCommand(command.Name));
            return ExitCode.Success;
        }

        // sample always interpolates (between frames); every other command that takes --interpolate does only when it resamples
        if (parsed.Has("--interpolate") && !parsed.Has("--fps") && command.Name != OptionTable.Sample)
        {
            throw new UsageException($"--interpolate goes with --fps: {command.Name} interpolates only when it resamples");
        }

        if (command.RunAll is not null)
        {
            return command.RunAll(parsed, stdin, stdout, stderr);
        }

        return BatchRunner.Run(command, parsed, stdin, stdout, stderr);
    }

    private static ExitCode RunCompletion(string[] args, Stream stdout)
    {
        ParsedArgs parsed = OptionParser.Parse(OptionTable.Completion, args);
        if (parsed.Help)
        {
            WriteText(stdout, HelpText.ForCommand(OptionTable.Completion));
            return ExitCode.Success;
        }

        if (parsed.Inputs.Count != 1)
        {
            throw new UsageException($"completion takes one shell: {Suggest.JoinOr(Completion.Shells)}");
        }

        WriteText(stdout, Completion.Script(parsed.Inputs[0]));
        return ExitCode.Success;
    }

    /// <summary>Parses a whole input: a path, or standard input for "-".</summary>
    public static BvhData Load(string path, Stream stdin, bool lenient = false) =>
        WithFileErrors(path, () => path == "-"
            ? BvhParser.Parse(stdin, "<stdin>", Options(lenient))
            : BvhParser.ParseFile(path, Options(lenient)));

    /// <summary>Opens an input for streaming: a path, or standard input for "-".</summary>
    public static BvhReader Open(string path, Stream stdin, bool lenient = false) =>
        WithFileErrors(path, () => path == "-"
            ? BvhReader.Create(stdin, "<stdin>", Options(lenient), leaveOpen: true)
            : BvhReader.Open(path, Options(lenient)));

    public static void WriteWarnings(IEnumerable<BvhWarning> warnings, TextWriter stderr)
    {
        foreach (BvhWarning warning in warnings)
        {
            stderr.WriteLine(warning.ToString());
        }
    }

    /// <summary>Writes one error line, control characters escaped: names and paths in it may come from anywhere.</summary>
    public static void WriteError(TextWriter stderr, string message) => stderr.WriteLine(BvhText.ForDisplay(message));

    private static BvhParseOptions Options(bool lenient) => lenient ? new BvhParseOptions { Lenient = true } : BvhParseOptions.Default;

    /// <summary>Turns the ways a file can fail to open into one-line messages.</summary>
    public static T WithFileErrors<T>(string path, Func<T> open)
    {
        if (path.Length == 0)
        {
            throw new UsageException("an input file name cannot be an empty string");
        }

        if (path != "-" && Directory.Exists(path))
        {
            throw new CliErrorException($"{path}: error: is a folder, not a BVH file");
        }

        try
        {
            return open();
        }
        catch (FileNotFoundException)
        {
            throw new CliErrorException($"{path}: error: no such file");
        }
        catch (DirectoryNotFoundException)
        {
            throw new CliErrorException($"{path}: error: no such file (the folder does not exist)");
        }
        catch (UnauthorizedAccessException)
        {
            throw new CliErrorException($"{path}: error: cannot read the file (permission denied)");
        }
        catch (IOException e) when (!IsBrokenPipe(e))
        {
            throw new CliErrorException($"{path}: error: cannot read the file: {e.Message}");
        }
    }

    private static void WriteText(Stream stdout, string text)
    {
        stdout.Write(System.Text.Encoding.UTF8.GetBytes(text));
        stdout.Flush();
    }

    private static bool IsBrokenPipe(IOException e) =>
        e.HResult == 32 || e.HResult == unchecked((int)0x800700E8) || e.Message.Contains("Broken pipe", StringComparison.OrdinalIgnoreCase);
}
