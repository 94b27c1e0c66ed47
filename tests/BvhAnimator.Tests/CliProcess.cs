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

        using Process process = Process.Start(start)!;
        Task<string> stdout = process.StandardOutput.ReadToEndAsync();
        Task<string> stderr = process.StandardError.ReadToEndAsync();
        if (!process.WaitForExit(TimeSpan.FromMinutes(2)))
        {
            process.Kill(entireProcessTree: true);
            throw new TimeoutException($"'{script}' did not finish in 2 minutes");
        }

        return (process.ExitCode, stdout.Result, stderr.Result);
    }

    public static bool IsRoot => Environment.UserName == "root";

    public static bool HasCommand(string name) => Bash($"command -v {name}").ExitCode == 0;
}
