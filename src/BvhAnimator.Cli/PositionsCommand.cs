using System.Globalization;
using System.Text;
using BvhAnimator.Output;

namespace BvhAnimator.Cli;

/// <summary><c>bvhanimator [positions] FILE... [options]</c>: every node's world position for every selected frame.</summary>
/// <remarks>
/// Streams: memory stays constant whatever the file's length. One input goes to standard output or
/// <c>-o FILE</c>; several inputs (or a folder) go to <c>-o FOLDER</c>, one output per input, processed
/// in parallel.
/// </remarks>
internal static class PositionsCommand
{
    public static int Run(string[] args, Stream stdin, Stream stdout, TextWriter stderr)
    {
        var options = PositionsOptions.Parse(args);
        if (options.Help)
        {
            stdout.Write(Encoding.UTF8.GetBytes(HelpText.Positions));
            return CliApp.Success;
        }

        List<string> inputs = ExpandInputs(options.Inputs);
        bool many = inputs.Count > 1 || options.Inputs.Any(Directory.Exists);
        if (!many)
        {
            using var progress = ProgressLine.Create(stderr, inputs[0]);
            RunOne(inputs[0], options, options.Output, stdin, stdout, stderr, options.Threads, progress);
            return CliApp.Success;
        }

        return RunMany(inputs, options, stderr);
    }

    private static void RunOne(string input, PositionsOptions options, string? output, Stream stdin, Stream stdout, TextWriter stderr, int threads, ProgressLine? progress)
    {
        if (options.Fps is double fps)
        {
            // Resampling needs frames on both sides of each time: the whole take is loaded.
            BvhData data = CliApp.Load(input, stdin, options.Lenient);
            CliApp.WriteWarnings(data.Warnings, stderr);
            if (data.FrameCount == 0)
            {
                throw new CliErrorException($"{input}: error: the file has no frames to resample");
            }

            long frames = BvhEdit.ResampledFrameCount(data, fps);
            if (frames > int.MaxValue)
            {
                throw new UsageException(string.Create(CultureInfo.InvariantCulture, $"--fps {fps:R} would make {(frames == long.MaxValue ? "more" : frames)} frames of '{input}', more than {int.MaxValue}"));
            }

            int count = (int)frames;
            (int first, int last) = options.Frames.Resolve(count);
            using var resampledTarget = OutputTarget.Open(output, stdout, input);
            CommonOptions common = CommonOptionsFor(options);
            AnimationCommands.WriteResampled(data, common, fps, count, first, last, resampledTarget.Stream);
            resampledTarget.Commit();
            return;
        }

        using BvhReader reader = CliApp.Open(input, stdin, options.Lenient);
        (int start, int end) = options.Frames.Resolve(reader.DeclaredFrameCount);
        progress?.SetTotal(reader.DeclaredFrameCount);
        using var target = OutputTarget.Open(output, stdout, input);
        var writer = BvhPositionWriter.Create(options.Format, target.Stream, reader.Skeleton, reader.FrameTime, reader.SourceName, options.Precision);
        try
        {
            PositionExport.Write(reader, writer, options.Translation, start, end, threads, progress);
        }
        finally
        {
            progress?.Clear();
            CliApp.WriteWarnings(reader.Warnings, stderr);
        }

        target.Commit();
    }

    private static int RunMany(List<string> inputs, PositionsOptions options, TextWriter stderr)
    {
        if (options.Output is null || !Directory.Exists(options.Output))
        {
            throw new UsageException(options.Output is null
                ? $"{inputs.Count} inputs need -o FOLDER for their outputs"
                : $"-o '{options.Output}' must be an existing folder when there are several inputs");
        }

        if (inputs.Contains("-"))
        {
            throw new UsageException("standard input ('-') cannot be one of several inputs");
        }

        string extension = options.Format switch
        {
            PositionFormat.Json => ".json",
            PositionFormat.Text => ".txt",
            _ => ".csv",
        };
        IGrouping<string, string>? duplicates = inputs.GroupBy(i => Path.GetFileNameWithoutExtension(i), StringComparer.Ordinal).FirstOrDefault(g => g.Count() > 1);
        if (duplicates is not null)
        {
            throw new UsageException($"two inputs would write the same output '{duplicates.Key}{extension}': {string.Join(", ", duplicates)}");
        }

        int failed = 0;
        int done = 0;
        using var progress = ProgressLine.Create(stderr, $"{inputs.Count} files");
        progress?.SetTotal(inputs.Count);
        var messages = new Lock();
        int workers = options.Threads == 0 ? Environment.ProcessorCount : options.Threads; // at most 4 per core (OptionRanges)
        Parallel.ForEach(inputs, new ParallelOptions { MaxDegreeOfParallelism = workers }, input =>
        {
            string output = Path.Combine(options.Output, Path.GetFileNameWithoutExtension(input) + extension);
            using var errors = new StringWriter();
            try
            {
                RunOne(input, options, output, Stream.Null, Stream.Null, errors, threads: 1, progress: null);
            }
            catch (Exception e) when (e is BvhFormatException or CliErrorException or BvhOverflowException or UsageException or IOException or UnauthorizedAccessException)
            {
                CliApp.WriteError(errors, e is BvhFormatException or CliErrorException or BvhOverflowException ? e.Message : $"{input}: error: {e.Message}");
                Interlocked.Increment(ref failed);
            }

            lock (messages)
            {
                progress?.Clear();
                stderr.Write(errors.ToString());
                progress?.Report(++done);
            }
        });

        progress?.Clear();
        CliApp.WriteError(stderr, $"{inputs.Count - failed} of {inputs.Count} files written to {options.Output}{(failed > 0 ? $"; {failed} failed" : "")}");
        return failed > 0 ? CliApp.BadInput : CliApp.Success;
    }

