using System.Diagnostics;
using System.Diagnostics.CodeAnalysis;
using System.Globalization;
using System.Runtime.InteropServices;

namespace BvhAnimator.Benchmarks;

/// <summary>
/// Child processes on Linux, spawned with posix_spawnp and reaped with wait4, which returns the child's own CPU time.
/// <para>
/// Peak memory needs a detour: the ru_maxrss that wait4 returns for a child spawned from this process starts at this
/// process's own high-water mark, because posix_spawn (vfork) and fork children both take over their parent's memory
/// until exec, and exec records it. So the peak comes from an extra, untimed run started by /bin/sh in the background:
/// the child is forked from a ~1 MiB shell, the shell exits, and the child is adopted by this process (a child
/// subreaper), which reaps it with wait4 and reads its ru_maxrss, the kernel's own peak of the child's resident set.
/// </para>
/// </summary>
internal static class LinuxChild
{
    private const string BackgroundScript = "o=$1; e=$2; shift 2; \"$@\" </dev/null >\"$o\" 2>\"$e\" & echo $!";

    /// <summary>Makes orphaned descendants children of this process (needed by <see cref="RunAdopted"/>).</summary>
    public static void BecomeSubreaper()
    {
        if (LibC.Prctl(LibC.SetChildSubreaper, 1, 0, 0, 0) != 0)
        {
            throw new InvalidOperationException($"prctl(PR_SET_CHILD_SUBREAPER): {Marshal.GetPInvokeErrorMessage(Marshal.GetLastPInvokeError())}");
        }
    }

    /// <summary>A timed run: wall time from spawn to reap, CPU time from wait4; no peak (see the class remarks).</summary>
    public static Sample Run(Command command, string standardOutput, string standardError)
    {
        using SpawnPlan plan = new(command.FileName, command.Arguments, standardOutput, standardError);
        long start = Stopwatch.GetTimestamp();
        if (!TryStart(plan, out int pid, out Sample? failure))
        {
            return failure;
        }

        (int status, long[] usage) = Reap(pid);
        double wall = Stopwatch.GetElapsedTime(start).TotalSeconds;
        return Result(status, usage, wall, peak: false, standardError);
    }

    /// <summary>An untimed run for the peak: the child is forked by /bin/sh in the background and adopted by this process.</summary>
    public static Sample RunAdopted(Command command, string standardOutput, string standardError)
    {
        string shellOutput = standardOutput + ".pid";
        using (SpawnPlan shell = new("/bin/sh", ["-c", BackgroundScript, "sh", standardOutput, standardError, command.FileName, .. command.Arguments], shellOutput, standardError + ".sh"))
        {
            if (!TryStart(shell, out int shellPid, out Sample? failure))
            {
                return failure;
            }

            (int shellStatus, _) = Reap(shellPid);
            if (ExitCode(shellStatus) != 0)
            {
                return Sample.Failure(ExitCode(shellStatus), $"/bin/sh failed: {FirstLine(standardError + ".sh")}");
            }
        }

        if (!int.TryParse(File.ReadAllText(shellOutput).Trim(), NumberStyles.None, CultureInfo.InvariantCulture, out int pid))
        {
            return Sample.Failure(1, $"/bin/sh printed no process id: {FirstLine(standardError + ".sh")}");
        }

        (int status, long[] usage) = Reap(pid); // the shell has exited, so the child is ours by now
        return Result(status, usage, wall: 0, peak: true, standardError);
    }

    /// <summary>Starts the plan; a failure to spawn (no such program, not executable) fails the row, as exit code 127.</summary>
    private static bool TryStart(SpawnPlan plan, out int pid, [NotNullWhen(false)] out Sample? failure)
    {
        try
        {
            pid = plan.Start();
            failure = null;
            return true;
        }
        catch (IOException e)
        {
            pid = 0;
            failure = Sample.Failure(127, e.Message);
            return false;
        }
    }

    private static (int Status, long[] Usage) Reap(int pid)
    {
        long[] usage = new long[LibC.RusageLongs];
        while (true)
        {
            if (LibC.Wait4(pid, out int status, 0, usage) == pid)
            {
                return (status, usage);
            }

            int error = Marshal.GetLastPInvokeError();
            if (error != LibC.Interrupted)
            {
                throw new InvalidOperationException($"wait4({pid}): {Marshal.GetPInvokeErrorMessage(error)}");
            }
        }
    }

    private static Sample Result(int status, long[] usage, double wall, bool peak, string standardError)
    {
        int exitCode = ExitCode(status);
        if (exitCode != 0)
        {
            return Sample.Failure(exitCode, FirstLine(standardError));
        }

        double cpu = usage[0] + (usage[1] / 1e6) + usage[2] + (usage[3] / 1e6);
        return new Sample(wall, cpu, peak ? usage[4] * 1024 : null, 0, "");
    }

    /// <summary>The exit code, or 128 + the signal number when a signal ended the child (as shells report it).</summary>
    private static int ExitCode(int status) => (status & 0x7F) == 0 ? (status >> 8) & 0xFF : 128 + (status & 0x7F);

    private static string FirstLine(string path) =>
        File.Exists(path) ? File.ReadLines(path).Select(l => l.Trim()).FirstOrDefault(l => l.Length > 0) ?? "" : "";
}
