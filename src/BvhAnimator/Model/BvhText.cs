using System.Globalization;
using System.Text;
using BvhAnimator.Internal;

namespace BvhAnimator;

/// <summary>The rules for text that comes from a BVH file: what a joint name may be, and how it is shown to people.</summary>
/// <remarks>
/// Human-readable outputs (the text format, messages, warnings) pass names through <see cref="EscapeControls"/>,
/// so a file cannot send escape sequences to a terminal. Machine formats (CSV, JSON, BVH) keep names verbatim.
/// </remarks>
public static class BvhText
{
    /// <summary>
    /// Escapes the control characters in <paramref name="text"/>: C0 controls and DEL (U+0000 to U+001F, U+007F)
    /// become <c>\xNN</c>, C1 controls (U+0080 to U+009F) become <c>\u00NN</c>; everything else, backslashes
    /// included, is kept.
    /// </summary>
    /// <param name="text">The text.</param>
    /// <returns>The text with no control characters, or <paramref name="text"/> itself when it had none.</returns>
    /// <exception cref="ArgumentNullException"><paramref name="text"/> is null.</exception>
    internal static string EscapeControls(string text)
    {
        ArgumentNullException.ThrowIfNull(text);
        int first = IndexOfControl(text);
        if (first < 0)
        {
            return text;
        }

        var escaped = new StringBuilder(text.Length + 8);
        escaped.Append(text, 0, first);
        for (int i = first; i < text.Length; i++)
        {
            AppendEscaped(escaped, text[i]);
        }

        return escaped.ToString();
    }

    /// <summary>
    /// Text from a file (a joint name, a source name) or a message, made safe to show to people on a terminal or in a log:
    /// the rule every human-readable output of the library follows. C0 controls and DEL (U+0000 to U+001F, U+007F) become
    /// <c>\xNN</c>, C1 controls (U+0080 to U+009F) become <c>\u00NN</c>; everything else, backslashes included, is kept, so
    /// text already shown this way is unchanged.
    /// </summary>
    /// <remarks>The library's own messages (<see cref="BvhFormatException"/>, <see cref="BvhWarning"/>, ...) already follow it;
    /// a host needs this for text it prints itself, as the CLI does for <c>info</c> and its error lines.</remarks>
    /// <param name="text">The text.</param>
    /// <returns>The text with no control characters, or <paramref name="text"/> itself when it had none.</returns>
    /// <exception cref="ArgumentNullException"><paramref name="text"/> is null.</exception>
    public static string ForDisplay(string text) => EscapeControls(text);

    /// <summary>The most characters of a value that a message quotes (40); a longer value is cut there, followed by "...".</summary>
    public static int MaxQuoted => 40;

    /// <summary>
    /// Quotes a value for a message: in single quotes, control characters escaped (as <see cref="EscapeControls"/>
    /// says), cut after <see cref="MaxQuoted"/> characters (never inside a surrogate pair) with "..." after it.
    /// The one rule for every value a message echoes (option values, patterns, tokens, fields).
    /// </summary>
    /// <param name="text">The value.</param>
    /// <param name="showReplacement">Show U+FFFD (what undecodable bytes became) as <c>\uFFFD</c>.</param>
    /// <returns>The quoted value, for instance <c>'LeftArm'</c>.</returns>
    public static string Quote(ReadOnlySpan<char> text, bool showReplacement = false)
    {
        int keep = Math.Min(text.Length, MaxQuoted);
        if (keep < text.Length && char.IsHighSurrogate(text[keep - 1]) && char.IsLowSurrogate(text[keep]))
        {
            keep--;
        }

        StringBuilder quoted = new StringBuilder(keep + 6).Append('\'');
        foreach (char c in text[..keep])
        {
            if (showReplacement && c == '\uFFFD')
            {
                quoted.Append("\\uFFFD");
            }
            else
            {
                AppendEscaped(quoted, c);
            }
        }

        return quoted.Append(keep < text.Length ? "...'" : "'").ToString();
    }

    /// <summary>
    /// The candidate closest to a mistyped word, for a "did you mean" hint: the first of those at the smallest edit
    /// distance (Levenshtein, case counting), if that is at most a third of the word's length (at least 2); else null.
    /// The library's one edit distance, which also suggests joint names.
    /// </summary>
    /// <param name="word">The mistyped word.</param>
    /// <param name="candidates">The valid words, in the order that breaks ties.</param>
    /// <returns>The closest candidate, or null when none is close.</returns>
    public static string? ClosestWord(string word, IEnumerable<string> candidates)
    {
        ArgumentNullException.ThrowIfNull(word);
        ArgumentNullException.ThrowIfNull(candidates);
        return NameSuggestions.ClosestWord(word, candidates);
    }

    /// <summary>Appends <paramref name="c"/>, escaped as <see cref="EscapeControls"/> says when it is a control character.</summary>
    internal static void AppendEscaped(StringBuilder text, char c)
    {
        if (c < 0x20 || c == 0x7F)
        {
            text.Append(CultureInfo.InvariantCulture, $"\\x{(int)c:x2}");
        }
        else if (c is >= '\u0080' and <= '\u009F')
        {
            text.Append(CultureInfo.InvariantCulture, $"\\u{(int)c:x4}");
        }
        else
        {
            text.Append(c);
        }
    }

    /// <summary>
    /// Why a joint name cannot be written to a BVH file and read back as the same name, or null when it can.
    /// The parser refuses such names and the writer too: one rule for both.
    /// </summary>
    internal static string? NameProblem(string name) =>
        string.IsNullOrWhiteSpace(name) ? "is empty or white space only"
        : name.AsSpan().IndexOfAny('\r', '\n') >= 0 ? "holds a line break"
        : name.AsSpan().IndexOfAny('\0', '\uFFFD') >= 0 ? "holds a NUL or U+FFFD, which readers reject"
        : IsTrimmedSpace(name[0]) || IsTrimmedSpace(name[^1]) ? "starts or ends with white space, which readers trim"
        : name[^1] == '{' ? "ends in '{', which readers take for the opening brace"
        : null;

    /// <summary>The characters a reader trims from both ends of a name (as BvhTokenizer does).</summary>
    internal static bool IsTrimmedSpace(char c) => c is ' ' or '\t' or '\v' or '\f';

    private static int IndexOfControl(string text)
    {
        for (int i = 0; i < text.Length; i++)
        {
            char c = text[i];
            if (c < 0x20 || c is >= '\u007F' and <= '\u009F')
            {
                return i;
            }
        }

        return -1;
    }
}
