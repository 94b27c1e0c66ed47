using System.Globalization;
using System.Text;
using BvhAnimator.Features;
using BvhAnimator.Gltf;
using BvhAnimator.Internal;
using BvhAnimator.Numpy;
using BvhAnimator.Positions;
using BvhAnimator.Rotations;

namespace BvhAnimator.Tests;

/// <summary>
/// The parallel export parses frame lines on worker threads; whatever the input, it must do what the
/// single-threaded path does: the same bytes, and on bad input the same error at the same place,
/// after the same frames.
/// </summary>
public sealed class ParallelExportTests
{
    private const int Frames = 3000;

    /// <summary>The 1-based line of frame 0: after the hierarchy's lines, Frames: and Frame Time:.</summary>
    private static readonly int s_firstFrameLine = Hierarchy.Split('\n').Length + 3;

    /// <summary>The stock two-joint arm's lines up to MOTION, without the last line's ending (<see cref="Take"/> adds it).</summary>
    private static string Hierarchy => TestBvh.Arm().HierarchyText().TrimEnd('\n');

    public static TheoryData<string, int, string> DamagedLines => new()
    {
        { "not a number", 1234, "1 2 3 4 5 6 7 8 x9" },
        { "too few values", 700, "1 2 3 4 5 6 7 8" },
        { "too many values", 2999, "1 2 3 4 5 6 7 8 9 10" },
        { "comma decimal", 5, "1 2 3 4,5 5 6 7 8 9" },
        { "not finite", 1500, "1 2 3 4 5 6 7 1e999 9" },
        { "non-ASCII before the bad value", 300, "1 2 3 4 5 6 7 \u00e9\u00e9 9" },
    };

    [Theory]
    [MemberData(nameof(DamagedLines))]
    public void Write_DamagedFrame_ParallelFailsAsSequential(string what, int frame, string line)
    {
        string text = Take(frame, line, "\n");
        (string parallel, byte[] parallelBytes) = Failure(text, threads: 2);
        (string sequential, byte[] sequentialBytes) = Failure(text, threads: 1);
        Assert.Equal(sequential, parallel);
        Assert.True(sequentialBytes.AsSpan().SequenceEqual(parallelBytes), $"{what}: the frames written before the error differ");
        Assert.StartsWith($"take.bvh({s_firstFrameLine + frame},", parallel, StringComparison.Ordinal); // the damaged frame's own line
    }

    [Fact]
    public void Write_DamagedFrameWithCrLfAndIndent_ReportsSameLineAndColumn()
    {
        string text = Take(2048, "  \t1 2 3 4 5 6 7 8 oops", "\r\n").Replace("\r\n\r\n", "\r\n\r\n\r\n", StringComparison.Ordinal);
        (string parallel, _) = Failure(text, threads: 2);
        (string sequential, _) = Failure(text, threads: 1);
        Assert.Equal(sequential, parallel);
        Assert.Contains("'oops'", parallel, StringComparison.Ordinal);
    }

    [Fact]
    public void Write_FileEndsEarly_ParallelWritesEveryFrameThenFailsAsSequential()
    {
        string text = Take(-1, "", "\n").Replace($"Frames: {Frames}", $"Frames: {Frames + 10}", StringComparison.Ordinal);
        (string parallel, byte[] parallelBytes) = Failure(text, threads: 2);
        (string sequential, byte[] sequentialBytes) = Failure(text, threads: 1);
        Assert.Equal(sequential, parallel);
        Assert.Contains($"ends after {Frames} frames", parallel, StringComparison.Ordinal);
        Assert.True(sequentialBytes.AsSpan().SequenceEqual(parallelBytes), "the frames written before the error differ");
        Assert.Equal(1 + (3 * Frames), Encoding.UTF8.GetString(parallelBytes).Split('\n', StringSplitOptions.RemoveEmptyEntries).Length); // the header, then 3 nodes a frame
    }

