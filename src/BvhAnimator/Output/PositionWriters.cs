using System.Globalization;
using System.Runtime.CompilerServices;
using System.Text;
using System.Text.Encodings.Web;
using System.Text.Json;
using BvhAnimator.Internal;

namespace BvhAnimator.Output;

/// <summary>The output formats of <see cref="BvhPositionWriter"/>.</summary>
public enum PositionFormat
{
    /// <summary>A readable block per frame: a heading, then one aligned line per node.</summary>
    Text,

    /// <summary>CSV with the header <c>frame,time,joint,x,y,z</c>, one row per node per frame.</summary>
    Csv,

    /// <summary>CSV with one row per frame: <c>frame,time,&lt;node&gt;.x,&lt;node&gt;.y,&lt;node&gt;.z,...</c> for every node in HIERARCHY order.</summary>
    WideCsv,

    /// <summary>One JSON document: source, frame time, node names and parents once, then every frame's positions.</summary>
    Json,
}

/// <summary>Writes world positions, frame by frame, as UTF-8 text.</summary>
/// <remarks>
/// <para>
/// Rows follow HIERARCHY order (<see cref="BvhJoint.Index"/>), End Sites included; frames are numbered
/// 0-based as in the file and <c>time = frame * FrameTime</c> seconds. Numbers are written with the
/// invariant culture and a fixed number of decimals (<see cref="Precision"/>; times with at least 6);
/// a value that rounds to zero is written without a minus sign.
/// </para>
/// <para>Call <see cref="WriteFrame(int, ReadOnlySpan{Vector3d})"/> for each frame in order, then <see cref="Complete"/>.</para>
/// </remarks>
public abstract class BvhPositionWriter
{
    /// <summary>Sets up the writer.</summary>
    /// <param name="output">The stream written to; it is flushed, not closed, by <see cref="Complete"/>.</param>
    /// <param name="skeleton">The hierarchy whose nodes are written.</param>
    /// <param name="frameTime">Seconds per frame.</param>
    /// <param name="precision">Decimals per coordinate, 0 to 15.</param>
    protected BvhPositionWriter(Stream output, BvhSkeleton skeleton, double frameTime, int precision)
    {
        ArgumentNullException.ThrowIfNull(output);
        ArgumentNullException.ThrowIfNull(skeleton);
        ArgumentOutOfRangeException.ThrowIfNegative(precision);
        ArgumentOutOfRangeException.ThrowIfGreaterThan(precision, 15);
        Output = output;
        Skeleton = skeleton;
        FrameTime = frameTime;
        Precision = precision;
    }

    /// <summary>The hierarchy whose nodes are written.</summary>
    public BvhSkeleton Skeleton { get; }

    /// <summary>Seconds per frame.</summary>
    public double FrameTime { get; }

