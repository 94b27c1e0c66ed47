using System.Runtime.Versioning;

namespace BvhAnimator.Tests;

/// <summary>
/// The library does not own the process: hosted in a program with a SIGTERM handler of its own (a game, a server
/// shutting down gracefully), the host decides what the signal does, and its writes after the signal succeed.
/// </summary>
[UnsupportedOSPlatform("windows")]
public sealed class LibraryHostTests : IDisposable
{
    private readonly string _dir = Directory.CreateTempSubdirectory("bvhanimator-host-").FullName;

    private static string HostDll => Path.Combine(AppContext.BaseDirectory, "BvhAnimator.LibraryHost.dll");

    public void Dispose() => Directory.Delete(_dir, recursive: true);

    [BashFact]
    public void WriteFile_HostCancelsSigterm_HostDecidesAndItsLastSaveSucceeds()
    {
        string input = TestPaths.DataFile("opencollar_kneel.bvh");
        string saves = Path.Combine(_dir, "saves");
        Directory.CreateDirectory(saves);

        // The host has written once (through the library's temporary-file path) before the signal comes.
        (int code, string stdout, string stderr) = CliProcess.Bash(
            $"cd '{_dir}'; dotnet '{HostDll}' '{input}' '{saves}' >out.txt 2>err.txt & pid=$!; "
            + "for i in $(seq 600); do grep -q ready out.txt && break; sleep 0.05; done; "
            + "kill -TERM $pid; wait $pid; echo rc=$?; cat out.txt err.txt");

        Assert.True(code == 0, stderr);
        Assert.Equal("rc=0\nready\nsaved\n", stdout);
        Assert.Equal(["first.bvh", "last.bvh", "last.npz"], Directory.GetFileSystemEntries(saves).Select(Path.GetFileName).Order(StringComparer.Ordinal));
        Assert.Equal(File.ReadAllBytes(Path.Combine(saves, "first.bvh")), File.ReadAllBytes(Path.Combine(saves, "last.bvh")));
    }
}
