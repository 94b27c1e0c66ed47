namespace BvhAnimator.Positions;

/// <summary>Streams a BVH file's world positions to a writer: read, evaluate, format and write, frame by frame (a <see cref="FrameSource"/> into a <see cref="PositionFrameSink"/> through <see cref="FramePipeline.Run"/>).</summary>
/// <remarks>
/// <para>
/// Memory stays constant whatever the file's length: frames are read in blocks, and at most a few
/// blocks are in flight (about 64 MiB together, whatever the thread count). With more than one thread, and a writer whose frames format apart
/// (text and both CSV layouts), blocks are evaluated and formatted in parallel while the calling
/// thread reads the next ones and writes finished ones in frame order; the output is byte-identical
/// to the single-threaded path.
/// </para>
/// <para>Frames <c>[start, end)</c> are written (0-based); frames before <c>start</c> are read and checked but not evaluated.</para>
/// <para>
/// For a take already in memory, <see cref="Write(BvhData, Stream, PositionWriteOptions?)"/> and its siblings
/// (a <see cref="TextWriter"/>, a file, a string) write every frame in one call.
/// </para>
/// </remarks>
public static class PositionExport
{
    private static readonly PositionWriteOptions s_defaultOptions = new();

    /// <summary>Writes the positions of frames <c>[start, end)</c> read from <paramref name="reader"/>.</summary>
    /// <param name="reader">A reader positioned at its first frame.</param>
    /// <param name="writer">The writer; <see cref="BvhPositionWriter.Complete"/> is called at the end.</param>
    /// <param name="translationMode">How position channels combine with OFFSETs.</param>
    /// <param name="start">The first frame written, 0-based.</param>
    /// <param name="end">One past the last frame written; frames past the file's end are not an error.</param>
    /// <param name="threads">Threads to use: 1 means the calling thread only; 0 (automatic) means one per core when the selection is long enough to gain from it (about 200,000 node-frames), else 1.</param>
    /// <param name="progress">Told the number of frames read so far, now and then.</param>
    /// <returns>The number of frames written.</returns>
    /// <exception cref="BvhFormatException">The motion data is malformed.</exception>
    public static int Write(
        BvhReader reader,
        BvhPositionWriter writer,
        BvhTranslationMode translationMode = BvhTranslationMode.Replace,
        int start = 0,
        int end = int.MaxValue,
        int threads = 0,
        IProgress<int>? progress = null)
    {
        ArgumentNullException.ThrowIfNull(reader);
        ArgumentNullException.ThrowIfNull(writer);
        ArgumentOutOfRangeException.ThrowIfNegative(start);
        ArgumentOutOfRangeException.ThrowIfNegative(threads);
        using var source = FrameSource.FromReader(reader, start, end, progress);
        return FramePipeline.Run(source, new PositionFrameSink(writer, translationMode), threads);
    }

    /// <summary>Writes every frame's world positions to a stream, then flushes it; it is not closed.</summary>
    /// <param name="data">The take.</param>
    /// <param name="destination">A writable stream, written from its current position.</param>
    /// <param name="options">Format, decimals and translation mode; text, 6 decimals and <see cref="BvhTranslationMode.Replace"/> when null.</param>
    /// <remarks>The bytes are those of <see cref="BvhPositionWriter.Create(PositionFormat, Stream, BvhData, int)"/> fed every frame, 0-based, at <c>frame * FrameTime</c> seconds.</remarks>
    /// <exception cref="ArgumentNullException"><paramref name="data"/> or <paramref name="destination"/> is null.</exception>
    /// <exception cref="BvhOverflowException">A position or a time is not finite.</exception>
    public static void Write(BvhData data, Stream destination, PositionWriteOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(data);
        FrameWriter.Write(FrameSource.FromData(data), destination, options ?? s_defaultOptions, threads: 1);
    }

    /// <summary>Writes every frame's world positions to a text writer, then flushes it; it is not closed.</summary>
    /// <param name="data">The take.</param>
    /// <param name="destination">The writer; it receives the very text <see cref="WriteToString"/> returns.</param>
    /// <param name="options">Format, decimals and translation mode; text, 6 decimals and <see cref="BvhTranslationMode.Replace"/> when null.</param>
    /// <exception cref="ArgumentNullException"><paramref name="data"/> or <paramref name="destination"/> is null.</exception>
    /// <exception cref="BvhOverflowException">A position or a time is not finite.</exception>
    public static void Write(BvhData data, TextWriter destination, PositionWriteOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(data);
        FrameWriter.Write(FrameSource.FromData(data), destination, options ?? s_defaultOptions, threads: 1);
    }

    /// <summary>Writes every frame's world positions to a file, atomically, as <see cref="BvhWriter.WriteFile"/> does.</summary>
    /// <param name="data">The take.</param>
    /// <param name="path">The file's path; an existing file is replaced only once the whole output is written. Its folder must exist.</param>
    /// <param name="options">Format, decimals and translation mode; text, 6 decimals and <see cref="BvhTranslationMode.Replace"/> when null.</param>
    /// <exception cref="ArgumentNullException"><paramref name="data"/> or <paramref name="path"/> is null.</exception>
    /// <exception cref="ArgumentException">The path is empty.</exception>
    /// <exception cref="BvhOverflowException">A position or a time is not finite; an existing file is left as it was.</exception>
    /// <exception cref="IOException">The file cannot be written or replaced.</exception>
    public static void WriteFile(BvhData data, string path, PositionWriteOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(data);
        FrameWriter.WriteFile(FrameSource.FromData(data), path, options ?? s_defaultOptions, threads: 1);
    }

    /// <summary>Writes every frame's world positions into a string.</summary>
    /// <param name="data">The take.</param>
    /// <param name="options">Format, decimals and translation mode; text, 6 decimals and <see cref="BvhTranslationMode.Replace"/> when null.</param>
    /// <returns>The whole output.</returns>
    /// <exception cref="ArgumentNullException"><paramref name="data"/> is null.</exception>
    /// <exception cref="BvhOverflowException">A position or a time is not finite.</exception>
    public static string WriteToString(BvhData data, PositionWriteOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(data);
        return FrameWriter.WriteToString(FrameSource.FromData(data), options ?? s_defaultOptions, threads: 1);
    }
}
