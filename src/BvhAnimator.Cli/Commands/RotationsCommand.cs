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

    public static void Run(ParsedArgs args, FileJob job) => StreamedExport.Run(args, job, source =>
    {
        NodeSelection? nodes = OptionValues.Nodes(args, source.Skeleton);
        if (nodes is not null && nodes.Indices.All(i => source.Skeleton.Joints[i].IsEndSite))
        {
            throw new UsageException($"--joints {BvhText.Quote(args.Text("--joints"))} selects only End Sites, which have no rotation; name joints");
        }

        RotationWriteOptions options = Options(args, nodes);
        return output => new RotationFrameSink(output, options);
    }, job.Threads, binary: args.Choice("--format") == "npz" ? "npz" : null);

    private static RotationWriteOptions Options(ParsedArgs args, NodeSelection? nodes) => new()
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
            "6d" => RotationRepresentation.SixD,
            "axis-angle" => RotationRepresentation.AxisAngle,
            _ => RotationRepresentation.Quaternion,
        },
        QuaternionOrder = args.Choice("--quaternion-order") == "xyzw" ? QuaternionOrder.Xyzw : QuaternionOrder.Wxyz,
        EulerOrder = args.Text("--euler-order") is string order ? EulerOrders.Parse(order) : null,
        Precision = args.Int("--precision"),
        Nodes = nodes,
    };
}
