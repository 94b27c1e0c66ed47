using System.Runtime.InteropServices;
using BvhAnimator;
using BvhAnimator.Numpy;

// A host with a graceful shutdown: its own SIGTERM handler cancels the signal's default action, and the host
// then saves once more before it exits. Usage: BvhAnimator.LibraryHost IN.bvh FOLDER. It writes FOLDER/first.bvh,
// prints "ready", waits (at most 30 s) for SIGTERM, writes FOLDER/last.bvh and FOLDER/last.npz, prints
// "saved" and exits 0; exit 3 when no SIGTERM came, 4 when a write failed (its message on stderr).
using var shutdown = new ManualResetEventSlim();
using var term = PosixSignalRegistration.Create(PosixSignal.SIGTERM, context =>
{
    context.Cancel = true;
    shutdown.Set();
});

BvhData take = BvhParser.ParseFile(args[0]);
string folder = args[1];
try
{
    BvhWriter.WriteFile(take, Path.Combine(folder, "first.bvh"));
    Console.WriteLine("ready");
    if (!shutdown.Wait(TimeSpan.FromSeconds(30)))
    {
        return 3;
    }

    BvhWriter.WriteFile(take, Path.Combine(folder, "last.bvh"));
    FrameWriter.WriteFile(FrameSource.FromData(take), Path.Combine(folder, "last.npz"), new NumpyWriteOptions { Archive = true });
    Console.WriteLine("saved");
    return 0;
}
catch (IOException e)
{
    Console.Error.WriteLine(e.Message);
    return 4;
}
