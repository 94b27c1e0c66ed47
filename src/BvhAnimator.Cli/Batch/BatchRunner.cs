namespace BvhAnimator.Cli;

/// <summary>
/// Runs a command on its inputs: one input to standard output or <c>-o FILE</c>; several, a folder or a
/// shard to <c>-o DIR</c> (created if missing), one output per input mirroring the folders' trees,
/// in parallel, every failure reported and the others still written.
/// </summary>
internal static class BatchRunner
{
    public static ExitCode Run(CommandSpec command, ParsedArgs args, Stream stdin, Stream stdout, TextWriter stderr)
    {
        if (args.Inputs.Count == 0)
        {
            throw new UsageException(command.Name == OptionTable.Positions ? "no input file" : $"{command.Name} needs an input file");
        }

        OutputPlan.CheckReportName(args);
        if (command.NeedsOutput is string needs && args.Output is null)
        {
            throw new UsageException(needs);
        }

        command.Validate?.Invoke(args);
        if (args.Command == OptionTable.Convert && args.Flag("--merge"))
        {
            return ConvertMerge.Run(args, stdin, stdout, stderr);
        }

        int threads = OptionRanges.EffectiveThreads(args.Int("--threads"));
        bool many = args.Inputs.Count > 1 || args.Shard is not null || args.Inputs.Any(i => i != "-" && Directory.Exists(i));
        return many ? RunMany(command, args, threads, stderr, stdout) : RunOne(command, args, threads, stdin, stdout, stderr);
    }

    private static ExitCode RunOne(CommandSpec command, ParsedArgs args, int threads, Stream stdin, Stream stdout, TextWriter stderr)
    {
        string input = args.Inputs[0];
        OutputPlan.Check(args, [input], [args.Output], folder: null);
        using var progress = ProgressLine.Create(stderr, input);
        var job = new FileJob(input, args.Output, stdin, stdout, stderr) { Threads = threads, Progress = progress, Quiet = args.Quiet };
        string? report = args.Text("--report");
        try
        {
            command.RunFile!(args, job);
        }
        catch (Exception e) when (report is not null && IsFileFailure(e))
        {
            BatchReport.Write(report, command.Name, [Result(job, ErrorLine(input, e))], stdout);
            throw;
        }

        if (report is not null)
        {
            BatchReport.Write(report, command.Name, [Result(job, null)], stdout);
        }

        return ExitCode.Success;
    }

    private static ExitCode RunMany(CommandSpec command, ParsedArgs args, int threads, TextWriter stderr, Stream stdout)
    {
        if (args.Inputs.Contains("-"))
        {
            throw new UsageException("standard input ('-') cannot be one of several inputs");
        }

        InputWalk walk = InputExpander.Expand(args.Inputs, args.Flag("--recursive"), args.Output);
        List<BatchInput> inputs = walk.Files;
        string folder = OutputFolder(args, walk.Count);
        string[] read = [.. inputs.Select(i => i.Path)]; // every input, this shard's or not, is kept from the outputs
        if (args.Shard is Shard shard)
        {
            inputs = [.. inputs.Where(i => shard.Contains(i.Relative))];
        }

        string[] outputs = OutputPaths(inputs, folder, command.Extension(args));
        OutputPlan.Check(args, read, outputs, folder, [.. inputs.Select(i => i.Path)]);
        CreateFolder(folder);
        string[] walkWarnings = walk.Warnings(args.Shard);
        Array.ForEach(args.Quiet ? [] : walkWarnings, w => CliApp.WriteError(stderr, w));
        var results = new BatchResult[inputs.Count];
        var messages = new Lock();
        int done = 0;
        using var progress = ProgressLine.Create(stderr, $"{inputs.Count} files");
        progress?.SetTotal(inputs.Count);
        int workers = threads == 0 ? Environment.ProcessorCount : threads; // at most 4 per core (OptionRanges)
        Parallel.For(0, inputs.Count, new ParallelOptions { MaxDegreeOfParallelism = workers }, i =>
        {
            using var warnings = new StringWriter();
            results[i] = RunInFolder(command, args, inputs[i].Path, outputs[i], warnings);
            lock (messages)
            {
                progress?.Clear();
                stderr.Write(warnings.ToString());
                progress?.Report(++done);
            }
        });

        progress?.Clear();
        results = [.. walk.Failures(args.Shard), .. results];
        Summarize(args, folder, results, stderr);
        if (args.Text("--report") is string report)
        {
            BatchReport.Write(report, command.Name, results, stdout, walkWarnings);
        }

        return results.All(r => r.Ok) ? ExitCode.Success : ExitCode.BadInput;
    }

