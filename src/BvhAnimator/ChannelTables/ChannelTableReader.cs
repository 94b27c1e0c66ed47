using BvhAnimator.Internal;

namespace BvhAnimator.ChannelTables;

/// <summary>
/// Reads a channel table (CSV of raw MOTION values, as <see cref="ChannelTableWriter"/> writes
/// it) against a hierarchy, giving the <see cref="BvhData"/> it holds (<c>Read</c>), or its frames one at a time as a
/// <see cref="FrameSource"/> (<c>Open</c>), to feed <see cref="FramePipeline.Run"/> in constant memory.
/// </summary>
/// <remarks>
/// <para>
/// The header must be <c>frame,time,</c> then exactly the hierarchy's channels in frame order, each
/// named <c>&lt;joint&gt;.&lt;channel&gt;</c> with the joint's <see cref="BvhJoint.UniqueName"/> and the
/// channel as BVH spells it (<c>Hips.Xposition</c>); names compare exactly. Each row then holds a frame:
/// its number (a whole number; the first row's may be any, a slice keeps its take's numbers, and each
/// next row's is one more), its time (a finite number, read for its form only: the frame time is the one
/// given), and one finite value per channel, in the file's units (positions in its length unit, rotations
/// in degrees). The rebuilt take's frames are numbered from 0. Values are read as the nearest double, so
/// a table written by <c>ChannelTableWriter</c> reads back as the very same values.
/// </para>
/// <para>
/// CSV as RFC 4180 says: fields may be quoted (<c>"Arm, left.Xrotation"</c>, a quote doubled inside);
/// lines end with LF, CR LF or CR; a UTF-8 byte order mark is skipped; blank lines are skipped; numbers
/// use the invariant culture ('.' for decimals) and may be surrounded by spaces or tabs. Anything else is a
/// <see cref="BvhFormatException"/> naming the 1-based line and column: an empty file, a header that
/// differs from the hierarchy's channels (naming the column, what the hierarchy has there and, for a
/// column out of place, where it belongs), a row with too few or too many fields, a frame number out of
/// sequence, a value that is not a number or not finite (<c>nan</c>, <c>inf</c>, <c>1e999</c>), bytes that
/// are not UTF-8 (from a file or stream: at the first bad byte's line and column).
/// </para>
/// </remarks>
public static class ChannelTableReader
{
    /// <summary>Reads a channel table from a file (UTF-8).</summary>
    /// <param name="path">The file's path; messages name it as given.</param>
    /// <param name="skeleton">The hierarchy the table's columns must match.</param>
    /// <param name="frameTime">Seconds per frame of the rebuilt take.</param>
    /// <returns>The take: <paramref name="skeleton"/>, one frame per row.</returns>
    /// <exception cref="ArgumentNullException"><paramref name="path"/> or <paramref name="skeleton"/> is null.</exception>
    /// <exception cref="ArgumentException">The frame time is negative or not finite.</exception>
    /// <exception cref="BvhFormatException">The table is malformed or does not match the hierarchy.</exception>
    /// <exception cref="IOException">The file cannot be read.</exception>
    /// <exception cref="UnauthorizedAccessException">The file may not be read.</exception>
    public static BvhData ReadFile(string path, BvhSkeleton skeleton, double frameTime)
    {
        ArgumentNullException.ThrowIfNull(path);
        ArgumentNullException.ThrowIfNull(skeleton);
        CheckFrameTime(frameTime);
        using var stream = new FileStream(path, FileMode.Open, FileAccess.Read, FileShare.Read, bufferSize: 1, FileOptions.SequentialScan);
        return Read(stream, skeleton, frameTime, path);
    }

    /// <summary>Reads a channel table from a stream of UTF-8 text, which is read to the end and left open.</summary>
    /// <param name="stream">The stream.</param>
    /// <param name="skeleton">The hierarchy the table's columns must match.</param>
    /// <param name="frameTime">Seconds per frame of the rebuilt take.</param>
    /// <param name="sourceName">The name used in messages.</param>
    /// <returns>The take: <paramref name="skeleton"/>, one frame per row.</returns>
    /// <exception cref="ArgumentNullException">An argument is null.</exception>
    /// <exception cref="ArgumentException">The frame time is negative or not finite.</exception>
    /// <exception cref="BvhFormatException">The table is malformed or does not match the hierarchy.</exception>
    public static BvhData Read(Stream stream, BvhSkeleton skeleton, double frameTime, string sourceName = "<stream>")
    {
        ArgumentNullException.ThrowIfNull(stream);
        // Not a StreamReader: it throws on invalid UTF-8 for its whole buffer, before the table's reader has seen any of
        // it, so the error could not name the bad byte's line and column.
        using var reader = new StrictUtf8Reader(stream);
        return Read(reader, skeleton, frameTime, sourceName);
    }

