using System.Runtime.InteropServices;

namespace BvhAnimator.Benchmarks;

/// <summary>The few Linux libc calls the benchmark needs to spawn a child and collect its resource usage itself.</summary>
internal static partial class LibC
{
    /// <summary>Linux open(2) flags (the generic values, x64 and arm64 alike) and errno values.</summary>
    public const int ReadOnly = 0, WriteOnly = 1, Create = 0x40, Truncate = 0x200, Interrupted = 4;

    /// <summary>posix_spawnattr flags: reset the listed signals to default, set the signal mask.</summary>
    public const short SetSignalDefault = 0x04, SetSignalMask = 0x08;

    /// <summary>prctl(PR_SET_CHILD_SUBREAPER): orphaned descendants are re-parented to this process.</summary>
    public const int SetChildSubreaper = 36;

    /// <summary>Bytes reserved for posix_spawn_file_actions_t (80 in glibc and musl), posix_spawnattr_t (336) and sigset_t (128).</summary>
    public const int OpaqueSize = 512;

    /// <summary>struct rusage as 18 longs on 64-bit Linux: ru_utime (s, µs), ru_stime (s, µs), ru_maxrss (KiB), then 13 counters.</summary>
    public const int RusageLongs = 18;

    [LibraryImport("libc", EntryPoint = "posix_spawnp", StringMarshalling = StringMarshalling.Utf8)]
    public static partial int PosixSpawnP(out int pid, string file, nint fileActions, nint attributes, nint[] argv, nint[] envp);

    [LibraryImport("libc", EntryPoint = "posix_spawn_file_actions_init")]
    public static partial int FileActionsInit(nint actions);

    [LibraryImport("libc", EntryPoint = "posix_spawn_file_actions_addopen", StringMarshalling = StringMarshalling.Utf8)]
    public static partial int FileActionsAddOpen(nint actions, int descriptor, string path, int flags, int mode);

    [LibraryImport("libc", EntryPoint = "posix_spawn_file_actions_destroy")]
    public static partial int FileActionsDestroy(nint actions);

    [LibraryImport("libc", EntryPoint = "posix_spawnattr_init")]
    public static partial int AttributesInit(nint attributes);

    [LibraryImport("libc", EntryPoint = "posix_spawnattr_setflags")]
    public static partial int AttributesSetFlags(nint attributes, short flags);

    [LibraryImport("libc", EntryPoint = "posix_spawnattr_setsigdefault")]
    public static partial int AttributesSetSignalDefault(nint attributes, nint signals);

    [LibraryImport("libc", EntryPoint = "posix_spawnattr_setsigmask")]
    public static partial int AttributesSetSignalMask(nint attributes, nint signals);

    [LibraryImport("libc", EntryPoint = "posix_spawnattr_destroy")]
    public static partial int AttributesDestroy(nint attributes);

    [LibraryImport("libc", EntryPoint = "sigfillset")]
    public static partial int SignalSetFill(nint signals);

    [LibraryImport("libc", EntryPoint = "sigemptyset")]
    public static partial int SignalSetEmpty(nint signals);

    /// <summary>wait4(2): reaps one child and returns its own resource usage (and that of the children it waited for).</summary>
    [LibraryImport("libc", EntryPoint = "wait4", SetLastError = true)]
    public static partial int Wait4(int pid, out int status, int options, [Out] long[] usage);

    /// <summary>getrusage(RUSAGE_SELF): this process's CPU time to the microsecond (/proc/self/stat counts 10 ms ticks).</summary>
    [LibraryImport("libc", EntryPoint = "getrusage", SetLastError = true)]
    public static partial int GetRusage(int who, [Out] long[] usage);

    [LibraryImport("libc", EntryPoint = "link", SetLastError = true, StringMarshalling = StringMarshalling.Utf8)]
    public static partial int Link(string existing, string created);

    [LibraryImport("libc", EntryPoint = "prctl", SetLastError = true)]
    public static partial int Prctl(int option, nuint argument2, nuint argument3, nuint argument4, nuint argument5);
}
