using System.Globalization;
using BvhAnimator.IO;

namespace BvhAnimator.Cli;

/// <summary><c>bvhanimator concat A.bvh B.bvh ... -o OUT.bvh [--fps N] [--align-root]</c>: the takes' frames one after the other in one BVH file, streamed.</summary>
internal static class ConcatCommand
{
    public static ExitCode Run(ParsedArgs args, Stream stdin, Stream stdout, TextWriter stderr)
    {
        List<string> inputs = args.Inputs;
        if (inputs.Count == 0)
        {
            throw new UsageException("concat needs input files: concat A.bvh B.bvh ... -o OUT.bvh");
        }

        string output = args.Output ?? throw new UsageException("concat needs -o OUT.bvh (or -o - for standard output)");
        if (inputs.Count(i => i == "-") > 1)
        {
            throw new UsageException("standard input ('-') can be only one of concat's inputs");
        }

        if (output is not ("-" or "") && inputs.FirstOrDefault(i => i != "-" && File.Exists(i) && SafeFileOutput.IsSameFile(i, output)) is string same)
        {
            throw new UsageException($"the output '{output}' is the input '{same}'; write to another file");
        }

        var readers = new List<BvhReader>();
        FrameSource? joined = null;
        try
        {
            foreach (string input in inputs)
            {
                readers.Add(CliApp.Open(input, stdin));
            }

            Check(inputs, readers, args.Has("--fps"));
            double? fps = args.Number("--fps");
            InterpolationMode interpolation = OptionValues.Interpolation(args);
            var sources = new List<FrameSource>();
            foreach (BvhReader reader in readers)
            {
                var source = FrameSource.FromReader(reader);
                sources.Add(fps is double rate ? source.Resample(rate, interpolation) : source);
            }

            joined = FrameSource.Concatenate(sources, args.Flag("--align-root"));
            using var target = OutputTarget.Open(output, stdout, input: null);
            using (var sink = new BvhFrameSink(target.Stream, new BvhWriteOptions { Precision = args.Int("--precision") }))
            {
                FramePipeline.Run(joined, new FinitePosesSink(sink, BvhTranslationMode.Replace, 0), threads: 1);
            }

            if (!args.Quiet)
            {
                CliApp.WriteWarnings(readers.SelectMany(r => r.Warnings), stderr);
            }

            target.Commit();
            return ExitCode.Success;
        }
        finally
        {
            joined?.Dispose();
            readers.ForEach(r => r.Dispose());
        }
    }

    /// <summary>Every take has the first's hierarchy and, without --fps, its frame time: else the first difference, naming the take.</summary>
    private static void Check(List<string> inputs, List<BvhReader> readers, bool resampled)
    {
        BvhReader first = readers[0];
        for (int i = 1; i < readers.Count; i++)
        {
            if (BvhEdit.FindDifference(first.Skeleton, readers[i].Skeleton, inputs[0]) is string difference)
            {
                throw new CliErrorException($"{inputs[i]}: error: does not match {inputs[0]}: {difference}");
            }

            double a = first.FrameTime;
            double b = readers[i].FrameTime;
            if (!resampled && Math.Abs(a - b) > 1e-9 * Math.Max(Math.Abs(a), Math.Abs(b)))
            {
                throw new CliErrorException(string.Create(CultureInfo.InvariantCulture, $"{inputs[i]}: error: the frame time {b:R} s is not {inputs[0]}'s {a:R} s; give --fps N to resample every take to one rate"));
            }
        }
    }
}
