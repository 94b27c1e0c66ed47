using System.Globalization;
using System.Text;
using BvhAnimator.Internal;

namespace BvhAnimator.ChannelTables;

/// <summary>
/// Writes the raw MOTION values as a channel table: CSV with one row per frame and one column per
/// channel, which <see cref="ChannelTableReader"/> turns back into the same <see cref="BvhData"/>.
/// </summary>
/// <remarks>
/// <para>
/// The header is <c>frame,time,</c> then one column per channel in frame order (joints in HIERARCHY
/// order, each joint's channels in CHANNELS order, so column <c>2 + c</c> holds the value at
/// <see cref="BvhJoint.ChannelOffset"/>-based index <c>c</c>), named <c>&lt;joint&gt;.&lt;channel&gt;</c>:
/// <c>Hips.Xposition</c>, <c>Hips.Zrotation</c>. The joint is its <see cref="BvhJoint.UniqueName"/> (a
/// repeated name is <c>X~2</c>), the channel as BVH spells it; a name holding a comma, a quote or a
/// line break is quoted as RFC 4180 says. End Sites have no channels, so no columns.
/// </para>
/// <para>
/// Each row is the 0-based frame number, the time <c>frame * frameTime</c> in seconds with 6 decimals,
/// then the frame's values in the file's units (positions in its length unit, rotations in degrees),
/// each in the shortest form that reads back as the very same double (the runtime's <c>"R"</c>, so
/// <c>0.5</c>, <c>-12.345678</c>, <c>1E-07</c>), with the invariant culture. Lines end with LF; the
/// output is UTF-8 without a byte order mark.
/// </para>
/// <para>
/// Construct it over a stream to write frames one by one in constant memory (<see cref="WriteFrame"/>,
/// then <see cref="Complete"/>), or write a whole take with <see cref="Write(BvhData, Stream)"/> and its siblings.
/// The writer only borrows the stream and holds nothing else (no temporary file), so it is not <see cref="IDisposable"/>:
/// the stream's owner closes it.
/// </para>
/// </remarks>
public sealed class ChannelTableWriter
{
    private readonly Stream _output;
    private readonly Utf8Buffer _csv;
    private readonly double _frameTime;

    /// <summary>Creates the writer and writes the header line.</summary>
    /// <param name="output">The stream written to; flushed, not closed, by <see cref="Complete"/>.</param>
    /// <param name="skeleton">The hierarchy whose channels are the columns.</param>
    /// <param name="frameTime">Seconds per frame, for the time column.</param>
    /// <exception cref="ArgumentNullException"><paramref name="output"/> or <paramref name="skeleton"/> is null.</exception>
    /// <exception cref="ArgumentException">The frame time is negative or not finite.</exception>
    public ChannelTableWriter(Stream output, BvhSkeleton skeleton, double frameTime)
    {
        ArgumentNullException.ThrowIfNull(output);
        ArgumentNullException.ThrowIfNull(skeleton);
        if (!double.IsFinite(frameTime) || frameTime < 0.0)
        {
            throw new ArgumentException("The frame time must be a finite, non-negative number of seconds.", nameof(frameTime));
        }

        _output = output;
        _frameTime = frameTime;
        Skeleton = skeleton;
        _csv = new Utf8Buffer(output);
        StringBuilder header = new StringBuilder(ChannelColumns.Frame).Append(',').Append(ChannelColumns.Time);
        foreach (string name in ChannelColumns.Names(skeleton))
        {
            header.Append(',').Append(CsvText.Quote(name));
        }

        _csv.Append(Encoding.UTF8.GetBytes(header.Append('\n').ToString()));
    }

    /// <summary>The hierarchy whose channels are written.</summary>
    public BvhSkeleton Skeleton { get; }

    /// <summary>Writes a whole take's channel table to a stream, then flushes it; it is not closed.</summary>
    /// <param name="data">The take; its frames are numbered from 0.</param>
    /// <param name="destination">A writable stream, written from its current position.</param>
    /// <exception cref="ArgumentNullException"><paramref name="data"/> or <paramref name="destination"/> is null.</exception>
    /// <exception cref="ArgumentException">A value is not finite.</exception>
    /// <exception cref="BvhOverflowException">A frame's time is not finite.</exception>
    public static void Write(BvhData data, Stream destination)
    {
        ArgumentNullException.ThrowIfNull(data);
        ArgumentNullException.ThrowIfNull(destination);
        var writer = new ChannelTableWriter(destination, data.Skeleton, data.FrameTime);
        using var source = FrameSource.FromData(data);
        FramePipeline.Run(source, new ChannelTableFrameSink(writer), threads: 1);
    }

