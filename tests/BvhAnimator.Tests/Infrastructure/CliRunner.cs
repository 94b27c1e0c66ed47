using System.Globalization;
using System.Text;
using BvhAnimator.Cli;

namespace BvhAnimator.Tests;

/// <summary>Runs the command-line program in-process and captures its output.</summary>
internal static class CliRunner
{
    public static CliResult Run(params string[] args) => RunWithInput([], args);

    public static CliResult RunWithInput(byte[] stdin, params string[] args)
    {
        using var input = new MemoryStream(stdin);
        using var output = new MemoryStream();
        using var error = new StringWriter(CultureInfo.InvariantCulture);
        int code = (int)CliApp.Run(args, input, output, error);
        return new CliResult(code, output.ToArray(), error.ToString());
    }

    /// <summary>Runs under <paramref name="culture"/> as the current culture and UI culture.</summary>
    public static CliResult RunInCulture(string culture, params string[] args)
    {
        using var scope = new CultureScope(culture);
        return Run(args);
    }
}

internal sealed record CliResult(int ExitCode, byte[] StdoutBytes, string Stderr)
{
    public string Stdout => Encoding.UTF8.GetString(StdoutBytes);
}