    [Fact]
    public void Write_TimeOverflowsMidTake_ParallelFailsAsSequential()
    {
        // 1e305 seconds a frame: frame 1798's time is past double's range.
        string text = Take(-1, "", "\n").Replace("Frame Time: 0.0333333", "Frame Time: 1e305", StringComparison.Ordinal);
        (string parallel, byte[] parallelBytes) = Failure(text, threads: 2);
        (string sequential, byte[] sequentialBytes) = Failure(text, threads: 1);
        Assert.Equal(sequential, parallel);
        Assert.Contains("frame 1798", parallel, StringComparison.Ordinal);
        Assert.True(sequentialBytes.AsSpan().SequenceEqual(parallelBytes), "the frames written before the error differ");
    }

    [Fact]
    public void Write_DamagedFrameBeforeStart_ParallelFailsAsSequential()
    {
        string text = Take(10, "1 2 3 x 5 6 7 8 9", "\n");
        Assert.Equal(Failure(text, threads: 1, start: 500).Message, Failure(text, threads: 2, start: 500).Message);
    }

    [Fact]
    public void Write_ValuesTheFastPathRefuses_ParallelEqualsSequential()
    {
        // Form feeds and vertical tabs separate values too; the careful path reads such lines.
        string text = Take(777, "1\f2\v3 4 5 6 7 8 9", "\n");
        Assert.Equal(Export(text, threads: 1), Export(text, threads: 2));
        Assert.Contains("777,", Encoding.UTF8.GetString(Export(text, threads: 2)), StringComparison.Ordinal);
    }

    [Fact]
    public void Write_BlankLinesBetweenFrames_ParallelEqualsSequential()
    {
        string text = Take(-1, "", "\n").Replace("\n0.5 ", "\n\n \n0.5 ", StringComparison.Ordinal);
        Assert.Equal(Export(text, threads: 1), Export(text, threads: 2));
    }

    [Theory]
    [InlineData(MatrixFormat.Csv, true)]
    [InlineData(MatrixFormat.Json, false)]
    public void Run_WorldMatricesOnTwoThreads_EqualsOneThread(MatrixFormat format, bool formatsApart)
    {
        AssertThreadsWriteTheSame(stream => new WorldMatrixFrameSink(stream, new WorldMatrixWriteOptions { Format = format, Precision = 5 }), formatsApart, minimumBytes: Frames * 100);
    }

    [Theory]
    [InlineData(RotationFormat.Text, RotationSpace.Both, true)]
    [InlineData(RotationFormat.Csv, RotationSpace.World, true)]
    [InlineData(RotationFormat.Csv, RotationSpace.Local, true)]
    [InlineData(RotationFormat.Json, RotationSpace.Both, false)]
    [InlineData(RotationFormat.Npz, RotationSpace.Both, true)]
    [InlineData(RotationFormat.Npz, RotationSpace.Local, true)]
    public void Run_RotationsOnTwoThreads_EqualsOneThread(RotationFormat format, RotationSpace space, bool formatsApart)
    {
        var options = new RotationWriteOptions { Format = format, Space = space, Representation = RotationRepresentation.Euler, Precision = 5 };
        AssertThreadsWriteTheSame(stream => new RotationFrameSink(stream, options), formatsApart, minimumBytes: Frames * 50);
    }

    /// <summary>Sinks that take frames one at a time (binary outputs) get them parsed ahead on worker threads: the same bytes on 1, 2 and 3 threads.</summary>
    [Theory]
    [InlineData("npy")]
    [InlineData("npz")]
    [InlineData("glb")]
    [InlineData("features")]
    [InlineData("rotations npz")]
    public void Run_BinarySinksOnTwoThreads_EqualsOneThread(string output)
    {
        Func<Stream, IFrameSink> sink = output switch
        {
            "npy" => stream => new NumpyFrameSink(stream),
            "npz" => stream => new NumpyFrameSink(stream, new NumpyWriteOptions { Archive = true }),
            "glb" => stream => new GltfFrameSink(stream),
            "features" => stream => new FeaturesFrameSink(stream, new FeaturesWriteOptions()),
            _ => stream => new RotationFrameSink(stream, new RotationWriteOptions { Format = RotationFormat.Npz }),
        };
        string text = Take(-1, "", "\n");
        byte[] Written(int threads)
        {
            using var reader = BvhReader.Create(new MemoryStream(Encoding.UTF8.GetBytes(text)), "take.bvh");
            using var stream = new MemoryStream();
            using var source = FrameSource.FromReader(reader, 10, Frames - 5);
            using IFrameSink made = sink(stream);
            Assert.Equal(Frames - 15, FramePipeline.Run(source, made, threads));
            return stream.ToArray();
        }

        byte[] sequential = Written(1);
        Assert.True(sequential.Length > Frames * 8);
        Assert.Equal(sequential, Written(2));
        Assert.Equal(sequential, Written(3));
    }

