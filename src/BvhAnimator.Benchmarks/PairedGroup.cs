namespace BvhAnimator.Benchmarks;

/// <summary>
/// Measurements made side by side: each round runs every variant once, in order (A B C A B C ...), so that whatever else
/// loads the machine hits all of them alike; ratios are taken per round and their median reported.
/// </summary>
internal sealed class PairedGroup(GroupKind kind, string title, int frames, long inputBytes, IReadOnlyList<Variant> variants)
{
    public GroupKind Kind { get; } = kind;

    public string Title { get; } = title;

    public int Frames { get; } = frames;

    public long InputBytes { get; } = inputBytes;

    public IReadOnlyList<Variant> Variants { get; } = variants;

    /// <summary>What the ratio columns compare with, for their header.</summary>
    public string BaselineLabel { get; init; } = "native";

    public List<string> Notes { get; } = [];

    /// <summary>The input shape (the source file's name) this group measures.</summary>
    public string Shape { get; init; } = "";

    public Variant? Find(string key) => Variants.FirstOrDefault(v => v.Key == key && v.Measured);

    public void Run(int runs)
    {
        foreach (Variant variant in Variants.Where(v => v.PeakRun is not null))
        {
            Report.Progress($"{Title}: {variant.Name}: untimed run (peak memory, warm-up)");
            Sample sample = variant.PeakRun!();
            Record(variant, sample);
            variant.PeakBytes = sample.PeakBytes;
        }

        for (int round = 1; round <= runs; round++)
        {
            Report.Progress($"{Title}: round {round} of {runs}");
            foreach (Variant variant in Variants.Where(v => v.Failure is null))
            {
                Sample sample = variant.Run();
                if (Record(variant, sample))
                {
                    variant.Samples.Add(sample);
                }
            }
        }

        foreach (Variant variant in Variants)
        {
            Report.Progress(Report.Describe(this, variant));
        }
    }

    /// <summary>The ratio of a variant's per-round values to its baseline's, or null when either was not measured.</summary>
    public double? Ratio(Variant variant, bool cpu)
    {
        Variant? baseline = variant.Baseline is null ? null : Find(variant.Baseline);
        if (!variant.Measured || baseline is null)
        {
            return null;
        }

        IReadOnlyList<double>? mine = cpu ? variant.Cpu : variant.Wall, theirs = cpu ? baseline.Cpu : baseline.Wall;
        return mine is null || theirs is null ? null : Stats.PairedRatio(mine, theirs);
    }

    /// <summary>Keeps the first failure and the output size; deletes the output. False when the run failed.</summary>
    private static bool Record(Variant variant, Sample sample)
    {
        if (!sample.Succeeded)
        {
            variant.Fail(sample);
            Report.Progress($"{variant.Name}: failed, {variant.Failure}");
            return false;
        }

        variant.OutputBytes ??= variant.Command?.OutputBytes();
        variant.Command?.DeleteOutput();
        return true;
    }
}
