namespace BvhAnimator.Benchmarks;

/// <summary>
/// One row of a <see cref="PairedGroup"/>: what runs once per round (<see cref="Run"/>), optionally an untimed run first
/// for the peak memory (<see cref="PeakRun"/>), and what it is compared with (<see cref="Baseline"/>, another row's key).
/// </summary>
internal sealed class Variant(string key, string name, Func<Sample> run)
{
    public string Key { get; } = key;

    public string Name { get; } = name;

    public Func<Sample> Run { get; } = run;

    public Func<Sample>? PeakRun { get; init; }

    /// <summary>The child's command line, when it is one: for the output size and the report.</summary>
    public Command? Command { get; init; }

    public string? Baseline { get; init; }

    /// <summary>False for a row that does not read the group's input (the empty app): no input throughput.</summary>
    public bool ReadsInput { get; init; } = true;

    /// <summary>Numbers written per frame (coordinates, quaternion or matrix components), for the per-value comparison of text outputs; 0 when not compared.</summary>
    public long ValuesPerFrame { get; init; }

    /// <summary>Positions per frame, for joint-frames per second (0: not computed).</summary>
    public int Nodes { get; init; }

    /// <summary>One sample per round, in round order, while <see cref="Failure"/> is null.</summary>
    public List<Sample> Samples { get; } = [];

    public long? PeakBytes { get; set; }

    public long? OutputBytes { get; set; }

    public string? Failure { get; private set; }

    public bool Measured => Failure is null && Samples.Count > 0;

    public IReadOnlyList<double> Wall => [.. Samples.Select(s => s.WallSeconds)];

    /// <summary>CPU seconds per round, or null when any round lacks them.</summary>
    public IReadOnlyList<double>? Cpu => Samples.All(s => s.CpuSeconds is not null) ? [.. Samples.Select(s => s.CpuSeconds!.Value)] : null;

    public void Fail(Sample sample)
    {
        Failure = $"exit code {sample.ExitCode}: {sample.Error}";
        Samples.Clear();
    }
}
