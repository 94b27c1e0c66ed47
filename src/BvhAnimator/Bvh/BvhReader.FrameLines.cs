using BvhAnimator.Internal;

namespace BvhAnimator;

/// <content>Frame lines read apart from their parsing, so that other threads can parse them.</content>
public sealed partial class BvhReader
{
    /// <summary>
    /// Whether <see cref="ReadFrameLine"/> may be used: in strict mode a frame line parses the same
    /// wherever it is parsed. In lenient mode a damaged value takes the previous frame's, so frames
    /// must be parsed in order.
    /// </summary>
    internal bool CanReadFrameLines => HasEveryDeclaredFrame && ChannelCount > 0;

    /// <summary>
    /// Whether reading gives every frame <c>Frames:</c> declares or fails: true in strict mode; a
    /// lenient reader keeps the frames a short file has.
    /// </summary>
    internal bool HasEveryDeclaredFrame => !_options.Lenient;

    /// <summary>Reads the next frame's line without parsing it, adding it to <paramref name="lines"/>.</summary>
    /// <returns><see langword="false"/> after the declared frames, as <see cref="ReadFrame"/>.</returns>
    /// <remarks>Parse the line with <see cref="ParseFrameLine"/>; only when <see cref="CanReadFrameLines"/>.</remarks>
    internal bool ReadFrameLine(FrameLines lines)
    {
        ObjectDisposedException.ThrowIf(_disposed, this);
        if (!StartFrame())
        {
            return false;
        }

        (int line, int column) = _tokens.Position();
        ReadOnlySpan<byte> text = _tokens.PeekLine();
        lines.Add(text, line, column);
        _tokens.SkipPeekedLine(text.Length);
        _framesRead++;
        return true;
    }

    /// <summary>
    /// Parses frame line <paramref name="index"/> of <paramref name="lines"/> into <paramref name="values"/>,
    /// exactly as <see cref="ReadFrame"/> would have: the same values, or the same error at the same place.
    /// </summary>
    /// <param name="skeleton">The file's skeleton.</param>
    /// <param name="sourceName">The file's name, for messages.</param>
    /// <param name="lines">The lines <see cref="ReadFrameLine"/> read.</param>
    /// <param name="index">The line's index in <paramref name="lines"/>.</param>
    /// <param name="frame">The frame's 0-based number in the file, for messages.</param>
    /// <param name="values">Exactly the skeleton's channel count of elements.</param>
    /// <exception cref="BvhFormatException">The line is not a valid frame.</exception>
    internal static void ParseFrameLine(BvhSkeleton skeleton, string sourceName, FrameLines lines, int index, int frame, Span<double> values)
    {
        ReadOnlySpan<byte> text = lines.Text(index);
        if (BvhNumber.ParseLine(text, values) == values.Length)
        {
            return;
        }

        // The careful path, with its messages, over this one line placed where it was in the file.
        (int line, int column) = lines.Position(index);
        using var reader = new BvhReader(BvhTokenizer.ForLine(text, sourceName, line, column), BvhParseOptions.Default)
        {
            Skeleton = skeleton,
            DeclaredFrameCount = frame + 1,
            _framesRead = frame,
        };
        reader.ReadFrame(values);
    }
}
