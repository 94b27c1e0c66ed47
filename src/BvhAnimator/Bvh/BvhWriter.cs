using System.Globalization;
using BvhAnimator.Internal;

namespace BvhAnimator;

/// <summary>Writes <see cref="BvhData"/> as BVH text that <see cref="BvhParser"/> (and other readers) read back, through a <see cref="BvhFrameSink"/>.</summary>
/// <remarks>
/// <para>
/// The output is UTF-8 without a byte order mark: <c>HIERARCHY</c>; every root in
/// <see cref="BvhSkeleton.Roots"/> order as a <c>ROOT</c> block holding its <c>OFFSET</c>, its
/// <c>CHANNELS</c> line (channels in the joint's order; <c>CHANNELS 0</c> for a joint without channels,
/// so the structure is explicit) and its children in order, <c>JOINT</c> blocks and <c>End Site</c>
/// blocks (an OFFSET only); then <c>MOTION</c>, <c>Frames: N</c>, <c>Frame Time: T</c> and one line per
/// frame holding that frame's <see cref="BvhSkeleton.ChannelCount"/> values separated by single spaces.
/// Lines are indented by depth with <see cref="BvhWriteOptions.Indent"/>.
/// </para>
/// <para>
/// Numbers use the invariant culture whatever the current culture is, with <c>.</c> as the decimal
/// point, and a value that rounds to zero is written without a minus sign. Motion values have exactly
/// <see cref="BvhWriteOptions.Precision"/> decimals (positions in the file's length unit, angles in
/// degrees). OFFSETs (in the file's length unit) have at least that many and more when needed, so that
/// they read back as the very same doubles. The frame time (seconds) is written in the runtime's
/// round-trip form (<c>"R"</c>), so it too reads back exactly.
/// </para>
/// <para>
/// Joint names are written as they are. A name that would not read back as the same text is rejected
/// with <see cref="ArgumentException"/> before anything is written: empty or white space only; holding
/// a line break (CR or LF), a NUL, U+FFFD or an unpaired surrogate; starting or ending with a space,
/// tab, vertical tab or form feed (a reader trims them); or ending in <c>{</c> (a reader takes it for
/// the opening brace). End Sites are written as <c>End Site</c>, so their names (<c>&lt;Parent&gt;_End</c>)
/// are not written. Motion values must be finite.
/// </para>
/// <para>
/// The hierarchy is walked with an explicit stack, so its depth cannot overflow the call stack.
/// The data is only read, so several threads may write the same <see cref="BvhData"/> at once.
/// </para>
/// </remarks>
public static class BvhWriter
{
    private static readonly BvhWriteOptions s_defaultOptions = new();

    /// <summary>Writes <paramref name="data"/> to a stream as UTF-8 BVH text, then flushes the stream; it is not closed.</summary>
    /// <param name="data">The file to write.</param>
    /// <param name="destination">A writable stream, written from its current position.</param>
    /// <param name="options">The layout; the defaults (6 decimals, tab indent, LF line ends) when null.</param>
    /// <exception cref="ArgumentNullException"><paramref name="data"/> or <paramref name="destination"/> is null.</exception>
    /// <exception cref="ArgumentException">
    /// The stream is not writable, a joint name would not read back, or a motion value is not finite;
    /// nothing has been written then.
    /// </exception>
    /// <exception cref="IOException">The stream fails.</exception>
    public static void Write(BvhData data, Stream destination, BvhWriteOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(data);
        ArgumentNullException.ThrowIfNull(destination);
        if (!destination.CanWrite)
        {
            throw new ArgumentException("The stream is not writable.", nameof(destination));
        }

        Check(data);
        WriteCore(data, destination, options);
    }

