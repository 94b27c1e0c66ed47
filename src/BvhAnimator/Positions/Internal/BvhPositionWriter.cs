using BvhAnimator.Positions;

namespace BvhAnimator.Internal;

/// <summary>Writes world positions, frame by frame, as UTF-8 text.</summary>
/// <remarks>
/// <para>
/// Rows follow HIERARCHY order (<see cref="BvhJoint.Index"/>), End Sites included (only the <see cref="Nodes"/> selected, when a selection is given); frames are numbered
/// 0-based as in the file and <c>time = frame * FrameTime</c> seconds. Numbers are written with the
/// invariant culture and a fixed number of decimals (<see cref="Precision"/>; times with at least 6);
/// a value that rounds to zero is written without a minus sign.
/// </para>
/// <para>Call <see cref="WriteFrame(int, ReadOnlySpan{Vector3d})"/> for each frame in order, then <see cref="Complete"/>.</para>
/// </remarks>
internal abstract class BvhPositionWriter
{
    /// <summary>Sets up the writer.</summary>
    /// <param name="output">The stream written to; it is flushed, not closed, by <see cref="Complete"/>.</param>
    /// <param name="skeleton">The hierarchy whose nodes are written.</param>
    /// <param name="frameTime">Seconds per frame.</param>
    /// <param name="precision">Decimals per coordinate, 0 to 15.</param>
    /// <param name="nodes">The nodes written, of <paramref name="skeleton"/>; every node when null.</param>
    protected BvhPositionWriter(Stream output, BvhSkeleton skeleton, double frameTime, int precision, NodeSelection? nodes = null)
    {
        ArgumentNullException.ThrowIfNull(output);
        ArgumentNullException.ThrowIfNull(skeleton);
        Output = output;
        Skeleton = skeleton;
        FrameTime = frameTime;
        Precision = Guard.Precision(precision);
        Nodes = Selection(skeleton, nodes);
    }

    /// <summary>The hierarchy whose nodes are written.</summary>
    public BvhSkeleton Skeleton { get; }

    /// <summary>Seconds per frame.</summary>
    public double FrameTime { get; }

    /// <summary>Decimals per coordinate.</summary>
    public int Precision { get; }

    /// <summary>The nodes written, in HIERARCHY order: every node unless a selection was given.</summary>
    public NodeSelection Nodes { get; }

    /// <summary>The stream written to.</summary>
    protected Stream Output { get; }

    /// <summary>Creates the writer for <paramref name="format"/>.</summary>
    /// <param name="format">The format.</param>
    /// <param name="output">The stream written to.</param>
    /// <param name="data">The file whose positions are written (its skeleton, frame time and source name).</param>
    /// <param name="precision">Decimals per coordinate, 0 to 15.</param>
    /// <returns>A new writer.</returns>
    public static BvhPositionWriter Create(PositionFormat format, Stream output, BvhData data, int precision = 6)
    {
        ArgumentNullException.ThrowIfNull(data);
        return Create(format, output, data.Skeleton, data.FrameTime, data.SourceName, precision);
    }

    /// <summary>Creates the writer for <paramref name="format"/>.</summary>
    /// <param name="format">The format.</param>
    /// <param name="output">The stream written to.</param>
    /// <param name="skeleton">The hierarchy whose nodes are written.</param>
    /// <param name="frameTime">Seconds per frame.</param>
    /// <param name="sourceName">The source's name (written by the JSON format).</param>
    /// <param name="precision">Decimals per coordinate, 0 to 15.</param>
    /// <param name="nodes">The nodes written (<see cref="NodeSelection.Parse"/>), of <paramref name="skeleton"/>; every node when null.</param>
    /// <returns>A new writer.</returns>
    /// <exception cref="ArgumentException"><paramref name="nodes"/> selects nodes of another skeleton.</exception>
    public static BvhPositionWriter Create(PositionFormat format, Stream output, BvhSkeleton skeleton, double frameTime, string sourceName, int precision = 6, NodeSelection? nodes = null)
    {
        ArgumentNullException.ThrowIfNull(sourceName);
        return format switch
        {
            PositionFormat.Text => new TextPositionWriter(output, skeleton, frameTime, precision, nodes),
            PositionFormat.Csv => new CsvPositionWriter(output, skeleton, frameTime, precision, nodes),
            PositionFormat.WideCsv => new WideCsvPositionWriter(output, skeleton, frameTime, precision, nodes),
            PositionFormat.Json => new JsonPositionWriter(output, skeleton, frameTime, sourceName, precision, nodes),
            _ => throw new ArgumentOutOfRangeException(nameof(format), format, "Unknown position format."),
        };
    }

