using System.Globalization;

namespace BvhAnimator.Cli;

/// <summary>A <c>--frames</c> selection: <c>A:B</c> (0-based, end exclusive), <c>A:</c>, <c>:B</c> or a single <c>N</c>; negative numbers count from the end.</summary>
internal readonly record struct FrameRange(int? Start, int? End, bool Single)
{
    public static FrameRange All => new(null, null, Single: false);

    public static FrameRange Parse(string text)
    {
        int colon = text.IndexOf(':', StringComparison.Ordinal);
        if (colon < 0)
        {
            return new FrameRange(ParseIndex(text, text), null, Single: true);
        }

        string start = text[..colon];
        string end = text[(colon + 1)..];
        return new FrameRange(
            start.Length == 0 ? null : ParseIndex(start, text),
            end.Length == 0 ? null : ParseIndex(end, text),
            Single: false);
    }

    /// <summary>Parses, refusing a range that is empty whatever the file: <c>5:2</c>, <c>3:3</c>, <c>-2:-5</c>.</summary>
    public static FrameRange ParseNonEmpty(string text)
    {
        FrameRange range = Parse(text);
        if (range is { Start: int start, End: int end } && (start < 0) == (end < 0) && end <= start)
        {
            throw new UsageException($"--frames {text} selects no frames: the end (exclusive) must come after the start");
        }

        return range;
    }

    /// <summary>Resolves against a file's frame count: the end is clamped, like a slice.</summary>
    public (int Start, int End) Resolve(int frameCount)
    {
        if (Single)
        {
            int n = Start!.Value < 0 ? frameCount + Start.Value : Start.Value;
            if (n < 0 || n >= frameCount)
            {
                throw new UsageException($"--frames {Start} is outside the file's {frameCount} frames (0 to {frameCount - 1})");
            }

            return (n, n + 1);
        }

        int s = Clamp(Start ?? 0, frameCount);
        int e = Clamp(End ?? frameCount, frameCount);
        if (Start is int explicitStart && explicitStart >= frameCount && frameCount > 0)
        {
            throw new UsageException($"--frames starts at {explicitStart}, past the file's last frame ({frameCount - 1})");
        }

        if (e <= s && frameCount > 0)
        {
            throw new UsageException($"--frames {Start}:{End} selects none of the file's {frameCount} frames");
        }

        return (s, Math.Max(s, e));
    }

    private static int Clamp(int index, int count) => index < 0 ? Math.Max(0, count + index) : Math.Min(index, count);

    private static int ParseIndex(string part, string whole)
    {
        if (!int.TryParse(part, NumberStyles.AllowLeadingSign, CultureInfo.InvariantCulture, out int value))
        {
            throw new UsageException($"--frames takes A:B, A:, :B or N (0-based frame numbers, end exclusive), not {BvhText.Quote(whole)}");
        }

        return value;
    }
}
