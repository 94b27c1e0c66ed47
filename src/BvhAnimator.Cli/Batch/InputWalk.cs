namespace BvhAnimator.Cli;

/// <summary>
/// What the inputs' walk found: the files to run, in order, and the folders' entries that are not run:
/// errors (a folder the user may not read; a broken link), which count as failed inputs, and warnings
/// (a link to a folder walked already; a FIFO, socket or device), which are skipped. Each finding keeps
/// its path below the folder given, so that <c>--shard</c> places it in exactly one shard.
/// </summary>
internal sealed class InputWalk
{
    public List<BatchInput> Files { get; } = [];

    public List<WalkFinding> Findings { get; } = [];

    /// <summary>Inputs for the count in messages: the files and the errors.</summary>
    public int Count => Files.Count + Findings.Count(f => f.IsError);

    /// <summary>The warnings (<c>path: warning: ...</c>) of <paramref name="shard"/>'s part of the walk.</summary>
    public string[] Warnings(Shard? shard) =>
        [.. Findings.Where(f => !f.IsError && (shard is not Shard s || s.Contains(f.Relative))).Select(f => f.Text)];

    /// <summary>The errors of <paramref name="shard"/>'s part of the walk, as failed results for the summary and the report.</summary>
    public BatchResult[] Failures(Shard? shard) =>
        [.. Findings.Where(f => f.IsError && (shard is not Shard s || s.Contains(f.Relative))).Select(f => new BatchResult(f.Path, null, 0, [], f.Text))];
}
