using System.Diagnostics;
using System.Globalization;
using System.Text;

namespace BvhAnimator.Benchmarks;

/// <summary>One child-process run: exit code, wall time, peak resident memory (VmHWM) and standard error.</summary>
internal sealed record ProcessResult(int ExitCode, double Seconds, long PeakBytes, string StandardOutput, string StandardError)
{
    public string FirstErrorLine =>
        StandardError.Split('\n', StringSplitOptions.RemoveEmptyEntries | StringSplitOptions.TrimEntries).FirstOrDefault() ?? "";
}

/// <summary>Runs a child process, timing it and polling /proc/PID/status for its VmHWM every 5 ms.</summary>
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
        string status = $"/proc/{process.Id}/status";
        process.BeginOutputReadLine();
        process.BeginErrorReadLine();
        long peak = 0;
        do
        {
            peak = Math.Max(peak, ReadHighWaterMark(status));
        }
        while (!process.WaitForExit(5));
        clock.Stop();
        peak = Math.Max(peak, ReadHighWaterMark(status)); // usually gone by now: a zombie has no memory map
        process.WaitForExit(); // drains the redirected streams
        lock (standardError)
        {
            return new ProcessResult(process.ExitCode, clock.Elapsed.TotalSeconds, peak, standardOutput.ToString(), standardError.ToString());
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

    /// <summary>Runs <paramref name="runs"/> times; the median run by wall time, or the first failure.</summary>
    public static ProcessResult RunMedian(int runs, string fileName, IReadOnlyList<string> arguments)
    {
        List<ProcessResult> results = [];
        for (int i = 0; i < runs; i++)
        {
            ProcessResult result = Run(fileName, arguments);
            if (result.ExitCode != 0)
            {
                return result;
            }

            results.Add(result);
        }

        ProcessResult median = results.OrderBy(r => r.Seconds).ElementAt(results.Count / 2);
        return median with { Seconds = Stats.Median(results.Select(r => r.Seconds)), PeakBytes = results.Max(r => r.PeakBytes) };
    }

    private static long ReadHighWaterMark(string statusPath)
    {
        try
        {
            foreach (string line in File.ReadLines(statusPath))
            {
                if (line.StartsWith("VmHWM:", StringComparison.Ordinal))
                {
                    string kilobytes = line["VmHWM:".Length..].Trim().Split(' ')[0];
                    return long.Parse(kilobytes, CultureInfo.InvariantCulture) * 1024;
                }
            }
        }
        catch (IOException)
        {
        }
        catch (UnauthorizedAccessException)
        {
        }

        return 0;
    }
}

/// <summary>Small statistics helpers.</summary>
internal static class Stats
{
    public static double Median(IEnumerable<double> values)
    {
        double[] sorted = [.. values.Order()];
        int middle = sorted.Length / 2;
        return sorted.Length % 2 == 1 ? sorted[middle] : (sorted[middle - 1] + sorted[middle]) / 2;
    }
}
