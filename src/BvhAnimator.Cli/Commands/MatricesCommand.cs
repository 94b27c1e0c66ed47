using BvhAnimator.Output;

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
        var kinematics = new ForwardKinematics(bvh.Skeleton, OptionValues.Translation(args));
        double[] values = new double[bvh.ChannelCount];
        var world = new Matrix4d[kinematics.NodeCount];
        int written = 0;
        for (int frame = 0; frame < end && bvh.ReadFrame(values); frame++)
        {
            if (frame >= start)
            {
                try
                {
                    kinematics.ComputeWorldMatrices(values, world);
                    writer.WriteFrame(frame, frame * bvh.FrameTime, world);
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
