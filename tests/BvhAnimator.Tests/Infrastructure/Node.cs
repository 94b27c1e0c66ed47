using System.Diagnostics;

namespace BvhAnimator.Tests;

/// <summary>Node.js found on this machine, used to check the HTML player's script with <c>node --check</c>.</summary>
internal static class Node
{
    private static readonly string[] s_names = OperatingSystem.IsWindows() ? ["node.exe"] : ["node", "nodejs"];

    private static readonly Lazy<string?> s_executable = new(Find);

    /// <summary>The executable, or null when there is none.</summary>
    public static string? Executable => s_executable.Value;

    /// <summary>Why the Node tests are skipped, or null when they run.</summary>
    public static string? WhyNoNode => Executable is null
        ? $"no Node.js: none of {string.Join(", ", s_names)} is on PATH; install nodejs or set BVHANIMATOR_NODE to check the player's script"
        : null;

    /// <summary>Runs <c>node --check</c> on a script file: a syntax check that runs nothing.</summary>
    /// <returns>The exit code and what node printed.</returns>
    public static (int ExitCode, string Output) Check(string scriptPath)
    {
        var start = new ProcessStartInfo(Executable ?? throw new InvalidOperationException(WhyNoNode))
        {
            RedirectStandardOutput = true,
            RedirectStandardError = true,
            UseShellExecute = false,
        };
        start.ArgumentList.Add("--check");
        start.ArgumentList.Add(scriptPath);
        using Process process = Process.Start(start)!;
        Task<string> stdout = process.StandardOutput.ReadToEndAsync();
        Task<string> stderr = process.StandardError.ReadToEndAsync();
        if (!process.WaitForExit(60_000))
        {
            process.Kill(entireProcessTree: true);
            throw new TimeoutException("node --check took more than a minute");
        }

        return (process.ExitCode, stdout.Result + stderr.Result);
    }

    private static string? Find()
    {
        if (Environment.GetEnvironmentVariable("BVHANIMATOR_NODE") is { Length: > 0 } configured)
        {
            return IsExecutable(configured) ? Path.GetFullPath(configured) : null;
        }

        string[] directories = (Environment.GetEnvironmentVariable("PATH") ?? string.Empty).Split(Path.PathSeparator, StringSplitOptions.RemoveEmptyEntries);
        return directories.SelectMany(d => s_names.Select(n => Path.Combine(d, n))).FirstOrDefault(IsExecutable);
    }

    private static bool IsExecutable(string path) =>
        File.Exists(path)
        && (OperatingSystem.IsWindows()
            || (File.GetUnixFileMode(path) & (UnixFileMode.UserExecute | UnixFileMode.GroupExecute | UnixFileMode.OtherExecute)) != 0);
}
