using System.Text;
using BvhAnimator.Internal;

namespace BvhAnimator;

/// <summary>Reads BVH files into <see cref="BvhData"/> (the exercise's <c>BVHParser</c>).</summary>
/// <remarks>
/// <para>
/// Accepts what real exporters write: any rotation order per joint, 0 to 6 channels on any joint,
/// position channels anywhere on the CHANNELS line, keywords in any case (<c>End Site</c> too), joint
/// names with spaces, <c>:</c> or <c>.</c> (the rest of the line, trimmed), LF, CR LF or CR line ends,
/// tabs, a UTF-8 byte order mark, blank lines, and numbers such as <c>.0083333</c>, <c>-0.000000</c>
/// and <c>2.18715e-15</c>. Numbers use the invariant culture: <c>1,5</c> is an error.
/// </para>
/// <para>
/// Malformed input throws <see cref="BvhFormatException"/> with the source name and a 1-based line
/// and column. More data lines than <c>Frames:</c> declares is a warning in <see cref="BvhData.Warnings"/>
/// and the declared count is used; fewer is an error.
/// </para>
/// </remarks>
public static class BvhParser
{
    /// <summary>Parses BVH text held in a string (not a path: for a file, use <see cref="ParseFile"/>).</summary>
    /// <param name="text">The whole file's text, starting with <c>HIERARCHY</c>.</param>
    /// <param name="sourceName">The name used in messages.</param>
    /// <param name="options">Parsing options; <see cref="BvhParseOptions.Default"/> when null.</param>
    /// <returns>The parsed file.</returns>
    /// <exception cref="BvhFormatException">
    /// The text is not valid BVH. When it is one line that names an existing file or ends in <c>.bvh</c>,
    /// the message says to use <see cref="ParseFile"/>.
    /// </exception>
    public static BvhData ParseText(string text, string sourceName = "<text>", BvhParseOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(text);
        ArgumentNullException.ThrowIfNull(sourceName);
        using var stream = new MemoryStream(Encoding.UTF8.GetBytes(text), writable: false);
        try
        {
            return Parse(stream, sourceName, options);
        }
        catch (BvhFormatException e) when (LooksLikePath(text))
        {
            throw new BvhFormatException(e.SourceName, e.Line, e.Column, e.Reason + "; to read a file, use BvhParser.ParseFile");
        }
    }

    /// <summary>Parses a BVH file from disk.</summary>
    /// <param name="path">The file's path; it is also the source name in messages.</param>
    /// <param name="options">Parsing options; <see cref="BvhParseOptions.Default"/> when null.</param>
    /// <returns>The parsed file.</returns>
    /// <exception cref="BvhFormatException">The file is not valid BVH.</exception>
    /// <exception cref="IOException">The file cannot be read.</exception>
    /// <exception cref="UnauthorizedAccessException">The file may not be read.</exception>
    public static BvhData ParseFile(string path, BvhParseOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(path);
        using var stream = new FileStream(path, FileMode.Open, FileAccess.Read, FileShare.Read, bufferSize: 1, FileOptions.SequentialScan);
        return Parse(stream, path, options);
    }

    /// <summary>Parses UTF-8 (or ASCII) BVH text from a stream, which is read to the end and left open.</summary>
    /// <param name="stream">The stream.</param>
    /// <param name="sourceName">The name used in messages.</param>
    /// <param name="options">Parsing options; <see cref="BvhParseOptions.Default"/> when null.</param>
    /// <returns>The parsed file.</returns>
    /// <exception cref="BvhFormatException">The text is not valid BVH.</exception>
    public static BvhData Parse(Stream stream, string sourceName = "<stream>", BvhParseOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(stream);
        ArgumentNullException.ThrowIfNull(sourceName);
        using var reader = BvhReader.Create(stream, sourceName, options, leaveOpen: true);
        BvhSkeleton skeleton = reader.Skeleton;
        int channels = skeleton.ChannelCount;

        // Size the buffer from what the input can hold, never from the declared count alone.
        long capacityFrames = reader.DeclaredFrameCount;
        if (channels > 0)
        {
            // The tokenizer has read ahead of the header by up to one block: count that block in.
            long bound = stream.CanSeek ? ((stream.Length - stream.Position + BvhTokenizer.BlockSize) / (2L * channels)) + 1 : 4096;
            capacityFrames = Math.Min(capacityFrames, Math.Min(bound, Array.MaxLength / channels));
        }

        double[] motion = new double[capacityFrames * channels];

        // Without channels, frames hold no values: the declared count is all there is.
        int frames = channels == 0 ? reader.DeclaredFrameCount : 0;
        while (channels > 0)
        {
            if ((long)(frames + 1) * channels > motion.Length)
            {
                long grown = Math.Min(Math.Max(motion.Length * 2L, channels * 16L), (long)Array.MaxLength / channels * channels);
                if (grown <= motion.Length)
                {
                    throw new InsufficientMemoryException($"{sourceName}: the motion data does not fit in one array.");
                }

                Array.Resize(ref motion, (int)grown);
            }

            if (!reader.ReadFrame(motion.AsSpan(frames * channels)))
            {
                break;
            }

            frames++;
        }

        reader.Finish();
        if (motion.Length != frames * channels)
        {
            Array.Resize(ref motion, frames * channels);
        }

        return new BvhData(skeleton, frames, reader.FrameTime, motion, sourceName, reader.Warnings);
    }

    /// <summary>Parses BVH text from a reader, which is read to the end and left open.</summary>
    /// <param name="reader">The reader.</param>
    /// <param name="sourceName">The name used in messages.</param>
    /// <param name="options">Parsing options; <see cref="BvhParseOptions.Default"/> when null.</param>
    /// <returns>The parsed file.</returns>
    /// <exception cref="BvhFormatException">The text is not valid BVH.</exception>
    public static BvhData Parse(TextReader reader, string sourceName = "<reader>", BvhParseOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(reader);
        using var stream = new TextReaderStream(reader);
        return Parse(stream, sourceName, options);
    }

    /// <summary>
    /// Whether text given as BVH is more likely a path: one line (no BVH file is) that ends in <c>.bvh</c>
    /// or names an existing file.
    /// </summary>
    private static bool LooksLikePath(string text)
    {
        const int MaxPathLength = 4096;
        string trimmed = text.Trim();
        return trimmed.Length is > 0 and <= MaxPathLength
            && trimmed.AsSpan().IndexOfAny('\n', '\r') < 0
            && (trimmed.EndsWith(".bvh", StringComparison.OrdinalIgnoreCase) || File.Exists(trimmed));
    }
}
