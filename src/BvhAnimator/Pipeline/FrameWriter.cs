using BvhAnimator.Internal;
using BvhAnimator.IO;

namespace BvhAnimator;

/// <summary>
/// Writes a <see cref="FrameSource"/> in any format (an <see cref="IFrameOutput"/>) to any destination: a stream, a text writer, a file
/// or a string. Each destination is written here once, for every format; each writer's whole-take methods are thin wrappers over these.
/// </summary>
/// <remarks>
/// Every method runs <see cref="FramePipeline.Run"/> over the sink the output creates, then disposes the sink. A file is written through
/// <see cref="SafeFileOutput"/>: an existing file is replaced only once the whole output is written (and flushed to the disk), and a failure
/// leaves it as it was.
/// </remarks>
public static class FrameWriter
{
    /// <summary>Writes every frame of <paramref name="source"/> to a stream, then flushes it; it is not closed.</summary>
    /// <param name="source">The frames, not started.</param>
    /// <param name="destination">A writable stream, written from its current position.</param>
    /// <param name="output">The format and its settings.</param>
    /// <param name="threads">Threads to use, as <see cref="FramePipeline.Run"/> takes them: 1 the calling thread only, 0 automatic.</param>
    /// <returns>The number of frames written.</returns>
    /// <exception cref="ArgumentNullException">An argument is null.</exception>
    /// <exception cref="BvhFormatException">A read frame is malformed.</exception>
    /// <exception cref="BvhOverflowException">A value is not finite; the message names the file and frame.</exception>
    public static int Write(FrameSource source, Stream destination, IFrameOutput output, int threads = 0)
    {
        ArgumentNullException.ThrowIfNull(output);
        return Write(source, destination, output.CreateSink, threads);
    }

    /// <summary>Writes every frame of <paramref name="source"/> to a text writer, then flushes it; it is not closed.</summary>
    /// <param name="source">The frames, not started.</param>
    /// <param name="destination">The writer; it receives the very text <see cref="WriteToString(FrameSource, IFrameOutput, int)"/> returns.</param>
    /// <param name="output">The format and its settings; a text format.</param>
    /// <param name="threads">Threads to use, as <see cref="FramePipeline.Run"/> takes them.</param>
    /// <returns>The number of frames written.</returns>
    /// <exception cref="ArgumentNullException">An argument is null.</exception>
    /// <exception cref="ArgumentException"><paramref name="output"/> is binary (<see cref="IFrameOutput.IsText"/> is false).</exception>
    /// <exception cref="BvhFormatException">A read frame is malformed.</exception>
    /// <exception cref="BvhOverflowException">A value is not finite; the message names the file and frame.</exception>
    public static int Write(FrameSource source, TextWriter destination, IFrameOutput output, int threads = 0)
    {
        ArgumentNullException.ThrowIfNull(output);
        RefuseBinary(output.IsText, nameof(output));
        return Write(source, destination, isText: true, output.CreateSink, threads);
    }

    /// <summary>Writes every frame of <paramref name="source"/> to a file, atomically.</summary>
    /// <param name="source">The frames, not started.</param>
    /// <param name="path">The file's path; an existing file is replaced only once the whole output is written. Its folder must exist.</param>
    /// <param name="output">The format and its settings.</param>
    /// <param name="threads">Threads to use, as <see cref="FramePipeline.Run"/> takes them.</param>
    /// <returns>The number of frames written.</returns>
    /// <exception cref="ArgumentNullException">An argument is null.</exception>
    /// <exception cref="ArgumentException">The path is empty.</exception>
    /// <exception cref="BvhFormatException">A read frame is malformed; an existing file is left as it was.</exception>
    /// <exception cref="BvhOverflowException">A value is not finite; an existing file is left as it was.</exception>
    /// <exception cref="IOException">The file cannot be written or replaced.</exception>
    public static int WriteFile(FrameSource source, string path, IFrameOutput output, int threads = 0)
    {
        ArgumentNullException.ThrowIfNull(output);
        return WriteFile(source, path, output.CreateSink, threads);
    }

    /// <summary>Writes every frame of <paramref name="source"/> into a string.</summary>
    /// <param name="source">The frames, not started.</param>
    /// <param name="output">The format and its settings; a text format.</param>
    /// <param name="threads">Threads to use, as <see cref="FramePipeline.Run"/> takes them.</param>
    /// <returns>The whole output.</returns>
    /// <exception cref="ArgumentNullException">An argument is null.</exception>
    /// <exception cref="ArgumentException"><paramref name="output"/> is binary (<see cref="IFrameOutput.IsText"/> is false).</exception>
    /// <exception cref="BvhFormatException">A read frame is malformed.</exception>
    /// <exception cref="BvhOverflowException">A value is not finite; the message names the file and frame.</exception>
    public static string WriteToString(FrameSource source, IFrameOutput output, int threads = 0)
    {
        ArgumentNullException.ThrowIfNull(output);
        RefuseBinary(output.IsText, nameof(output));
        return WriteToString(source, isText: true, output.CreateSink, threads);
    }

    /// <summary>The stream destination for a sink made by <paramref name="createSink"/> (a writer's own settings, such as a node selection).</summary>
    internal static int Write(FrameSource source, Stream destination, Func<Stream, IFrameSink> createSink, int threads)
    {
        ArgumentNullException.ThrowIfNull(source);
        ArgumentNullException.ThrowIfNull(destination);
        using IFrameSink sink = createSink(destination);
        return FramePipeline.Run(source, sink, threads);
    }

    /// <summary>The text writer destination; <paramref name="isText"/> false refuses it (as the caller's <c>options</c>).</summary>
    internal static int Write(FrameSource source, TextWriter destination, bool isText, Func<Stream, IFrameSink> createSink, int threads)
    {
        ArgumentNullException.ThrowIfNull(source);
        ArgumentNullException.ThrowIfNull(destination);
        RefuseBinary(isText, "options");
        int written = 0;
        OutputTargets.ToTextWriter(destination, stream => written = Write(source, stream, createSink, threads));
        return written;
    }

    /// <summary>The file destination.</summary>
    internal static int WriteFile(FrameSource source, string path, Func<Stream, IFrameSink> createSink, int threads)
    {
        ArgumentNullException.ThrowIfNull(source);
        ArgumentException.ThrowIfNullOrEmpty(path);
        int written = 0;
        OutputTargets.ToFile(path, stream => written = Write(source, stream, createSink, threads));
        return written;
    }

    /// <summary>The string destination; <paramref name="isText"/> false refuses it.</summary>
    internal static string WriteToString(FrameSource source, bool isText, Func<Stream, IFrameSink> createSink, int threads)
    {
        ArgumentNullException.ThrowIfNull(source);
        RefuseBinary(isText, "options");
        return OutputTargets.ToText(stream => Write(source, stream, createSink, threads));
    }

    private static void RefuseBinary(bool isText, string paramName)
    {
        if (!isText)
        {
            throw new ArgumentException("The format is binary, not text: write it to a Stream or with WriteFile.", paramName);
        }
    }
}
