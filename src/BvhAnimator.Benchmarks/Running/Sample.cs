namespace BvhAnimator.Benchmarks;

/// <summary>
/// One run: wall seconds, CPU seconds (user + system; null where not measured), peak resident bytes (null where not
/// measured), exit code and the first line of standard error when it failed.
/// </summary>
internal sealed record Sample(double WallSeconds, double? CpuSeconds, long? PeakBytes, int ExitCode, string Error)
{
    public bool Succeeded => ExitCode == 0;

    public static Sample Failure(int exitCode, string error) => new(0, null, null, exitCode, error);
}
