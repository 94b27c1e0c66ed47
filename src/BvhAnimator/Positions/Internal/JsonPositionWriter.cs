using System.Text.Json;

namespace BvhAnimator.Internal;

/// <summary>
/// One JSON document: <c>{"source", "frameTime", "joints": [names], "parents": [indices],
/// "frames": [{"frame", "time", "positions": [[x, y, z], ...]}, ...]}</c>, written with
/// <see cref="Utf8JsonWriter"/>.
/// </summary>
/// <remarks>Coordinates have the digits the text and CSV formats give at <see cref="BvhPositionWriter.Precision"/> decimals (correctly rounded), trailing zeros dropped; a parent index of -1 marks a root. With a <see cref="NodeSelection"/>, "joints" and "positions" hold the selected nodes only and each parent is the nearest selected ancestor's index among them (-1 when none is selected).</remarks>
internal sealed class JsonPositionWriter : BvhPositionWriter
{
    private readonly Utf8JsonWriter _json;

    /// <summary>Creates the writer and writes everything before the first frame.</summary>
    /// <param name="output">The stream written to.</param>
    /// <param name="skeleton">The hierarchy whose nodes are written.</param>
    /// <param name="frameTime">Seconds per frame.</param>
    /// <param name="sourceName">The source's name.</param>
    /// <param name="precision">Decimals per coordinate, 0 to 15.</param>
    /// <param name="nodes">The nodes written, of <paramref name="skeleton"/>; every node when null.</param>
    public JsonPositionWriter(Stream output, BvhSkeleton skeleton, double frameTime, string sourceName, int precision = 6, NodeSelection? nodes = null)
        : base(output, skeleton, frameTime, precision, nodes)
    {
        ArgumentNullException.ThrowIfNull(sourceName);
        _json = JsonNumbers.StartDocument(output, Nodes, frameTime, sourceName);
    }

    /// <inheritdoc/>
    public override void WriteFrame(int frame, double time, ReadOnlySpan<Vector3d> positions)
    {
        CheckPositions(positions);
        _json.WriteStartObject();
        _json.WriteNumber("frame", frame);
        JsonNumbers.WriteTime(_json, frame, time, Precision);
        _json.WriteStartArray("positions");
        int[] nodes = NodeIndices;
        for (int k = 0; k < nodes.Length; k++)
        {
            int i = nodes[k];
            Vector3d p = positions[i];
            _json.WriteStartArray();
            JsonNumbers.WriteFixed(_json, p.X, Precision, Skeleton.Joints[i].Name);
            JsonNumbers.WriteFixed(_json, p.Y, Precision, Skeleton.Joints[i].Name);
            JsonNumbers.WriteFixed(_json, p.Z, Precision, Skeleton.Joints[i].Name);
            _json.WriteEndArray();
        }

        _json.WriteEndArray();
        _json.WriteEndObject();
        JsonNumbers.FlushIfFull(_json);
    }

    /// <inheritdoc/>
    public override void Complete()
    {
        JsonNumbers.EndDocument(_json, Output);
    }
}
