using System.Globalization;
using System.Text;
using System.Text.Json;
using BvhAnimator.Internal;

namespace BvhAnimator.Output;

/// <summary>Writes every node's world matrix <c>M'</c> per frame, as CSV or JSON.</summary>
/// <remarks>
/// CSV: header <c>frame,time,joint,m11,m12,...,m44</c>, one row per node per frame, the 16 elements
/// row by row (column-vector convention: the translation is <c>m14, m24, m34</c>). JSON:
/// <c>{"source", "frameTime", "joints", "parents", "frames": [{"frame", "time", "matrices": [[16 numbers], ...]}]}</c>.
/// Numbers use the invariant culture and a fixed number of decimals.
/// </remarks>
public sealed class WorldMatrixWriter
{
    private readonly Stream _output;
    private readonly BvhSkeleton _skeleton;
    private readonly int _precision;
    private readonly Utf8Buffer? _csv;
    private readonly Utf8JsonWriter? _json;
    private readonly byte[][] _names;

    /// <summary>Creates the writer and writes what comes before the first frame.</summary>
    /// <param name="output">The stream written to; flushed, not closed, by <see cref="Complete"/>.</param>
    /// <param name="skeleton">The hierarchy.</param>
    /// <param name="frameTime">Seconds per frame (written by JSON).</param>
    /// <param name="sourceName">The source's name (written by JSON).</param>
    /// <param name="json"><see langword="true"/> for JSON, else CSV.</param>
    /// <param name="precision">Decimals, 0 to 15.</param>
    public WorldMatrixWriter(Stream output, BvhSkeleton skeleton, double frameTime, string sourceName, bool json, int precision = 6)
    {
        ArgumentNullException.ThrowIfNull(output);
        ArgumentNullException.ThrowIfNull(skeleton);
        ArgumentNullException.ThrowIfNull(sourceName);
        ArgumentOutOfRangeException.ThrowIfNegative(precision);
        ArgumentOutOfRangeException.ThrowIfGreaterThan(precision, 15);
        _output = output;
        _skeleton = skeleton;
        _precision = precision;
        _names = [.. skeleton.Joints.Select(j => Encoding.UTF8.GetBytes(CsvText.Quote(j.UniqueName)))];
        if (json)
        {
            _json = JsonNumbers.StartDocument(output, skeleton, frameTime, sourceName);
        }
        else
        {
            _csv = new Utf8Buffer(output);
            _csv.Append("frame,time,joint,m11,m12,m13,m14,m21,m22,m23,m24,m31,m32,m33,m34,m41,m42,m43,m44\n"u8);
        }
    }

    /// <summary>Writes one frame's world matrices.</summary>
    /// <param name="frame">The 0-based frame number.</param>
    /// <param name="time">The frame's time in seconds.</param>
    /// <param name="world">Every node's world matrix, by <see cref="BvhJoint.Index"/>.</param>
    public void WriteFrame(int frame, double time, ReadOnlySpan<Matrix4d> world)
    {
        if (world.Length < _names.Length)
        {
            throw new ArgumentException($"{_names.Length} matrices are needed; {world.Length} were given.", nameof(world));
        }

        if (_json is not null)
        {
            _json.WriteStartObject();
            _json.WriteNumber("frame", frame);
            JsonNumbers.WriteTime(_json, frame, time, _precision);
            _json.WriteStartArray("matrices");
            for (int i = 0; i < _names.Length; i++)
            {
                _json.WriteStartArray();
                for (int e = 0; e < 16; e++)
                {
                    JsonNumbers.WriteFixed(_json, world[i][e / 4, e % 4], _precision, _skeleton.Joints[i].Name);
                }

                _json.WriteEndArray();
            }

            _json.WriteEndArray();
            _json.WriteEndObject();
            if (_json.BytesPending > 1 << 16)
            {
                _json.Flush();
            }

            return;
        }

        BvhOverflowException.CheckTime(time, frame);
        Span<byte> prefix = stackalloc byte[FixedFormatter.MaxLength + 16];
        frame.TryFormat(prefix, out int length, default, CultureInfo.InvariantCulture);
        prefix[length++] = (byte)',';
        length += FixedFormatter.Format(time, Math.Max(_precision, 6), prefix[length..]);
        prefix[length++] = (byte)',';
        for (int i = 0; i < _names.Length; i++)
        {
            _csv!.Append(prefix[..length]);
            _csv.Append(_names[i]);
            for (int e = 0; e < 16; e++)
            {
                Span<byte> free = _csv.Free;
                free[0] = (byte)',';
                _csv.Advance(1 + FixedFormatter.Format(world[i][e / 4, e % 4], _precision, free[1..]));
            }

            _csv.Append((byte)'\n');
        }
    }

    /// <summary>Writes what follows the last frame and flushes.</summary>
    public void Complete()
    {
        if (_json is not null)
        {
            _json.WriteEndArray();
            _json.WriteEndObject();
            _json.Flush();
            _output.Write("\n"u8);
        }
        else
        {
            _csv!.Flush();
        }

        _output.Flush();
    }

    /// <summary>The hierarchy written.</summary>
    public BvhSkeleton Skeleton => _skeleton;
}
