using BvhAnimator.ChannelTables;

namespace BvhAnimator.Cli;

/// <summary><c>bvhanimator channels FILE [options]</c>: the raw MOTION values as a channel table, streamed.</summary>
internal static class ChannelsCommand
{
    public static void Run(ParsedArgs args, FileJob job) =>
        StreamedExport.Run(args, job, source => output => new ChannelTableFrameSink(new ChannelTableWriter(output, source.Skeleton, source.FrameTime)));
}
