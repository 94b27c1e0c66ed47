namespace BvhAnimator.Benchmarks;

/// <summary>Small statistics helpers.</summary>
internal static class Stats
{
    public static double Median(IEnumerable<double> values)
    {
        double[] sorted = [.. values.Order()];
        if (sorted.Length == 0)
        {
            throw new InvalidOperationException("the median of no values");
        }

        int middle = sorted.Length / 2;
        return sorted.Length % 2 == 1 ? sorted[middle] : (sorted[middle - 1] + sorted[middle]) / 2;
    }

    /// <summary>The median of the per-round ratios a[i] / b[i]: paired runs, so that noise common to a round cancels.</summary>
    public static double PairedRatio(IReadOnlyList<double> a, IReadOnlyList<double> b)
    {
        if (a.Count != b.Count)
        {
            throw new InvalidOperationException($"unpaired samples ({a.Count} and {b.Count})");
        }

        return Median(a.Zip(b, (x, y) => x / y));
    }
}