    /// <summary>Parsed ahead, a damaged line is the same error, after the same frames given to the sink, as on one thread.</summary>
    [Theory]
    [MemberData(nameof(DamagedLines))]
    public void Run_DamagedFrameParsedAhead_FailsAsSequential(string what, int frame, string line)
    {
        string text = Take(frame, line, "\n");
        (string Message, List<int> Frames) Run(int threads)
        {
            using var reader = BvhReader.Create(new MemoryStream(Encoding.UTF8.GetBytes(text)), "take.bvh");
            using var source = FrameSource.FromReader(reader);
            var sink = new RecordingSink();
            Exception error = Assert.ThrowsAny<Exception>(() => FramePipeline.Run(source, sink, threads));
            Assert.True(error is BvhFormatException or BvhOverflowException, $"{what}: unexpected {error.GetType().Name}: {error}");
            return (error.Message, sink.Frames);
        }

        (string sequential, List<int> sequentialFrames) = Run(1);
        (string parallel, List<int> parallelFrames) = Run(2);
        Assert.Equal(sequential, parallel);
        Assert.Equal(sequentialFrames, parallelFrames);
        Assert.Equal(frame, parallelFrames.Count);
    }

    /// <summary>On two threads the reader runs ahead of a sink that takes frames one at a time (their lines parsed on a worker); on one it does not.</summary>
    [Theory]
    [InlineData(1, false)]
    [InlineData(2, true)]
    public void Run_SinkTakingFramesOneAtATime_ReaderRunsAheadOnTwoThreads(int threads, bool ahead)
    {
        using var reader = BvhReader.Create(new MemoryStream(Encoding.UTF8.GetBytes(Take(-1, "", "\n"))), "take.bvh");
        using var source = FrameSource.FromReader(reader);
        var sink = new RecordingSink { Reader = reader };

        Assert.Equal(Frames, FramePipeline.Run(source, sink, threads));

        Assert.Equal(ahead, sink.ReadWhenFirstGiven > 1);
    }

    /// <summary>The output fails mid-take (a full disk): on two threads, where a worker writes, the same error reaches the caller after the same bytes, and nothing hangs.</summary>
    [Fact]
    public void Run_OutputFailsMidTake_ParallelThrowsAsSequentialAfterTheSameBytes()
    {
        string text = Take(-1, "", "\n");
        (string Message, byte[] Written) Run(int threads)
        {
            using var reader = BvhReader.Create(new MemoryStream(Encoding.UTF8.GetBytes(text)), "take.bvh");
            using var output = new FullDiskStream(capacity: 100_000);
            using var source = FrameSource.FromReader(reader);
            using var sink = new PositionFrameSink(output, new PositionWriteOptions { Format = PositionFormat.Csv, Precision = 5 });
            Task<int> run = Task.Run(() => FramePipeline.Run(source, sink, threads));
            Assert.True(((IAsyncResult)run).AsyncWaitHandle.WaitOne(TimeSpan.FromMinutes(1)), $"{threads} threads: the run did not end");
            IOException error = Assert.IsType<IOException>(run.Exception?.InnerException);
            return (error.Message, output.ToArray());
        }

        (string sequential, byte[] sequentialBytes) = Run(1);
        (string parallel, byte[] parallelBytes) = Run(2);
        Assert.Equal("No space left on the test stream.", parallel);
        Assert.Equal(sequential, parallel);
        Assert.Equal(100_000, parallelBytes.Length);
        Assert.Equal(sequentialBytes, parallelBytes);
    }

