using System.Runtime.InteropServices;

namespace BvhAnimator.Internal;

/// <summary>
/// The process's live temporary output files. On SIGINT, SIGTERM or SIGHUP they are deleted, and the
/// signal's default action then ends the process as it would have without them (exit status 128+n).
/// SIGXFSZ (a file-size limit, <c>ulimit -f</c>) is ignored, so that the write fails with EFBIG and the
/// temporary file is deleted like on any other write error, instead of the signal killing the process.
/// </summary>
internal static class TemporaryFiles
{
    private static readonly object s_lock = new(); // not System.Threading.Lock: the library also targets .NET 8
    private static readonly HashSet<string> s_live = new(StringComparer.Ordinal);
    private static readonly List<PosixSignalRegistration> s_registrations = [];
    private static bool s_ending;

    /// <summary>SIGXFSZ's number on Linux, macOS and the BSDs (<see cref="PosixSignal"/> has no name for it).</summary>
    private const int SigXfsz = 25;

    /// <summary>Records <paramref name="path"/> as live; false when a signal is ending the process (create nothing then).</summary>
    public static bool TryAdd(string path)
    {
        lock (s_lock)
        {
            if (s_ending)
            {
                return false;
            }

            if (s_registrations.Count == 0 && !OperatingSystem.IsWindows() && !OperatingSystem.IsBrowser())
            {
                foreach (PosixSignal signal in (ReadOnlySpan<PosixSignal>)[PosixSignal.SIGINT, PosixSignal.SIGTERM, PosixSignal.SIGHUP])
                {
                    s_registrations.Add(PosixSignalRegistration.Create(signal, OnSignal));
                }

                if (OperatingSystem.IsLinux() || OperatingSystem.IsMacOS() || OperatingSystem.IsFreeBSD())
                {
                    s_registrations.Add(PosixSignalRegistration.Create((PosixSignal)SigXfsz, context => context.Cancel = true));
                }
            }

            s_live.Add(path);
            return true;
        }
    }

    /// <summary>
    /// Runs <paramref name="commit"/> (the rename that makes the file final) and forgets <paramref name="path"/>,
    /// unless a signal is ending the process: then the file is already gone and nothing is renamed.
    /// </summary>
    public static bool TryCommit(string path, Action commit)
    {
        lock (s_lock)
        {
            if (s_ending)
            {
                return false;
            }

            commit();
            s_live.Remove(path);
            return true;
        }
    }

    /// <summary>Deletes <paramref name="path"/> (best effort) and forgets it.</summary>
    public static void Delete(string path)
    {
        lock (s_lock)
        {
            TryDelete(path);
            s_live.Remove(path);
        }
    }

    private static void OnSignal(PosixSignalContext context)
    {
        lock (s_lock)
        {
            s_ending = true;
            foreach (string path in s_live)
            {
                TryDelete(path);
            }

            s_live.Clear();
        }

        // context.Cancel stays false: the runtime then carries out the signal's default action.
    }

    private static void TryDelete(string path)
    {
        try
        {
            File.Delete(path);
        }
        catch (IOException)
        {
            // Best effort: nothing else can be done about a file that cannot be deleted.
        }
        catch (UnauthorizedAccessException)
        {
            // As above.
        }
    }
}
