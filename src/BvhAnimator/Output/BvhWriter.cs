using System.Globalization;
using System.Text;
using BvhAnimator.Internal;

namespace BvhAnimator.Output;

/// <summary>How <see cref="BvhWriter"/> lays out its text.</summary>
/// <remarks>Every property is checked when it is set, so an options object is always valid.</remarks>
public sealed class BvhWriteOptions
{
    /// <summary>The largest number of decimals <see cref="Decimals"/> accepts.</summary>
    public const int MaxDecimals = 15;

    private readonly int _decimals = 6;
    private readonly string _indent = "\t";
    private readonly string _newLine = "\n";

    /// <summary>
    /// Decimals per motion value, 0 to <see cref="MaxDecimals"/>; 6 by default. Values are rounded to the
    /// nearest such decimal, as the runtime's <c>"F"</c> format rounds, so a value read back differs
    /// from the one written by at most half a unit in the last place: 0.5e-6 for 6 decimals, in the
    /// channel's unit (the file's length unit for positions, degrees for rotations).
    /// </summary>
    /// <remarks>OFFSETs use at least this many decimals, and more when fewer would not read back exactly.</remarks>
    /// <exception cref="ArgumentOutOfRangeException">The value is negative or above <see cref="MaxDecimals"/>.</exception>
    public int Decimals
    {
        get => _decimals;
        init
        {
            ArgumentOutOfRangeException.ThrowIfNegative(value);
            ArgumentOutOfRangeException.ThrowIfGreaterThan(value, MaxDecimals);
            _decimals = value;
        }
    }

    /// <summary>The text written once per level of depth before each HIERARCHY line; one tab by default.</summary>
    /// <remarks>
    /// Spaces and tabs only (the empty string too: no indentation). Indentation stops growing past
    /// 64 levels, so that absurdly deep chains still give output linear in their size.
    /// </remarks>
    /// <exception cref="ArgumentNullException">The value is null.</exception>
    /// <exception cref="ArgumentException">The value holds something other than spaces and tabs.</exception>
    public string Indent
    {
        get => _indent;
        init
        {
            ArgumentNullException.ThrowIfNull(value);
            if (value.AsSpan().IndexOfAnyExcept(' ', '\t') >= 0)
            {
                throw new ArgumentException("The indent may hold only spaces and tabs.", nameof(value));
            }

            _indent = value;
        }
    }

