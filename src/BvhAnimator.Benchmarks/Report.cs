using System.Globalization;
using System.Runtime.InteropServices;
using System.Text;

namespace BvhAnimator.Benchmarks;

/// <summary>One table row; a null <see cref="Seconds"/> is a measurement that could not be made (see <see cref="Note"/>).</summary>
internal sealed record Row(string Measurement, int Frames, long InputBytes, double? Seconds)
{
    public int Nodes { get; init; }

    public long? OutputBytes { get; init; }

    public long? PeakBytes { get; init; }

    public double? NativeSeconds { get; init; }

    public string? Note { get; init; }
}

/// <summary>The Markdown report.</summary>
internal static class Report
{
    public static string Render(IReadOnlyList<Row> rows, IReadOnlyList<string> header, IReadOnlyList<string> footnotes)
    {
        StringBuilder text = new();
        text.AppendLine("# BvhAnimator benchmark").AppendLine();
        foreach (string line in header)
        {
            text.AppendLine(Inv($"- {line}"));
        }

        text.AppendLine()
            .AppendLine("| Measurement | Frames | Input MB | Median s | In MB/s | M joint-frames/s | Out MB | Out MB/s | Peak MiB | ours/native |")
            .AppendLine("|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|");
        List<string> notes = [];
        foreach (Row row in rows)
        {
            string measurement = row.Measurement;
            if (row.Note is not null)
            {
                string note = Inv($"{row.Measurement}: {row.Note}");
                if (!notes.Contains(note))
                {
                    notes.Add(note);
                }

                measurement += Inv($" [{notes.IndexOf(note) + 1}]");
            }

            string[] cells = row.Seconds is double s
                ?
                [
                    Inv($"{s:F3}"),
                    row.InputBytes > 0 ? Inv($"{row.InputBytes / 1e6 / s:F1}") : "",
                    row.Nodes > 0 ? Inv($"{(double)row.Nodes * row.Frames / s / 1e6:F2}") : "",
                    row.OutputBytes is long o ? Inv($"{o / 1e6:F1}") : "",
                    row.OutputBytes is long b ? Inv($"{b / 1e6 / s:F1}") : "",
                    row.PeakBytes is long p and > 0 ? Inv($"{p / 1048576.0:F1}") : "",
                    row.NativeSeconds is double n ? Inv($"{s / n:F2}x") : "",
                ]
                : ["n/a", "n/a", "n/a", "n/a", "n/a", "n/a", "n/a"];
            string input = row.InputBytes > 0 ? Inv($"{row.InputBytes / 1e6:F1}") : "";
            string frames = row.Frames > 0 ? Inv($"{row.Frames:N0}") : "";
            text.AppendLine(Inv($"| {measurement} | {frames} | {input} | {string.Join(" | ", cells)} |"));
        }

        text.AppendLine();
        foreach (string footnote in footnotes)
        {
            text.AppendLine(Inv($"- {footnote}"));
        }

        for (int i = 0; i < notes.Count; i++)
        {
            text.AppendLine(Inv($"- [{i + 1}] {notes[i]}"));
        }

        return text.ToString();
    }

    /// <summary>Core count, CPU model, OS and .NET version for the header.</summary>
    public static string Machine()
    {
        string cpu = "";
        try
        {
            cpu = File.ReadLines("/proc/cpuinfo").FirstOrDefault(l => l.StartsWith("model name", StringComparison.Ordinal))?.Split(':', 2)[1].Trim() ?? "";
        }
        catch (IOException)
        {
        }

        return Inv($"Machine: {Environment.ProcessorCount} cores{(cpu.Length > 0 ? ", " + cpu : "")}; {RuntimeInformation.OSDescription}; {RuntimeInformation.FrameworkDescription}");
    }

    /// <summary>A time-stamped progress line on standard error.</summary>
    public static void Progress(string message) => Console.Error.WriteLine(Inv($"[{DateTime.Now:HH:mm:ss}] {message}"));

    public static string Inv(FormattableString text) => text.ToString(CultureInfo.InvariantCulture);
}
