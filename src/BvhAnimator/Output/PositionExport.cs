using System.Runtime.ExceptionServices;
using BvhAnimator.Internal;

namespace BvhAnimator.Output;

/// <summary>Streams a BVH file's world positions to a writer: read, evaluate, format and write, frame by frame.</summary>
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
    private const int MaxFramesPerBlock = 256;
    private const long BlockBytes = 1 << 20; // a block's values and formatted text, estimated
    private const long InFlightBytes = 64 << 20; // every block in flight together
    private const long MinParallelWork = 200_000; // node-frames, about 3,000 frames of a 66-node skeleton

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
        // Automatic: parallel only when there is enough work to pay for starting the threads.
        long work = (long)Math.Max(0, Math.Min(end, reader.DeclaredFrameCount) - start) * reader.Skeleton.Joints.Count;
        int workers = threads != 0 ? threads : work < MinParallelWork ? 1 : Environment.ProcessorCount;
        int written = workers > 1 && writer.CanFormatFramesApart
            ? WriteParallel(reader, writer, translationMode, start, end, workers, progress)
            : WriteSequential(reader, writer, translationMode, start, end, progress);
        if (reader.FramesRead >= reader.DeclaredFrameCount)
        {
            reader.Finish(); // every frame was read: check what follows them for warnings
        }

        writer.Complete();
        return written;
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
        ArgumentNullException.ThrowIfNull(destination);
        options ??= s_defaultOptions;
        var writer = BvhPositionWriter.Create(options.Format, destination, data, options.Precision);
        var kinematics = new ForwardKinematics(data.Skeleton, options.TranslationMode);
        var positions = new Vector3d[kinematics.NodeCount];
        for (int frame = 0; frame < data.FrameCount; frame++)
        {
            try
            {
                kinematics.ComputePositions(data.GetFrame(frame), positions);
                writer.WriteFrame(frame, positions);
            }
            catch (BvhOverflowException e)
            {
                throw e.At(data.SourceName, frame);
            }
        }

        writer.Complete();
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
        ArgumentNullException.ThrowIfNull(destination);
        OutputTargets.ToTextWriter(destination, stream => Write(data, stream, options));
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
        ArgumentException.ThrowIfNullOrEmpty(path);
        OutputTargets.ToFile(path, stream => Write(data, stream, options));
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
        return OutputTargets.ToText(stream => Write(data, stream, options));
    }

    private static int WriteSequential(BvhReader reader, BvhPositionWriter writer, BvhTranslationMode mode, int start, int end, IProgress<int>? progress)
    {
        var kinematics = new ForwardKinematics(reader.Skeleton, mode);
        double[] values = new double[reader.ChannelCount];
        var positions = new Vector3d[kinematics.NodeCount];
        int written = 0;
        for (int frame = 0; frame < end && reader.ReadFrame(values); frame++)
        {
            if (frame >= start)
            {
                try
                {
                    kinematics.ComputePositions(values, positions);
                    writer.WriteFrame(frame, positions);
                }
                catch (BvhOverflowException e)
                {
                    throw e.At(reader.SourceName, frame);
                }

                written++;
            }

            if ((frame & 1023) == 1023)
            {
                progress?.Report(frame + 1);
            }
        }

        progress?.Report(reader.FramesRead);
        return written;
    }

    private static int WriteParallel(BvhReader reader, BvhPositionWriter writer, BvhTranslationMode mode, int start, int end, int workers, IProgress<int>? progress)
    {
        int channels = reader.ChannelCount;
        (int framesPerBlock, int window) = BlockShape(reader.Skeleton, channels, writer.Precision, workers);
        var pending = new Queue<Task<Block>>();
        var free = new Stack<Block>();
        double[] skipped = new double[channels];
        ExceptionDispatchInfo? readFailure = null;
        int written = 0;
        int frame = 0;
        bool more = true;
        try
        {
            while (more || pending.Count > 0)
            {
                // Keep a few blocks per worker in flight; write the oldest when the window is full or input is done.
                if (more && pending.Count < window)
                {
                    Block block = free.Count > 0 ? free.Pop() : new Block(reader, framesPerBlock, mode);
                    try
                    {
                        more = Fill(block, reader, skipped, framesPerBlock, start, end, ref frame) && frame < end;
                    }
                    catch (BvhFormatException e)
                    {
                        // Frames before the bad place are still written, as the sequential path writes them.
                        readFailure = ExceptionDispatchInfo.Capture(e);
                        more = false;
                    }

                    if (block.Count > 0)
                    {
                        pending.Enqueue(Task.Run(() => block.Format(writer)));
                    }
                    else
                    {
                        free.Push(block);
                    }

                    progress?.Report(reader.FramesRead);
                    continue;
                }

                Block done = pending.Dequeue().GetAwaiter().GetResult();
                writer.WriteFormatted(done.Output.Written);
                written += done.Formatted;
                done.Failure?.Throw();
                free.Push(done);
            }
        }
        finally
        {
            // On failure let the workers finish before their buffers are dropped.
            foreach (Task<Block> task in pending)
            {
                task.ContinueWith(static _ => { }, TaskScheduler.Default).Wait();
            }
        }

        readFailure?.Throw();
        return written;
    }

    /// <summary>Reads frames into <paramref name="block"/> until it holds <paramref name="capacity"/> frames of <c>[start, end)</c>, or about <see cref="BlockBytes"/> of text.</summary>
    /// <returns>Whether the input may have more frames.</returns>
    /// <remarks>
    /// In strict mode the frames' lines are only copied here and parsed by the worker; frames before
    /// <paramref name="start"/> are parsed here, into <paramref name="skipped"/>, to be checked.
    /// </remarks>
    private static bool Fill(Block block, BvhReader reader, double[] skipped, int capacity, int start, int end, ref int frame)
    {
        int channels = reader.ChannelCount;
        bool apart = reader.CanReadFrameLines;
        block.Clear();
        while (block.Count < capacity && frame < end && block.Lines.ByteCount < BlockBytes)
        {
            bool read = frame < start ? reader.ReadFrame(skipped)
                : apart ? reader.ReadFrameLine(block.Lines)
                : reader.ReadFrame(block.Values.AsSpan(block.Count * channels, channels));
            if (!read)
            {
                return false;
            }

            if (frame >= start)
            {
                block.FirstFrame = block.Count == 0 ? frame : block.FirstFrame;
                block.Count++;
            }

            frame++;
        }

        return true;
    }

    /// <summary>
    /// Frames per block and blocks in flight: a block holds about <see cref="BlockBytes"/> (its values and
    /// an estimate of its text), and all in flight about <see cref="InFlightBytes"/>, whatever the thread
    /// count, so memory is bounded for any skeleton and any <c>threads</c>.
    /// </summary>
    private static (int FramesPerBlock, int Window) BlockShape(BvhSkeleton skeleton, int channels, int precision, int workers)
    {
        long nameBytes = skeleton.Joints.Max(j => (long)j.Name.Length) * 3; // UTF-8, worst case per char
        long frameBytes = (channels * 8L) + (skeleton.Joints.Count * (nameBytes + (3L * (precision + 24)) + 48));
        int framesPerBlock = (int)Math.Clamp(BlockBytes / Math.Max(1L, frameBytes), 1L, MaxFramesPerBlock);
        long blockBytes = framesPerBlock * frameBytes;
        int window = (int)Math.Clamp(InFlightBytes / Math.Max(1L, blockBytes), 2L, 2L * workers);
        return (framesPerBlock, window);
    }

    /// <summary>A run of consecutive frames with everything needed to parse, evaluate and format them on another thread.</summary>
    private sealed class Block(BvhReader reader, int capacity, BvhTranslationMode mode)
    {
        private readonly ForwardKinematics _kinematics = new(reader.Skeleton, mode);
        private readonly Vector3d[] _positions = new Vector3d[reader.Skeleton.Joints.Count];
        private readonly BvhSkeleton _skeleton = reader.Skeleton;
        private readonly string _sourceName = reader.SourceName;
        private readonly bool _apart = reader.CanReadFrameLines;
        private readonly int _channels = reader.ChannelCount;

        /// <summary>The frames' values, unless their lines are parsed here (<see cref="Lines"/>).</summary>
        public double[] Values { get; } = new double[(reader.CanReadFrameLines ? 1 : capacity) * reader.ChannelCount];

        /// <summary>The frames' lines, when they are parsed here.</summary>
        public FrameLines Lines { get; } = new();

        public Utf8Buffer Output { get; } = new(output: null);

        public int FirstFrame { get; set; }

        public int Count { get; set; }

        /// <summary>The frames formatted into <see cref="Output"/>: all of them, unless <see cref="Failure"/> says why not.</summary>
        public int Formatted { get; private set; }

        /// <summary>The error at frame <c>FirstFrame + Formatted</c>, if any.</summary>
        public ExceptionDispatchInfo? Failure { get; private set; }

        public void Clear()
        {
            Lines.Clear();
            Count = 0;
            FirstFrame = -1;
        }

        public Block Format(BvhPositionWriter writer)
        {
            Output.Clear();
            Formatted = 0;
            Failure = null;
            for (int i = 0; i < Count; i++)
            {
                int frame = FirstFrame + i;
                double time = frame * writer.FrameTime;
                try
                {
                    Span<double> values = _apart ? Values : Values.AsSpan(i * _channels, _channels);
                    if (_apart)
                    {
                        BvhReader.ParseFrameLine(_skeleton, _sourceName, Lines, i, frame, values);
                    }

                    _kinematics.ComputePositions(values, _positions);
                    BvhOverflowException.CheckTime(time, frame);
                }
                catch (BvhOverflowException e)
                {
                    Failure = ExceptionDispatchInfo.Capture(e.At(_sourceName, frame));
                    break;
                }
                catch (BvhFormatException e)
                {
                    Failure = ExceptionDispatchInfo.Capture(e);
                    break;
                }

                writer.FormatFrame(frame, time, _positions, Output);
                Formatted++;
            }

            return this;
        }
    }
}
