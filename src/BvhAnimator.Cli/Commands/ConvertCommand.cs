using System.Globalization;
using BvhAnimator.Output;

namespace BvhAnimator.Cli;

/// <summary><c>bvhanimator convert IN -o OUT [edits]</c>: rewrites a BVH file (<c>-o -</c>: to standard output).</summary>
internal static class ConvertCommand
{
    public static void Validate(ParsedArgs args)
    {
        if (args.Output is null)
        {
            throw new UsageException("convert needs -o OUT.bvh (or -o - for standard output)");
        }

        PositionsCommand.Validate(args);
        ValidateTables(args);
        GltfOutput.Validate(args);
    }

    public static void Run(ParsedArgs args, FileJob job)
    {
        BvhData data = args.Text("--hierarchy") is string hierarchy ? LoadTable(job, hierarchy) : CliApp.Load(job.Input, job.Stdin, args.Lenient);
        job.Warn(data.Warnings);
        (data, BvhTranslationMode mode) = Edit(data, args);
        if (GltfOutput.FormatOf(job.Output, args.Flag("--bin")) is GltfFormat gltf)
        {
            GltfOutput.Write(data, mode, args, job, gltf);
            job.Frames = data.FrameCount;
            return;
        }

        // The whole input is in memory by now: convert may write over it (input: null).
        using var target = OutputTarget.Open(job.Output, job.Stdout, input: null);
        BvhWriter.Write(data, target.Stream, new BvhWriteOptions { Decimals = args.Int("--decimals") });
        job.Frames = data.FrameCount;
        target.Commit();
    }

    /// <summary>Whether an input is a channel table: a .csv file (standard input is one when --hierarchy is given).</summary>
    private static bool IsTable(string input) => input.EndsWith(".csv", StringComparison.OrdinalIgnoreCase);

    /// <summary>A channel table needs --hierarchy, and --hierarchy needs channel tables.</summary>
    private static void ValidateTables(ParsedArgs args)
    {
        string? hierarchy = args.Text("--hierarchy");
        if (hierarchy is null)
        {
            if (args.Inputs.FirstOrDefault(IsTable) is string table)
            {
                throw new UsageException($"'{table}' is a channel table: convert needs --hierarchy FILE.bvh, the BVH file it was written from");
            }

            return;
        }

        if (hierarchy.Length == 0)
        {
            throw new UsageException("--hierarchy needs a file name, not an empty string");
        }

        if (args.Inputs.FirstOrDefault(i => !IsTable(i) && i != "-") is string other)
        {
            throw new UsageException($"--hierarchy goes with channel tables (.csv) as input; '{other}' is not a .csv file (a BVH file has its own hierarchy)");
        }

        if (hierarchy == "-" && args.Inputs.Contains("-"))
        {
            throw new UsageException("the channel table and --hierarchy cannot both be standard input ('-')");
        }

        if (args.Lenient)
        {
            throw new UsageException("--lenient salvages damaged BVH motion; a channel table is read strictly");
        }
    }

    /// <summary>Rebuilds a take from a channel table on the hierarchy and frame time of <paramref name="hierarchy"/> (only its header is read).</summary>
    private static BvhData LoadTable(FileJob job, string hierarchy)
    {
        BvhSkeleton skeleton;
        double frameTime;
        using (BvhReader bvh = CliApp.Open(hierarchy, job.Stdin))
        {
            skeleton = bvh.Skeleton;
            frameTime = bvh.FrameTime;
            job.Warn(bvh.Warnings);
        }

        return CliApp.WithFileErrors(job.Input, () => job.Input == "-"
            ? ChannelTableReader.Read(job.Stdin, skeleton, frameTime, "<stdin>")
            : ChannelTableReader.ReadFile(job.Input, skeleton, frameTime));
    }

    /// <summary>Applies convert's edits in their fixed order (range, rate, axes, rotation order, scale, translation) and checks the result's positions; returns the result's translation convention too.</summary>
    private static (BvhData Data, BvhTranslationMode Mode) Edit(BvhData data, ParsedArgs args)
    {
        (int start, int end) = args.Frames.Resolve(data.FrameCount);
        BvhTranslationMode mode = OptionValues.Translation(args);
        try
        {
            if (start != 0 || end != data.FrameCount)
            {
                data = BvhEdit.Slice(data, start, end);
            }

            if (args.Number("--fps") is double rate)
            {
                long frames = BvhEdit.ResampledFrameCount(data, rate);
                if (frames > BvhEdit.MaxResampledFrames || frames * data.ChannelCount > BvhEdit.MaxResampledValues)
                {
                    throw new UsageException(string.Create(CultureInfo.InvariantCulture, $"--fps {rate:R} would make {(frames == long.MaxValue ? "more" : frames)} frames of {data.ChannelCount} channels; convert makes at most {BvhEdit.MaxResampledFrames} frames and {BvhEdit.MaxResampledValues} values"));
                }

                data = BvhEdit.Resample(data, rate, OptionValues.Interpolation(args));
            }

            if (OptionValues.Axes(args) is Matrix4d b)
            {
                data = BvhEdit.ChangeBasis(data, b, mode);
                mode = BvhTranslationMode.Replace;
            }

            if (OptionValues.Order(args) is EulerOrder o)
            {
                data = BvhEdit.ChangeRotationOrder(data, o);
            }

            if (args.Number("--scale") is double s)
            {
                data = BvhEdit.Scale(data, s);
            }

            if (args.Text("--to-translation") is string word && OptionValues.Translation(word) is var to && to != mode)
            {
                data = BvhEdit.ConvertTranslation(data, mode, to);
                mode = to;
            }

            ThrowIfPositionsOverflow(data, mode);
        }
        catch (BvhOverflowException e)
        {
            throw e.At(data.SourceName, -1);
        }

        return (data, mode);
    }

    /// <summary>Evaluates every frame of an edited take, so that what convert writes has finite times and world positions (a scale can overflow).</summary>
    private static void ThrowIfPositionsOverflow(BvhData data, BvhTranslationMode mode)
    {
        if (data.FrameCount > 0)
        {
            // Frame times grow with the frame: the last one is the largest (the positions output fails there too).
            BvhOverflowException.CheckTime((data.FrameCount - 1) * data.FrameTime, data.FrameCount - 1);
        }

        var kinematics = new ForwardKinematics(data.Skeleton, mode);
        var positions = new Vector3d[kinematics.NodeCount];
        for (int frame = 0; frame < data.FrameCount; frame++)
        {
            try
            {
                kinematics.ComputePositions(data.GetFrame(frame), positions);
            }
            catch (BvhOverflowException e)
            {
                throw e.At(data.SourceName, frame);
            }
        }
    }
}