    /// <summary>
    /// The input stream fails mid-take (a dropped network share): on more threads, where the workers read, every frame read
    /// before the fault is still written, as one thread writes them, and then the fault reaches the caller as it is.
    /// </summary>
    [Theory]
    [InlineData(2, true)]
    [InlineData(3, true)]
    [InlineData(2, false)]
    public void Run_InputFailsMidTake_ParallelWritesTheSameFramesThenThrowsTheFault(int threads, bool formatsApart)
    {
        byte[] text = Encoding.UTF8.GetBytes(Take(-1, "", "\n"));
        (string Message, int Written) Run(int threads)
        {
            using var reader = BvhReader.Create(new FailingReadStream(text, failAt: text.Length * 2 / 3), "take.bvh");
            using var source = FrameSource.FromReader(reader);
            var apart = new FaultingSink(faultAt: int.MaxValue);
            var oneAtATime = new RecordingSink();
            IOException error = Assert.Throws<IOException>(() => FramePipeline.Run(source, formatsApart ? apart : oneAtATime, threads));
            Assert.Equal(formatsApart && threads > 1, apart.FormattedApart);
            Assert.Equal(Enumerable.Range(0, oneAtATime.Frames.Count), oneAtATime.Frames);
            return (error.Message, formatsApart ? apart.Written : oneAtATime.Frames.Count);
        }

        (string sequential, int sequentialFrames) = Run(1);
        (string parallel, int parallelFrames) = Run(threads);

        Assert.Equal("The test stream failed.", parallel);
        Assert.Equal(sequential, parallel);
        Assert.InRange(sequentialFrames, Frames / 2, Frames * 2 / 3);
        Assert.Equal(sequentialFrames, parallelFrames);
    }

    /// <summary>The workers tell the progress, one call at a time: the frames read never go back, and the last call gives them all.</summary>
    [Theory]
    [InlineData(2)]
    [InlineData(3)]
    public void Run_ProgressOnMoreThreads_ToldInOrderUpToTheLastFrame(int threads)
    {
        using var reader = BvhReader.Create(new MemoryStream(Encoding.UTF8.GetBytes(Take(-1, "", "\n"))), "take.bvh");
        var told = new List<int>();
        var progress = new RecordingProgress(told);
        using var source = FrameSource.FromReader(reader, progress: progress);
        using var sink = new PositionFrameSink(Stream.Null, new PositionWriteOptions { Format = PositionFormat.Csv });

        Assert.Equal(Frames, FramePipeline.Run(source, sink, threads));

        Assert.True(told.Count > 2, $"told {told.Count} times");
        Assert.Equal(told.Order(), told);
        Assert.Equal(Frames, told[^1]);
        Assert.Equal(0, progress.AtOnce);
    }

    /// <summary>A fault in a worker's formatting (not a bad frame) is rethrown to the caller as it is, as one thread throws it.</summary>
    [Theory]
    [InlineData(1)]
    [InlineData(2)]
    [InlineData(3)]
    public void Run_FormatterFaults_CallerGetsTheFault(int threads)
    {
        using var reader = BvhReader.Create(new MemoryStream(Encoding.UTF8.GetBytes(Take(-1, "", "\n"))), "take.bvh");
        using var source = FrameSource.FromReader(reader);
        var sink = new FaultingSink(faultAt: 2345);

        InvalidOperationException error = Assert.Throws<InvalidOperationException>(() => FramePipeline.Run(source, sink, threads));

        Assert.Equal("fault at frame 2345", error.Message);
        Assert.Equal(threads > 1, sink.FormattedApart);
        Assert.Equal(2345, sink.Written); // every frame before the fault, none after it
    }

