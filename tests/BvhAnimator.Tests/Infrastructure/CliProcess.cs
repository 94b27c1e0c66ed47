using System.Diagnostics;

namespace BvhAnimator.Tests;

/// <summary>Runs the built command-line program as a real process, for what only a process shows: pipes, users, environment.</summary>
internal static class CliProcess
{
    /// <summary>The CLI assembly, copied beside the tests by the project reference.</summary>
    public static string CliDll => Path.Combine(AppContext.BaseDirectory, "BvhAnimator.Cli.dll");

    /// <summary>Runs <c>bash -c script</c>, where <c>$CLI</c> runs the program; returns the exit code and both outputs.</summary>
    public static (int ExitCode, string Stdout, string Stderr) Bash(string script, IDictionary<string, string>? environment = null)
    {
        var start = new ProcessStartInfo("bash")
        {
            RedirectStandardOutput = true,
            RedirectStandardError = true,
            UseShellExecute = false,
        };
        start.ArgumentList.Add("-c");
        start.ArgumentList.Add(script);
        start.Environment["CLI"] = $"dotnet {CliDll}";
        foreach ((string key, string value) in environment ?? new Dictionary<string, string>())
        {
            start.Environment[key] = value;
        }

        return Wait(start, script);
    }

    /// <summary>
    /// Runs the program directly (no shell) with <paramref name="args"/> in <paramref name="workingDirectory"/>,
    /// so that relative paths resolve there without changing this process's current folder.
    /// </summary>
    public static (int ExitCode, string Stdout, string Stderr) Run(string workingDirectory, IEnumerable<string> args)
    {
        var start = new ProcessStartInfo("dotnet")
        {
            RedirectStandardOutput = true,
            RedirectStandardError = true,
            UseShellExecute = false,
            WorkingDirectory = workingDirectory,
        };
        start.ArgumentList.Add(CliDll);
        foreach (string arg in args)
        {
            start.ArgumentList.Add(arg);
        }

        return Wait(start, string.Join(' ', args));
    }

    private static (int ExitCode, string Stdout, string Stderr) Wait(ProcessStartInfo start, string what)
    {
        using Process process = Process.Start(start)!;
        Task<string> stdout = process.StandardOutput.ReadToEndAsync();
        Task<string> stderr = process.StandardError.ReadToEndAsync();
        if (!process.WaitForExit(TimeSpan.FromMinutes(2)))
        {
            process.Kill(entireProcessTree: true);
            throw new TimeoutException($"'{what}' did not finish in 2 minutes");
        }

        return (process.ExitCode, stdout.Result, stderr.Result);
    }

    public static bool IsRoot => Environment.UserName == "root";

    public static bool HasCommand(string name) => Bash($"command -v {name}").ExitCode == 0;
}