    private static BatchResult RunInFolder(CommandSpec command, ParsedArgs args, string input, string output, TextWriter warnings)
    {
        var job = new FileJob(input, output, Stream.Null, Stream.Null, warnings) { Threads = 1, Quiet = args.Quiet };
        try
        {
            Directory.CreateDirectory(Path.GetDirectoryName(output)!);
            command.RunFile!(args, job);
            return Result(job, null);
        }
        catch (Exception e) when (IsFileFailure(e))
        {
            return Result(job, ErrorLine(input, e));
        }
    }

    /// <summary>The summary on stderr: the count, then each failed file's one-line error; with -q the errors only.</summary>
    private static void Summarize(ParsedArgs args, string folder, BatchResult[] results, TextWriter stderr)
    {
        BatchResult[] failed = [.. results.Where(r => !r.Ok)];
        if (!args.Quiet)
        {
            CliApp.WriteError(stderr, $"{results.Length - failed.Length} of {results.Length} files written to {folder}{(failed.Length > 0 ? $"; {failed.Length} failed:" : "")}");
        }

        foreach (BatchResult result in failed)
        {
            CliApp.WriteError(stderr, result.Error!);
        }
    }

    private static string OutputFolder(ParsedArgs args, int count)
    {
        string? folder = args.Output;
        if (folder is null or "-")
        {
            throw new UsageException($"{count} input{(count == 1 ? "" : "s")} need -o FOLDER for their outputs");
        }

        if (folder.Length == 0)
        {
            throw new UsageException("-o needs a folder name, not an empty string");
        }

        string oneFile = args.Command == OptionTable.Convert
            ? "; or make one file: --merge puts every input in one glTF as its own animation (-o NAME.glb --merge), and 'bvhanimator concat A.bvh B.bvh -o OUT.bvh' joins BVH takes into one"
            : "";
        if (File.Exists(folder))
        {
            throw new UsageException($"-o '{folder}' is a file; several inputs, a folder or a shard need a folder{oneFile}");
        }

        // A name with an output's extension (take.glb, all.bvh) that is not an existing folder is a file meant: never make a folder of it.
        if (!Directory.Exists(folder) && Path.GetExtension(folder).ToLowerInvariant() is ".bvh" or ".glb" or ".gltf" or ".csv" or ".json" or ".npy" or ".npz" or ".svg" or ".html" or ".txt")
        {
            throw new UsageException(
                $"-o '{folder}' names a file, but {(count == 1 ? "a folder input has" : $"there are {count} inputs, with")} one output each: give -o FOLDER"
                + oneFile);
        }

        return folder;
    }

    /// <summary>Each input's output below <paramref name="folder"/>; two inputs that would write the same file are a usage error, before any work.</summary>
    private static string[] OutputPaths(List<BatchInput> inputs, string folder, string extension)
    {
        string[] outputs = [.. inputs.Select(i => Path.Combine(folder, Path.ChangeExtension(i.Relative, extension)))];
        IGrouping<string, int>? clash = Enumerable.Range(0, inputs.Count).GroupBy(i => outputs[i], StringComparer.OrdinalIgnoreCase).FirstOrDefault(g => g.Count() > 1);
        if (clash is not null)
        {
            throw new UsageException($"two inputs would write the same output '{clash.Key}': {string.Join(", ", clash.Select(i => inputs[i].Path))} (-r keeps folders' trees apart)");
        }

        return outputs;
    }

    private static void CreateFolder(string folder)
    {
        try
        {
            Directory.CreateDirectory(folder);
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException)
        {
            throw new CliErrorException($"{folder}: error: cannot create the output folder: {e.Message}");
        }
    }

    private static BatchResult Result(FileJob job, string? error) =>
        new(job.Input, error is not null || job.Output is null or "-" ? null : job.Output, error is null ? job.Frames : 0, job.Warnings, error);

    private static bool IsFileFailure(Exception e) =>
        e is BvhFormatException or CliErrorException or BvhOverflowException or UsageException or IOException or UnauthorizedAccessException;

    private static string ErrorLine(string input, Exception e) =>
        e is BvhFormatException or CliErrorException or BvhOverflowException ? e.Message : $"{input}: error: {e.Message}";
}
