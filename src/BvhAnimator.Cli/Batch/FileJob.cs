namespace BvhAnimator.Cli;

/// <summary>One input's run: where it reads and writes, and what it found (frames, warnings) for the summary and the report.</summary>
internal sealed class FileJob(string input, string? output, Stream stdin, Stream stdout, TextWriter stderr)
{
    public string Input { get; } = input;

    /// <summary>The output path; null or "-" for standard output.</summary>
    public string? Output { get; } = output;

    public Stream Stdin { get; } = stdin;

    public Stream Stdout { get; } = stdout;

    public TextWriter Stderr { get; } = stderr;

    /// <summary>Threads within the file (the positions, matrices and rotations exports); 1 when files run in parallel.</summary>
    public int Threads { get; init; }

    public ProgressLine? Progress { get; init; }

    public bool Quiet { get; init; }

    /// <summary>The frames written (or read, for info).</summary>
    public int Frames { get; set; }

    public List<string> Warnings { get; } = [];

    /// <summary>Records warnings, and prints them unless quiet.</summary>
    public void Warn(IEnumerable<BvhWarning> warnings)
    {
        foreach (BvhWarning warning in warnings)
        {
            string text = warning.ToString();
            Warnings.Add(text);
            if (!Quiet)
            {
                Stderr.WriteLine(text);
            }
        }
    }
}
