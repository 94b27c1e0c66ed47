using BvhAnimator.IO;

namespace BvhAnimator.Cli;

/// <summary><c>bvhanimator retarget IN --to TARGET.bvh -o OUT.bvh [--map FILE.csv] [--up y|z]</c>: IN's motion on TARGET's skeleton, streamed.</summary>
internal static class RetargetCommand
{
    public static void Validate(ParsedArgs args)
    {
        string to = args.Text("--to") ?? throw new UsageException("retarget needs --to TARGET.bvh, the skeleton to put the motion on");
        if (to.Length == 0)
        {
            throw new UsageException("--to needs a file name, not an empty string");
        }

        if (args.Text("--map") is "")
        {
            throw new UsageException("--map needs a file name, not an empty string");
        }

        if (to == "-" && args.Inputs.Contains("-"))
        {
            throw new UsageException("the input and --to cannot both be standard input ('-')");
        }

        if (args.Text("--map") == "-" && (to == "-" || args.Inputs.Contains("-")))
        {
            throw new UsageException("only one of the input, --to and --map can be standard input ('-')");
        }
    }

    public static void Run(ParsedArgs args, FileJob job)
    {
        string to = args.Text("--to")!;
        string? map = args.Text("--map");
        foreach (string? other in (string?[])[to, map])
        {
            if (other is not (null or "-") && job.Output is not (null or "-") && File.Exists(other) && SafeFileOutput.IsSameFile(other, job.Output))
            {
                throw new UsageException($"the output '{job.Output}' is {(other == to ? "--to" : "--map")} '{other}'; write to another file");
            }
        }

        BvhSkeleton target;
        using (BvhReader skeleton = CliApp.Open(to, job.Stdin))
        {
            target = skeleton.Skeleton;
        }

        using BvhReader reader = CliApp.Open(job.Input, job.Stdin, args.Lenient);
        IReadOnlyList<(string Source, string Target)> pairs = map is null ? [] : CliApp.WithFileErrors(map, () => map == "-"
            ? RetargetOptions.ReadMap(new StreamReader(job.Stdin), "<stdin>", reader.Skeleton, target)
            : RetargetOptions.ReadMapFile(map, reader.Skeleton, target));
        var retargeter = new BvhRetargeter(reader.Skeleton, target, new RetargetOptions { Map = pairs, Up = OptionValues.Up(args) });
        Warn(job, job.Input, retargeter.SourceHipHeight, args);
        Warn(job, to, retargeter.TargetHipHeight, args);
        using var output = OutputTarget.Open(job.Output, job.Stdout, input: job.Input);
        using (FrameSource frames = retargeter.Retarget(FrameSource.FromReader(reader, progress: job.Progress)))
        using (var sink = new BvhFrameSink(output.Stream, new BvhWriteOptions { Precision = args.Int("--precision") }))
        {
            job.Frames = FramePipeline.Run(frames, new FinitePosesSink(sink, BvhTranslationMode.Replace, 0), threads: 1);
        }

        job.Warn(reader.Warnings);
        output.Commit();
    }

    /// <summary>A zero rest hip height leaves the root's translation unscaled: said once, naming the file.</summary>
    private static void Warn(FileJob job, string file, double height, ParsedArgs args)
    {
        if (height != 0.0)
        {
            return;
        }

        string text = $"{file}: warning: the rest hip height is zero (the root is not above the lowest End Site along +{args.Choice("--up")!.ToUpperInvariant()}): the root's translation is not scaled";
        job.Warnings.Add(text);
        if (!job.Quiet)
        {
            CliApp.WriteError(job.Stderr, text);
        }
    }
}