    /// <summary>Decimals per coordinate.</summary>
    public int Precision { get; }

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
    /// <returns>A new writer.</returns>
    public static BvhPositionWriter Create(PositionFormat format, Stream output, BvhSkeleton skeleton, double frameTime, string sourceName, int precision = 6)
    {
        ArgumentNullException.ThrowIfNull(sourceName);
        return format switch
        {
            PositionFormat.Text => new TextPositionWriter(output, skeleton, frameTime, precision),
            PositionFormat.Csv => new CsvPositionWriter(output, skeleton, frameTime, precision),
            PositionFormat.WideCsv => new WideCsvPositionWriter(output, skeleton, frameTime, precision),
            PositionFormat.Json => new JsonPositionWriter(output, skeleton, frameTime, sourceName, precision),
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

    /// <summary>Whether frames can be formatted apart, in any order and on several threads, with <see cref="FormatFrame"/>.</summary>
    internal virtual bool CanFormatFramesApart => false;

    /// <summary>Formats one frame into <paramref name="sink"/>; thread-safe where <see cref="CanFormatFramesApart"/>.</summary>
    internal virtual void FormatFrame(int frame, double time, ReadOnlySpan<Vector3d> positions, Utf8Buffer sink) => throw new NotSupportedException();

    /// <summary>Writes bytes made by <see cref="FormatFrame"/>, in frame order.</summary>
    internal virtual void WriteFormatted(ReadOnlySpan<byte> bytes) => throw new NotSupportedException();
}

/// <summary>A writer whose frames are formatted independently of each other (so also in parallel).</summary>
public abstract class FrameFormattingWriter : BvhPositionWriter
{
    private readonly Utf8Buffer _buffer;

    private protected FrameFormattingWriter(Stream output, BvhSkeleton skeleton, double frameTime, int precision)
        : base(output, skeleton, frameTime, precision)
    {
        _buffer = new Utf8Buffer(output);
    }

    /// <inheritdoc/>
    public override void WriteFrame(int frame, double time, ReadOnlySpan<Vector3d> positions)
    {
        CheckPositions(positions);
        BvhOverflowException.CheckTime(time, frame);
        FormatFrame(frame, time, positions, _buffer);
    }

    /// <inheritdoc/>
    public override void Complete()
    {
        _buffer.Flush();
        Output.Flush();
    }

    internal override bool CanFormatFramesApart => true;

    internal override void WriteFormatted(ReadOnlySpan<byte> bytes) => _buffer.Append(bytes);

    /// <summary>Writes text before the first frame (a header).</summary>
    private protected void WriteHeader(ReadOnlySpan<byte> bytes) => _buffer.Append(bytes);
}

/// <summary>Collects UTF-8 output: written to a stream in large blocks, or kept in memory when there is no stream.</summary>
internal sealed class Utf8Buffer(Stream? output)
{
    private const int Size = 1 << 16;
    private const int Reserve = 1024;
    private byte[] _bytes = new byte[Size];
    private int _length;

    /// <summary>Room for at least 1 KiB more.</summary>
    public Span<byte> Free
    {
        get
        {
            if (_bytes.Length - _length < Reserve)
            {
                if (output is null)
                {
                    Array.Resize(ref _bytes, _bytes.Length * 2);
                }
                else
                {
                    Flush();
                }
            }

            return _bytes.AsSpan(_length);
        }
    }

    /// <summary>The bytes held (in memory mode, everything since the last <see cref="Clear"/>).</summary>
    public ReadOnlySpan<byte> Written => _bytes.AsSpan(0, _length);

    public void Advance(int count) => _length += count;

    public void Append(ReadOnlySpan<byte> bytes)
    {
        while (bytes.Length > 0)
        {
            Span<byte> free = Free;
            int n = Math.Min(free.Length, bytes.Length);
            bytes[..n].CopyTo(free);
            _length += n;
            bytes = bytes[n..];
        }
    }

    public void Append(byte b)
    {
        Free[0] = b;
        _length++;
    }

    public void Clear() => _length = 0;

    public void Flush()
    {
        output?.Write(_bytes, 0, _length);
        _length = 0;
    }
}

/// <summary>CSV: <c>frame,time,joint,x,y,z</c>, one row per node per frame.</summary>
/// <remarks>Joint names that contain a comma, a quote or a line end are quoted as RFC 4180 says.</remarks>
public sealed class CsvPositionWriter : FrameFormattingWriter
{
    private readonly byte[][] _names;

    /// <summary>Creates the writer and writes the header line.</summary>
    /// <param name="output">The stream written to.</param>
    /// <param name="skeleton">The hierarchy whose nodes are written.</param>
    /// <param name="frameTime">Seconds per frame.</param>
    /// <param name="precision">Decimals per coordinate, 0 to 15.</param>
    public CsvPositionWriter(Stream output, BvhSkeleton skeleton, double frameTime, int precision = 6)
        : base(output, skeleton, frameTime, precision)
    {
        _names = [.. skeleton.Joints.Select(j => Encoding.UTF8.GetBytes(CsvText.Quote(j.UniqueName)))];
        WriteHeader("frame,time,joint,x,y,z\n"u8);
    }

    [MethodImpl(MethodImplOptions.AggressiveOptimization)]
    internal override void FormatFrame(int frame, double time, ReadOnlySpan<Vector3d> positions, Utf8Buffer sink)
    {
        Span<byte> prefix = stackalloc byte[FixedFormatter.MaxLength + 16];
        frame.TryFormat(prefix, out int length, default, CultureInfo.InvariantCulture);
        prefix[length++] = (byte)',';
        length += FormatTime(time, prefix[length..]);
        prefix[length++] = (byte)',';
        prefix = prefix[..length];
        for (int i = 0; i < _names.Length; i++)
        {
            sink.Append(prefix);
            sink.Append(_names[i]);
            Vector3d p = positions[i];
            Span<byte> free = sink.Free;
            int n = 0;
            free[n++] = (byte)',';
            n += FormatCoordinate(p.X, free[n..]);
            free[n++] = (byte)',';
            n += FormatCoordinate(p.Y, free[n..]);
            free[n++] = (byte)',';
            n += FormatCoordinate(p.Z, free[n..]);
            free[n++] = (byte)'\n';
            sink.Advance(n);
        }
    }
}

/// <summary>CSV with one row per frame: <c>frame,time,&lt;node&gt;.x,&lt;node&gt;.y,&lt;node&gt;.z,...</c>, nodes in HIERARCHY order.</summary>
/// <remarks>The layout data-frame libraries load directly; header names are quoted as RFC 4180 says when needed.</remarks>
public sealed class WideCsvPositionWriter : FrameFormattingWriter
{
    /// <summary>Creates the writer and writes the header line.</summary>
    /// <param name="output">The stream written to.</param>
    /// <param name="skeleton">The hierarchy whose nodes are written.</param>
    /// <param name="frameTime">Seconds per frame.</param>
    /// <param name="precision">Decimals per coordinate, 0 to 15.</param>
    public WideCsvPositionWriter(Stream output, BvhSkeleton skeleton, double frameTime, int precision = 6)
        : base(output, skeleton, frameTime, precision)
    {
        var header = new StringBuilder("frame,time");
        foreach (BvhJoint joint in skeleton.Joints)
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
        sink.Advance(n);
        int count = Skeleton.Joints.Count;
        for (int i = 0; i < count; i++)
        {
            Vector3d p = positions[i];
            free = sink.Free;
            n = 0;
            free[n++] = (byte)',';
            n += FormatCoordinate(p.X, free[n..]);
            free[n++] = (byte)',';
            n += FormatCoordinate(p.Y, free[n..]);
            free[n++] = (byte)',';
            n += FormatCoordinate(p.Z, free[n..]);
            sink.Advance(n);
        }

        sink.Append((byte)'\n');
    }
}

/// <summary>CSV quoting.</summary>
internal static class CsvText
{
    public static string Quote(string text) =>
        text.AsSpan().IndexOfAny(",\"\r\n") < 0 ? text : $"\"{text.Replace("\"", "\"\"", StringComparison.Ordinal)}\"";
}

