using System.Globalization;
using BvhAnimator.Internal;

namespace BvhAnimator.ChannelTables;

/// <summary>
/// Reads a channel table (CSV of raw MOTION values, as <see cref="ChannelTableWriter"/> writes
/// it) against a hierarchy, giving the <see cref="BvhData"/> it holds.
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
    private const NumberStyles NumberStyle = NumberStyles.AllowLeadingSign | NumberStyles.AllowDecimalPoint | NumberStyles.AllowExponent;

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
        string[] names = ChannelColumns.Names(skeleton);
        var csv = new CsvRecordReader(reader, sourceName, maxFields: names.Length + 3); // frame, time, the channels, and one too many for the message
        ChannelTableHeader.Check(csv, names, sourceName);
        double[] motion = ReadRows(csv, names, sourceName, out int frames);
        return new BvhData(skeleton, frames, frameTime, motion, sourceName);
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
    private static double[] ReadRows(CsvRecordReader csv, string[] names, string source, out int frames)
    {
        int channels = names.Length;
        double[] motion = new double[Math.Min(channels * 64L, 1 << 20)];
        int first = -1;
        frames = 0;
        while (csv.ReadRecord())
        {
            if (csv.IsBlank)
            {
                continue;
            }

            ChannelTableHeader.CheckFieldCount(csv, channels, source);
            if (frames == int.MaxValue)
            {
                BvhFormatException.Throw(source, csv.Line, 1, $"the table holds more than {int.MaxValue} frames");
            }

            int frame = ReadFrameNumber(csv, first < 0 ? null : first + (long)frames, source);
            first = first < 0 ? frame : first;
            ReadTime(csv, frame, source);
            long needed = (long)(frames + 1) * channels;
            if (needed > motion.Length)
            {
                if (needed > Array.MaxLength)
                {
                    BvhFormatException.Throw(source, csv.Line, 1, $"the table holds more values than one array can ({Array.MaxLength})");
                }

                Array.Resize(ref motion, (int)Math.Min(Math.Max(motion.Length * 2L, needed), Array.MaxLength));
            }

            Span<double> values = motion.AsSpan(frames * channels, channels);
            for (int c = 0; c < channels; c++)
            {
                values[c] = ReadValue(csv, c + 2, names[c], frame, source);
            }

            frames++;
        }

        if (motion.Length != frames * channels)
        {
            Array.Resize(ref motion, frames * channels);
        }

        return motion;
    }

    private static int ReadFrameNumber(CsvRecordReader csv, long? expected, string source)
    {
        CsvField field = csv.Field(0);
        ReadOnlySpan<char> text = csv.Text(0).Trim(" \t");
        if (!int.TryParse(text, NumberStyles.None, CultureInfo.InvariantCulture, out int frame))
        {
            BvhFormatException.Throw(source, field.Line, field.Column, $"expected a frame number (a whole number from 0) in column 1, found {Found(csv.Text(0))}");
        }

        if (expected is long next && frame != next)
        {
            BvhFormatException.Throw(source, field.Line, field.Column, string.Create(
                CultureInfo.InvariantCulture,
                $"expected frame {next} after frame {next - 1} (one row per frame, in order, without gaps), found {frame}"));
        }

        return frame;
    }

    private static void ReadTime(CsvRecordReader csv, int frame, string source)
    {
        CsvField field = csv.Field(1);
        if (!TryParseNumber(csv.Text(1), out double time) || !double.IsFinite(time))
        {
            BvhFormatException.Throw(source, field.Line, field.Column, string.Create(
                CultureInfo.InvariantCulture,
                $"expected the time of frame {frame} in seconds (a finite number) in column 2, found {Found(csv.Text(1))}"));
        }
    }

    private static double ReadValue(CsvRecordReader csv, int index, string name, int frame, string source)
    {
        ReadOnlySpan<char> text = csv.Text(index);
        if (TryParseNumber(text, out double value) && double.IsFinite(value))
        {
            return value;
        }

        CsvField field = csv.Field(index);
        string what = TryParseNumber(text, out _) ? "a finite number" : "a number";
        BvhFormatException.Throw(source, field.Line, field.Column, string.Create(
            CultureInfo.InvariantCulture,
            $"expected {what} for '{name}' (column {index + 1}) of frame {frame}, found {Found(text)} (numbers use '.' for decimals and no thousands separators)"));
        return 0.0;
    }

    /// <summary>Parses a number as the invariant culture writes it, blanks around it allowed; the nearest double, as BVH numbers are read.</summary>
    private static bool TryParseNumber(ReadOnlySpan<char> text, out double value) =>
        double.TryParse(text.Trim(" \t"), NumberStyle, CultureInfo.InvariantCulture, out value);

    /// <summary>A field's text for a message, quoted as <see cref="BvhText.Quote"/> says; "nothing" for an empty field.</summary>
    internal static string Found(ReadOnlySpan<char> text) =>
        text.Length == 0 ? "nothing" : BvhText.Quote(text);
}
