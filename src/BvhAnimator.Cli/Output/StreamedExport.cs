namespace BvhAnimator.Cli;

/// <summary>
/// A streamed command's run: the input opened for streaming, its frames in --frames (resampled with --fps where the command
/// takes it) read once through the sink the command makes, to the output (replaced only when all is written); the reader's
/// warnings once every frame is written.
/// </summary>
internal static class StreamedExport
{
    /// <summary>Streams the input of <paramref name="job"/> through a sink to its output.</summary>
    /// <param name="args">The options (--lenient, --frames, --fps, --interpolate).</param>
    /// <param name="job">The input and output.</param>
    /// <param name="sinkFor">
    /// Called with the frames' source (its skeleton and frame time) before the output is opened (so that its checks fail before
    /// any output is made); returns what makes the sink for the output's stream.
    /// </param>
    /// <param name="threads">The threads the sink may use (1 for one that is not parallel).</param>
    /// <param name="binary">The --format word of a binary output (refused on a terminal, see <see cref="OutputTarget.Open"/>); null for text.</param>
    public static void Run(ParsedArgs args, FileJob job, Func<FrameSource, Func<Stream, IFrameSink>> sinkFor, int threads = 1, string? binary = null)
    {
        using BvhReader? reader = args.Lenient && args.Has("--fps") ? null : CliApp.Open(job.Input, job.Stdin, args.Lenient);
        using FrameSource source = Source(args, job, reader);
        Func<Stream, IFrameSink> makeSink = sinkFor(source);
        using var target = OutputTarget.Open(job.Output, job.Stdout, job.Input, binary);
        using IFrameSink sink = makeSink(target.Stream);
        job.Frames = FramePipeline.Run(source, sink, threads);
        if (reader is not null)
        {
            job.Warn(reader.Warnings);
        }

        target.Commit();
    }

    /// <summary>
    /// The input's frames in --frames, resampled to --fps when it is given: streamed from the reader (holding two frames when
    /// resampled), or, without a reader (lenient and resampled: a lenient reader may end before the count it declares, and
    /// resampling needs the count first), from the take loaded, whose warnings are given at once.
    /// </summary>
    /// <exception cref="UsageException">Resampling would make more frames than a source counts.</exception>
    private static FrameSource Source(ParsedArgs args, FileJob job, BvhReader? reader)
    {
        FrameSource frames;
        if (reader is not null)
        {
            (int start, int end) = args.Frames.Resolve(reader.DeclaredFrameCount);
            frames = FrameSource.FromReader(reader, start, end);
        }
        else
        {
            BvhData data = CliApp.Load(job.Input, job.Stdin, lenient: true);
            job.Warn(data.Warnings);
            (int start, int end) = args.Frames.Resolve(data.FrameCount);
            frames = FrameSource.FromData(data, start, end);
        }

        if (args.Number("--fps") is not double fps)
        {
            return frames;
        }

        try
        {
            OptionValues.ResampledFrames(fps, BvhEdit.ResampledFrameCount(frames.FrameCount ?? 0, frames.FrameTime, fps), job.Input);
        }
        catch
        {
            frames.Dispose();
            throw;
        }

        return frames.Resample(fps, OptionValues.Interpolation(args));
    }
}
