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
/// For a take already in memory, or any other <see cref="FrameSource"/>, <see cref="FrameWriter"/> writes every frame with a
/// <see cref="PositionWriteOptions"/> to a stream, a <see cref="TextWriter"/>, a file or a string:
/// <c>FrameWriter.WriteToString(FrameSource.FromData(take), new PositionWriteOptions { Format = PositionFormat.Csv })</c>.
/// </para>
/// </remarks>
public static class PositionExport
{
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

}
