using System.Globalization;
using System.Text;
using static BvhAnimator.Benchmarks.Report;

namespace BvhAnimator.Benchmarks;

/// <summary>The targets, each with the measured value of each CLI build and whether it is met.</summary>
internal static class Targets
{
    private const int Large = 100_000, Huge = 1_000_000;

    private static readonly (string Prefix, string Name)[] s_builds = [("jit", "CLI (JIT)"), ("aot", "CLI (AOT)")];

    public static string Render(IReadOnlyList<PairedGroup> groups)
    {
        StringBuilder text = new();
        text.AppendLine().AppendLine("## Targets").AppendLine()
            .AppendLine("The 1,000-frame target is the Native AOT build's; the others are the CLI's. Both builds are shown for every target; a ratio is the median of the per-round ratios.").AppendLine()
            .AppendLine("| Target | Build | Goal | Measured | Met |")
            .AppendLine("|---|---|--:|--:|---|");
        foreach ((string prefix, string name) in s_builds)
        {
            foreach ((string target, string goal, Result result) in Measure(groups, prefix))
            {
                string measured = result.Value is not double v ? Inv($"n/a ({result.Missing})")
                    : result.Unit == "x" ? Inv($"{v:F2}x") : Inv($"{v:F1}{result.Unit}");
                string met = result.Value is double m ? Meets(m, goal) ? "met" : "**not met**" : "n/a";
                text.AppendLine(Inv($"| {target} | {name} | {goal} | {measured} | {met} |"));
            }
        }

        return text.ToString();
    }

    private static IEnumerable<(string Target, string Goal, Result Result)> Measure(IReadOnlyList<PairedGroup> groups, string build)
    {
        PairedGroup? large = Process(groups, Large), huge = Process(groups, Huge), small = Process(groups, Groups.StartupFrames);
        yield return ("100,000 frames, csv wide, 2 threads: wall / native wall", "≤ 0.70", Ratio(large, Large, $"{build}-wide2", cpu: false));
        yield return ("100,000 frames, csv wide, --threads 1: CPU / native CPU", "≤ 1.00", Ratio(large, Large, $"{build}-wide1", cpu: true));
        yield return ("100,000 frames, csv long, 2 threads: wall / native wall", "≤ 1.20", Ratio(large, Large, $"{build}-long2", cpu: false));
        yield return ("1,000 frames, csv wide, 2 threads: wall / native wall", "≤ 1.50", Ratio(small, Groups.StartupFrames, $"{build}-wide2", cpu: false));
        yield return ("peak memory, 100,000 frames (largest of the CLI rows)", "≤ 64", Peak(large, Large, build));
        yield return ("peak memory, 1,000,000 frames (largest of the CLI rows)", "≤ 64", Peak(huge, Huge, build));
        yield return ("speed-up, 2 threads over 1 (100,000 frames, csv wide, wall)", "≥ 1.80", Speedup(large, build));
    }

    private static PairedGroup? Process(IReadOnlyList<PairedGroup> groups, int frames) =>
        groups.FirstOrDefault(g => g.Kind == GroupKind.Process && g.Frames == frames);

    private static Result Ratio(PairedGroup? group, int frames, string key, bool cpu)
    {
        if (Missing(group, frames, [key, "native"]) is string why)
        {
            return new Result(null, "", why);
        }

        double? ratio = group!.Ratio(group.Find(key)!, cpu);
        return new Result(ratio, "x", ratio is null ? "CPU time is measured on Linux only" : "");
    }

    private static Result Peak(PairedGroup? group, int frames, string build)
    {
        string[] keys = [.. Groups.CliRows.Select(r => $"{build}-{r.Key}")];
        if (Missing(group, frames, keys) is string why)
        {
            return new Result(null, "", why);
        }

        long?[] peaks = [.. keys.Select(k => group!.Find(k)!.PeakBytes)];
        return peaks.All(p => p is not null)
            ? new Result(peaks.Max()!.Value / 1048576.0, " MiB", "")
            : new Result(null, "", "peak memory is measured on Linux only");
    }

    /// <summary>Median over the rounds of wall(--threads 1) / wall(2 threads).</summary>
    private static Result Speedup(PairedGroup? group, string build)
    {
        if (Missing(group, Large, [$"{build}-wide1", $"{build}-wide2"]) is string why)
        {
            return new Result(null, "", why);
        }

        return new Result(Stats.PairedRatio(group!.Find($"{build}-wide1")!.Wall, group.Find($"{build}-wide2")!.Wall), "x", "");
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