    private static CommonOptions CommonOptionsFor(PositionsOptions options) => new()
    {
        Format = options.Format,
        Translation = options.Translation,
        Interpolation = options.Interpolation,
        Precision = options.Precision,
    };

    /// <summary>Files as given, and the <c>.bvh</c> files of folders (sorted, not recursive).</summary>
    private static List<string> ExpandInputs(IReadOnlyList<string> inputs)
    {
        var files = new List<string>();
        foreach (string input in inputs)
        {
            if (Directory.Exists(input))
            {
                string[] found = [.. Directory.EnumerateFiles(input)
                    .Where(f => f.EndsWith(".bvh", StringComparison.OrdinalIgnoreCase))
                    .Order(StringComparer.Ordinal)];
                if (found.Length == 0)
                {
                    throw new CliErrorException($"{input}: error: the folder holds no .bvh files");
                }

                files.AddRange(found);
            }
            else
            {
                files.Add(input);
            }
        }

        return files;
    }
}

/// <summary>The options of the positions command.</summary>
internal sealed class PositionsOptions
{
    public List<string> Inputs { get; } = [];

    public string? Output { get; private set; }

    public PositionFormat Format { get; private set; } = PositionFormat.Text;

    public FrameRange Frames { get; private set; } = FrameRange.All;

    public BvhTranslationMode Translation { get; private set; } = BvhTranslationMode.Replace;

    public int Precision { get; private set; } = 6;

    public bool Lenient { get; private set; }

    public int Threads { get; private set; }

    public double? Fps { get; private set; }

    public InterpolationMode Interpolation { get; private set; } = InterpolationMode.Slerp;

    public bool Help { get; private set; }

    private static readonly string[] s_known =
        ["--format", "-f", "--layout", "--frames", "--translation", "-t", "--precision", "-p", "--output", "-o", "--threads", "-j", "--lenient", "--fps", "--interpolate", "--help", "-h"];

    public static PositionsOptions Parse(string[] args)
    {
        var options = new PositionsOptions();
        var reader = new ArgumentReader(args);
        bool wide = false;
        while (!reader.AtEnd)
        {
            string arg = reader.Next();
            switch (arg)
            {
                case "-h" or "--help":
                    options.Help = true;
                    return options;
                case "-f" or "--format":
                    options.Format = CommonOptions.ParseFormat(reader.TakeValue(arg));
                    break;
                case "--layout":
                    wide = ParseLayout(reader.TakeValue(arg));
                    break;
                case "--frames":
                    options.Frames = FrameRange.Parse(reader.TakeValue(arg));
                    break;
                case "-t" or "--translation":
                    options.Translation = CommonOptions.ParseTranslation(arg, reader.TakeValue(arg));
                    break;
                case "-p" or "--precision":
                    options.Precision = reader.TakeInt(arg, 0, OptionRanges.MaxPrecision);
                    break;
                case "-o" or "--output":
                    options.Output = reader.TakeValue(arg);
                    break;
                case "-j" or "--threads":
                    options.Threads = OptionRanges.EffectiveThreads(reader.TakeInt(arg, 0, OptionRanges.MaxThreadsOption));
                    break;
                case "--lenient":
                    reader.RejectInlineValue(arg);
                    options.Lenient = true;
                    break;
                case "--fps":
                    options.Fps = OptionRanges.Number(arg, reader.TakeValue(arg), OptionRanges.MinFps, OptionRanges.MaxFps);
                    break;
                case "--interpolate":
                    options.Interpolation = CommonOptions.ParseInterpolation(reader.TakeValue(arg));
                    break;
                default:
                    if (arg != "-" && ArgumentReader.IsOption(arg))
                    {
                        throw Suggest.UnknownOption(arg, s_known);
                    }

                    options.Inputs.Add(arg);
                    break;
            }
        }

        if (options.Inputs.Count == 0)
        {
            throw new UsageException("no input file");
        }

        if (wide)
        {
            if (options.Format != PositionFormat.Csv)
            {
                throw new UsageException("--layout wide goes with --format csv");
            }

            options.Format = PositionFormat.WideCsv;
        }

        return options;
    }

    private static bool ParseLayout(string text) => text.ToUpperInvariant() switch
    {
        "LONG" => false,
        "WIDE" => true,
        _ => throw new UsageException($"--layout takes long or wide, not '{text}'"),
    };
}