    /// <summary>A stream that gives its bytes up to <c>failAt</c>, then fails.</summary>
    private sealed class FailingReadStream(byte[] bytes, int failAt) : Stream
    {
        private int _position;

        public override bool CanRead => true;

        public override bool CanSeek => false;

        public override bool CanWrite => false;

        public override long Length => throw new NotSupportedException();

        public override long Position { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }

        public override int Read(Span<byte> buffer)
        {
            if (_position >= failAt)
            {
                throw new IOException("The test stream failed.");
            }

            int count = Math.Min(buffer.Length, failAt - _position);
            bytes.AsSpan(_position, count).CopyTo(buffer);
            _position += count;
            return count;
        }

        public override int Read(byte[] buffer, int offset, int count) => Read(buffer.AsSpan(offset, count));

        public override void Flush()
        {
        }

        public override long Seek(long offset, SeekOrigin origin) => throw new NotSupportedException();

        public override void SetLength(long value) => throw new NotSupportedException();

        public override void Write(byte[] buffer, int offset, int count) => throw new NotSupportedException();
    }

    /// <summary>Records every value told, and counts calls that overlapped another.</summary>
    private sealed class RecordingProgress(List<int> told) : IProgress<int>
    {
        private int _inside;

        public int AtOnce { get; private set; }

        public void Report(int value)
        {
            if (Interlocked.Increment(ref _inside) > 1)
            {
                AtOnce++;
            }

            told.Add(value);
            Thread.Sleep(0);
            Interlocked.Decrement(ref _inside);
        }
    }

    /// <summary>A stream that takes <c>capacity</c> bytes, then fails as a full disk does.</summary>
    private sealed class FullDiskStream(int capacity) : Stream
    {
        private readonly MemoryStream _taken = new();

        public override bool CanRead => false;

        public override bool CanSeek => false;

        public override bool CanWrite => true;

        public override long Length => throw new NotSupportedException();

        public override long Position { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }

        public byte[] ToArray() => _taken.ToArray();

        public override void Write(ReadOnlySpan<byte> buffer)
        {
            int room = capacity - (int)_taken.Length;
            _taken.Write(buffer[..Math.Min(room, buffer.Length)]);
            if (buffer.Length > room)
            {
                throw new IOException("No space left on the test stream.");
            }
        }

        public override void Write(byte[] buffer, int offset, int count) => Write(buffer.AsSpan(offset, count));

        public override void Flush()
        {
        }

        public override int Read(byte[] buffer, int offset, int count) => throw new NotSupportedException();

        public override long Seek(long offset, SeekOrigin origin) => throw new NotSupportedException();

        public override void SetLength(long value) => throw new NotSupportedException();
    }

    /// <summary>A sink of the block pipeline whose formatting faults at one frame; it counts the frames written in order.</summary>
    private sealed class FaultingSink(int faultAt) : IFrameSink, IParallelFrameSink
    {
        public int Written { get; private set; }

        public bool FormattedApart { get; private set; }

        public bool CanFormatFramesApart => true;

        public long FormattedFrameBytes => 4;

        public void Begin(BvhSkeleton skeleton, double frameTime, string sourceName, int? frameCount)
        {
        }

        public void WriteFrame(int index, double time, ReadOnlySpan<double> values)
        {
            Fault(index);
            Written++;
        }

        public IFrameFormatter CreateFormatter()
        {
            FormattedApart = true;
            return new Formatter(this);
        }

        public void WriteFormatted(ReadOnlySpan<byte> bytes) => Written += bytes.Length / 4;

        public void Complete()
        {
        }

        public void Dispose()
        {
        }

        private void Fault(int index)
        {
            if (index == faultAt)
            {
                throw new InvalidOperationException($"fault at frame {index}");
            }
        }

        private sealed class Formatter(FaultingSink sink) : IFrameFormatter
        {
            public void Format(int index, double time, ReadOnlySpan<double> values, Utf8Buffer output)
            {
                sink.Fault(index);
                output.Append([1, 2, 3, 4]);
            }
        }
    }

