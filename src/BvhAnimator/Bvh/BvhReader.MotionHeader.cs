using System.Text;
using BvhAnimator.Internal;

namespace BvhAnimator;

/// <content>Reading the MOTION header: <c>Frames:</c> and <c>Frame Time:</c>.</content>
public sealed partial class BvhReader
{
    /// <summary>Reads <c>Frames:</c> and <c>Frame Time:</c> after MOTION, up to the first frame's line.</summary>
    private void ReadMotionHeader()
    {
        DeclaredFrameCount = ReadFrameCount();
        FrameTime = ReadFrameTime();
        if (!_tokens.AtLineEnd())
        {
            ReadOnlySpan<byte> extra = _tokens.ReadToken();
            _tokens.Fail(_tokens.TokenPosition(), $"expected the end of the line after the frame time, found {BvhTokenizer.Describe(extra)}");
        }

        _tokens.ConsumeLineEnd();
    }

    private int ReadFrameCount()
    {
        // "Frames:" may be glued to its value ("Frames:120") or followed by spaces or a tab.
        int c = _tokens.SkipWhitespace();
        if (c < 0)
        {
            _tokens.Fail(_tokens.Position(), "expected 'Frames:' after MOTION, found the end of the file");
        }

        ReadOnlySpan<byte> token = _tokens.ReadToken();
        (int Line, int Column) at = _tokens.TokenPosition();
        if (!StartsWith(token, "Frames:"))
        {
            _tokens.Fail(at, $"expected 'Frames:' after MOTION, found {BvhTokenizer.Describe(token)}");
        }

        _framesLine = at.Line;
        ReadOnlySpan<byte> value = ValueAfter(token, "Frames:", ref at, "expected the number of frames after 'Frames:'");
        if (!TryParseCount(value, out long frames))
        {
            _tokens.Fail(at, $"expected the number of frames (a whole number, 0 or more) after 'Frames:', found {BvhTokenizer.Describe(value)}");
        }

        if (frames > int.MaxValue)
        {
            _tokens.Fail(at, $"the frame count {Encoding.ASCII.GetString(value)} is too large (at most {int.MaxValue})");
        }

        if (ChannelCount == 0 && frames > MaxFramesWithoutChannels)
        {
            // Nothing to read per frame, so nothing bounds the count: every frame would be the same pose.
            _tokens.Fail(at, $"the file has no channels, so its {frames} frames would all be the same pose; a file without channels may declare at most {MaxFramesWithoutChannels}");
        }

        return (int)frames;
    }

    private double ReadFrameTime()
    {
        int c = _tokens.SkipWhitespace();
        if (c < 0)
        {
            _tokens.Fail(_tokens.Position(), "expected 'Frame Time:' after the frame count, found the end of the file");
        }

        ReadOnlySpan<byte> token = _tokens.ReadToken();
        if (!Is(token, "Frame"))
        {
            _tokens.Fail(_tokens.TokenPosition(), $"expected 'Frame Time:' after the frame count, found {BvhTokenizer.Describe(token)}");
        }

        if (_tokens.AtLineEnd())
        {
            _tokens.Fail(_tokens.Position(), "expected 'Time:' after 'Frame'");
        }

        token = _tokens.ReadToken();
        (int Line, int Column) at = _tokens.TokenPosition();
        if (!StartsWith(token, "Time:"))
        {
            _tokens.Fail(at, $"expected 'Time:' after 'Frame', found {BvhTokenizer.Describe(token)}");
        }

        ReadOnlySpan<byte> value = ValueAfter(token, "Time:", ref at, "expected the frame time in seconds after 'Frame Time:'");
        if (!BvhNumber.TryParse(value, out double frameTime) || !double.IsFinite(frameTime))
        {
            NotANumber(value, "the frame time", salvageable: false);
        }

        if (frameTime < 0.0)
        {
            _tokens.Fail(at, $"the frame time must not be negative, found {BvhTokenizer.Describe(value)}");
        }

        if (frameTime == 0.0)
        {
            Warn(at, "the frame time is 0; every frame's time will be 0 s");
        }

        return frameTime;
    }

    /// <summary>
    /// The value after a label such as <c>Frames:</c>: glued to it in <paramref name="token"/>, or the next
    /// token on the line (then <paramref name="at"/> moves to it).
    /// </summary>
    private ReadOnlySpan<byte> ValueAfter(ReadOnlySpan<byte> token, string label, ref (int Line, int Column) at, string missing)
    {
        ReadOnlySpan<byte> value = token[label.Length..];
        if (value.IsEmpty)
        {
            if (_tokens.AtLineEnd())
            {
                _tokens.Fail(_tokens.Position(), missing);
            }

            value = _tokens.ReadToken();
            at = _tokens.TokenPosition();
        }

        return value;
    }

    private static bool TryParseCount(ReadOnlySpan<byte> token, out long value)
    {
        value = 0;
        if (token.IsEmpty || token.Length > 18)
        {
            if (token.Length > 18 && token.IndexOfAnyExceptInRange((byte)'0', (byte)'9') < 0)
            {
                value = long.MaxValue;
                return true;
            }

            return false;
        }

        foreach (byte b in token)
        {
            if ((uint)(b - '0') > 9)
            {
                return false;
            }

            value = (value * 10) + (b - '0');
        }

        return true;
    }
}
