using BvhAnimator.Output;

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
        double[] values = new double[bvh.ChannelCount];
        int written = 0;
        for (int frame = 0; frame < end && bvh.ReadFrame(values); frame++)
        {
            if (frame >= start)
            {
                try
                {
                    writer.WriteFrame(frame, values);
                    written++;
                }
                catch (BvhOverflowException e)
                {
                    throw e.At(bvh.SourceName, frame);
                }
            }
        }

        if (bvh.FramesRead >= bvh.DeclaredFrameCount)
        {
            bvh.ReadFrame(values); // past the last frame: checks what follows it, for warnings
        }

        writer.Complete();
        job.Warn(bvh.Warnings);
        job.Frames = written;
        target.Commit();
    }
}
