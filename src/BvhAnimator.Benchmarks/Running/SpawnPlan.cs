using System.Collections;
using System.Runtime.InteropServices;

namespace BvhAnimator.Benchmarks;

/// <summary>
/// Everything posix_spawnp needs, marshalled before the clock starts: argv and envp (this process's environment), standard
/// input from /dev/null, standard output and error to files, default signal dispositions and an empty signal mask
/// (like <see cref="System.Diagnostics.Process"/>, which resets the SIGPIPE that .NET ignores).
/// </summary>
internal sealed class SpawnPlan : IDisposable
{
    private readonly string _file;
    private readonly nint[] _argv;
    private readonly nint[] _envp;
    private readonly nint _actions = Marshal.AllocHGlobal(LibC.OpaqueSize);
    private readonly nint _attributes = Marshal.AllocHGlobal(LibC.OpaqueSize);
    private readonly nint _defaultSignals = Marshal.AllocHGlobal(LibC.OpaqueSize);
    private readonly nint _signalMask = Marshal.AllocHGlobal(LibC.OpaqueSize);

    public SpawnPlan(string file, IReadOnlyList<string> arguments, string standardOutput, string standardError)
    {
        _file = file;
        _argv = NullTerminated([file, .. arguments]);
        _envp = NullTerminated(Environment.GetEnvironmentVariables().Cast<DictionaryEntry>().Select(e => $"{e.Key}={e.Value}"));
        const int mode = 0x1A4; // 0644
        Check(LibC.FileActionsInit(_actions), "posix_spawn_file_actions_init");
        Check(LibC.FileActionsAddOpen(_actions, 0, "/dev/null", LibC.ReadOnly, 0), "posix_spawn_file_actions_addopen");
        Check(LibC.FileActionsAddOpen(_actions, 1, standardOutput, LibC.WriteOnly | LibC.Create | LibC.Truncate, mode), "posix_spawn_file_actions_addopen");
        Check(LibC.FileActionsAddOpen(_actions, 2, standardError, LibC.WriteOnly | LibC.Create | LibC.Truncate, mode), "posix_spawn_file_actions_addopen");
        Check(LibC.AttributesInit(_attributes), "posix_spawnattr_init");
        Check(LibC.SignalSetFill(_defaultSignals), "sigfillset");
        Check(LibC.SignalSetEmpty(_signalMask), "sigemptyset");
        Check(LibC.AttributesSetSignalDefault(_attributes, _defaultSignals), "posix_spawnattr_setsigdefault");
        Check(LibC.AttributesSetSignalMask(_attributes, _signalMask), "posix_spawnattr_setsigmask");
        Check(LibC.AttributesSetFlags(_attributes, LibC.SetSignalDefault | LibC.SetSignalMask), "posix_spawnattr_setflags");
    }

    /// <summary>Starts the child (looked up on PATH when the file name has no slash); its process id.</summary>
    public int Start()
    {
        Check(LibC.PosixSpawnP(out int pid, _file, _actions, _attributes, _argv, _envp), $"posix_spawnp {_file}");
        return pid;
    }

    public void Dispose()
    {
        LibC.FileActionsDestroy(_actions);
        LibC.AttributesDestroy(_attributes);
        foreach (nint block in (ReadOnlySpan<nint>)[_actions, _attributes, _defaultSignals, _signalMask])
        {
            Marshal.FreeHGlobal(block);
        }

        foreach (nint text in (ReadOnlySpan<nint>)[.. _argv, .. _envp])
        {
            Marshal.FreeCoTaskMem(text); // a no-op for the null terminators
        }
    }

    private static nint[] NullTerminated(IEnumerable<string> strings) => [.. strings.Select(Marshal.StringToCoTaskMemUTF8), 0];

    /// <summary>posix_spawn and its helpers return the error number instead of setting errno.</summary>
    private static void Check(int error, string what)
    {
        if (error != 0)
        {
            throw new IOException($"{what}: {Marshal.GetPInvokeErrorMessage(error)}");
        }
    }
}
