using System.Globalization;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
using System.Text;

namespace BvhAnimator.Internal;

/// <summary>A readable block per frame: <c>Frame N (t = S s)</c>, then one aligned line per node.</summary>
/// <remarks>
/// Nodes are named by <see cref="BvhJoint.UniqueName"/> with control characters escaped
/// (<see cref="BvhText.EscapeControls"/>). Names are padded to the longest one of at most
/// <see cref="MaxPaddedWidth"/> characters; a longer name is written whole and not padded to.
/// </remarks>
internal sealed class TextPositionWriter : FrameFormattingWriter
{
    /// <summary>The widest name column: longer names are not padded to.</summary>
    public static int MaxPaddedWidth => 32;

    /// <summary>
    /// The bytes a column is written in at once: more than the widest padding and space (the width is
    /// <c>precision + 7</c>, at most 22), and as many as most numbers take.
    /// </summary>
    private const int ColumnBlock = 32;

    private readonly byte[][] _paddedNames;
    private readonly int[] _nodes;
    private readonly int _width;

    /// <summary>Creates the writer.</summary>
    /// <param name="output">The stream written to.</param>
    /// <param name="skeleton">The hierarchy whose nodes are written.</param>
    /// <param name="frameTime">Seconds per frame.</param>
    /// <param name="precision">Decimals per coordinate, 0 to 15.</param>
    /// <param name="nodes">The nodes written, of <paramref name="skeleton"/>; every node when null.</param>
    public TextPositionWriter(Stream output, BvhSkeleton skeleton, double frameTime, int precision = 6, NodeSelection? nodes = null)
        : base(output, skeleton, frameTime, precision, nodes)
    {
        _nodes = NodeIndices;
        string[] names = [.. SelectedJoints.Select(j => BvhText.EscapeControls(j.UniqueName))];
        int nameWidth = Math.Min(MaxPaddedWidth, names.Max(n => n.Length <= MaxPaddedWidth ? n.Length : 0));
        _paddedNames = [.. names.Select(n => Encoding.UTF8.GetBytes("  " + n.PadRight(nameWidth)))];
        _width = precision + 7;
    }

    [MethodImpl(MethodImplOptions.AggressiveOptimization)]
    internal override void FormatFrame(int frame, double time, ReadOnlySpan<Vector3d> positions, Utf8Buffer sink)
    {
        Span<byte> free = sink.Free;
        int n = 0;
        "Frame "u8.CopyTo(free);
        n += 6;
        frame.TryFormat(free[n..], out int written, default, CultureInfo.InvariantCulture);
        n += written;
        " (t = "u8.CopyTo(free[n..]);
        n += 6;
        n += FormatTime(time, free[n..]);
        " s)\n"u8.CopyTo(free[n..]);
        n += 4;
        sink.Advance(n);

        Span<byte> number = stackalloc byte[FixedFormatter.MaxLength];
        for (int i = 0; i < _paddedNames.Length; i++)
        {
            sink.Append(_paddedNames[i]);
            Vector3d p = positions[_nodes[i]];
            AppendColumn(sink, p.X, number);
            AppendColumn(sink, p.Y, number);
            AppendColumn(sink, p.Z, number);
            sink.Append((byte)'\n');
        }

        sink.Append((byte)'\n');
    }

    /// <summary>Writes a space and <paramref name="value"/> right-aligned in <see cref="_width"/> columns.</summary>
    /// <param name="sink">The output.</param>
    /// <param name="value">The coordinate.</param>
    /// <param name="scratch">At least <see cref="FixedFormatter.MaxLength"/> bytes.</param>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private void AppendColumn(Utf8Buffer sink, double value, Span<byte> scratch)
    {
        int length = FormatCoordinate(value, scratch);
        int pad = Math.Max(0, _width - length);
        Span<byte> free = sink.Free;
        if (length <= ColumnBlock && free.Length >= 2 * ColumnBlock)
        {
            // Fixed-size blocks instead of a fill and a copy of the exact lengths: a block of spaces for the
            // separating space and the padding, then the number's block on it.
            ref byte target = ref MemoryMarshal.GetReference(free);
            Unsafe.InitBlockUnaligned(ref target, (byte)' ', ColumnBlock);
            Unsafe.CopyBlockUnaligned(ref Unsafe.Add(ref target, 1 + pad), ref MemoryMarshal.GetReference(scratch), ColumnBlock);
        }
        else
        {
            free[..(pad + 1)].Fill((byte)' ');
            scratch[..length].CopyTo(free[(pad + 1)..]);
        }

        sink.Advance(pad + 1 + length);
    }
}
