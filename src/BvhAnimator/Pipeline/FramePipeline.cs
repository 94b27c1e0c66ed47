using System.Runtime.ExceptionServices;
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
/// started) and a sink whose frames format apart (the text and CSV positions of <see cref="Positions.PositionFrameSink"/>, the
/// <see cref="Numpy.NumpyFrameSink"/>, the CSV of <see cref="Rotations.WorldMatrixFrameSink"/>, every format of
/// <see cref="Rotations.RotationFrameSink"/> but JSON, and <see cref="Features.FeaturesFrameSink"/>), frames are parsed, evaluated
/// and formatted (as text, or as records of numbers) in blocks on as many worker threads of its own as asked for, which take
/// turns reading the next block's lines; the worker that finishes the oldest block writes it, in frame order, through
/// the sink's sequential step, one worker at a time (so the sink's stream is written from those threads, never two at once,
/// and never after <see cref="Run"/> returns or throws). The output is byte-identical to one thread's, an error is the same error
/// after the same frames, and memory stays bounded (about 64 MiB of blocks in flight, whatever the thread count). Other sinks
/// given a strict reader's frames (glTF, BVH, a sink of the caller's) have the lines read and parsed ahead on workers and take the
/// frames in order on the calling thread. On either path the source's progress is told from those workers, one call at a time.
/// </para>
/// <para>
/// From a <see cref="SampledFrameSource"/>, the sinks that write poses (positions and NumPy) write the sampler's poses
/// exactly, not the forward kinematics of <see cref="SampledFrameSource.Values"/>.
/// </para>
/// </remarks>
public static class FramePipeline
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
        if (sink is ISampledPoseSink poseSink && source is SampledFrameSource sampled)
        {
            poseSink.UsePoses(sampled);
        }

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
            : ParseAheadShape(source, threads) is (ReaderFrameSource ahead, int parsers)
            ? RunParseAhead(ahead, sink, parsers)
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

    /// <summary>
    /// The reader and parser count when frames can be parsed ahead on worker threads for a sink that takes them one at a time
    /// (binary outputs): a strict reader not started, whose frame lines can be cut apart, and enough work; null otherwise.
    /// </summary>
    private static (ReaderFrameSource, int)? ParseAheadShape(FrameSource source, int threads)
    {
        if (source is not ReaderFrameSource { Index: < 0 } reader || !reader.Reader.CanReadFrameLines)
        {
            return null;
        }

        long work = (long)reader.ExpectedCount * reader.Skeleton.Joints.Count;
        int workers = threads != 0 ? threads : work < MinParallelWork ? 1 : Environment.ProcessorCount;
        return workers > 1 ? (reader, workers - 1) : null;
    }

    /// <summary>
    /// Parse-ahead: the calling thread cuts frame lines into blocks and gives every frame, in order, to the sink, while
    /// <paramref name="parsers"/> worker threads parse the blocks ahead of it. The sink sees exactly the sequential path's calls;
    /// a bad line is the same error after the same frames.
    /// </summary>
    private static int RunParseAhead(ReaderFrameSource source, IFrameSink sink, int parsers)
    {
        int channels = source.Reader.ChannelCount;
        int framesPerBlock = (int)Math.Clamp(BlockBytes / Math.Max(1L, channels * 16L), 1L, MaxFramesPerBlock);
        return RunBlocks(source, parsers, framesPerBlock, Math.Max(2, 2 * parsers), () => new Block(source, formatter: null, framesPerBlock), done =>
        {
            for (int i = 0; i < done.Done; i++)
            {
                int index = done.FirstFrame + i;
                try
                {
                    sink.WriteFrame(index, index * source.FrameTime, done.Values.AsSpan(i * channels, channels));
                }
                catch (BvhOverflowException e)
                {
                    throw e.At(source.SourceName, index);
                }
            }

            done.Failure?.Throw();
            return done.Done;
        });
    }

    // The block pipeline: frames parsed, evaluated and formatted on worker threads, written in frame order.
    private const int MaxFramesPerBlock = 256;
    private const long BlockBytes = 1 << 20; // a block's values and formatted text, estimated
    private const long InFlightBytes = 64 << 20; // every block in flight together

    private static int RunParallel(ReaderFrameSource source, IParallelFrameSink sink, int workers)
    {
        (int framesPerBlock, int window) = BlockShape(source.Reader.ChannelCount, sink.FormattedFrameBytes, workers);
        return RunBlocks(source, workers, framesPerBlock, window, () => new Block(source, sink.CreateFormatter(), framesPerBlock), done =>
        {
            try
            {
                sink.WriteFormatted(done.Output.Written);
            }
            catch (BvhOverflowException e)
            {
                // A sink's sequential step (the features' differences) knows the frame, not the file.
                throw e.At(source.SourceName, done.FirstFrame);
            }

            done.Failure?.Throw();
            return done.Done;
        }, consumeOnWorkers: true);
    }

    /// <summary>
    /// The one block loop of both parallel paths: exactly <paramref name="workers"/> threads of its own each take the next
    /// block's frame lines from the reader, in turn (a few blocks per worker in flight), then run <see cref="Block.Work"/> on
    /// it; each worked block goes, in frame order, to <paramref name="consume"/>, which returns its frames and throws the
    /// block's failure after them. A bad line met while reading is thrown once the frames before it are consumed, as the
    /// sequential path does.
    /// </summary>
    /// <remarks>
    /// <para>
    /// The workers are as many threads as asked for, not thread-pool work items: the pool may run more items at once than there
    /// are cores, and a preempted item holding the oldest block stalls the whole window behind it.
    /// </para>
    /// <para>
    /// The reading is done by the workers, one at a time, not by a thread of its own: a reading thread beside them would be one
    /// busy thread more than there are cores, taking turns with a worker on one core, and the lines it copies would be in the
    /// other core's cache. With <paramref name="consumeOnWorkers"/> (the pipeline's own sinks), the worker that finishes the
    /// oldest block consumes it, and any after it that are ready, one worker at a time, and the calling thread only waits.
    /// Otherwise (a caller's sink) the calling thread consumes.
    /// </para>
    /// </remarks>
    private static int RunBlocks(ReaderFrameSource source, int workers, int framesPerBlock, int window, Func<Block> make, Func<Block, int> consume, bool consumeOnWorkers = false)
    {
        using var crew = new BlockCrew(source, framesPerBlock, window, make, consumeOnWorkers ? consume : null);
        crew.Start(workers);
        int written = 0;
        try
        {
            if (consumeOnWorkers)
            {
                crew.WaitForWorkers();
                written = crew.Consumed;
            }
            else
            {
                while (crew.NextInOrder() is Block done)
                {
                    done.Finished.Wait();
                    done.Unexpected?.Throw();
                    written += consume(done);
                    crew.Release(done);
                }
            }

            crew.Failure?.Throw();
        }
        catch
        {
            // Blocks not yet begun are skipped, not worked for nothing.
            crew.Abandon();
            throw;
        }

        crew.ReadFailure?.Throw();
        source.Ended();
        return written;
    }

    /// <summary>
    /// The block pipeline's worker threads and the blocks they share. Each worker takes a free block, fills it with the next frame
    /// lines under the read lock (so blocks are filled in frame order, and the order queue takes them in that order), works it,
    /// and, with an in-order consumer, consumes every worked block at the head of the order unless another worker is doing so.
    /// Disposing abandons what is not begun and waits for the workers to end, so no buffer is dropped while in use.
    /// </summary>
    private sealed class BlockCrew(ReaderFrameSource source, int framesPerBlock, int window, Func<Block> make, Func<Block, int>? consume) : IDisposable
    {
        private readonly object _read = new(); // guards the reader, _skipped, _frame, _more, ReadFailure; taken before _order
        private readonly double[] _skipped = new double[source.Reader.ChannelCount];
        private readonly Stack<Block> _free = new(); // guarded by itself, with _kept; waited on for a block to be released
        private readonly Queue<Block> _order = new(); // filled, not yet consumed, in frame order; guarded by itself
        private readonly List<Block> _kept = []; // every block made, at most the window
        private Task[] _threads = [];
        private int _frame = source.Reader.FramesRead;
        private bool _more = true;
        private bool _consuming; // a worker is consuming; guarded by _order
        private bool _filled; // no block will join the order; guarded by _order
        private volatile bool _abandoned;

        /// <summary>The frames consumed by the workers; read once they have ended.</summary>
        public int Consumed { get; private set; }

        /// <summary>The first failure in frame order of working or consuming a block (not a bad line read); read once the workers have ended.</summary>
        public ExceptionDispatchInfo? Failure { get; private set; }

        /// <summary>What ended the reading before the last frame (a bad line, or the stream's fault); read once the workers have ended.</summary>
        public ExceptionDispatchInfo? ReadFailure { get; private set; }

        public void Start(int workers)
        {
            _threads = new Task[workers];
            for (int i = 0; i < workers; i++)
            {
                _threads[i] = Task.Factory.StartNew(Run, CancellationToken.None, TaskCreationOptions.LongRunning, TaskScheduler.Default);
            }
        }

        /// <summary>Waits for every worker to end; a fault of the loop itself (not of a block) is thrown here.</summary>
        public void WaitForWorkers() => Task.WaitAll(_threads);

        /// <summary>For the calling thread as consumer: the oldest block not consumed (maybe still being worked), or null once there are no more.</summary>
        public Block? NextInOrder()
        {
            lock (_order)
            {
                while (_order.Count == 0 && !_filled)
                {
                    Monitor.Wait(_order);
                }

                return _order.Count > 0 ? _order.Peek() : null;
            }
        }

        /// <summary>For the calling thread as consumer: the oldest block is consumed; it goes back to be filled again.</summary>
        public void Release(Block block)
        {
            lock (_order)
            {
                _order.Dequeue();
            }

            Free(block);
        }

        /// <summary>Blocks not yet begun are skipped (and still marked finished), and no more are filled.</summary>
        public void Abandon()
        {
            _abandoned = true;
            lock (_free)
            {
                Monitor.PulseAll(_free);
            }
        }

        public void Dispose()
        {
            Abandon();
            try
            {
                Task.WaitAll(_threads);
            }
            catch (AggregateException)
            {
                // A fault of the loop itself was thrown by WaitForWorkers already, or a failure is being thrown.
            }

            foreach (Block block in _kept)
            {
                block.Finished.Dispose();
            }
        }

        private void Run()
        {
            try
            {
                while (Fill() is Block block)
                {
                    try
                    {
                        if (!_abandoned)
                        {
                            block.Work();
                        }
                    }
                    catch (Exception e)
                    {
                        // Not a bad frame (those are the block's Failure): a fault, rethrown on the calling thread.
                        block.Unexpected = ExceptionDispatchInfo.Capture(e);
                    }

                    if (consume is null)
                    {
                        block.Finished.Set();
                    }
                    else
                    {
                        ConsumeReady(block);
                    }
                }
            }
            finally
            {
                // No block joins the order once any worker stops filling: the reading has ended or is abandoned.
                lock (_order)
                {
                    _filled = true;
                    Monitor.PulseAll(_order);
                }
            }
        }

        /// <summary>A free block filled with the next frames and put in the order; null once the frames are read or abandoned.</summary>
        private Block? Fill()
        {
            if (Take() is not Block block)
            {
                return null;
            }

            lock (_read)
            {
                if (!_more || _abandoned)
                {
                    Free(block);
                    return null;
                }

                try
                {
                    _more = FillBlock(block, source.Reader, _skipped, framesPerBlock, source.Start, source.End, ref _frame) && _frame < source.End;
                }
                catch (Exception e)
                {
                    // Frames before the bad place are still written, as the sequential path writes them.
                    ReadFailure = ExceptionDispatchInfo.Capture(e);
                    _more = false;
                }

                source.Progress?.Report(source.Reader.FramesRead);
                if (block.Count == 0)
                {
                    Free(block);
                    return null;
                }

                block.Finished.Reset();
                block.Unexpected = null;
                block.Worked = false;
                lock (_order)
                {
                    _order.Enqueue(block);
                    Monitor.PulseAll(_order);
                }

                return block;
            }
        }

        /// <summary>A free block, made while fewer than the window are; waits for one to be released otherwise. Null once abandoned.</summary>
        private Block? Take()
        {
            lock (_free)
            {
                while (!_abandoned)
                {
                    if (_free.Count > 0)
                    {
                        return _free.Pop();
                    }

                    if (_kept.Count < window)
                    {
                        Block block = make();
                        _kept.Add(block);
                        return block;
                    }

                    // Monitor.Wait blocks at once: spinning here would take the core from the thread that has work.
                    Monitor.Wait(_free);
                }

                return null;
            }
        }

        private void Free(Block block)
        {
            lock (_free)
            {
                _free.Push(block);
                Monitor.Pulse(_free);
            }
        }

        /// <summary>Marks <paramref name="worked"/> worked; unless another worker is consuming, consumes every worked block at the head of the order.</summary>
        private void ConsumeReady(Block worked)
        {
            lock (_order)
            {
                worked.Worked = true;
                if (_consuming)
                {
                    return; // the consuming worker will find it worked
                }

                _consuming = true;
            }

            while (true)
            {
                Block next;
                lock (_order)
                {
                    if (_order.Count == 0 || !_order.Peek().Worked)
                    {
                        _consuming = false;
                        return;
                    }

                    next = _order.Dequeue();
                }

                try
                {
                    if (next.Unexpected is not null)
                    {
                        Failure ??= next.Unexpected;
                        Abandon();
                    }
                    else if (!_abandoned)
                    {
                        Consumed += consume!(next);
                    }
                }
                catch (Exception e)
                {
                    // The block's own failure (thrown after its frames) or the sink's: nothing after it is consumed.
                    Failure ??= ExceptionDispatchInfo.Capture(e);
                    Abandon();
                }
                finally
                {
                    next.Finished.Set();
                    Free(next);
                }
            }
        }
    }

    /// <summary>Reads frames into <paramref name="block"/> until it holds <paramref name="capacity"/> frames of <c>[start, end)</c>, or about <see cref="BlockBytes"/> of text.</summary>
    /// <returns>Whether the input may have more frames.</returns>
    /// <remarks>
    /// In strict mode the frames' lines are only copied here and parsed by the worker; frames before
    /// <paramref name="start"/> are parsed here, into <paramref name="skipped"/>, to be checked.
    /// </remarks>
    private static bool FillBlock(Block block, BvhReader reader, double[] skipped, int capacity, int start, int end, ref int frame)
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
    /// count, so memory is bounded for any skeleton and any thread count.
    /// </summary>
    private static (int FramesPerBlock, int Window) BlockShape(int channels, long formattedFrameBytes, int workers)
    {
        long frameBytes = (channels * 8L) + formattedFrameBytes;
        int framesPerBlock = (int)Math.Clamp(BlockBytes / Math.Max(1L, frameBytes), 1L, MaxFramesPerBlock);
        long blockBytes = framesPerBlock * frameBytes;
        int window = (int)Math.Clamp(InFlightBytes / Math.Max(1L, blockBytes), 2L, 2L * workers);
        return (framesPerBlock, window);
    }

    /// <summary>
    /// A run of consecutive frames with everything needed to parse them, and to evaluate and format them when it has a formatter,
    /// on another thread. Without a formatter (parse-ahead) it keeps every frame's values for the sink.
    /// </summary>
    private sealed class Block(ReaderFrameSource source, IFrameFormatter? formatter, int capacity)
    {
        private readonly BvhSkeleton _skeleton = source.Skeleton;
        private readonly string _sourceName = source.SourceName;
        private readonly double _frameTime = source.FrameTime;
        private readonly bool _apart = source.Reader.CanReadFrameLines;
        private readonly int _channels = source.Reader.ChannelCount;

        /// <summary>The frames' values (one frame's, reused, when lines are parsed and formatted here; every frame's otherwise).</summary>
        public double[] Values { get; } = GC.AllocateUninitializedArray<double>((source.Reader.CanReadFrameLines && formatter is not null ? 1 : capacity) * source.Reader.ChannelCount);

        /// <summary>The frames' lines, when they are parsed here.</summary>
        // Both buffers hold a whole block from the start, not zeroed: growing them by doubling would touch about twice the
        // memory, and on a VM each page's first touch is a costly fault, paid before the first block.
        public FrameLines Lines { get; } = new((int)BlockBytes + (1 << 16));

        public Utf8Buffer Output { get; } = new(output: null, formatter is null ? 0 : (int)BlockBytes + Utf8Buffer.Reserve);

        public int FirstFrame { get; set; }

        public int Count { get; set; }

        /// <summary>The frames done (parsed, and formatted into <see cref="Output"/> when there is a formatter): all of them, unless <see cref="Failure"/> says why not.</summary>
        public int Done { get; private set; }

        /// <summary>The error at frame <c>FirstFrame + Done</c>, if any.</summary>
        public ExceptionDispatchInfo? Failure { get; private set; }

        /// <summary>A fault that is not a bad frame, thrown by <see cref="Work"/>, if any.</summary>
        public ExceptionDispatchInfo? Unexpected { get; set; }

        /// <summary>Set when the block is worked (and consumed, when the workers consume); reset when it is given again.</summary>
        public ManualResetEventSlim Finished { get; } = new(initialState: false, spinCount: 1);

        /// <summary>Whether <see cref="Work"/> has ended; guarded by the workers' order.</summary>
        public bool Worked { get; set; }

        public void Clear()
        {
            Lines.Clear();
            Count = 0;
            FirstFrame = -1;
        }

        public Block Work()
        {
            Output.Clear();
            Done = 0;
            Failure = null;
            for (int i = 0; i < Count; i++)
            {
                int frame = FirstFrame + i;
                int written = Output.Written.Length;
                try
                {
                    Span<double> values = _apart && formatter is not null ? Values : Values.AsSpan(i * _channels, _channels);
                    if (_apart)
                    {
                        BvhReader.ParseFrameLine(_skeleton, _sourceName, Lines, i, frame, values);
                    }

                    formatter?.Format(frame, frame * _frameTime, values, Output);
                }
                catch (Exception e)
                {
                    // A bad frame, or a fault of the sink's formatting: thrown after the frames before it, as one thread throws it.
                    Output.Truncate(written);
                    Failure = ExceptionDispatchInfo.Capture(e is BvhOverflowException overflow ? overflow.At(_sourceName, frame) : e);
                    break;
                }

                Done++;
            }

            return this;
        }
    }
}