    /// <summary>Reads a channel table from a text reader, which is read to the end and left open.</summary>
    /// <param name="reader">The reader.</param>
    /// <param name="skeleton">The hierarchy the table's columns must match.</param>
    /// <param name="frameTime">Seconds per frame of the rebuilt take.</param>
    /// <param name="sourceName">The name used in messages.</param>
    /// <returns>The take: <paramref name="skeleton"/>, one frame per row.</returns>
    /// <exception cref="ArgumentNullException">An argument is null.</exception>
    /// <exception cref="ArgumentException">The frame time is negative or not finite.</exception>
    /// <exception cref="BvhFormatException">The table is malformed or does not match the hierarchy.</exception>
    public static BvhData Read(TextReader reader, BvhSkeleton skeleton, double frameTime, string sourceName = "<reader>")
    {
        ArgumentNullException.ThrowIfNull(reader);
        ArgumentNullException.ThrowIfNull(skeleton);
        ArgumentNullException.ThrowIfNull(sourceName);
        CheckFrameTime(frameTime);
        var rows = ChannelTableRows.Open(reader, skeleton, sourceName);
        double[] motion = ReadRows(rows, skeleton.ChannelCount, sourceName, out int frames);
        return new BvhData(skeleton, frames, frameTime, motion, sourceName);
    }

    /// <summary>Opens a channel table file (UTF-8) as a <see cref="FrameSource"/> that reads its rows one at a time, in constant memory.</summary>
    /// <param name="path">The file's path; messages name it as given.</param>
    /// <param name="skeleton">The hierarchy the table's columns must match.</param>
    /// <param name="frameTime">Seconds per frame of the rebuilt take.</param>
    /// <returns>
    /// The source, which owns the file: its frames are <see cref="ReadFile"/>'s, numbered from 0, and its
    /// <see cref="FrameSource.FrameCount"/> is null (rows are counted as they are read). The header is checked here; a bad row
    /// throws <see cref="BvhFormatException"/> from <see cref="FrameSource.MoveNext"/>, once the rows before it are given.
    /// </returns>
    /// <exception cref="ArgumentNullException"><paramref name="path"/> or <paramref name="skeleton"/> is null.</exception>
    /// <exception cref="ArgumentException">The frame time is negative or not finite.</exception>
    /// <exception cref="BvhFormatException">The header is malformed or does not match the hierarchy.</exception>
    /// <exception cref="IOException">The file cannot be read.</exception>
    /// <exception cref="UnauthorizedAccessException">The file may not be read.</exception>
    public static FrameSource OpenFile(string path, BvhSkeleton skeleton, double frameTime)
    {
        ArgumentNullException.ThrowIfNull(path);
        ArgumentNullException.ThrowIfNull(skeleton);
        CheckFrameTime(frameTime);
        var stream = new FileStream(path, FileMode.Open, FileAccess.Read, FileShare.Read, bufferSize: 1, FileOptions.SequentialScan);
        try
        {
            return Open(new StrictUtf8Reader(stream), skeleton, frameTime, path, stream);
        }
        catch
        {
            stream.Dispose();
            throw;
        }
    }

    /// <summary>Opens a channel table held in a stream of UTF-8 text as a <see cref="FrameSource"/> that reads its rows one at a time.</summary>
    /// <param name="stream">The stream, read as frames are asked for; it is left open.</param>
    /// <param name="skeleton">The hierarchy the table's columns must match.</param>
    /// <param name="frameTime">Seconds per frame of the rebuilt take.</param>
    /// <param name="sourceName">The name used in messages.</param>
    /// <returns>The source, as <see cref="OpenFile"/> gives it.</returns>
    /// <exception cref="ArgumentNullException">An argument is null.</exception>
    /// <exception cref="ArgumentException">The frame time is negative or not finite.</exception>
    /// <exception cref="BvhFormatException">The header is malformed or does not match the hierarchy.</exception>
    public static FrameSource Open(Stream stream, BvhSkeleton skeleton, double frameTime, string sourceName = "<stream>")
    {
        ArgumentNullException.ThrowIfNull(stream);
        return Open(new StrictUtf8Reader(stream), skeleton, frameTime, sourceName);
    }

