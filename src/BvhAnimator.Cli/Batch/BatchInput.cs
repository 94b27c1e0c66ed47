namespace BvhAnimator.Cli;

/// <summary>One input of a run: its path, and its path below the folder it was found in (its file name when given directly).</summary>
internal sealed record BatchInput(string Path, string Relative);
