using System.Globalization;
using BvhAnimator.Internal;

namespace BvhAnimator;

/// <summary>The BVH sink: the frames of a <see cref="FrameSource"/> as BVH text, laid out as <see cref="BvhWriter"/> lays it out.</summary>
/// <remarks>
/// <para>
/// Feed it with <see cref="FramePipeline.Run"/>. <see cref="Begin"/> writes the hierarchy. A BVH file states <c>Frames: N</c>
/// before its frames, so when the source knows its <see cref="FrameSource.FrameCount"/> the motion header follows at once and
/// each frame is written as it comes (constant memory); when it does not (a lenient reader, a channel table read row by row)
/// the frames' text goes to a temporary file in the system's temporary folder (<c>TMPDIR</c>; on Unix it has no name from the
/// start, elsewhere it is deleted on <see cref="Dispose"/> and on exit), and <see cref="Complete"/> writes the header with the
/// count of frames actually given, then copies them: memory stays bounded and the count is never a guess.
/// </para>
/// <para>
/// A joint name that would not read back is an <see cref="ArgumentException"/> from <see cref="Begin"/>, before anything is
/// written. A value that is not finite is a <see cref="BvhOverflowException"/> naming the joint and channel, to which the
/// driver adds the file and frame; the output then holds the frames before it, so write through a temporary file (as
/// <see cref="BvhWriter.WriteFile"/> does) when a part must never be seen. A source that gives another number of frames
/// than it announced is an <see cref="InvalidOperationException"/>, not a wrong <c>Frames</c> line.
/// </para>
/// </remarks>
public sealed class BvhFrameSink : IFrameSink
{
    private const int SpillChunk = 1 << 16;
    private static readonly BvhWriteOptions s_defaultOptions = new();

    private readonly Stream _destination;
    private readonly BvhWriteOptions _options;
    private BvhTextLayout.Layout _output;
    private BvhTextLayout.Layout _spilled;
    private SpillFile? _spill;
    private BvhSkeleton? _skeleton;
    private string _sourceName = "";
    private double _frameTime;
    private int? _announced;
    private int _written;

    /// <summary>Creates the sink.</summary>
    /// <param name="destination">A writable stream, written from its current position forward only (a pipe will do), flushed by <see cref="Complete"/>; it is not closed.</param>
    /// <param name="options">The layout; the defaults (6 decimals, tab indent, LF line ends) when null.</param>
    /// <exception cref="ArgumentNullException"><paramref name="destination"/> is null.</exception>
    /// <exception cref="ArgumentException">The stream is not writable.</exception>
    public BvhFrameSink(Stream destination, BvhWriteOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(destination);
        if (!destination.CanWrite)
        {
            throw new ArgumentException("The stream is not writable.", nameof(destination));
        }

        _destination = destination;
        _options = options ?? s_defaultOptions;
    }

    /// <summary>The frames written so far.</summary>
    public int FrameCount => _written;

    /// <inheritdoc/>
    /// <exception cref="ArgumentNullException"><paramref name="skeleton"/> or <paramref name="sourceName"/> is null.</exception>
    /// <exception cref="ArgumentException">A joint name would not read back; nothing has been written then.</exception>
    /// <exception cref="InvalidOperationException">The sink has begun already.</exception>
    /// <exception cref="IOException">The destination fails, or the temporary file cannot be made.</exception>
    public void Begin(BvhSkeleton skeleton, double frameTime, string sourceName, int? frameCount)
    {
        ArgumentNullException.ThrowIfNull(skeleton);
        ArgumentNullException.ThrowIfNull(sourceName);
        if (_skeleton is not null)
        {
            throw new InvalidOperationException("The sink has begun already.");
        }

        byte[]?[] names = BvhTextLayout.EncodeNames(skeleton);
        _skeleton = skeleton;
        _sourceName = sourceName;
        _frameTime = frameTime;
        _announced = frameCount;
        _output = BvhTextLayout.For(new Utf8Buffer(_destination), _options);
        BvhTextLayout.WriteHierarchy(_output, skeleton, names);
        if (frameCount is int count)
        {
            BvhTextLayout.WriteMotionHeader(_output, count, frameTime);
            return;
        }

        _spill = new SpillFile();
        _spilled = BvhTextLayout.For(new Utf8Buffer(output: null), _options);
    }

