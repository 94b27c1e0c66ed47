using System.Globalization;
using System.Text;

namespace BvhAnimator.Internal;

/// <summary>BVH text as <see cref="BvhWriter"/> lays it out, in pieces: the hierarchy, the motion header, one frame's line.</summary>
internal static class BvhTextLayout
{
    /// <summary>Indentation stops growing past this depth, keeping output linear in size for absurd chains.</summary>
    private const int MaxIndentDepth = 64;

    private static readonly UTF8Encoding s_strictUtf8 = new(encoderShouldEmitUTF8Identifier: false, throwOnInvalidBytes: true);

    /// <summary>The layout <paramref name="options"/> asks for, written to <paramref name="sink"/>.</summary>
    public static Layout For(Utf8Buffer sink, BvhWriteOptions options) =>
        new(sink, Encoding.ASCII.GetBytes(options.NewLine), Encoding.ASCII.GetBytes(options.Indent), options.Precision);

    /// <summary>Each node's name as UTF-8, by <see cref="BvhJoint.Index"/> (null for End Sites), checked to read back.</summary>
    /// <exception cref="ArgumentException">A joint name would not read back (the parameter named is <c>data</c>).</exception>
    public static byte[]?[] EncodeNames(BvhSkeleton skeleton)
    {
        IReadOnlyList<BvhJoint> joints = skeleton.Joints;
        byte[]?[] names = new byte[joints.Count][];
        for (int i = 0; i < joints.Count; i++)
        {
            BvhJoint joint = joints[i];
            if (!joint.IsEndSite)
            {
                names[i] = EncodeName(joint.Name);
            }
        }

        return names;
    }

    /// <summary>Writes <c>HIERARCHY</c> and every root's tree in order.</summary>
    public static void WriteHierarchy(Layout layout, BvhSkeleton skeleton, byte[]?[] names)
    {
        layout.Sink.Append("HIERARCHY"u8);
        layout.EndLine();
        foreach (BvhJoint root in skeleton.Roots)
        {
            WriteTree(layout, root, names);
        }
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

    /// <summary>Writes <c>MOTION</c>, <c>Frames: N</c> and <c>Frame Time: T</c> (round-trip form).</summary>
    public static void WriteMotionHeader(Layout layout, int frameCount, double frameTime)
    {
        Utf8Buffer sink = layout.Sink;
        sink.Append("MOTION"u8);
        layout.EndLine();
        sink.Append("Frames: "u8);
        AppendInteger(sink, frameCount);
        layout.EndLine();
        sink.Append("Frame Time: "u8);
        Span<byte> free = sink.Free;
        if (!frameTime.TryFormat(free, out int written, "R", CultureInfo.InvariantCulture))
        {
            throw new InvalidOperationException("The frame time does not fit the buffer.");
        }

        sink.Advance(written);
        layout.EndLine();
    }

    /// <summary>Writes one frame's line, its values separated by single spaces; without channels a frame has no values, so no line.</summary>
    public static void WriteFrame(Layout layout, ReadOnlySpan<double> frame)
    {
        if (frame.Length == 0)
        {
            return;
        }

        Utf8Buffer sink = layout.Sink;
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

    /// <summary>Where the text goes and how its lines are laid out.</summary>
    public readonly record struct Layout(Utf8Buffer Sink, byte[] NewLine, byte[] Indent, int Decimals)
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
    /// fewest, up to <see cref="Guard.MaxPrecision"/>, that read back as the same double, else
    /// the round-trip form.
    /// </summary>
    private static void AppendOffset(Utf8Buffer sink, double value, int decimals)
    {
        sink.Append((byte)' ');
        Span<byte> free = sink.Free;
        for (int d = decimals; d <= Guard.MaxPrecision; d++)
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
