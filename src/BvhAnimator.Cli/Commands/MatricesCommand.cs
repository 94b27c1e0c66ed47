using BvhAnimator.Rotations;

namespace BvhAnimator.Cli;

/// <summary><c>bvhanimator matrices FILE [options]</c>: every node's world 4x4 matrix per frame.</summary>
internal static class MatricesCommand
{
    public static void Run(ParsedArgs args, FileJob job)
    {
        using BvhReader bvh = CliApp.Open(job.Input, job.Stdin, args.Lenient);
        (int start, int end) = args.Frames.Resolve(bvh.DeclaredFrameCount);
        NodeSelection? nodes = OptionValues.Nodes(args, bvh.Skeleton);
        using var target = OutputTarget.Open(job.Output, job.Stdout, job.Input);
        var writer = new WorldMatrixWriter(target.Stream, bvh.Skeleton, bvh.FrameTime, bvh.SourceName, args.Choice("--format") == "json" ? MatrixFormat.Json : MatrixFormat.Csv, args.Int("--precision"), nodes);
        using var source = FrameSource.FromReader(bvh, start, end);
        job.Frames = FramePipeline.Run(source, new WorldMatrixFrameSink(writer, OptionValues.Translation(args)), job.Threads);
        job.Warn(bvh.Warnings);
        target.Commit();
    }
}
