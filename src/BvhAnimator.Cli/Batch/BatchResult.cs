namespace BvhAnimator.Cli;

/// <summary>What became of one input, for the summary and the <c>--report</c>.</summary>
internal sealed record BatchResult(string Input, string? Output, int Frames, IReadOnlyList<string> Warnings, string? Error)
{
    public bool Ok => Error is null;
}
