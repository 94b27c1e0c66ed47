namespace BvhAnimator;

/// <summary>A problem in a BVH file that did not stop it from being read, with its place in the source.</summary>
/// <param name="SourceName">The file name or other name given for the source.</param>
/// <param name="Line">The 1-based line.</param>
/// <param name="Column">The 1-based column, in characters.</param>
/// <param name="Message">What was noticed and what was done about it.</param>
public readonly record struct BvhWarning(string SourceName, int Line, int Column, string Message)
{
    /// <summary>The file name or other name given for the source.</summary>
    public string SourceName { get; init; } = SourceName ?? throw new ArgumentNullException(nameof(SourceName));

    /// <summary>What was noticed and what was done about it.</summary>
    public string Message { get; init; } = Message ?? throw new ArgumentNullException(nameof(Message));

    /// <summary>Formats MSBuild-style: <c>file(line,col): warning: message</c>, control characters escaped (<see cref="BvhText.EscapeControls"/>).</summary>
    /// <returns>The formatted warning, safe to print.</returns>
    public override string ToString() =>
        $"{BvhText.EscapeControls(SourceName)}({Line},{Column}): warning: {BvhText.EscapeControls(Message)}";
}
