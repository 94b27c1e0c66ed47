using System.Globalization;
using System.Runtime.InteropServices;
using System.Text;

namespace BvhAnimator.Benchmarks;

/// <summary>The Markdown report: a header, one table per <see cref="PairedGroup"/>, how it was measured.</summary>
internal static class Report
{
    private const string NotAvailable = "n/a";

    public static string Render(IReadOnlyList<PairedGroup> groups, IReadOnlyList<string> header, IReadOnlyList<string> methods)
    {
        StringBuilder text = new();
        text.AppendLine("# BvhAnimator benchmark").AppendLine();
        foreach (string line in header)
        {
            text.AppendLine(Inv($"- {line}"));
        }

        foreach (PairedGroup group in groups)
        {
            RenderGroup(text, group);
        }

        text.AppendLine().AppendLine("## How it is measured").AppendLine();
        foreach (string method in methods)
        {
            text.AppendLine(Inv($"- {method}"));
        }

        return text.ToString();
    }

    /// <summary>A progress line for one row.</summary>
    public static string Describe(PairedGroup group, Variant variant)
    {
        string what = Inv($"{group.Title}, {variant.Name}");
        if (!variant.Measured)
        {
            return Inv($"{what}: n/a ({variant.Failure ?? "not run"})");
        }

        string cpu = variant.Cpu is { } c ? Inv($", CPU {Stats.Median(c):F3} s") : "";
        string peak = variant.PeakBytes is long p ? Inv($", peak {p / 1048576.0:F1} MiB") : "";
        string ratio = group.Ratio(variant, cpu: false) is double r ? Inv($", {r:F2}x {group.BaselineLabel} wall") : "";
        return Inv($"{what}: wall {Stats.Median(variant.Wall):F3} s{cpu}{peak}{ratio}");
    }

    private static void RenderGroup(StringBuilder text, PairedGroup group)
    {
        string input = group.InputBytes > 0 ? Inv($" ({group.InputBytes / 1e6:F1} MB in)") : "";
        string baseline = group.BaselineLabel;
        text.AppendLine().AppendLine(Inv($"## {group.Title}{input}")).AppendLine()
            .AppendLine(Inv($"| Measurement | Wall s | Wall min–max | CPU s | CPU min–max | CPU/wall | In MB/s | M joint-frames/s | Out MB | Peak MiB | wall / {baseline} | CPU / {baseline} |"))
            .AppendLine("|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|");
        List<string> notes = [];
        foreach (Variant variant in group.Variants)
        {
            string name = variant.Name;
            if (variant.Failure is not null)
            {
                notes.Add(Inv($"{variant.Name}: {variant.Failure}"));
                name += Inv($" [{notes.Count}]");
            }

            text.AppendLine(Inv($"| {name} | {string.Join(" | ", Cells(group, variant))} |"));
        }

        if (group.Notes.Count + notes.Count > 0)
        {
            text.AppendLine();
        }

        foreach (string note in group.Notes)
        {
            text.AppendLine(Inv($"- {note}"));
        }

        for (int i = 0; i < notes.Count; i++)
        {
            text.AppendLine(Inv($"- [{i + 1}] {notes[i]}"));
        }
    }

    private static string[] Cells(PairedGroup group, Variant variant)
    {
        if (!variant.Measured)
        {
            return [.. Enumerable.Repeat(NotAvailable, 11)];
        }

        double wall = Stats.Median(variant.Wall);
        IReadOnlyList<double>? cpu = variant.Cpu;
        return
        [
            Inv($"{wall:F3}"),
            Range(variant.Wall),
            cpu is null ? NotAvailable : Inv($"{Stats.Median(cpu):F3}"),
            cpu is null ? NotAvailable : Range(cpu),
            cpu is null ? NotAvailable : Inv($"{Stats.Median(cpu) / wall:F2}"),
            variant.ReadsInput && group.InputBytes > 0 ? Inv($"{group.InputBytes / 1e6 / wall:F1}") : "",
            variant.Nodes > 0 ? Inv($"{(double)variant.Nodes * group.Frames / wall / 1e6:F2}") : "",
            variant.OutputBytes is long o ? Inv($"{o / 1e6:F1}") : "",
            variant.PeakBytes is long p ? Inv($"{p / 1048576.0:F1}") : variant.PeakRun is null ? "" : NotAvailable,
            Ratio(group, variant, cpu: false),
            Ratio(group, variant, cpu: true),
        ];
    }

    private static string Range(IReadOnlyList<double> values) => Inv($"{values.Min():F3}–{values.Max():F3}");

    private static string Ratio(PairedGroup group, Variant variant, bool cpu) =>
        group.Ratio(variant, cpu) is double r ? Inv($"{r:F2}x") : variant.Baseline is null ? "" : NotAvailable;

    /// <summary>Core count, CPU model with its family, model and stepping (machines that print the same name differ), load, OS and .NET version for the header.</summary>
    public static string Machine()
    {
        string cpu = "";
        string load = "";
        try
        {
            // The first processor's block: "model name", "cpu family", "model" and "stepping".
            string[] block = [.. File.ReadLines("/proc/cpuinfo").TakeWhile(l => l.Length > 0)];
            string Field(string name) => block.FirstOrDefault(l => l.Split(':', 2)[0].Trim() == name)?.Split(':', 2)[1].Trim() ?? "?";
            cpu = Inv($"{Field("model name")} (cpu family {Field("cpu family")}, model {Field("model")}, stepping {Field("stepping")})");
            load = "; load average " + File.ReadAllText("/proc/loadavg").Split(' ')[0];
        }
        catch (IOException)
        {
        }
        catch (UnauthorizedAccessException)
        {
        }

        return Inv($"Machine: {Environment.ProcessorCount} cores{(cpu.Length > 0 ? ", " + cpu : "")}{load}; {RuntimeInformation.OSDescription}; {RuntimeInformation.FrameworkDescription}; {DateTime.UtcNow:yyyy-MM-dd}");
    }

    /// <summary>A time-stamped progress line on standard error.</summary>
    public static void Progress(string message) => Console.Error.WriteLine(Inv($"[{DateTime.Now:HH:mm:ss}] {message}"));

    public static string Inv(FormattableString text) => text.ToString(CultureInfo.InvariantCulture);
}
