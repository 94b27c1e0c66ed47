namespace BvhAnimator.Benchmarks;

/// <summary>
/// Runs the measured child processes: through <see cref="LinuxChild"/> on Linux (wall, CPU and peak memory), through
/// <see cref="ProcessRunner"/> elsewhere (wall time only; CPU and memory are reported as n/a).
/// </summary>
internal sealed class ChildRunner(string workFolder)
{
    private readonly string _standardOutput = Path.Combine(workFolder, "child.stdout");
    private readonly string _standardError = Path.Combine(workFolder, "child.stderr");

    /// <summary>True where CPU time and peak memory are measured.</summary>
    public static bool MeasuresResources => OperatingSystem.IsLinux();

    /// <summary>How CPU time is measured, for the report.</summary>
    public static string CpuMethod => MeasuresResources
        ? "CPU s: user + system time of the child from wait4(2) on its own process id (children are spawned with posix_spawnp and reaped by the benchmark itself, one at a time), so it is that run's alone."
        : "CPU s: n/a (measured on Linux only).";

    /// <summary>How peak memory is measured, for the report.</summary>
    public static string PeakMethod => MeasuresResources
        ? "Peak MiB: ru_maxrss (the kernel's peak resident set) of one extra, untimed run per row, which also warms the caches. That run is forked by /bin/sh in the background and adopted by the benchmark (PR_SET_CHILD_SUBREAPER) before it is reaped with wait4: a child spawned straight from the benchmark would report at least the benchmark's own peak, as exec keeps the parent's high-water mark. The floor is the shell's resident set at fork, about 1 MiB."
        : "Peak MiB: n/a (measured on Linux only).";

    /// <summary>Call once, after the builds and before the first <see cref="Peak"/>.</summary>
    public static void Prepare()
    {
        if (MeasuresResources)
        {
            LinuxChild.BecomeSubreaper();
        }
    }

    /// <summary>A timed run.</summary>
    public Sample Timed(Command command)
    {
        command.DeleteOutput();
        if (MeasuresResources)
        {
            return LinuxChild.Run(command, _standardOutput, _standardError);
        }

        ProcessResult result = ProcessRunner.Run(command.FileName, command.Arguments);
        return result.ExitCode == 0 ? new Sample(result.Seconds, null, null, 0, "") : Sample.Failure(result.ExitCode, result.FirstErrorLine);
    }

    /// <summary>An untimed run for the peak memory (a warm-up where that is not measured).</summary>
    public Sample Peak(Command command)
    {
        command.DeleteOutput();
        if (MeasuresResources)
        {
            return LinuxChild.RunAdopted(command, _standardOutput, _standardError);
        }

        Sample sample = Timed(command);
        return sample with { WallSeconds = 0 };
    }
}