    /// <summary>The line end: <c>"\n"</c> (the default), <c>"\r\n"</c> or <c>"\r"</c>. Every line, the last included, ends with it.</summary>
    /// <exception cref="ArgumentException">The value is not one of the three line ends.</exception>
    public string NewLine
    {
        get => _newLine;
        init
        {
            if (value is not ("\n" or "\r\n" or "\r"))
            {
                throw new ArgumentException("The line end must be \"\\n\", \"\\r\\n\" or \"\\r\".", nameof(value));
            }

            _newLine = value;
        }
    }
}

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
    /// <param name="output">A writable stream, written from its current position.</param>
    /// <param name="options">The layout; the defaults (6 decimals, tab indent, LF line ends) when null.</param>
    /// <exception cref="ArgumentNullException"><paramref name="data"/> or <paramref name="output"/> is null.</exception>
    /// <exception cref="ArgumentException">
    /// The stream is not writable, a joint name would not read back, or a motion value is not finite;
    /// nothing has been written then.
    /// </exception>
    /// <exception cref="IOException">The stream fails.</exception>
    public static void Write(BvhData data, Stream output, BvhWriteOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(data);
        ArgumentNullException.ThrowIfNull(output);
        if (!output.CanWrite)
        {
            throw new ArgumentException("The stream is not writable.", nameof(output));
        }

        byte[]?[] names = Check(data);
        WriteCore(data, names, output, options ?? s_defaultOptions);
        output.Flush();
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
        using var output = SafeFileOutput.Open(path);
        WriteCore(data, names, output.Stream, options ?? s_defaultOptions);
        output.Commit(flushToDisk: true);
    }

    /// <summary>Writes <paramref name="data"/> as BVH text into a string.</summary>
    /// <param name="data">The file to write.</param>
    /// <param name="options">The layout; the defaults (6 decimals, tab indent, LF line ends) when null.</param>
    /// <returns>The whole file's text.</returns>
    /// <exception cref="ArgumentNullException"><paramref name="data"/> is null.</exception>
    /// <exception cref="ArgumentException">A joint name would not read back, or a motion value is not finite.</exception>
    public static string WriteToString(BvhData data, BvhWriteOptions? options = null)
    {
        using var stream = new MemoryStream();
        Write(data, stream, options);
        return Encoding.UTF8.GetString(stream.GetBuffer(), 0, checked((int)stream.Length));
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
        var sink = new Utf8Buffer(output);
        byte[] newLine = Encoding.ASCII.GetBytes(options.NewLine);
        byte[] indent = Encoding.ASCII.GetBytes(options.Indent);
        int decimals = options.Decimals;

        sink.Append("HIERARCHY"u8);
        sink.Append(newLine);

        // Depth-first, children in order; a Close entry writes the '}' after a joint's children.
        var stack = new Stack<(BvhJoint Joint, int Depth, bool Close)>();
        foreach (BvhJoint root in data.Roots)
        {
            stack.Push((root, 0, false));
            while (stack.Count > 0)
            {
                (BvhJoint joint, int depth, bool close) = stack.Pop();
                if (close)
                {
                    AppendIndent(sink, indent, depth);
                    sink.Append((byte)'}');
                    sink.Append(newLine);
                    continue;
                }

                AppendIndent(sink, indent, depth);
                if (joint.IsEndSite)
                {
                    sink.Append("End Site"u8);
                }
                else
                {
                    sink.Append(joint.IsRoot ? "ROOT "u8 : "JOINT "u8);
                    sink.Append(names[joint.Index]);
                }

                sink.Append(newLine);
                AppendIndent(sink, indent, depth);
                sink.Append((byte)'{');
                sink.Append(newLine);

                AppendIndent(sink, indent, depth + 1);
                sink.Append("OFFSET"u8);
                AppendOffset(sink, joint.Offset.X, decimals);
                AppendOffset(sink, joint.Offset.Y, decimals);
                AppendOffset(sink, joint.Offset.Z, decimals);
                sink.Append(newLine);

                if (joint.IsEndSite)
                {
                    AppendIndent(sink, indent, depth);
                    sink.Append((byte)'}');
                    sink.Append(newLine);
                    continue;
                }

                AppendIndent(sink, indent, depth + 1);
                sink.Append("CHANNELS "u8);
                AppendInteger(sink, joint.Channels.Count);
                foreach (BvhChannel channel in joint.Channels)
                {
                    sink.Append((byte)' ');
                    sink.Append(ChannelName(channel));
                }

                sink.Append(newLine);
                stack.Push((joint, depth, true));
                for (int i = joint.Children.Count - 1; i >= 0; i--)
                {
                    stack.Push((joint.Children[i], depth + 1, false));
                }
            }
        }

        sink.Append("MOTION"u8);
        sink.Append(newLine);
        sink.Append("Frames: "u8);
        AppendInteger(sink, data.FrameCount);
        sink.Append(newLine);
        sink.Append("Frame Time: "u8);
        Span<byte> free = sink.Free;
        if (!data.FrameTime.TryFormat(free, out int written, "R", CultureInfo.InvariantCulture))
        {
            throw new InvalidOperationException("The frame time does not fit the buffer.");
        }

        sink.Advance(written);
        sink.Append(newLine);

        // Without channels a frame has no values, so there are no lines to write.
        int channels = data.ChannelCount;
        if (channels > 0)
        {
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

                    sink.Advance(FixedFormatter.Format(frame[i], decimals, sink.Free));
                }

                sink.Append(newLine);
            }
        }

        sink.Flush();
    }

    private static void AppendIndent(Utf8Buffer sink, byte[] indent, int depth)
    {
        if (indent.Length == 0)
        {
            return;
        }

        for (int i = 0; i < Math.Min(depth, MaxIndentDepth); i++)
        {
            sink.Append(indent);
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
