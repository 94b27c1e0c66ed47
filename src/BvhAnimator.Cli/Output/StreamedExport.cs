namespace BvhAnimator.Cli;

/// <summary>
/// A streamed command's run: the input opened for streaming, its frames in --frames read once through the sink the command
/// makes, to the output (replaced only when all is written); the reader's warnings once every frame is written.
/// </summary>
internal static class StreamedExport
{
    /// <summary>Streams the input of <paramref name="job"/> through a sink to its output.</summary>
    /// <param name="args">The options (--lenient, --frames).</param>
    /// <param name="job">The input and output.</param>
    /// <param name="sinkFor">
    /// Called with the reader, its frame range resolved, before the output is opened (so that its checks fail before any output
    /// is made); returns what makes the sink for the output's stream.
    /// </param>
    /// <param name="threads">The threads the sink may use (1 for one that is not parallel).</param>
    /// <param name="binary">The --format word of a binary output (refused on a terminal, see <see cref="OutputTarget.Open"/>); null for text.</param>
    public static void Run(ParsedArgs args, FileJob job, Func<BvhReader, Func<Stream, IFrameSink>> sinkFor, int threads = 1, string? binary = null)
    {
        using BvhReader reader = CliApp.Open(job.Input, job.Stdin, args.Lenient);
        (int start, int end) = args.Frames.Resolve(reader.DeclaredFrameCount);
        Func<Stream, IFrameSink> makeSink = sinkFor(reader);
        using var target = OutputTarget.Open(job.Output, job.Stdout, job.Input, binary);
        using IFrameSink sink = makeSink(target.Stream);
        using var source = FrameSource.FromReader(reader, start, end);
        job.Frames = FramePipeline.Run(source, sink, threads);
        job.Warn(reader.Warnings);
        target.Commit();
    }
}
