using System.Globalization;
using BvhAnimator.ChannelTables;

namespace BvhAnimator.Internal;

/// <summary>The checks of a channel table's layout against its hierarchy: the header, and each row's field count.</summary>
internal static class ChannelTableHeader
{
    private const string Layout = "frame, time, then one column per channel of the hierarchy, named <joint>.<channel>";

    /// <summary>Reads the header (the first non-blank record) and checks it is <c>frame,time</c> then <paramref name="names"/>, exactly.</summary>
    public static void Check(CsvRecordReader csv, string[] names, string source)
    {
        bool any;
        while ((any = csv.ReadRecord()) && csv.IsBlank)
        {
        }

        if (!any)
        {
            BvhFormatException.Throw(source, 1, 1, $"the table is empty; expected a header line: {Layout}");
        }

        string[] expected = [ChannelColumns.Frame, ChannelColumns.Time, .. names];
        if (csv.Count >= 3 && csv.Text(2).SequenceEqual("joint") && !expected[2].Equals("joint", StringComparison.Ordinal))
        {
            CsvField field = csv.Field(2);
            BvhFormatException.Throw(source, field.Line, field.Column, "this is a table of positions or matrices (one row per joint), not a channel table; 'bvhanimator channels' writes one");
        }

        for (int i = 0; i < Math.Min(csv.Count, expected.Length); i++)
        {
            if (!csv.Text(i).SequenceEqual(expected[i]))
            {
                CsvField field = csv.Field(i);
                BvhFormatException.Throw(source, field.Line, field.Column, Mismatch(csv.Text(i).ToString(), i, expected));
            }
        }

        if (csv.Count < expected.Length)
        {
            BvhFormatException.Throw(source, csv.End.Line, csv.End.Column, string.Create(
                CultureInfo.InvariantCulture,
                $"the header has {csv.Count} columns; the hierarchy's {names.Length} channels need {expected.Length} ({Layout}): the first missing is '{expected[csv.Count]}'"));
        }

        if (csv.Count > expected.Length)
        {
            CsvField field = csv.Field(expected.Length);
            BvhFormatException.Throw(source, field.Line, field.Column, string.Create(
                CultureInfo.InvariantCulture,
                $"the header has {csv.Count} columns; the hierarchy's {names.Length} channels need {expected.Length} ({Layout}): column {expected.Length + 1} {ChannelTableReader.Found(csv.Text(expected.Length))} is one too many"));
        }
    }

    /// <summary>Checks a data row has as many fields as the header.</summary>
    public static void CheckFieldCount(CsvRecordReader csv, int channels, string source)
    {
        int expected = channels + 2;
        if (csv.Count == expected)
        {
            return;
        }

        (int line, int column) = csv.Count < expected ? csv.End : (csv.Field(expected).Line, csv.Field(expected).Column);
        string hint = csv.Count > expected ? " (numbers use '.' for decimals: a decimal comma splits a value in two)" : "";
        BvhFormatException.Throw(source, line, column, string.Create(
            CultureInfo.InvariantCulture,
            $"this row has {csv.Count} columns; the header has {expected} (frame, time and {channels} channels){hint}"));
    }

    /// <summary>What is wrong with header column <paramref name="index"/>: what the hierarchy has there, and where the name found belongs if it is elsewhere.</summary>
    private static string Mismatch(string found, int index, string[] expected)
    {
        string column = (index + 1).ToString(CultureInfo.InvariantCulture);
        if (index < 2)
        {
            return $"column {column} of the header is {ChannelTableReader.Found(found)}; a channel table starts with 'frame,time'";
        }

        int elsewhere = Array.IndexOf(expected, found, 2);
        if (elsewhere >= 0)
        {
            return string.Create(CultureInfo.InvariantCulture,
                $"column {column} of the header is '{found}', but the hierarchy's channel there is '{expected[index]}' and '{found}' is column {elsewhere + 1}: the columns must follow the hierarchy's channel order (is a column missing or moved?)");
        }

        string hint = string.Equals(found, expected[index], StringComparison.OrdinalIgnoreCase)
            ? "; names compare exactly, case included"
            : NameSuggestions.EditDistance(found, expected[index], 3) <= 3 ? "" : "; was the table written from this hierarchy?";
        return $"column {column} of the header is {ChannelTableReader.Found(found)}; did you mean '{expected[index]}' (the hierarchy's channel there){hint}";
    }
}