    /// <summary>Writes a whole take's channel table to a text writer, then flushes it; it is not closed.</summary>
    /// <param name="data">The take.</param>
    /// <param name="destination">The writer; it receives the very text <see cref="WriteToString"/> returns.</param>
    /// <exception cref="ArgumentNullException"><paramref name="data"/> or <paramref name="destination"/> is null.</exception>
    /// <exception cref="ArgumentException">A value is not finite.</exception>
    /// <exception cref="BvhOverflowException">A frame's time is not finite.</exception>
    public static void Write(BvhData data, TextWriter destination)
    {
        ArgumentNullException.ThrowIfNull(data);
        ArgumentNullException.ThrowIfNull(destination);
        OutputTargets.ToTextWriter(destination, stream => Write(data, stream));
    }

    /// <summary>Writes a whole take's channel table to a file, atomically, as <see cref="BvhWriter.WriteFile"/> does.</summary>
    /// <param name="data">The take.</param>
    /// <param name="path">The file's path; an existing file is replaced only once the whole output is written. Its folder must exist.</param>
    /// <exception cref="ArgumentNullException"><paramref name="data"/> or <paramref name="path"/> is null.</exception>
    /// <exception cref="ArgumentException">The path is empty, or a value is not finite; an existing file is left as it was.</exception>
    /// <exception cref="BvhOverflowException">A frame's time is not finite; an existing file is left as it was.</exception>
    /// <exception cref="IOException">The file cannot be written or replaced.</exception>
    public static void WriteFile(BvhData data, string path)
    {
        ArgumentNullException.ThrowIfNull(data);
        ArgumentException.ThrowIfNullOrEmpty(path);
        OutputTargets.ToFile(path, stream => Write(data, stream));
    }

    /// <summary>Writes a whole take's channel table into a string.</summary>
    /// <param name="data">The take.</param>
    /// <returns>The whole table.</returns>
    /// <exception cref="ArgumentNullException"><paramref name="data"/> is null.</exception>
    /// <exception cref="ArgumentException">A value is not finite.</exception>
    /// <exception cref="BvhOverflowException">A frame's time is not finite.</exception>
    public static string WriteToString(BvhData data)
    {
        ArgumentNullException.ThrowIfNull(data);
        return OutputTargets.ToText(stream => Write(data, stream));
    }

    /// <summary>Writes one frame's row: its number, its time <c>frame * frameTime</c> and its values.</summary>
    /// <param name="frame">The frame number written (0-based; a slice may keep the numbers of the take it came from).</param>
    /// <param name="values">The frame's <see cref="BvhSkeleton.ChannelCount"/> values, in frame order.</param>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="frame"/> is negative.</exception>
    /// <exception cref="ArgumentException"><paramref name="values"/> has the wrong length, or a value is not finite.</exception>
    /// <exception cref="BvhOverflowException">The frame's time is not finite.</exception>
    public void WriteFrame(int frame, ReadOnlySpan<double> values)
    {
        ArgumentOutOfRangeException.ThrowIfNegative(frame);
        if (values.Length != Skeleton.ChannelCount)
        {
            throw new ArgumentException($"{Skeleton.ChannelCount} values are needed; {values.Length} were given.", nameof(values));
        }

        double time = frame * _frameTime;
        BvhOverflowException.CheckTime(time, frame);
        Span<byte> free = _csv.Free;
        _csv.Advance(CsvText.FormatRowStart(frame, time, 6, free) - 1);
        for (int i = 0; i < values.Length; i++)
        {
            double value = values[i];
            if (!double.IsFinite(value))
            {
                throw new ArgumentException(
                    string.Create(CultureInfo.InvariantCulture, $"Value {i} of frame {frame} is {value}; channel values must be finite."),
                    nameof(values));
            }

            free = _csv.Free;
            free[0] = (byte)',';
            value.TryFormat(free[1..], out int written, "R", CultureInfo.InvariantCulture);
            _csv.Advance(1 + written);
        }

        _csv.Append((byte)'\n');
    }

    /// <summary>Writes what is buffered and flushes the stream.</summary>
    public void Complete()
    {
        _csv.Flush();
        _output.Flush();
    }
}
