using System.Diagnostics;
using System.Text;

namespace BvhAnimator.Benchmarks;

/// <summary>The outcome of a build step: exit code, wall seconds and what it printed.</summary>
internal sealed record ProcessResult(int ExitCode, double Seconds, string StandardOutput, string StandardError)
{
    public string FirstErrorLine =>
        StandardError.Split('\n', StringSplitOptions.RemoveEmptyEntries | StringSplitOptions.TrimEntries).FirstOrDefault() ?? "";
}

/// <summary>Runs a child through <see cref="Process"/>, capturing its output: for builds, and for timing where <see cref="LinuxChild"/> is unavailable.</summary>
internal static class ProcessRunner
{
    public static ProcessResult Run(string fileName, IEnumerable<string> arguments, string? workingDirectory = null)
    {
        ProcessStartInfo start = new(fileName)
        {
            UseShellExecute = false,
            RedirectStandardOutput = true,
            RedirectStandardError = true,
            WorkingDirectory = workingDirectory ?? "",
        };
        foreach (string argument in arguments)
        {
            start.ArgumentList.Add(argument);
        }

        StringBuilder standardOutput = new(), standardError = new();
        using Process process = new() { StartInfo = start };
        process.OutputDataReceived += (_, e) => Append(standardOutput, e.Data);
        process.ErrorDataReceived += (_, e) => Append(standardError, e.Data);
        var clock = Stopwatch.StartNew();
        process.Start();
        process.BeginOutputReadLine();
        process.BeginErrorReadLine();
        process.WaitForExit(); // also drains the redirected streams
        clock.Stop();
        lock (standardOutput)
        {
            lock (standardError)
            {
                return new ProcessResult(process.ExitCode, clock.Elapsed.TotalSeconds, standardOutput.ToString(), standardError.ToString());
            }
        }
    }

    private static void Append(StringBuilder text, string? line)
    {
        if (line is not null)
        {
            lock (text)
            {
                text.AppendLine(line);
            }
        }
    }
}
