namespace BvhAnimator.Cli;

/// <summary>A folder entry the walk does not run: <paramref name="Text"/> is its one line, <c>path: error: ...</c> or <c>path: warning: ...</c>.</summary>
internal sealed record WalkFinding(string Path, string Relative, string Text, bool IsError);