/// <summary>A readable block per frame: <c>Frame N (t = S s)</c>, then one aligned line per node.</summary>
/// <remarks>
/// Nodes are named by <see cref="BvhJoint.UniqueName"/> with control characters escaped
/// (<see cref="BvhText.EscapeControls"/>). Names are padded to the longest one of at most
/// <see cref="MaxPaddedWidth"/> characters; a longer name is written whole and not padded to.
/// </remarks>
public sealed class TextPositionWriter : FrameFormattingWriter
{
    /// <summary>The widest name column: longer names are not padded to.</summary>
    public const int MaxPaddedWidth = 32;

    private readonly byte[][] _paddedNames;
    private readonly int _width;

    /// <summary>Creates the writer.</summary>
    /// <param name="output">The stream written to.</param>
    /// <param name="skeleton">The hierarchy whose nodes are written.</param>
    /// <param name="frameTime">Seconds per frame.</param>
    /// <param name="precision">Decimals per coordinate, 0 to 15.</param>
    public TextPositionWriter(Stream output, BvhSkeleton skeleton, double frameTime, int precision = 6)
        : base(output, skeleton, frameTime, precision)
    {
        string[] names = [.. skeleton.Joints.Select(j => BvhText.EscapeControls(j.UniqueName))];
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
            Vector3d p = positions[i];
            AppendColumn(sink, p.X, number);
            AppendColumn(sink, p.Y, number);
            AppendColumn(sink, p.Z, number);
            sink.Append((byte)'\n');
        }

        sink.Append((byte)'\n');
    }

    [MethodImpl(MethodImplOptions.AggressiveOptimization)]
    private void AppendColumn(Utf8Buffer sink, double value, Span<byte> scratch)
    {
        int length = FormatCoordinate(value, scratch);
        int pad = Math.Max(0, _width - length);
        Span<byte> free = sink.Free;
        free[..(pad + 1)].Fill((byte)' ');
        sink.Advance(pad + 1);
        sink.Append(scratch[..length]);
    }
}

/// <summary>
/// One JSON document: <c>{"source", "frameTime", "joints": [names], "parents": [indices],
/// "frames": [{"frame", "time", "positions": [[x, y, z], ...]}, ...]}</c>, written with
/// <see cref="Utf8JsonWriter"/>.
/// </summary>
/// <remarks>Coordinates have the digits the text and CSV formats give at <see cref="BvhPositionWriter.Precision"/> decimals (correctly rounded), trailing zeros dropped; a parent index of -1 marks a root.</remarks>
public sealed class JsonPositionWriter : BvhPositionWriter
{
    private readonly Utf8JsonWriter _json;