    /// <summary>Writes <paramref name="data"/> as BVH text to a text writer, then flushes it; it is not closed.</summary>
    /// <param name="data">The file to write.</param>
    /// <param name="destination">The writer; it receives the very text <see cref="WriteToString"/> returns.</param>
    /// <param name="options">The layout; the defaults (6 decimals, tab indent, LF line ends) when null.</param>
    /// <exception cref="ArgumentNullException"><paramref name="data"/> or <paramref name="destination"/> is null.</exception>
    /// <exception cref="ArgumentException">A joint name would not read back, or a motion value is not finite; nothing has been written then.</exception>
    public static void Write(BvhData data, TextWriter destination, BvhWriteOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(data);
        ArgumentNullException.ThrowIfNull(destination);
        Check(data);
        OutputTargets.ToTextWriter(destination, stream => WriteCore(data, stream, options));
    }

    /// <summary>
    /// Writes <paramref name="data"/> to a file atomically: to a temporary file in the same folder, which
    /// then replaces <paramref name="path"/> in one rename. Readers see the old file or the complete new
    /// one, never a part; on failure the temporary file is deleted and an existing file is left as it was.
    /// A replaced file keeps its permission bits (and owner where the process may change it); a symbolic
    /// link is followed and its target replaced; a FIFO or a device is written in place, never replaced.
    /// </summary>
    /// <param name="data">The file to write.</param>
    /// <param name="path">The file's path; an existing file is replaced. Its folder must exist.</param>
    /// <param name="options">The layout; the defaults (6 decimals, tab indent, LF line ends) when null.</param>
    /// <exception cref="ArgumentNullException"><paramref name="data"/> or <paramref name="path"/> is null.</exception>
    /// <exception cref="ArgumentException">
    /// The path is empty, a joint name would not read back, or a motion value is not finite; nothing has
    /// been written then.
    /// </exception>
    /// <exception cref="DirectoryNotFoundException">The folder does not exist.</exception>
    /// <exception cref="IOException">The path names a folder, or the file cannot be written or replaced.</exception>
    /// <exception cref="UnauthorizedAccessException">
    /// The file, or for a new file its folder, may not be written (an existing file is refused when the
    /// caller could not open it for writing, even where the folder would allow replacing it).
    /// </exception>
    public static void WriteFile(BvhData data, string path, BvhWriteOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(data);
        ArgumentException.ThrowIfNullOrEmpty(path);
        Check(data);
        OutputTargets.ToFile(path, stream => WriteCore(data, stream, options));
    }

    /// <summary>Writes <paramref name="data"/> as BVH text into a string.</summary>
    /// <param name="data">The file to write.</param>
    /// <param name="options">The layout; the defaults (6 decimals, tab indent, LF line ends) when null.</param>
    /// <returns>The whole file's text.</returns>
    /// <exception cref="ArgumentNullException"><paramref name="data"/> is null.</exception>
    /// <exception cref="ArgumentException">A joint name would not read back, or a motion value is not finite.</exception>
    public static string WriteToString(BvhData data, BvhWriteOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(data);
        return OutputTargets.ToText(stream => Write(data, stream, options));
    }

    /// <summary>Checks everything that could make the output unreadable, before anything is written.</summary>
    private static void Check(BvhData data)
    {
        BvhTextLayout.EncodeNames(data.Skeleton);
        ReadOnlySpan<double> motion = data.Motion.Span;
        for (int i = 0; i < motion.Length; i++)
        {
            if (!double.IsFinite(motion[i]))
            {
                int channels = data.Skeleton.ChannelCount;
                throw new ArgumentException(
                    $"Value {i % channels} of frame {i / channels} is {motion[i].ToString(CultureInfo.InvariantCulture)}; BVH values must be finite.",
                    nameof(data));
            }
        }
    }

    /// <summary>Writes every frame of the checked take through a <see cref="BvhFrameSink"/>; the stream is flushed.</summary>
    private static void WriteCore(BvhData data, Stream output, BvhWriteOptions? options)
    {
        using var source = FrameSource.FromData(data);
        using var sink = new BvhFrameSink(output, options ?? s_defaultOptions);
        FramePipeline.Run(source, sink, threads: 1);
    }
}
