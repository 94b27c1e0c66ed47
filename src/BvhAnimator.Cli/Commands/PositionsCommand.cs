using BvhAnimator.Numpy;
using BvhAnimator.Positions;
using BvhAnimator.Rotations;

namespace BvhAnimator.Cli;

/// <summary><c>bvhanimator [positions] FILE... [options]</c>: every node's world position for every selected frame.</summary>
/// <remarks>Streams: memory stays constant whatever the file's length (except with <c>--fps</c>, which loads the take).</remarks>
internal static class PositionsCommand
{
    public static void Validate(ParsedArgs args)
    {
        if (args.Choice("--layout") == "wide" && args.Choice("--format") != "csv")
        {
            throw new UsageException("--layout wide goes with --format csv");
        }

        ValidateNumpy(args);
    }

    /// <summary>--quaternion-order is npz's; then what every NumPy output asks (<see cref="NumpyOutput.Validate"/>).</summary>
    private static void ValidateNumpy(ParsedArgs args)
    {
        if (args.Has("--quaternion-order") && args.Choice("--format") != "npz")
        {
            throw new UsageException("--quaternion-order goes with --format npz (the only output with rotations)");
        }

        NumpyOutput.Validate(args);
    }

    public static void Run(ParsedArgs args, FileJob job)
    {
        if (args.Number("--fps") is double fps)
        {
            RunResampled(args, job, fps);
            return;
        }

        using BvhReader reader = CliApp.Open(job.Input, job.Stdin, args.Lenient);
        (int start, int end) = args.Frames.Resolve(reader.DeclaredFrameCount);
        job.Progress?.SetTotal(reader.DeclaredFrameCount);
        using var target = OutputTarget.Open(job.Output, job.Stdout, job.Input, BinaryFormat(args));
        try
        {
            using FrameSource source = RootRelative(args, FrameSource.FromReader(reader, start, end, job.Progress));
            NodeSelection? nodes = OptionValues.Nodes(args, source.Skeleton);
            job.Frames = FrameWriter.Write(source, target.Stream, Output(args, nodes), job.Threads);
        }
        finally
        {
            job.Progress?.Clear();
            job.Warn(reader.Warnings);
        }

        target.Commit();
    }

    /// <summary>Resampling needs frames on both sides of each time: the whole take is loaded; samples stream, one at a time.</summary>
    private static void RunResampled(ParsedArgs args, FileJob job, double fps)
    {
        BvhData data = CliApp.Load(job.Input, job.Stdin, args.Lenient);
        job.Warn(data.Warnings);
        if (data.FrameCount == 0)
        {
            throw new CliErrorException($"{job.Input}: error: the file has no frames to resample");
        }

        int frames = OptionValues.ResampledFrames(fps, BvhEdit.ResampledFrameCount(data, fps), job.Input);
        (int start, int end) = args.Frames.Resolve(frames);
        var sampler = new PoseSampler(data, OptionValues.Translation(args)) { Interpolation = OptionValues.Interpolation(args) };
        using FrameSource source = RootRelative(args, SampledFrameSource.AtRate(sampler, fps, start, end));
        NodeSelection? nodes = OptionValues.Nodes(args, source.Skeleton);
        using var target = OutputTarget.Open(job.Output, job.Stdout, job.Input, BinaryFormat(args));
        job.Frames = FrameWriter.Write(source, target.Stream, Output(args, nodes), threads: 1);
        target.Commit();
    }

    /// <summary><c>--root-relative</c>: the source moved so that the first root is at the origin in every frame (every node's world
    /// position minus the root's); otherwise the source itself.</summary>
    private static FrameSource RootRelative(ParsedArgs args, FrameSource source)
    {
        if (!args.Has("--root-relative"))
        {
            return source;
        }

        try
        {
            return source.RootRelative(OptionValues.Translation(args));
        }
        catch
        {
            source.Dispose();
            throw;
        }
    }

    /// <summary>The library's options for the text formats (text, csv, wide csv, json).</summary>
    public static PositionWriteOptions TextOptions(ParsedArgs args, NodeSelection? nodes) => new()
    {
        Format = OptionValues.Format(args),
        Precision = args.Int("--precision"),
        Nodes = nodes,
        TranslationMode = OptionValues.Translation(args),
    };

    /// <summary>The --format word when it is binary (npy, npz), else null.</summary>
    private static string? BinaryFormat(ParsedArgs args) => NumpyOutput.IsNumpy(args.Choice("--format")) ? args.Choice("--format") : null;

    /// <summary>The library's options for the --format given: NumPy's for npy and npz (binary), else the text formats'.</summary>
    private static IFrameOutput Output(ParsedArgs args, NodeSelection? nodes) =>
        NumpyOutput.IsNumpy(args.Choice("--format"))
            ? new NumpyWriteOptions
            {
                Archive = args.Choice("--format") == "npz",
                TranslationMode = OptionValues.Translation(args),
                Nodes = nodes,
                QuaternionOrder = args.Choice("--quaternion-order") == "xyzw" ? QuaternionOrder.Xyzw : QuaternionOrder.Wxyz,
            }
            : TextOptions(args, nodes);
}