    /// <summary>Creates the writer and writes everything before the first frame.</summary>
    /// <param name="output">The stream written to.</param>
    /// <param name="skeleton">The hierarchy whose nodes are written.</param>
    /// <param name="frameTime">Seconds per frame.</param>
    /// <param name="sourceName">The source's name.</param>
    /// <param name="precision">Decimals per coordinate, 0 to 15.</param>
    public JsonPositionWriter(Stream output, BvhSkeleton skeleton, double frameTime, string sourceName, int precision = 6)
        : base(output, skeleton, frameTime, precision)
    {
        ArgumentNullException.ThrowIfNull(sourceName);
        _json = StartDocument(output, skeleton, frameTime, sourceName);
    }

    /// <summary>Starts the JSON document both JSON writers share: source, frame time, joint names and parents, then opens "frames".</summary>
    internal static Utf8JsonWriter StartDocument(Stream output, BvhSkeleton skeleton, double frameTime, string sourceName)
    {
        var json = new Utf8JsonWriter(output, new JsonWriterOptions { Indented = false, Encoder = JavaScriptEncoder.UnsafeRelaxedJsonEscaping });
        json.WriteStartObject();
        json.WriteString("source", sourceName);
        json.WriteNumber("frameTime", frameTime);
        json.WriteStartArray("joints");
        foreach (BvhJoint joint in skeleton.Joints)
        {
            json.WriteStringValue(joint.UniqueName);
        }

        json.WriteEndArray();
        json.WriteStartArray("parents");
        foreach (BvhJoint joint in skeleton.Joints)
        {
            json.WriteNumberValue(joint.Parent?.Index ?? -1);
        }

        json.WriteEndArray();
        json.WriteStartArray("frames");
        return json;
    }

    /// <inheritdoc/>
    public override void WriteFrame(int frame, double time, ReadOnlySpan<Vector3d> positions)
    {
        CheckPositions(positions);
        _json.WriteStartObject();
        _json.WriteNumber("frame", frame);
        WriteTime(_json, frame, time, Precision);
        _json.WriteStartArray("positions");
        for (int i = 0; i < Skeleton.Joints.Count; i++)
        {
            Vector3d p = positions[i];
            _json.WriteStartArray();
            WriteFixed(_json, p.X, Precision, Skeleton.Joints[i].Name);
            WriteFixed(_json, p.Y, Precision, Skeleton.Joints[i].Name);
            WriteFixed(_json, p.Z, Precision, Skeleton.Joints[i].Name);
            _json.WriteEndArray();
        }

        _json.WriteEndArray();
        _json.WriteEndObject();
        if (_json.BytesPending > 1 << 16)
        {
            _json.Flush();
        }
    }

    /// <inheritdoc/>
    public override void Complete()
    {
        _json.WriteEndArray();
        _json.WriteEndObject();
        _json.Flush();
        Output.Write("\n"u8);
        Output.Flush();
    }

    /// <summary>Writes <c>"time": seconds</c> with the decimals of the text and CSV formats (at least 6).</summary>
    internal static void WriteTime(Utf8JsonWriter json, int frame, double time, int precision)
    {
        BvhOverflowException.CheckTime(time, frame);
        json.WritePropertyName("time"u8);
        WriteFixed(json, time, Math.Max(precision, 6), jointName: null);
    }

    /// <summary>
    /// Writes a number with the very digits the text and CSV formats give (<see cref="FixedFormatter"/>,
    /// correctly rounded like <c>"F" + decimals</c>), trailing zeros dropped: the shortest form of that value.
    /// </summary>
    /// <exception cref="BvhOverflowException">The value is not finite (JSON has no infinity).</exception>
    internal static void WriteFixed(Utf8JsonWriter json, double value, int decimals, string? jointName)
    {
        if (!double.IsFinite(value))
        {
            throw new BvhOverflowException(null, -1, jointName, jointName is null ? "time" : "world position");
        }

        Span<byte> digits = stackalloc byte[FixedFormatter.MaxLength];
        int length = FixedFormatter.Format(value, decimals, digits);
        if (decimals > 0)
        {
            while (digits[length - 1] == (byte)'0')
            {
                length--;
            }

            if (digits[length - 1] == (byte)'.')
            {
                length--;
            }
        }

        json.WriteRawValue(digits[..length], skipInputValidation: true);
    }
}
