using BvhAnimator.ChannelTables;

namespace BvhAnimator.Cli;

/// <summary><c>bvhanimator channels FILE [options]</c>: the raw MOTION values as a channel table, streamed.</summary>
internal static class ChannelsCommand
{
    public static void Run(ParsedArgs args, FileJob job)
    {
        using BvhReader bvh = CliApp.Open(job.Input, job.Stdin, args.Lenient);
        (int start, int end) = args.Frames.Resolve(bvh.DeclaredFrameCount);
        using var target = OutputTarget.Open(job.Output, job.Stdout, job.Input);
        var writer = new ChannelTableWriter(target.Stream, bvh.Skeleton, bvh.FrameTime);
        using var source = FrameSource.FromReader(bvh, start, end);
        job.Frames = FramePipeline.Run(source, new ChannelTableFrameSink(writer), threads: 1);
        job.Warn(bvh.Warnings);
        target.Commit();
    }
}
