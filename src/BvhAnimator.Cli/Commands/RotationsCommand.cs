using BvhAnimator.Rotations;

namespace BvhAnimator.Cli;

/// <summary><c>bvhanimator rotations FILE [options]</c>: every joint's local and/or world rotation per frame.</summary>
internal static class RotationsCommand
{
    public static void Validate(ParsedArgs args)
    {
        if (args.Has("--euler-order") && args.Choice("--as") != "euler")
        {
            throw new UsageException("--euler-order goes with --as euler");
        }

        if (args.Has("--quaternion-order") && args.Choice("--as") != "quaternion")
        {
            throw new UsageException("--quaternion-order goes with --as quaternion");
        }

        NumpyOutput.Validate(args);
    }

    public static void Run(ParsedArgs args, FileJob job)
    {
        using BvhReader bvh = CliApp.Open(job.Input, job.Stdin, args.Lenient);
        (int start, int end) = args.Frames.Resolve(bvh.DeclaredFrameCount);
        NodeSelection? nodes = OptionValues.Nodes(args, bvh.Skeleton);
        if (nodes is not null && nodes.Indices.All(i => bvh.Skeleton.Joints[i].IsEndSite))
        {
            throw new UsageException($"--joints {BvhText.Quote(args.Text("--joints"))} selects only End Sites, which have no rotation; name joints");
        }

        RotationWriteOptions options = Options(args);
        using var target = OutputTarget.Open(job.Output, job.Stdout, job.Input, args.Choice("--format") == "npz" ? "npz" : null);
        using var writer = new RotationWriter(target.Stream, bvh.Skeleton, bvh.FrameTime, bvh.SourceName, options, nodes);
        job.Frames = RotationExport.Write(bvh, writer, start, end);
        job.Warn(bvh.Warnings);
        target.Commit();
    }

    private static RotationWriteOptions Options(ParsedArgs args) => new()
    {
        Format = args.Choice("--format") switch
        {
            "csv" => RotationFormat.Csv,
            "json" => RotationFormat.Json,
            "npz" => RotationFormat.Npz,
            _ => RotationFormat.Text,
        },
        Space = args.Choice("--space") switch
        {
            "world" => RotationSpace.World,
            "both" => RotationSpace.Both,
            _ => RotationSpace.Local,
        },
        Representation = args.Choice("--as") switch
        {
            "euler" => RotationRepresentation.Euler,
            "matrix" => RotationRepresentation.Matrix,
            _ => RotationRepresentation.Quaternion,
        },
        QuaternionOrder = args.Choice("--quaternion-order") == "xyzw" ? QuaternionOrder.Xyzw : QuaternionOrder.Wxyz,
        EulerOrder = args.Text("--euler-order") is string order ? EulerOrders.Parse(order) : null,
        Precision = args.Int("--precision"),
    };
}
