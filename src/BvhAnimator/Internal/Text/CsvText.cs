using System.Globalization;

namespace BvhAnimator.Internal;

/// <summary>CSV quoting and the <c>frame,time,</c> start the long CSV layouts share.</summary>
internal static class CsvText
{
    /// <summary>The room <see cref="FormatRowStart"/> needs.</summary>
    public const int RowStartLength = FixedFormatter.MaxLength + 16;

    public static string Quote(string text) =>
        text.AsSpan().IndexOfAny(",\"\r\n") < 0 ? text : $"\"{text.Replace("\"", "\"\"", StringComparison.Ordinal)}\"";

    /// <summary>Writes <c>frame,time,</c>: the 0-based frame, then the time in seconds with at least 6 decimals.</summary>
    /// <param name="frame">The frame number.</param>
    /// <param name="time">The time in seconds.</param>
    /// <param name="precision">The decimals of coordinates; times get at least 6.</param>
    /// <param name="destination">At least <see cref="RowStartLength"/> bytes.</param>
    /// <returns>The number of bytes written.</returns>
    public static int FormatRowStart(int frame, double time, int precision, Span<byte> destination)
    {
        frame.TryFormat(destination, out int length, default, CultureInfo.InvariantCulture);
        destination[length++] = (byte)',';
        length += FixedFormatter.Format(time, Math.Max(precision, 6), destination[length..]);
        destination[length++] = (byte)',';
        return length;
    }
}
