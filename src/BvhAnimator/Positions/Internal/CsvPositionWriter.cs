using System.Runtime.CompilerServices;
using System.Text;

namespace BvhAnimator.Internal;

/// <summary>CSV: <c>frame,time,joint,x,y,z</c>, one row per node per frame.</summary>
/// <remarks>Joint names that contain a comma, a quote or a line end are quoted as RFC 4180 says.</remarks>
internal sealed class CsvPositionWriter : FrameFormattingWriter
{
    private readonly byte[][] _names;
    private readonly int[] _nodes;

    /// <summary>Creates the writer and writes the header line.</summary>
    /// <param name="output">The stream written to.</param>
    /// <param name="skeleton">The hierarchy whose nodes are written.</param>
    /// <param name="frameTime">Seconds per frame.</param>
    /// <param name="precision">Decimals per coordinate, 0 to 15.</param>
    /// <param name="nodes">The nodes written, of <paramref name="skeleton"/>; every node when null.</param>
    public CsvPositionWriter(Stream output, BvhSkeleton skeleton, double frameTime, int precision = 6, NodeSelection? nodes = null)
        : base(output, skeleton, frameTime, precision, nodes)
    {
        _nodes = NodeIndices;
        _names = [.. SelectedJoints.Select(j => Encoding.UTF8.GetBytes(CsvText.Quote(j.UniqueName)))];
        WriteHeader("frame,time,joint,x,y,z\n"u8);
    }

    [MethodImpl(MethodImplOptions.AggressiveOptimization)]
    internal override void FormatFrame(int frame, double time, ReadOnlySpan<Vector3d> positions, Utf8Buffer sink)
    {
        Span<byte> prefix = stackalloc byte[CsvText.RowStartLength];
        prefix = prefix[..CsvText.FormatRowStart(frame, time, Precision, prefix)];
        for (int i = 0; i < _names.Length; i++)
        {
            sink.Append(prefix);
            sink.Append(_names[i]);
            Span<byte> free = sink.Free;
            int n = FormatCsvPoint(positions[_nodes[i]], free);
            free[n++] = (byte)'\n';
            sink.Advance(n);
        }
    }
}
