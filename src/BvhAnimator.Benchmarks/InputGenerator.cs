using System.Text;
using System.Text.RegularExpressions;

namespace BvhAnimator.Benchmarks;

/// <summary>Makes long BVH inputs from a real one: the HIERARCHY and MOTION header byte for byte, the frame lines cycled.</summary>
internal sealed partial class InputGenerator
{
    private readonly byte[] _head;
    private readonly byte[] _framesLine;
    private readonly byte[] _tail;
    private readonly List<byte[]> _lines = [];

    public InputGenerator(string sourcePath)
    {
        SourcePath = sourcePath;
        byte[] data = File.ReadAllBytes(sourcePath);
        string text = Encoding.Latin1.GetString(data); // one char per byte, so indexes are byte offsets
        Match motion = MotionRegex().Match(text);
        if (!motion.Success)
        {
            throw new InvalidDataException($"{sourcePath}: no MOTION line");
        }

        byte[] eol = text.AsSpan(0, motion.Index + motion.Length).Contains("\r\n", StringComparison.Ordinal) ? "\r\n"u8.ToArray() : "\n"u8.ToArray();
        int pos = motion.Index + motion.Length;
        int framesStart = -1, framesEnd = -1, frameTimeEnd = -1;
        while (pos < text.Length && frameTimeEnd < 0)
        {
            int end = NextLineEnd(text, pos);
            string line = text[pos..end].Trim();
            if (line.StartsWith("frames:", StringComparison.OrdinalIgnoreCase))
            {
                (framesStart, framesEnd) = (pos, end);
            }
            else if (line.StartsWith("frame time:", StringComparison.OrdinalIgnoreCase))
            {
                frameTimeEnd = end;
            }
            else if (line.Length > 0)
            {
                break;
            }

            pos = end;
        }

        if (framesStart < 0 || frameTimeEnd < 0)
        {
            throw new InvalidDataException($"{sourcePath}: no Frames:/Frame Time: lines after MOTION");
        }

        _head = data[..framesStart];
        _framesLine = data[framesStart..framesEnd];
        _tail = data[framesEnd..frameTimeEnd];
        for (int end; pos < text.Length; pos = end)
        {
            end = NextLineEnd(text, pos);
            string line = text[pos..end].TrimEnd('\r', '\n');
            if (line.Trim().Length > 0)
            {
                _lines.Add([.. Encoding.Latin1.GetBytes(line), .. eol]);
            }
        }

        if (_lines.Count == 0)
        {
            throw new InvalidDataException($"{sourcePath}: no frame lines");
        }
    }

    public string SourcePath { get; }

    /// <summary>Writes (or reuses, when one of the same size is there) the N-frame input in <paramref name="folder"/>.</summary>
    public string Make(string folder, int frames, out bool reused)
    {
        byte[] framesLine = Encoding.Latin1.GetBytes(DigitsRegex().Replace(Encoding.Latin1.GetString(_framesLine), frames.ToString(System.Globalization.CultureInfo.InvariantCulture), 1));
        long blockLength = _lines.Sum(l => (long)l.Length);
        long size = _head.Length + framesLine.Length + _tail.Length + (frames / _lines.Count * blockLength)
            + _lines.Take(frames % _lines.Count).Sum(l => (long)l.Length);
        string path = Path.Combine(folder, $"{Path.GetFileNameWithoutExtension(SourcePath)}_{frames}.bvh");
        reused = File.Exists(path) && new FileInfo(path).Length == size;
        if (reused)
        {
            return path;
        }

        string temporary = path + ".tmp";
        using (FileStream output = new(temporary, FileMode.Create, FileAccess.Write, FileShare.None, 1 << 20))
        {
            output.Write(_head);
            output.Write(framesLine);
            output.Write(_tail);
            for (int i = 0; i < frames; i++)
            {
                output.Write(_lines[i % _lines.Count]);
            }
        }

        File.Move(temporary, path, overwrite: true);
        return path;
    }

    private static int NextLineEnd(string text, int start)
    {
        int newline = text.IndexOf('\n', start);
        return newline < 0 ? text.Length : newline + 1;
    }

    [GeneratedRegex(@"^[ \t]*MOTION[ \t]*\r?\n", RegexOptions.Multiline)]
    private static partial Regex MotionRegex();

    [GeneratedRegex(@"\d+")]
    private static partial Regex DigitsRegex();
}
