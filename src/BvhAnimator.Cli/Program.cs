using BvhAnimator.Cli;
using Microsoft.Win32.SafeHandles;

// On Unix, write to file descriptor 1 directly: Console's stream ignores EPIPE, so a closed pipe
// ("| head -1") would go unnoticed and the whole file would still be processed.
using Stream stdin = Console.OpenStandardInput();
using Stream stdout = OperatingSystem.IsWindows()
    ? Console.OpenStandardOutput()
    : new FileStream(new SafeFileHandle(1, ownsHandle: false), FileAccess.Write, bufferSize: 0);
return CliApp.Run(args, stdin, stdout, Console.Error);
