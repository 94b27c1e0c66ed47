namespace BvhAnimator.Cli;

/// <summary>What every NumPy output (--format npy and npz, of positions and rotations) asks of the command line.</summary>
internal static class NumpyOutput
{
    /// <summary>Whether <paramref name="format"/> (the --format word) is a NumPy format.</summary>
    public static bool IsNumpy(string? format) => format is "npy" or "npz";

    /// <summary>npy and npz write float64s (no decimals to choose) and are binary (never written to a terminal).</summary>
    /// <exception cref="UsageException">With a NumPy format: --precision is given, or the output is a terminal.</exception>
    public static void Validate(ParsedArgs args)
    {
        string? format = args.Choice("--format");
        if (!IsNumpy(format))
        {
            return;
        }

        if (args.Has("--precision"))
        {
            throw new UsageException($"--precision goes with text, csv and json: --format {format} writes every number as a float64");
        }

        OutputTarget.RefuseTerminal(args.Output, format!);
    }
}
