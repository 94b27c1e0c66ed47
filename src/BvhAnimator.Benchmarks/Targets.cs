using System.Globalization;
using System.Text;
using static BvhAnimator.Benchmarks.Report;

namespace BvhAnimator.Benchmarks;

/// <summary>The issue's targets, each with the measured value of each CLI build and whether it is met.</summary>
internal static class Targets
{
    private const int Large = 100_000;

    /// <summary>The goal of a row that is there for context, not a target.</summary>
    private const string Context = "—";

    /// <summary>The targets table: every target of the speed issue, per input shape, for the installed tool's build (Native AOT; the JIT's when there is none).</summary>
    public static string Render(IReadOnlyList<PairedGroup> groups)
    {
        bool aot = groups.Any(g => g.Variants.Any(v => v.Key.StartsWith("aot-", StringComparison.Ordinal) && v.Measured));
        (string prefix, string name) = aot ? ("aot", "CLI (AOT)") : ("jit", "CLI (JIT)");
        StringBuilder text = new();
        text.AppendLine().AppendLine("## Targets").AppendLine()
            .AppendLine(Inv($"Measured with {name}, the installed tool's build{(aot ? "" : " (no AOT build: the JIT's instead)")}, on the machine above; a ratio is the median of the per-round ratios. A target is met only on this machine.")).AppendLine()
            .AppendLine("| Target | Build | Goal | Measured | Met |")
            .AppendLine("|---|---|--:|--:|---|");
        foreach ((string target, string goal, Result result) in Measure(groups, prefix))
        {
            string measured = result.Value is not double v ? Inv($"n/a ({result.Missing})")
                : result.Unit == "x" ? Inv($"{v:F2}x") : Inv($"{v:F1}{result.Unit}");
            string met = goal == Context ? "context" : result.Value is double m ? Meets(m, goal) ? "met" : "**not met**" : "n/a";
            text.AppendLine(Inv($"| {target} | {name} | {goal} | {measured} | {met} |"));
        }

        return text.ToString();
    }

    private static IEnumerable<(string Target, string Goal, Result Result)> Measure(IReadOnlyList<PairedGroup> groups, string build)
    {
        PairedGroup? large = Process(groups, Large), small = Process(groups, Groups.StartupFrames);
        foreach (PairedGroup shape in groups.Where(g => (g.Kind == GroupKind.Process && g.Frames == Large) || g.Kind == GroupKind.Shape))
        {
            yield return (Inv($"{shape.Shape}: per core, --threads 1: CPU / native CPU"), "≤ 0.90", Ratio(shape, Large, $"{build}-wide1", cpu: true));
            yield return (Inv($"{shape.Shape}: two cores, 2 threads: wall / native wall"), "≤ 0.55", Ratio(shape, Large, $"{build}-wide2", cpu: false));
        }

        yield return (Inv($"{large?.Shape ?? "first shape"}: 2 threads over 1 (csv wide, wall)"), "≥ 1.90", Speedup(large, build));
        yield return (Inv($"{large?.Shape ?? "first shape"}: two native references at once, throughput over one (the machine's own two-core scaling in these rounds, the ceiling of the line above)"), Context, Ceiling(large));
        yield return (Inv($"{large?.Shape ?? "first shape"}: CPU of 2 threads over CPU of 1 (csv wide; what the second busy core cost the CLI in these rounds)"), Context, CpuOver(large, $"{build}-wide2", $"{build}-wide1", 1));
        yield return (Inv($"{large?.Shape ?? "first shape"}: CPU of each of two native references at once over CPU of one (what the second busy core cost the native program)"), Context, CpuOver(large, Groups.NativePairKey, "native", 2));
        yield return ("start-up: 1,000 frames, csv wide: wall / native wall", "≤ 1.25", Ratio(small, Groups.StartupFrames, $"{build}-wide2", cpu: false));
        PairedGroup? outputs = groups.FirstOrDefault(g => g.Kind == GroupKind.Outputs);
        foreach ((string key, string name, _, _, _, int perNode, _) in Groups.OutputRows.Skip(1))
        {
            yield return perNode == 0
                ? (Inv($"{outputs?.Shape}: {name}: wall / positions csv wide wall"), "≤ 1.50", Ratio(outputs, Large, $"{build}-{key}", cpu: false))
                : (Inv($"{outputs?.Shape}: {name}: wall per number written / positions csv wide's"), "≤ 1.00", PerValue(outputs, $"{build}-{key}", $"{build}-{Groups.OutputRows[0].Key}"));
        }

        PairedGroup? folder = groups.FirstOrDefault(g => g.Kind == GroupKind.Folder);
        yield return (Inv($"folder of {Groups.FolderFiles:N0} files of {Groups.FolderFrames:N0} frames: default threads over -j 1 (wall)"), "≥ 1.80", Over(folder, $"{build}-{Groups.FolderRows[0].Key}", $"{build}-{Groups.FolderRows[1].Key}"));
        yield return ("peak memory, every CLI row of every table", "≤ 64", Peak(groups, build));
    }

    private static PairedGroup? Process(IReadOnlyList<PairedGroup> groups, int frames) =>
        groups.FirstOrDefault(g => g.Kind == GroupKind.Process && g.Frames == frames);

    private static Result Ratio(PairedGroup? group, int frames, string key, bool cpu)
    {
        string baseline = group?.Variants.FirstOrDefault(v => v.Key == key)?.Baseline ?? "native";
        if (Missing(group, frames, [key, baseline]) is string why)
        {
            return new Result(null, "", why);
        }

        double? ratio = group!.Ratio(group.Find(key)!, cpu);
        return new Result(ratio, "x", ratio is null ? "CPU time is measured on Linux only" : "");
    }

    /// <summary>The largest peak memory of the build's rows, in every group.</summary>
    private static Result Peak(IReadOnlyList<PairedGroup> groups, string build)
    {
        long?[] peaks = [.. groups.SelectMany(g => g.Variants).Where(v => v.Key.StartsWith(build + "-", StringComparison.Ordinal) && v.Measured).Select(v => v.PeakBytes)];
        return peaks.Length == 0 ? new Result(null, "", "no CLI row measured")
            : peaks.All(p => p is not null) ? new Result(peaks.Max()!.Value / 1048576.0, " MiB", "")
            : new Result(null, "", "peak memory is measured on Linux only");
    }

    /// <summary>Twice the native reference's wall over the wall of two of them at once, median over the rounds: 2x when this machine's two cores are wholly its own.</summary>
    private static Result Ceiling(PairedGroup? group)
    {
        if (Missing(group, Large, ["native", Groups.NativePairKey]) is string why)
        {
            return new Result(null, "", why);
        }

        return new Result(2.0 / Stats.PairedRatio(group!.Find(Groups.NativePairKey)!.Wall, group.Find("native")!.Wall), "x", "");
    }

    /// <summary>Median over the rounds of CPU(<paramref name="key"/>) / (<paramref name="share"/> x CPU(<paramref name="baseline"/>)).</summary>
    private static Result CpuOver(PairedGroup? group, string key, string baseline, int share)
    {
        if (Missing(group, Large, [key, baseline]) is string why)
        {
            return new Result(null, "", why);
        }

        IReadOnlyList<double>? cpu = group!.Find(key)!.Cpu, baseCpu = group.Find(baseline)!.Cpu;
        return cpu is null || baseCpu is null
            ? new Result(null, "", "CPU time is measured on Linux only")
            : new Result(Stats.PairedRatio(cpu, baseCpu) / share, "x", "");
    }

    /// <summary>Median over the rounds of wall(--threads 1) / wall(2 threads).</summary>
    private static Result Speedup(PairedGroup? group, string build) => Over(group, $"{build}-wide1", $"{build}-wide2");

    /// <summary>Median over the rounds of wall(<paramref name="slow"/>) / wall(<paramref name="fast"/>).</summary>
    private static Result Over(PairedGroup? group, string slow, string fast)
    {
        if (Missing(group, group?.Frames ?? 0, [slow, fast]) is string why)
        {
            return new Result(null, "", why);
        }

        return new Result(Stats.PairedRatio(group!.Find(slow)!.Wall, group.Find(fast)!.Wall), "x", "");
    }

    /// <summary>Wall per number written of <paramref name="key"/> over <paramref name="yardstick"/>'s: the wall ratio times the yardstick's numbers over the row's.</summary>
    private static Result PerValue(PairedGroup? group, string key, string yardstick)
    {
        if (Missing(group, Large, [key, yardstick]) is string why)
        {
            return new Result(null, "", why);
        }

        Variant row = group!.Find(key)!, baseline = group.Find(yardstick)!;
        return new Result(Stats.PairedRatio(row.Wall, baseline.Wall) * baseline.ValuesPerFrame / row.ValuesPerFrame, "x", "");
    }

    /// <summary>Why a value cannot be given, or null when the group and every row it needs were measured.</summary>
    private static string? Missing(PairedGroup? group, int frames, IEnumerable<string> keys)
    {
        if (group is null)
        {
            return Inv($"--frames has no {frames}");
        }

        string? key = keys.FirstOrDefault(k => group.Find(k) is null);
        Variant? row = key is null ? null : group.Variants.FirstOrDefault(v => v.Key == key);
        return key is null ? null
            : row is null ? (key == "native" ? "no native reference" : key.StartsWith("aot", StringComparison.Ordinal) ? "no AOT build" : Inv($"no {key} row"))
            : Inv($"{row.Name} failed");
    }

    private static bool Meets(double value, string goal)
    {
        double limit = double.Parse(goal.AsSpan(2), CultureInfo.InvariantCulture);
        return goal.StartsWith('≤') ? value <= limit : value >= limit;
    }

    private sealed record Result(double? Value, string Unit, string Missing);
}
