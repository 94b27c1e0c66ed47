using System.Globalization;
using BvhAnimator.ChannelTables;

namespace BvhAnimator.Internal;

/// <summary>The data rows of a channel table whose header was checked, one at a time: the row's frame number and time, then its values.</summary>
internal sealed class ChannelTableRows(CsvRecordReader csv, string[] names, string source)
{
    private const NumberStyles NumberStyle = NumberStyles.AllowLeadingSign | NumberStyles.AllowDecimalPoint | NumberStyles.AllowExponent;

    private int _first = -1;

    /// <summary>The rows read so far.</summary>
    public int Count { get; private set; }

    /// <summary>The 1-based line of the current row.</summary>
    public int Line => csv.Line;

    /// <summary>Opens a table: checks its header against <paramref name="skeleton"/>'s channels.</summary>
    public static ChannelTableRows Open(TextReader reader, BvhSkeleton skeleton, string sourceName)
    {
        string[] names = ChannelColumns.Names(skeleton);
        var csv = new CsvRecordReader(reader, sourceName, maxFields: names.Length + 3); // frame, time, the channels, and one too many for the message
        ChannelTableHeader.Check(csv, names, sourceName);
        return new ChannelTableRows(csv, names, sourceName);
    }

    /// <summary>Moves to the next data row (blank lines skipped) and checks its field count, frame number and time.</summary>
    /// <param name="frame">The row's frame number as the table gives it.</param>
    /// <returns><see langword="false"/> at the end of the table.</returns>
    public bool Next(out int frame)
    {
        frame = -1;
        while (csv.ReadRecord())
        {
            if (csv.IsBlank)
            {
                continue;
            }

            ChannelTableHeader.CheckFieldCount(csv, names.Length, source);
            if (Count == int.MaxValue)
            {
                BvhFormatException.Throw(source, csv.Line, 1, $"the table holds more than {int.MaxValue} frames");
            }

            frame = ReadFrameNumber(_first < 0 ? null : _first + (long)Count);
            _first = _first < 0 ? frame : _first;
            ReadTime(frame);
            return true;
        }

        return false;
    }

    /// <summary>Reads the current row's values (the row <see cref="Next"/> moved to, numbered <paramref name="frame"/>) and counts the row.</summary>
    public void ReadValues(int frame, Span<double> values)
    {
        for (int c = 0; c < names.Length; c++)
        {
            values[c] = ReadValue(c + 2, names[c], frame);
        }

        Count++;
    }

    private int ReadFrameNumber(long? expected)
    {
        CsvField field = csv.Field(0);
        ReadOnlySpan<char> text = csv.Text(0).Trim(" \t");
        if (!int.TryParse(text, NumberStyles.None, CultureInfo.InvariantCulture, out int frame))
        {
            BvhFormatException.Throw(source, field.Line, field.Column, $"expected a frame number (a whole number from 0) in column 1, found {ChannelTableReader.Found(csv.Text(0))}");
        }

        if (expected is long next && frame != next)
        {
            BvhFormatException.Throw(source, field.Line, field.Column, string.Create(
                CultureInfo.InvariantCulture,
                $"expected frame {next} after frame {next - 1} (one row per frame, in order, without gaps), found {frame}"));
        }

        return frame;
    }

    private void ReadTime(int frame)
    {
        CsvField field = csv.Field(1);
        if (!TryParseNumber(csv.Text(1), out double time) || !double.IsFinite(time))
        {
            BvhFormatException.Throw(source, field.Line, field.Column, string.Create(
                CultureInfo.InvariantCulture,
                $"expected the time of frame {frame} in seconds (a finite number) in column 2, found {ChannelTableReader.Found(csv.Text(1))}"));
        }
    }

    private double ReadValue(int index, string name, int frame)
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
            $"expected {what} for '{name}' (column {index + 1}) of frame {frame}, found {ChannelTableReader.Found(text)} (numbers use '.' for decimals and no thousands separators)"));
        return 0.0;
    }

    /// <summary>Parses a number as the invariant culture writes it, blanks around it allowed; the nearest double, as BVH numbers are read.</summary>
    private static bool TryParseNumber(ReadOnlySpan<char> text, out double value) =>
        double.TryParse(text.Trim(" \t"), NumberStyle, CultureInfo.InvariantCulture, out value);
}
