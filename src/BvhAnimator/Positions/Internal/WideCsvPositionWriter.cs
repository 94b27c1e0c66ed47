using System.Globalization;
using System.Runtime.CompilerServices;
using System.Text;

namespace BvhAnimator.Internal;

/// <summary>CSV with one row per frame: <c>frame,time,&lt;node&gt;.x,&lt;node&gt;.y,&lt;node&gt;.z,...</c>, nodes in HIERARCHY order.</summary>
/// <remarks>The layout data-frame libraries load directly; header names are quoted as RFC 4180 says when needed.</remarks>
internal sealed class WideCsvPositionWriter : FrameFormattingWriter
{
    /// <summary>Creates the writer and writes the header line.</summary>
    /// <param name="output">The stream written to.</param>
    /// <param name="skeleton">The hierarchy whose nodes are written.</param>
    /// <param name="frameTime">Seconds per frame.</param>
    /// <param name="precision">Decimals per coordinate, 0 to 15.</param>
    /// <param name="nodes">The nodes written, of <paramref name="skeleton"/>; every node when null.</param>
    public WideCsvPositionWriter(Stream output, BvhSkeleton skeleton, double frameTime, int precision = 6, NodeSelection? nodes = null)
        : base(output, skeleton, frameTime, precision, nodes)
    {
        var header = new StringBuilder("frame,time");
        foreach (BvhJoint joint in SelectedJoints)
        {
            foreach (string axis in new[] { ".x", ".y", ".z" })
            {
                header.Append(',').Append(CsvText.Quote(joint.UniqueName + axis));
            }
        }

        WriteHeader(Encoding.UTF8.GetBytes(header.Append('\n').ToString()));
    }

    [MethodImpl(MethodImplOptions.AggressiveOptimization)]
    internal override void FormatFrame(int frame, double time, ReadOnlySpan<Vector3d> positions, Utf8Buffer sink)
    {
        Span<byte> free = sink.Free;
        frame.TryFormat(free, out int n, default, CultureInfo.InvariantCulture);
        free[n++] = (byte)',';
        n += FormatTime(time, free[n..]);
        int[] nodes = NodeIndices;
        for (int i = 0; i < nodes.Length; i++)
        {
            // The buffer's free room is asked for again only when a point might not fit what is left of it.
            if (free.Length - n < CsvPointLength)
            {
                sink.Advance(n);
                free = sink.Free;
                n = 0;
            }

            n += FormatCsvPoint(positions[nodes[i]], free[n..]);
        }

        sink.Advance(n);
        sink.Append((byte)'\n');
    }
}
