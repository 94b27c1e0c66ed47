using System.Text;
using System.Text.Json;
using BvhAnimator.Rotations;

namespace BvhAnimator.Internal;

/// <summary>Writes every node's world matrix <c>M'</c> per frame, as CSV or JSON.</summary>
/// <remarks>
/// <para>
/// CSV: header <c>frame,time,joint,m11,m12,...,m44</c>, one row per node per frame, the 16 elements
/// row by row (column-vector convention, <c>p' = M' * p</c>: the translation is <c>m14, m24, m34</c>). JSON:
/// <c>{"source", "frameTime", "joints", "parents", "frames": [{"frame", "time", "matrices": [[16 numbers], ...]}]}</c>.
/// A <see cref="NodeSelection"/> limits the nodes written (JSON parents then index the selection, as <see cref="NodeSelection.ParentIndices"/> says).
/// Numbers use the invariant culture and a fixed number of decimals; frames are 0-based and times in seconds.
/// </para>
/// <para>
/// Construct it over a stream to write frames one by one (<see cref="WriteFrame"/>, then <see cref="Complete"/>),
/// or write any <see cref="FrameSource"/> (a whole take: <see cref="FrameSource.FromData"/>) with a <see cref="WorldMatrixWriteOptions"/>
/// through <see cref="FrameWriter"/>, to a stream, a text writer, a file or a string.
/// </para>
/// </remarks>
internal sealed class WorldMatrixWriter
{
    private readonly Stream _output;
    private readonly BvhSkeleton _skeleton;
    private readonly int _precision;
    private readonly Utf8Buffer? _csv;
    private readonly Utf8JsonWriter? _json;
    private readonly byte[][] _names;
    private readonly int[] _nodes;

    /// <summary>Creates the writer and writes what comes before the first frame.</summary>
    /// <param name="output">The stream written to; flushed, not closed, by <see cref="Complete"/>.</param>
    /// <param name="skeleton">The hierarchy.</param>
    /// <param name="frameTime">Seconds per frame (written by JSON).</param>
    /// <param name="sourceName">The source's name (written by JSON).</param>
    /// <param name="format">CSV or JSON.</param>
    /// <param name="precision">Decimals, 0 to 15.</param>
    /// <param name="nodes">The nodes written (<see cref="NodeSelection.Parse"/>), of <paramref name="skeleton"/>; every node when null.</param>
    /// <exception cref="ArgumentException"><paramref name="nodes"/> selects nodes of another skeleton.</exception>
    public WorldMatrixWriter(Stream output, BvhSkeleton skeleton, double frameTime, string sourceName, MatrixFormat format, int precision = 6, NodeSelection? nodes = null)
    {
        ArgumentNullException.ThrowIfNull(output);
        ArgumentNullException.ThrowIfNull(skeleton);
        ArgumentNullException.ThrowIfNull(sourceName);
        Guard.Defined(format);
        _output = output;
        _skeleton = skeleton;
        _precision = Guard.Precision(precision);
        Nodes = BvhPositionWriter.Selection(skeleton, nodes);
        _nodes = Nodes.IndexArray;
        _names = [.. _nodes.Select(i => Encoding.UTF8.GetBytes(CsvText.Quote(skeleton.Joints[i].UniqueName)))];
        if (format == MatrixFormat.Json)
        {
            _json = JsonNumbers.StartDocument(output, Nodes, frameTime, sourceName);
        }
        else
        {
            _csv = new Utf8Buffer(output);
            _csv.Append("frame,time,joint,m11,m12,m13,m14,m21,m22,m23,m24,m31,m32,m33,m34,m41,m42,m43,m44\n"u8);
        }
    }

    /// <summary>The hierarchy written.</summary>
    public BvhSkeleton Skeleton => _skeleton;

    /// <summary>The nodes written, in HIERARCHY order: every node unless a selection was given.</summary>
    public NodeSelection Nodes { get; }

    /// <summary>Writes one frame's world matrices.</summary>
    /// <param name="frame">The 0-based frame number.</param>
    /// <param name="time">The frame's time in seconds.</param>
    /// <param name="world">Every node's world matrix, by <see cref="BvhJoint.Index"/>.</param>
    public void WriteFrame(int frame, double time, ReadOnlySpan<Matrix4d> world)
    {
        if (world.Length < _skeleton.Joints.Count)
        {
            throw new ArgumentException($"{_skeleton.Joints.Count} matrices are needed; {world.Length} were given.", nameof(world));
        }

        if (_json is not null)
        {
            WriteJsonFrame(_json, frame, time, world);
        }
        else
        {
            WriteCsvFrame(_csv!, frame, time, world);
        }
    }

    /// <summary>Writes what follows the last frame and flushes.</summary>
    public void Complete()
    {
        if (_json is not null)
        {
            JsonNumbers.EndDocument(_json, _output);
            return;
        }

        _csv!.Flush();
        _output.Flush();
    }

    /// <summary>Whether frames format apart, in any order and on several threads (<see cref="FormatFrame"/>): CSV rows do; a JSON document does not.</summary>
    internal bool CanFormatFramesApart => _csv is not null;

    /// <summary>An estimate of one CSV frame's bytes, to size the parallel pipeline's blocks.</summary>
    internal long FormattedFrameBytes =>
        _nodes.Length * ((_names.Length == 0 ? 0 : _names.Max(n => (long)n.Length)) + (16L * (_precision + 24)) + CsvText.RowStartLength + 1);

    /// <summary>Formats one CSV frame into <paramref name="sink"/>; thread-safe (it reads only what the constructor set).</summary>
    internal void FormatFrame(int frame, double time, ReadOnlySpan<Matrix4d> world, Utf8Buffer sink) => WriteCsvFrame(sink, frame, time, world);

    /// <summary>Writes bytes <see cref="FormatFrame"/> made, in frame order.</summary>
    internal void WriteFormatted(ReadOnlySpan<byte> bytes) => _csv!.AppendLarge(bytes);

    private void WriteJsonFrame(Utf8JsonWriter json, int frame, double time, ReadOnlySpan<Matrix4d> world)
    {
        json.WriteStartObject();
        json.WriteNumber("frame", frame);
        JsonNumbers.WriteTime(json, frame, time, _precision);
        json.WriteStartArray("matrices");
        foreach (int i in _nodes)
        {
            json.WriteStartArray();
            for (int e = 0; e < 16; e++)
            {
                JsonNumbers.WriteFixed(json, world[i][e / 4, e % 4], _precision, _skeleton.Joints[i].Name);
            }

            json.WriteEndArray();
        }

        json.WriteEndArray();
        json.WriteEndObject();
        JsonNumbers.FlushIfFull(json);
    }

    private void WriteCsvFrame(Utf8Buffer csv, int frame, double time, ReadOnlySpan<Matrix4d> world)
    {
        BvhOverflowException.CheckTime(time, frame);
        Span<byte> prefix = stackalloc byte[CsvText.RowStartLength];
        prefix = prefix[..CsvText.FormatRowStart(frame, time, _precision, prefix)];
        for (int k = 0; k < _nodes.Length; k++)
        {
            int i = _nodes[k];
            csv.Append(prefix);
            csv.Append(_names[k]);
            for (int e = 0; e < 16; e++)
            {
                Span<byte> free = csv.Free;
                free[0] = (byte)',';
                csv.Advance(1 + FixedFormatter.Format(world[i][e / 4, e % 4], _precision, free[1..]));
            }

            csv.Append((byte)'\n');
        }
    }
}
