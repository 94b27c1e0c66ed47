using System.Diagnostics.CodeAnalysis;

namespace BvhAnimator;

/// <summary>The input is not a valid BVH file; says where and why.</summary>
/// <remarks>
/// <see cref="Exception.Message"/> is MSBuild-style, <c>file(line,col): error: reason</c>, with a 1-based
/// line and a 1-based column counted in characters (a tab counts as one). Control characters in the
/// message are escaped (<see cref="BvhText.EscapeControls"/>), so it is safe to print.
/// </remarks>
public sealed class BvhFormatException : FormatException
{
    /// <summary>Creates the exception.</summary>
    /// <param name="sourceName">The file name or other name given for the source.</param>
    /// <param name="line">The 1-based line.</param>
    /// <param name="column">The 1-based column.</param>
    /// <param name="reason">What was expected and what was found.</param>
    /// <exception cref="ArgumentNullException"><paramref name="sourceName"/> or <paramref name="reason"/> is null.</exception>
    public BvhFormatException(string sourceName, int line, int column, string reason)
        : base($"{BvhText.EscapeControls(sourceName ?? "")}({line},{column}): error: {BvhText.EscapeControls(reason ?? "")}")
    {
        ArgumentNullException.ThrowIfNull(sourceName);
        ArgumentNullException.ThrowIfNull(reason);
        SourceName = sourceName;
        Line = line;
        Column = column;
        Reason = BvhText.EscapeControls(reason);
    }

    /// <summary>The file name or other name given for the source.</summary>
    public string SourceName { get; }

    /// <summary>The 1-based line of the problem.</summary>
    public int Line { get; }

    /// <summary>The 1-based column of the problem, in characters.</summary>
    public int Column { get; }

    /// <summary>What was expected and what was found, without the location.</summary>
    public string Reason { get; }

    /// <summary>The one place the library throws this exception from.</summary>
    [DoesNotReturn]
    internal static void Throw(string sourceName, int line, int column, string reason) =>
        throw new BvhFormatException(sourceName, line, column, reason);
}
