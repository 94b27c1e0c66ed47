using System.Runtime.InteropServices;

namespace BvhAnimator.Benchmarks;

/// <summary>
/// The programs under test: the CLI on the JIT (a Release build run with dotnet), its Native AOT build and the native
/// reference; either of the last two is null when unavailable, with the reason in its note.
/// </summary>
internal sealed record Programs(string Cli, string? Aot, string AotNote, string? Native, string NativeNote)
{
    /// <summary>Builds what is not given: the native binary in <paramref name="work"/> (reused while newer than its source), the AOT build in <paramref name="scratch"/>.</summary>
    public static Programs Prepare(Options options, string root, string work, string scratch)
    {
        string cli = options.Cli is null ? BuildCli(root) : Path.GetFullPath(options.Cli);
        string? aot = LocateAot(options, root, scratch, Path.GetFileNameWithoutExtension(cli), out string aotNote);
        Report.Progress(aot is null ? $"Native AOT build skipped: {aotNote}" : $"Native AOT build: {aot}");
        string? native = NativeReference.Locate(options.Native, root, work, out string nativeNote);
        Report.Progress(native is null ? $"native reference skipped: {nativeNote}" : $"native reference: {native}");
        return new Programs(cli, aot, aot is null ? $"skipped ({aotNote})" : aotNote, native, native is null ? $"skipped ({nativeNote})" : native);
    }

    private static string BuildCli(string root)
    {
        Report.Progress("building src/BvhAnimator.Cli (Release)");
        ProcessResult build = ProcessRunner.Run("dotnet", ["build", "src/BvhAnimator.Cli", "-c", "Release", "-target:Build", "-getProperty:TargetPath"], root);
        string[] lines = build.StandardOutput.Split('\n', StringSplitOptions.RemoveEmptyEntries | StringSplitOptions.TrimEntries);
        if (build.ExitCode != 0 || lines.Length == 0 || !File.Exists(lines[^1]))
        {
            throw new InvalidOperationException($"building the CLI failed (exit {build.ExitCode}); pass --cli PATH or retry:\n{build.StandardOutput}{build.StandardError}");
        }

        return lines[^1];
    }

    /// <summary>The AOT binary: --aot PATH, or a fresh dotnet publish -p:PublishAot=true into SCRATCH/aot; null with the reason.</summary>
    private static string? LocateAot(Options options, string root, string scratch, string assemblyName, out string note)
    {
        if (options.NoAot)
        {
            note = "--no-aot";
            return null;
        }

        if (options.Aot is not null)
        {
            note = Path.GetFullPath(options.Aot) + " (--aot)";
            return File.Exists(options.Aot) ? Path.GetFullPath(options.Aot) : Fail($"--aot {options.Aot} does not exist", out note);
        }

        string folder = Path.Combine(scratch, "aot");
        string[] arguments = ["publish", "src/BvhAnimator.Cli", "-c", "Release", "-r", RuntimeInformation.RuntimeIdentifier, "-p:PublishAot=true", "-o", folder];
        Report.Progress($"publishing the Native AOT build: dotnet {string.Join(' ', arguments)}");
        ProcessResult publish = ProcessRunner.Run("dotnet", arguments, root);
        string binary = Path.Combine(folder, assemblyName + (OperatingSystem.IsWindows() ? ".exe" : ""));
        if (publish.ExitCode != 0 || !File.Exists(binary))
        {
            string reason = FirstError(publish.StandardOutput + publish.StandardError);
            return Fail($"dotnet publish -p:PublishAot=true failed (exit {publish.ExitCode}): {reason}", out note);
        }

        note = Report.Inv($"{binary} (dotnet {string.Join(' ', arguments)}, {publish.Seconds:F0} s)");
        return binary;
    }

    /// <summary>The first MSBuild error line (MSBuild prints them on standard output), else the last line.</summary>
    private static string FirstError(string text)
    {
        string[] lines = text.Split('\n', StringSplitOptions.RemoveEmptyEntries | StringSplitOptions.TrimEntries);
        return lines.FirstOrDefault(l => l.Contains("error", StringComparison.OrdinalIgnoreCase)) ?? lines.LastOrDefault() ?? "no output";
    }

    private static string? Fail(string message, out string note)
    {
        note = message;
        return null;
    }
}
