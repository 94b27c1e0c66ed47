namespace BvhAnimator.Benchmarks;

/// <summary>The single-threaded Rust yardstick (../shared/bench/native_reference.rs), built once with rustc.</summary>
internal static class NativeReference
{
    /// <summary>The binary: <paramref name="given"/>, or a fresh rustc build in the work folder; null (with the reason) when unavailable.</summary>
    public static string? Locate(string? given, string repositoryRoot, string workFolder, out string reason)
    {
        reason = "";
        if (given is not null)
        {
            return File.Exists(given) ? Path.GetFullPath(given) : Fail($"--native {given} does not exist", out reason);
        }

        string source = Path.GetFullPath(Path.Combine(repositoryRoot, "..", "shared", "bench", "native_reference.rs"));
        if (!File.Exists(source))
        {
            return Fail($"{source} not found", out reason);
        }

        string? rustc = FindOnPath("rustc");
        if (rustc is null)
        {
            return Fail("rustc is not on PATH", out reason);
        }

        string binary = Path.Combine(workFolder, "native_reference");
        if (File.Exists(binary) && File.GetLastWriteTimeUtc(binary) >= File.GetLastWriteTimeUtc(source))
        {
            Report.Progress($"native reference: reusing {binary}");
            return binary;
        }

        Report.Progress($"native reference: building {binary} with {rustc}");
        ProcessResult build = ProcessRunner.Run(rustc,
            ["--edition", "2021", "-C", "opt-level=3", "-C", "codegen-units=1", "-C", "panic=abort", source, "-o", binary], workFolder);
        return build.ExitCode == 0 ? binary : Fail($"rustc failed ({build.ExitCode}): {build.FirstErrorLine}", out reason);
    }

    public static string[] CsvArguments(string input, string output) => ["csv", input, "--stream", "--fmt", "fixed5", "--out", output];

    private static string? Fail(string message, out string reason)
    {
        reason = message;
        return null;
    }

    private static string? FindOnPath(string name)
    {
        foreach (string folder in (Environment.GetEnvironmentVariable("PATH") ?? "").Split(Path.PathSeparator, StringSplitOptions.RemoveEmptyEntries))
        {
            string candidate = Path.Combine(folder, name);
            if (File.Exists(candidate))
            {
                return candidate;
            }
        }

        return null;
    }
}
