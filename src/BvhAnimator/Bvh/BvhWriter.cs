using System.Globalization;
using System.Text;
using BvhAnimator.Internal;

namespace BvhAnimator;

/// <summary>Writes <see cref="BvhData"/> as BVH text that <see cref="BvhParser"/> (and other readers) read back.</summary>
/// <remarks>
/// <para>
/// The output is UTF-8 without a byte order mark: <c>HIERARCHY</c>; every root in
/// <see cref="BvhSkeleton.Roots"/> order as a <c>ROOT</c> block holding its <c>OFFSET</c>, its
/// <c>CHANNELS</c> line (channels in the joint's order; <c>CHANNELS 0</c> for a joint without channels,
/// so the structure is explicit) and its children in order, <c>JOINT</c> blocks and <c>End Site</c>
/// blocks (an OFFSET only); then <c>MOTION</c>, <c>Frames: N</c>, <c>Frame Time: T</c> and one line per
/// frame holding that frame's <see cref="BvhData.ChannelCount"/> values separated by single spaces.
/// Lines are indented by depth with <see cref="BvhWriteOptions.Indent"/>.
/// </para>
/// <para>
/// Numbers use the invariant culture whatever the current culture is, with <c>.</c> as the decimal
/// point, and a value that rounds to zero is written without a minus sign. Motion values have exactly
/// <see cref="BvhWriteOptions.Decimals"/> decimals (positions in the file's length unit, angles in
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
    /// <summary>Indentation stops growing past this depth, keeping output linear in size for absurd chains.</summary>
    private const int MaxIndentDepth = 64;

    private static readonly BvhWriteOptions s_defaultOptions = new();
    private static readonly UTF8Encoding s_strictUtf8 = new(encoderShouldEmitUTF8Identifier: false, throwOnInvalidBytes: true);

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

        byte[]?[] names = Check(data);
        WriteCore(data, names, destination, options ?? s_defaultOptions);
        destination.Flush();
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
        byte[]?[] names = Check(data);
        OutputTargets.ToTextWriter(destination, stream =>
        {
            WriteCore(data, names, stream, options ?? s_defaultOptions);
            stream.Flush();
        });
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
        byte[]?[] names = Check(data);
        OutputTargets.ToFile(path, stream => WriteCore(data, names, stream, options ?? s_defaultOptions));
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
    /// <returns>Each node's name as UTF-8, by <see cref="BvhJoint.Index"/>; null for End Sites.</returns>
    private static byte[]?[] Check(BvhData data)
    {
        IReadOnlyList<BvhJoint> joints = data.Joints;
        byte[]?[] names = new byte[joints.Count][];
        for (int i = 0; i < joints.Count; i++)
        {
            BvhJoint joint = joints[i];
            if (!joint.IsEndSite)
            {
                names[i] = EncodeName(joint.Name);
            }
        }

        ReadOnlySpan<double> motion = data.Motion.Span;
        for (int i = 0; i < motion.Length; i++)
        {
            if (!double.IsFinite(motion[i]))
            {
                int channels = data.ChannelCount;
                throw new ArgumentException(
                    $"Value {i % channels} of frame {i / channels} is {motion[i].ToString(CultureInfo.InvariantCulture)}; BVH values must be finite.",
                    nameof(data));
            }
        }

        return names;
    }

    private static byte[] EncodeName(string name)
    {
        string? problem = BvhText.NameProblem(name);
        if (problem is null)
        {
            try
            {
                return s_strictUtf8.GetBytes(name);
            }
            catch (EncoderFallbackException)
            {
                problem = "holds an unpaired surrogate, which UTF-8 cannot encode";
            }
        }

        throw new ArgumentException($"The joint name '{BvhText.EscapeControls(name)}' {problem}; it would not read back.", "data");
    }

    private static void WriteCore(BvhData data, byte[]?[] names, Stream output, BvhWriteOptions options)
    {
        var layout = new Layout(new Utf8Buffer(output), Encoding.ASCII.GetBytes(options.NewLine), Encoding.ASCII.GetBytes(options.Indent), options.Decimals);
        layout.Sink.Append("HIERARCHY"u8);
        layout.EndLine();
        foreach (BvhJoint root in data.Roots)
        {
            WriteTree(layout, root, names);
        }

        WriteMotionHeader(layout, data);
        WriteFrames(layout, data);
        layout.Sink.Flush();
    }

    /// <summary>Writes one root's tree depth-first, children in order; a Close entry writes the '}' after a joint's children.</summary>
    private static void WriteTree(Layout layout, BvhJoint root, byte[]?[] names)
    {
        var stack = new Stack<(BvhJoint Joint, int Depth, bool Close)>();
        stack.Push((root, 0, false));
        while (stack.Count > 0)
        {
            (BvhJoint joint, int depth, bool close) = stack.Pop();
            if (close)
            {
                layout.Line(depth, "}"u8);
                continue;
            }

            WriteJointHead(layout, joint, names, depth);
            if (joint.IsEndSite)
            {
                layout.Line(depth, "}"u8);
                continue;
            }

            stack.Push((joint, depth, true));
            for (int i = joint.Children.Count - 1; i >= 0; i--)
            {
                stack.Push((joint.Children[i], depth + 1, false));
            }
        }
    }

    /// <summary>Writes a node's name line, its '{', its OFFSET and (for a joint) its CHANNELS line.</summary>
    private static void WriteJointHead(Layout layout, BvhJoint joint, byte[]?[] names, int depth)
    {
        Utf8Buffer sink = layout.Sink;
        layout.StartLine(depth);
        if (joint.IsEndSite)
        {
            sink.Append("End Site"u8);
        }
        else
        {
            sink.Append(joint.IsRoot ? "ROOT "u8 : "JOINT "u8);
            sink.Append(names[joint.Index]);
        }

        layout.EndLine();
        layout.Line(depth, "{"u8);
        layout.StartLine(depth + 1);
        sink.Append("OFFSET"u8);
        AppendOffset(sink, joint.Offset.X, layout.Decimals);
        AppendOffset(sink, joint.Offset.Y, layout.Decimals);
        AppendOffset(sink, joint.Offset.Z, layout.Decimals);
        layout.EndLine();
        if (joint.IsEndSite)
        {
            return;
        }

        layout.StartLine(depth + 1);
        sink.Append("CHANNELS "u8);
        AppendInteger(sink, joint.Channels.Count);
        foreach (BvhChannel channel in joint.Channels)
        {
            sink.Append((byte)' ');
            sink.Append(ChannelName(channel));
        }

        layout.EndLine();
    }

    private static void WriteMotionHeader(Layout layout, BvhData data)
    {
        Utf8Buffer sink = layout.Sink;
        sink.Append("MOTION"u8);
        layout.EndLine();
        sink.Append("Frames: "u8);
        AppendInteger(sink, data.FrameCount);
        layout.EndLine();
        sink.Append("Frame Time: "u8);
        Span<byte> free = sink.Free;
        if (!data.FrameTime.TryFormat(free, out int written, "R", CultureInfo.InvariantCulture))
        {
            throw new InvalidOperationException("The frame time does not fit the buffer.");
        }

        sink.Advance(written);
        layout.EndLine();
    }

    /// <summary>Writes one line per frame; without channels a frame has no values, so there are no lines.</summary>
    private static void WriteFrames(Layout layout, BvhData data)
    {
        int channels = data.ChannelCount;
        if (channels == 0)
        {
            return;
        }

        Utf8Buffer sink = layout.Sink;
        ReadOnlySpan<double> motion = data.Motion.Span;
        for (int start = 0; start < motion.Length; start += channels)
        {
            ReadOnlySpan<double> frame = motion.Slice(start, channels);
            for (int i = 0; i < frame.Length; i++)
            {
                if (i > 0)
                {
                    sink.Append((byte)' ');
                }

                sink.Advance(FixedFormatter.Format(frame[i], layout.Decimals, sink.Free));
            }

            layout.EndLine();
        }
    }

    /// <summary>Where the text goes and how its lines are laid out.</summary>
    private readonly record struct Layout(Utf8Buffer Sink, byte[] NewLine, byte[] Indent, int Decimals)
    {
        /// <summary>Writes the indentation for <paramref name="depth"/>, which stops growing past <see cref="MaxIndentDepth"/>.</summary>
        public void StartLine(int depth)
        {
            if (Indent.Length == 0)
            {
                return;
            }

            for (int i = 0; i < Math.Min(depth, MaxIndentDepth); i++)
            {
                Sink.Append(Indent);
            }
        }

        public void EndLine() => Sink.Append(NewLine);

        /// <summary>Writes a whole indented line.</summary>
        public void Line(int depth, ReadOnlySpan<byte> text)
        {
            StartLine(depth);
            Sink.Append(text);
            EndLine();
        }
    }

    private static void AppendInteger(Utf8Buffer sink, int value)
    {
        value.TryFormat(sink.Free, out int written, default, CultureInfo.InvariantCulture);
        sink.Advance(written);
    }

    /// <summary>
    /// Writes a space and an OFFSET coordinate with at least <paramref name="decimals"/> decimals: the
    /// fewest, up to <see cref="BvhWriteOptions.MaxDecimals"/>, that read back as the same double, else
    /// the round-trip form.
    /// </summary>
    private static void AppendOffset(Utf8Buffer sink, double value, int decimals)
    {
        sink.Append((byte)' ');
        Span<byte> free = sink.Free;
        for (int d = decimals; d <= BvhWriteOptions.MaxDecimals; d++)
        {
            int length = FixedFormatter.Format(value, d, free);
            if (BvhNumber.TryParse(free[..length], out double parsed) && parsed == value)
            {
                sink.Advance(length);
                return;
            }
        }

        if (!value.TryFormat(free, out int written, "R", CultureInfo.InvariantCulture))
        {
            throw new InvalidOperationException("The offset does not fit the buffer.");
        }

        sink.Advance(written);
    }

    private static ReadOnlySpan<byte> ChannelName(BvhChannel channel) => channel.ToBvhNameUtf8();
}
