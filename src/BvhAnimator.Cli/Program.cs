using BvhAnimator.Cli;
using Microsoft.Win32.SafeHandles;

IReadOnlyList<IDisposable> signals = ProcessSignals.Install();
using Stream stdin = Console.OpenStandardInput();
using Stream stdout = OpenStandardOutput();
ExitCode status = CliApp.Run(args, stdin, stdout, Console.Error);
GC.KeepAlive(signals);
return (int)status;

// When standard output is a pipe on Unix, write to file descriptor 1 directly: Console's stream
// ignores EPIPE, so a closed pipe ("| head -1") would go unnoticed and the whole file would still be
// processed. A regular file (seekable, maybe shared with other commands' output) keeps Console's
// stream, which writes at the file's shared offset.
static Stream OpenStandardOutput()
{
    if (!OperatingSystem.IsWindows())
    {
        var handle = new SafeFileHandle(1, ownsHandle: false);
        var direct = new FileStream(handle, FileAccess.Write, bufferSize: 0);
        if (!direct.CanSeek)
        {
            return direct;
        }

        direct.Dispose();
    }

    return Console.OpenStandardOutput();
}