    /// <inheritdoc/>
    /// <exception cref="InvalidOperationException"><see cref="Begin"/> has not been called, or the frame is one more than the source announced.</exception>
    /// <exception cref="ArgumentException">The frame has another channel count than the skeleton.</exception>
    /// <exception cref="BvhOverflowException">A value is not finite.</exception>
    /// <exception cref="IOException">The destination or the temporary file fails.</exception>
    public void WriteFrame(int index, double time, ReadOnlySpan<double> values)
    {
        BvhSkeleton skeleton = _skeleton ?? throw new InvalidOperationException("Begin has not been called.");
        if (values.Length != skeleton.ChannelCount)
        {
            throw new ArgumentException($"A frame holds {skeleton.ChannelCount} channel values, not {values.Length}.", nameof(values));
        }

        if (_written == _announced)
        {
            throw new InvalidOperationException(string.Create(CultureInfo.InvariantCulture, $"{_sourceName}: the source announced {_announced} frames and gives more; the BVH file's Frames line would be wrong."));
        }

        int bad = values.IndexOfAnyExceptInRange(double.MinValue, double.MaxValue);
        if (bad >= 0)
        {
            throw NotFinite(skeleton, bad);
        }

        if (_spill is null)
        {
            BvhTextLayout.WriteFrame(_output, values);
        }
        else
        {
            BvhTextLayout.WriteFrame(_spilled, values);
            if (_spilled.Sink.Written.Length >= SpillChunk)
            {
                _spill.Write(_spilled.Sink.Written);
                _spilled.Sink.Clear();
            }
        }

        _written++;
    }

    /// <inheritdoc/>
    /// <exception cref="InvalidOperationException"><see cref="Begin"/> has not been called, or the source gave fewer frames than it announced.</exception>
    /// <exception cref="IOException">The destination or the temporary file fails.</exception>
    public void Complete()
    {
        if (_skeleton is null)
        {
            throw new InvalidOperationException("Begin has not been called.");
        }

        if (_announced is int announced && _written != announced)
        {
            throw new InvalidOperationException(string.Create(CultureInfo.InvariantCulture, $"{_sourceName}: the source announced {announced} frames and gave {_written}; the BVH file's Frames line would be wrong."));
        }

        if (_spill is SpillFile spill)
        {
            spill.Write(_spilled.Sink.Written);
            _spilled.Sink.Clear();
            BvhTextLayout.WriteMotionHeader(_output, _written, _frameTime);
            _output.Sink.Flush();
            byte[] chunk = new byte[SpillChunk];
            for (long offset = 0; offset < spill.Length; offset += chunk.Length)
            {
                Span<byte> part = chunk.AsSpan(0, (int)Math.Min(chunk.Length, spill.Length - offset));
                spill.Read(offset, part);
                _destination.Write(part);
            }
        }

        _output.Sink.Flush();
        _destination.Flush();
    }

    /// <summary>Removes the temporary file, if any; the destination belongs to the caller.</summary>
    public void Dispose()
    {
        _spill?.Dispose();
        _spill = null;
    }

    /// <summary>The error for channel value <paramref name="channel"/> (0-based, in CHANNELS order), which is not finite.</summary>
    private static BvhOverflowException NotFinite(BvhSkeleton skeleton, int channel)
    {
        foreach (BvhJoint joint in skeleton.Joints)
        {
            if (channel >= joint.ChannelOffset && channel < joint.ChannelOffset + joint.Channels.Count)
            {
                return new BvhOverflowException(null, -1, joint.Name, $"{joint.Channels[channel - joint.ChannelOffset].ToBvhName()} value");
            }
        }

        return new BvhOverflowException(null, -1, null, "channel value");
    }
}