    /// <summary>Writes one frame.</summary>
    /// <param name="frame">The 0-based frame index in the file.</param>
    /// <param name="positions">The world position of every node, by <see cref="BvhJoint.Index"/>.</param>
    public void WriteFrame(int frame, ReadOnlySpan<Vector3d> positions) => WriteFrame(frame, frame * FrameTime, positions);

    /// <summary>Writes one frame with an explicit time, for poses sampled between frames.</summary>
    /// <param name="frame">The 0-based frame (or sample) number written.</param>
    /// <param name="time">The time written, in seconds.</param>
    /// <param name="positions">The world position of every node, by <see cref="BvhJoint.Index"/>.</param>
    public abstract void WriteFrame(int frame, double time, ReadOnlySpan<Vector3d> positions);

    /// <summary>Writes what follows the last frame and flushes the stream.</summary>
    public abstract void Complete();

    /// <summary>Formats a coordinate with <see cref="Precision"/> decimals into <paramref name="destination"/>.</summary>
    /// <param name="value">The value.</param>
    /// <param name="destination">At least 350 bytes.</param>
    /// <returns>The number of bytes written.</returns>
    protected int FormatCoordinate(double value, Span<byte> destination) => FixedFormatter.Format(value, Precision, destination);

    /// <summary>Formats a time in seconds with at least 6 decimals into <paramref name="destination"/>.</summary>
    /// <param name="seconds">The time.</param>
    /// <param name="destination">At least 350 bytes.</param>
    /// <returns>The number of bytes written.</returns>
    protected int FormatTime(double seconds, Span<byte> destination) => FixedFormatter.Format(seconds, Math.Max(Precision, 6), destination);

    /// <summary>Checks that a frame's buffer has a position for every node.</summary>
    /// <param name="positions">The buffer.</param>
    protected void CheckPositions(ReadOnlySpan<Vector3d> positions)
    {
        if (positions.Length < Skeleton.Joints.Count)
        {
            throw new ArgumentException($"{Skeleton.Joints.Count} positions are needed; {positions.Length} were given.", nameof(positions));
        }
    }

    /// <summary>The selection's indices, for the formatting loops.</summary>
    internal int[] NodeIndices => Nodes.IndexArray;

    /// <summary>The selected nodes, in HIERARCHY order.</summary>
    internal IEnumerable<BvhJoint> SelectedJoints => Nodes.IndexArray.Select(i => Skeleton.Joints[i]);

    /// <summary><paramref name="nodes"/>, checked to belong to <paramref name="skeleton"/>, or every node.</summary>
    internal static NodeSelection Selection(BvhSkeleton skeleton, NodeSelection? nodes)
    {
        if (nodes is null)
        {
            return NodeSelection.All(skeleton);
        }

        return ReferenceEquals(nodes.Skeleton, skeleton) ? nodes : throw new ArgumentException("The selection is of another skeleton.", nameof(nodes));
    }

    /// <summary>Whether frames can be formatted apart, in any order and on several threads, with <see cref="FormatFrame"/>.</summary>
    internal virtual bool CanFormatFramesApart => false;

    /// <summary>Formats one frame into <paramref name="sink"/>; thread-safe where <see cref="CanFormatFramesApart"/>.</summary>
    internal virtual void FormatFrame(int frame, double time, ReadOnlySpan<Vector3d> positions, Utf8Buffer sink) => throw new NotSupportedException();

    /// <summary>Writes bytes made by <see cref="FormatFrame"/>, in frame order.</summary>
    internal virtual void WriteFormatted(ReadOnlySpan<byte> bytes) => throw new NotSupportedException();
}
