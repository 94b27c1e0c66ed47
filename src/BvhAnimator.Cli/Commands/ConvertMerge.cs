using BvhAnimator.Gltf;

namespace BvhAnimator.Cli;

/// <summary>
/// <c>bvhanimator convert A.bvh B.bvh ... -o takes.glb --merge</c>: every input, edited as convert edits one, becomes one
/// animation of one glTF (named after its file, <c>~2</c> for a repeated name) on the first input's skeleton; the inputs'
/// names, hierarchy and channels must match. Inputs are read one at a time; the file is written after the last.
/// </summary>
internal static class ConvertMerge
{
    /// <summary>--merge writes one glTF file, so it refuses what makes one output per input or per take.</summary>
    public static void Validate(ParsedArgs args)
    {
        if (!args.Flag("--merge"))
        {
            return;
        }

        if (GltfOutput.FormatOf(args, args.Output) is null)
        {
            throw new UsageException("--merge writes one glTF with an animation per input: give -o NAME.glb or -o NAME.gltf (BVH takes join into one take with 'bvhanimator concat A.bvh B.bvh -o OUT.bvh')");
        }

        if (args.Output is string output && output != "-" && Directory.Exists(output))
        {
            throw new UsageException($"-o '{output}' is a folder; --merge writes one file: -o NAME.glb or -o NAME.gltf");
        }

        foreach ((string option, string why) in (ReadOnlySpan<(string, string)>)[
            ("--root-motion", "writes one take's table: run convert on each take for its own"),
            ("--shard", "splits the inputs into one output each"),
            ("--report", "lists one output per input")])
        {
            if (args.Has(option))
            {
                throw new UsageException($"{option} {why}; --merge writes one file");
            }
        }
    }

    public static ExitCode Run(ParsedArgs args, Stream stdin, Stream stdout, TextWriter stderr)
    {
        string output = args.Output!;
        GltfFormat format = GltfOutput.FormatOf(args, output)!.Value;
        string[] inputs = Inputs(args, stderr);
        OutputPlan.Check(args, inputs, [output], folder: null);
        using ProgressLine? progress = inputs.Length > 1 ? ProgressLine.Create(stderr, $"{inputs.Length} files") : null;
        progress?.SetTotal(inputs.Length);
        GltfStreamWriter? writer = null;
        BvhSkeleton? first = null;
        try
        {
            for (int i = 0; i < inputs.Length; i++)
            {
                string input = inputs[i];
                var job = new FileJob(input, output, stdin, stdout, stderr) { Threads = 1, Quiet = args.Quiet };
                using BvhReader? reader = ConvertCommand.StreamsBvh(args) ? CliApp.Open(input, stdin, args.Lenient) : null;
                ConvertCommand.Edited read = ConvertCommand.Source(args, job, reader);
                if (first is not null && BvhEdit.FindDifference(first, read.Source.Skeleton, inputs[0]) is string difference)
                {
                    read.Dispose();
                    throw new CliErrorException($"{input}: error: does not match {inputs[0]}: {difference}; --merge puts takes of one skeleton in one file");
                }

                first ??= read.Source.Skeleton;
                using ConvertCommand.Edited frames = ConvertCommand.Edit(read, args, bvhOutput: false, job);
                writer ??= GltfOutput.CreateWriter(frames.Source, frames.FrameTime, frames.Mode, args, format);
                string name = input == "-" ? "take" : Path.GetFileNameWithoutExtension(input);
                if (GltfOutput.Append(writer, frames.Source, frames.Frames, args, name) == 0)
                {
                    throw new CliErrorException($"{input}: error: no frames{(args.Has("--frames") ? " in the --frames range" : "")}; --merge makes one animation of each input, and a glTF animation needs a frame");
                }

                progress?.Clear();
                ConvertCommand.Warn(job, reader);
                progress?.Report(i + 1);
            }

            progress?.Clear();
            GltfOutput.Complete(writer!, output, stdout, inputs[0]);
            return ExitCode.Success;
        }
        finally
        {
            writer?.Dispose();
        }
    }

    /// <summary>The files to merge, in order: standard input alone, or the inputs with their folders walked (as a batch walks them); a walk's error stops the run.</summary>
    private static string[] Inputs(ParsedArgs args, TextWriter stderr)
    {
        if (args.Inputs is ["-"])
        {
            return ["-"];
        }

        if (args.Inputs.Contains("-"))
        {
            throw new UsageException("standard input ('-') cannot be one of several inputs");
        }

        InputWalk walk = InputExpander.Expand(args.Inputs, args.Flag("--recursive"), args.Output);
        if (walk.Failures(null) is [BatchResult failed, ..])
        {
            throw new CliErrorException(failed.Error!);
        }

        Array.ForEach(args.Quiet ? [] : walk.Warnings(null), w => CliApp.WriteError(stderr, w));
        return walk.Files.Count > 0
            ? [.. walk.Files.Select(f => f.Path)]
            : throw new CliErrorException($"{args.Inputs[0]}: error: no BVH files to merge");
    }
}