    /// <summary>Opens a channel table read from a text reader as a <see cref="FrameSource"/> that reads its rows one at a time.</summary>
    /// <param name="reader">The reader, read as frames are asked for; it is left open.</param>
    /// <param name="skeleton">The hierarchy the table's columns must match.</param>
    /// <param name="frameTime">Seconds per frame of the rebuilt take.</param>
    /// <param name="sourceName">The name used in messages.</param>
    /// <returns>The source, as <see cref="OpenFile"/> gives it.</returns>
    /// <exception cref="ArgumentNullException">An argument is null.</exception>
    /// <exception cref="ArgumentException">The frame time is negative or not finite.</exception>
    /// <exception cref="BvhFormatException">The header is malformed or does not match the hierarchy.</exception>
    public static FrameSource Open(TextReader reader, BvhSkeleton skeleton, double frameTime, string sourceName = "<reader>") =>
        Open(reader, skeleton, frameTime, sourceName, owned: null);

    private static FrameSource Open(TextReader reader, BvhSkeleton skeleton, double frameTime, string sourceName, IDisposable? owned)
    {
        ArgumentNullException.ThrowIfNull(reader);
        ArgumentNullException.ThrowIfNull(skeleton);
        ArgumentNullException.ThrowIfNull(sourceName);
        CheckFrameTime(frameTime);
        var rows = ChannelTableRows.Open(reader, skeleton, sourceName);
        return new ChannelTableFrameSource(rows, skeleton, frameTime, sourceName, owned);
    }

    /// <summary>Reads a channel table held in a string.</summary>
    /// <param name="text">The table's text.</param>
    /// <param name="skeleton">The hierarchy the table's columns must match.</param>
    /// <param name="frameTime">Seconds per frame of the rebuilt take.</param>
    /// <param name="sourceName">The name used in messages.</param>
    /// <returns>The take: <paramref name="skeleton"/>, one frame per row.</returns>
    /// <exception cref="ArgumentNullException">An argument is null.</exception>
    /// <exception cref="ArgumentException">The frame time is negative or not finite.</exception>
    /// <exception cref="BvhFormatException">The table is malformed or does not match the hierarchy.</exception>
    public static BvhData ReadText(string text, BvhSkeleton skeleton, double frameTime, string sourceName = "<text>")
    {
        ArgumentNullException.ThrowIfNull(text);
        using var reader = new StringReader(text);
        return Read(reader, skeleton, frameTime, sourceName);
    }

    private static void CheckFrameTime(double frameTime)
    {
        if (!double.IsFinite(frameTime) || frameTime < 0.0)
        {
            throw new ArgumentException("The frame time must be a finite, non-negative number of seconds.", nameof(frameTime));
        }
    }

    /// <summary>Reads every data row into one array of exactly <c>frames * channels</c> values.</summary>
    private static double[] ReadRows(ChannelTableRows rows, int channels, string source, out int frames)
    {
        double[] motion = new double[Math.Min(channels * 64L, 1 << 20)];
        while (rows.Next(out int frame))
        {
            long needed = (long)(rows.Count + 1) * channels;
            if (needed > motion.Length)
            {
                if (needed > Array.MaxLength)
                {
                    BvhFormatException.Throw(source, rows.Line, 1, $"the table holds more values than one array can ({Array.MaxLength})");
                }

                Array.Resize(ref motion, (int)Math.Min(Math.Max(motion.Length * 2L, needed), Array.MaxLength));
            }

            rows.ReadValues(frame, motion.AsSpan(rows.Count * channels, channels));
        }

        frames = rows.Count;
        if (motion.Length != frames * channels)
        {
            Array.Resize(ref motion, frames * channels);
        }

        return motion;
    }

    /// <summary>A field's text for a message, quoted as <see cref="BvhText.Quote"/> says; "nothing" for an empty field.</summary>
    internal static string Found(ReadOnlySpan<char> text) =>
        text.Length == 0 ? "nothing" : BvhText.Quote(text);
}
