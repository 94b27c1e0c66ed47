using BvhAnimator.Internal;

namespace BvhAnimator;

/// <summary>The driver of every export: pulls frames from a <see cref="FrameSource"/> and pushes them to an <see cref="IFrameSink"/>.</summary>
/// <remarks>
/// <para>
/// <see cref="Run"/> calls <see cref="IFrameSink.Begin"/>, then <see cref="IFrameSink.WriteFrame"/> for each frame the source
/// gives, then <see cref="IFrameSink.Complete"/>; it does not dispose either. It is the one place that adds the file and frame
/// to a <see cref="BvhOverflowException"/>, whether the source, an edit, forward kinematics or the sink raised it: the file is the
/// source's <see cref="FrameSource.SourceName"/> and the frame its <see cref="FrameSource.Index"/>, where the error did not
/// know them already.
/// </para>
/// <para>
/// With more than one thread, a source straight from a strict <see cref="BvhReader"/> (<see cref="FrameSource.FromReader"/>, not
/// started) and a sink whose frames format apart (the text and CSV positions of <see cref="Positions.PositionFrameSink"/>),
/// frames are parsed, evaluated and formatted in blocks on worker threads while the calling thread reads the next blocks and
/// writes finished ones in frame order: the output is byte-identical to one thread's, and memory stays bounded (about 64 MiB of
/// blocks in flight, whatever the thread count).
/// </para>
/// </remarks>
public static partial class FramePipeline
{
    private const long MinParallelWork = 200_000; // node-frames, about 3,000 frames of a 66-node skeleton

    /// <summary>Writes every frame of <paramref name="source"/> to <paramref name="sink"/>.</summary>
    /// <param name="source">The frames, not started.</param>
    /// <param name="sink">The output; <see cref="IFrameSink.Complete"/> is called after the last frame, not <see cref="IDisposable.Dispose"/>.</param>
    /// <param name="threads">Threads to use: 1 means the calling thread only; 0 (automatic) means one per core when the work is long enough to gain from it (about 200,000 node-frames) and the source and sink allow it (see the remarks), else 1.</param>
    /// <returns>The number of frames written.</returns>
    /// <exception cref="ArgumentNullException"><paramref name="source"/> or <paramref name="sink"/> is null.</exception>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="threads"/> is negative.</exception>
    /// <exception cref="BvhFormatException">A read frame is malformed.</exception>
    /// <exception cref="BvhOverflowException">A value is not finite; the message names the file and frame.</exception>
    public static int Run(FrameSource source, IFrameSink sink, int threads = 0)
    {
        ArgumentNullException.ThrowIfNull(source);
        ArgumentNullException.ThrowIfNull(sink);
        ArgumentOutOfRangeException.ThrowIfNegative(threads);
        try
        {
            sink.Begin(source.Skeleton, source.FrameTime, source.SourceName, source.FrameCount);
        }
        catch (BvhOverflowException e)
        {
            throw e.At(source.SourceName, -1);
        }

        int written = ParallelShape(source, sink, threads) is (ReaderFrameSource reader, IParallelFrameSink parallel, int workers)
            ? RunParallel(reader, parallel, workers)
            : RunSequential(source, sink);
        try
        {
            sink.Complete();
        }
        catch (BvhOverflowException e)
        {
            throw e.At(source.SourceName, -1);
        }

        return written;
    }

    private static int RunSequential(FrameSource source, IFrameSink sink)
    {
        int written = 0;
        while (true)
        {
            try
            {
                if (!source.MoveNext())
                {
                    return written;
                }

                sink.WriteFrame(source.Index, source.Time, source.Values);
            }
            catch (BvhOverflowException e)
            {
                throw e.At(source.SourceName, source.Index);
            }

            written++;
        }
    }

    /// <summary>The reader, sink and worker count when the block pipeline applies; null otherwise.</summary>
    private static (ReaderFrameSource, IParallelFrameSink, int)? ParallelShape(FrameSource source, IFrameSink sink, int threads)
    {
        if (source is not ReaderFrameSource { Index: < 0 } reader || sink is not IParallelFrameSink { CanFormatFramesApart: true } parallel)
        {
            return null;
        }

        // Automatic: parallel only when there is enough work to pay for starting the threads.
        long work = (long)reader.ExpectedCount * reader.Skeleton.Joints.Count;
        int workers = threads != 0 ? threads : work < MinParallelWork ? 1 : Environment.ProcessorCount;
        return workers > 1 ? (reader, parallel, workers) : null;
    }
}
