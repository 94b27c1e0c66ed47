using BvhAnimator.Features;
using BvhAnimator.Rotations;

namespace BvhAnimator.Cli;

/// <summary><c>bvhanimator features FILE [options]</c>: positions, velocities, accelerations, foot contacts and the root's trajectory per frame, as npz or CSV.</summary>
internal static class FeaturesCommand
{
    public static void Validate(ParsedArgs args)
    {
        if (args.Has("--quaternion-order") && args.Choice("--format") != "npz")
        {
            throw new UsageException("--quaternion-order goes with --format npz: the features CSV has no rotations");
        }

        NumpyOutput.Validate(args);
    }

    public static void Run(ParsedArgs args, FileJob job) => StreamedExport.Run(args, job, source =>
    {
        UpAxis up = OptionValues.Up(args);
        NodeSelection feet = Feet(args, source.Skeleton, up);
        if (feet.Indices.Count == 0)
        {
            string text = $"{job.Input}: warning: no feet found (no End Site of a joint named *toe*, *foot* or *ankle* on a left or right side): contacts is empty; name them with --feet";
            job.Warnings.Add(text);
            if (!job.Quiet)
            {
                CliApp.WriteError(job.Stderr, text);
            }
        }

        var options = new FeaturesWriteOptions
        {
            Format = args.Choice("--format") == "csv" ? FeaturesFormat.Csv : FeaturesFormat.Npz,
            Feet = feet,
            ContactHeight = args.Number("--contact-height"),
            ContactSpeed = args.Number("--contact-speed"),
            Up = up,
            TranslationMode = OptionValues.Translation(args),
            QuaternionOrder = args.Choice("--quaternion-order") == "xyzw" ? QuaternionOrder.Xyzw : QuaternionOrder.Wxyz,
            Precision = args.Int("--precision"),
        };
        return output => new FeaturesFrameSink(output, options);
    }, job.Threads, binary: args.Choice("--format") == "csv" ? null : "npz");

    /// <summary>The nodes --feet names, or the default feet without it.</summary>
    /// <exception cref="UsageException">A pattern matches no node (the message suggests close names) or is empty.</exception>
    private static NodeSelection Feet(ParsedArgs args, BvhSkeleton skeleton, UpAxis up)
    {
        if (args.Text("--feet") is not string list)
        {
            return FeaturesFrameSink.DefaultFeet(skeleton, up);
        }

        if (list.Split(',').Any(name => name.Trim().Length == 0))
        {
            throw new UsageException($"--feet {BvhText.Quote(list)} has an empty name");
        }

        try
        {
            return NodeSelection.Parse(skeleton, list);
        }
        catch (KeyNotFoundException e)
        {
            throw new UsageException($"--feet: {e.Message}");
        }
    }
}
