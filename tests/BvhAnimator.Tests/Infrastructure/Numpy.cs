using System.Diagnostics;

namespace BvhAnimator.Tests;

/// <summary>A Python 3 with NumPy on this machine, to check that <c>np.load</c> reads what the library writes.</summary>
/// <remarks>
/// Tried in order: <c>BVHANIMATOR_PYTHON</c>, <c>python3</c> on PATH, then <c>/usr/bin/python3</c> (where Debian's
/// <c>python3-numpy</c> installs: a pyenv shim first on PATH may lack NumPy).
/// </remarks>
internal static class Numpy
{
    private static readonly Lazy<string?> s_python = new(Find);

    /// <summary>The Python that imports NumPy, or null.</summary>
    public static string? Python => s_python.Value;

    public static string? WhyNoNumpy => Python is null
        ? "no Python 3 with NumPy: neither python3 on PATH nor /usr/bin/python3 imports numpy; install python3-numpy or set BVHANIMATOR_PYTHON"
        : null;

    /// <summary>Runs a script with the arguments; returns its standard output, failing the test on a non-zero exit.</summary>
    public static string Run(string script, params string[] args) => RunIn(null, script, args);

    /// <summary>As <see cref="Run"/>, in <paramref name="workingDirectory"/> (this process's current folder when null).</summary>
    public static string RunIn(string? workingDirectory, string script, params string[] args)
    {
        (int code, string stdout, string stderr) = Start(Python ?? throw new InvalidOperationException(WhyNoNumpy), ["-c", script, .. args], workingDirectory);
        Assert.True(code == 0, $"python exited with {code}: {stderr}");
        return stdout;
    }

    private static string? Find()
    {
        string[] candidates = Environment.GetEnvironmentVariable("BVHANIMATOR_PYTHON") is { Length: > 0 } configured
            ? [configured]
            : ["python3", "/usr/bin/python3"];
        return candidates.FirstOrDefault(HasNumpy);
    }

    private static bool HasNumpy(string python)
    {
        try
        {
            return Start(python, ["-c", "import numpy"]).Code == 0;
        }
        catch (System.ComponentModel.Win32Exception)
        {
            return false; // not there
        }
    }

    private static (int Code, string Stdout, string Stderr) Start(string python, string[] args, string? workingDirectory = null)
    {
        var start = new ProcessStartInfo(python) { RedirectStandardOutput = true, RedirectStandardError = true, UseShellExecute = false, WorkingDirectory = workingDirectory ?? "" };
        foreach (string arg in args)
        {
            start.ArgumentList.Add(arg);
        }

        using Process process = Process.Start(start)!;
        Task<string> stdout = process.StandardOutput.ReadToEndAsync();
        Task<string> stderr = process.StandardError.ReadToEndAsync();
        if (!process.WaitForExit(120_000))
        {
            process.Kill(entireProcessTree: true);
            throw new TimeoutException($"{python} took more than two minutes");
        }

        return (process.ExitCode, stdout.Result, stderr.Result);
    }
}