    /// <summary>A sink that takes frames one at a time (no block formatting) and records their numbers and first values.</summary>
    private sealed class RecordingSink : IFrameSink
    {
        public List<int> Frames { get; } = [];

        public BvhReader? Reader { get; init; }

        /// <summary>The reader's frames read when the first frame came.</summary>
        public int ReadWhenFirstGiven { get; private set; }

        public void Begin(BvhSkeleton skeleton, double frameTime, string sourceName, int? frameCount)
        {
        }

        public void WriteFrame(int index, double time, ReadOnlySpan<double> values)
        {
            Assert.Equal(index * 0.0333333, time, 1e-12);
            if (Frames.Count == 0 && Reader is not null)
            {
                ReadWhenFirstGiven = Reader.FramesRead;
            }

            Frames.Add(index);
        }

        public void Complete()
        {
        }

        public void Dispose()
        {
        }
    }

    /// <summary>The sink made by <paramref name="sink"/> writes the same bytes on 1, 2 and 3 threads, and formats frames apart or not as expected.</summary>
    private static void AssertThreadsWriteTheSame(Func<Stream, IFrameSink> sink, bool formatsApart, int minimumBytes)
    {
        string text = Take(-1, "", "\n");
        byte[] Written(int threads)
        {
            using var reader = BvhReader.Create(new MemoryStream(Encoding.UTF8.GetBytes(text)), "take.bvh");
            using var output = new MemoryStream();
            using var source = FrameSource.FromReader(reader);
            using IFrameSink made = sink(output);
            Assert.Equal(Frames, FramePipeline.Run(source, made, threads));
            Assert.Equal(formatsApart, ((IParallelFrameSink)made).CanFormatFramesApart);
            return output.ToArray();
        }

        byte[] sequential = Written(1);
        Assert.True(sequential.Length > minimumBytes);
        Assert.Equal(sequential, Written(2));
        Assert.Equal(sequential, Written(3));
    }

    /// <summary>A take of <see cref="Frames"/> frames; frame <paramref name="damaged"/> (0-based) is <paramref name="line"/> instead.</summary>
    private static string Take(int damaged, string line, string newline)
    {
        StringBuilder text = new StringBuilder(Hierarchy.ReplaceLineEndings(newline)).Append(newline);
        text.Append(CultureInfo.InvariantCulture, $"Frames: {Frames}{newline}Frame Time: 0.0333333{newline}");
        for (int f = 0; f < Frames; f++)
        {
            text.Append(f == damaged ? line : string.Create(CultureInfo.InvariantCulture, $"{f % 7 * 0.5} {f % 3} {-f % 5} {f % 90} {f % 45 * 0.1} {f % 30} {f % 60 * -1.5} 12.25 {f % 11}"));
            text.Append(newline);
        }

        return text.ToString();
    }

    private static byte[] Export(string text, int threads, int start = 0)
    {
        using var reader = BvhReader.Create(new MemoryStream(Encoding.UTF8.GetBytes(text)), "take.bvh");
        using var output = new MemoryStream();
        using var source = FrameSource.FromReader(reader, start);
        FrameWriter.Write(source, output, new PositionWriteOptions { Format = PositionFormat.Csv, Precision = 5 }, threads);
        return output.ToArray();
    }

    /// <summary>The error's message, and the output once the writer is completed after it.</summary>
    private static (string Message, byte[] Written) Failure(string text, int threads, int start = 0)
    {
        using var reader = BvhReader.Create(new MemoryStream(Encoding.UTF8.GetBytes(text)), "take.bvh");
        using var output = new MemoryStream();
        using var source = FrameSource.FromReader(reader, start);
        using var sink = new PositionFrameSink(output, new PositionWriteOptions { Format = PositionFormat.Csv, Precision = 5 });
        Exception error = Assert.ThrowsAny<Exception>(() => FramePipeline.Run(source, sink, threads));
        Assert.True(error is BvhFormatException or BvhOverflowException, $"unexpected {error.GetType().Name}: {error}");
        sink.Complete();
        return (error.Message, output.ToArray());
    }
}
