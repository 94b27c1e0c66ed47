using System.Runtime.InteropServices;
using BvhAnimator.IO;

namespace BvhAnimator.Cli;

/// <summary>
/// The program's signal policy (the library has none). SIGINT, SIGTERM and SIGHUP delete the outputs' temporary
/// files (<see cref="TemporaryOutputFiles.Abandon"/>) and the runtime's own per-process files in <c>TMPDIR</c>
/// (<c>clr-debug-pipe-PID-*</c>, <c>dotnet-diagnostic-PID-*</c>, which a JIT build's runtime makes unless
/// <c>DOTNET_EnableDiagnostics=0</c> and which a process ended by a signal leaves behind), then let the
/// signal's default action end the process (exit status 128+n). SIGXFSZ (a file-size limit, <c>ulimit -f</c>)
/// is ignored, so that the write fails with EFBIG and the temporary file goes like on any other write error.
/// </summary>
internal static class ProcessSignals
{
    /// <summary>SIGXFSZ's number on Linux, macOS and the BSDs (<see cref="PosixSignal"/> has no name for it).</summary>
    private const int SigXfsz = 25;

    /// <summary>Installs the policy for the life of the process; the registrations returned keep it installed.</summary>
    public static IReadOnlyList<IDisposable> Install()
    {
        if (OperatingSystem.IsWindows() || OperatingSystem.IsBrowser())
        {
            return [];
        }

        var registrations = new List<IDisposable>();
        foreach (PosixSignal signal in (ReadOnlySpan<PosixSignal>)[PosixSignal.SIGINT, PosixSignal.SIGTERM, PosixSignal.SIGHUP])
        {
            registrations.Add(PosixSignalRegistration.Create(signal, OnEndingSignal));
        }

        if (OperatingSystem.IsLinux() || OperatingSystem.IsMacOS() || OperatingSystem.IsFreeBSD())
        {
            registrations.Add(PosixSignalRegistration.Create((PosixSignal)SigXfsz, context => context.Cancel = true));
        }

        return registrations;
    }

    private static void OnEndingSignal(PosixSignalContext context)
    {
        TemporaryOutputFiles.Abandon();
        DeleteRuntimeFiles();

        // context.Cancel stays false: the runtime then carries out the signal's default action.
    }

    /// <summary>The runtime's diagnostics pipes and socket of this process, which its normal exit would remove.</summary>
    private static void DeleteRuntimeFiles()
    {
        string folder = Path.GetTempPath();
        int pid = Environment.ProcessId;
        foreach (string prefix in (ReadOnlySpan<string>)[$"clr-debug-pipe-{pid}-", $"dotnet-diagnostic-{pid}-"])
        {
            try
            {
                foreach (string path in Directory.EnumerateFiles(folder, prefix + "*"))
                {
                    File.Delete(path);
                }
            }
            catch (Exception e) when (e is IOException or UnauthorizedAccessException)
            {
                // Best effort: the process is ending, and nothing else can be done about it.
            }
        }
    }
}
