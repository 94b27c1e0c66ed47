using System.Globalization;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
using System.Runtime.Intrinsics;
using System.Text;
using System.Text.Json;
using BvhAnimator.Numpy;
using BvhAnimator.Rotations;

namespace BvhAnimator.Internal;

/// <summary>Writes every joint's local and/or world rotation per frame, as quaternions, Euler angles, 3x3 matrices, 6D or axis-angle, in text, CSV, JSON or a NumPy <c>.npz</c>.</summary>
/// <remarks>
/// The public layout is <see cref="RotationFrameSink"/>'s (its remarks). Call <see cref="WriteFrame"/> for each frame in order, then
/// <see cref="Complete"/>; <see cref="Dispose"/> discards an unfinished <c>.npz</c>'s temporary files (the other formats hold none).
/// </remarks>
internal sealed class RotationWriter : IDisposable
{
    private static readonly RotationWriteOptions s_defaultOptions = new();

    private readonly Stream _output;
    private readonly ForwardKinematics _kinematics;
    private readonly RotationLayout _layout;
    private readonly RotationFormat _format;
    private readonly int _precision;
    private readonly int[] _joints;
    private readonly byte[][] _names;
    private readonly byte[][] _orders;
    private readonly byte[][] _csvLabels = [];
    private readonly int[] _csvLabelLengths = [];
    private readonly Quaterniond[] _world;
    private readonly double[] _values;
    private readonly Utf8Buffer? _buffer;
    private readonly Utf8JsonWriter? _json;
    private readonly NpzWriter? _npz;
    private readonly NpzStreamedArray? _frameRows;
    private readonly NpzStreamedArray[] _rotationRows = [];
    private readonly NpzTakeRows? _takeRows;
    private readonly double[] _row = [];

    /// <summary>Creates the writer and writes what comes before the first frame.</summary>
    /// <param name="output">The stream written to; flushed, not closed, by <see cref="Complete"/>.</param>
    /// <param name="skeleton">The hierarchy.</param>
    /// <param name="frameTime">Seconds per frame (written by JSON and Npz).</param>
    /// <param name="sourceName">The source's name (written by JSON).</param>
    /// <param name="options">Format, space, representation, orders and decimals; text, local quaternions <c>wxyz</c> and 6 decimals when null.</param>
    /// <param name="nodes">The nodes written (<see cref="NodeSelection.Parse"/>), of <paramref name="skeleton"/>; <see cref="RotationWriteOptions.Nodes"/> (every node) when null. End Sites in it are left out of the rotations; the npz's skeleton keeps them.</param>
    /// <param name="rows">Npz: the number of frames that will be written, when known: its growing arrays are declared with it (and written in place in a file).</param>
    /// <exception cref="ArgumentException"><paramref name="nodes"/> selects nodes of another skeleton, or only End Sites.</exception>
    /// <exception cref="IOException">Npz: a temporary file cannot be created.</exception>
    public RotationWriter(Stream output, BvhSkeleton skeleton, double frameTime, string sourceName, RotationWriteOptions? options = null, NodeSelection? nodes = null, int? rows = null)
    {
        ArgumentNullException.ThrowIfNull(output);
        ArgumentNullException.ThrowIfNull(skeleton);
        ArgumentNullException.ThrowIfNull(sourceName);
        options ??= s_defaultOptions;
        _output = output;
        _kinematics = new ForwardKinematics(skeleton);
        NodeSelection selection = BvhPositionWriter.Selection(skeleton, nodes ?? options.Nodes);
        _layout = new RotationLayout(selection, options);
        _format = options.Format;
        _precision = options.Precision;
        Skeleton = skeleton;
        Options = options;
        _joints = _layout.Selection.IndexArray;
        _world = new Quaterniond[skeleton.Joints.Count];
        _values = new double[_layout.ComponentCount];
        _orders = [.. _layout.Orders.Select(o => Encoding.UTF8.GetBytes(o.ToString()))];
        if (_format == RotationFormat.Json)
        {
            _names = [];
            _json = JsonNumbers.StartDocument(output, _layout.Selection, frameTime, sourceName, WriteJsonHead);
            return;
        }

        if (_format == RotationFormat.Npz)
        {
            _names = [];
            _row = new double[_joints.Length * _layout.ComponentCount];
            _npz = new NpzWriter(output);
            try
            {
                WriteNpzHead(_npz, selection, frameTime);
                _frameRows = _npz.AddGrowingArray("frames", [], rows, NpyDataType.Int64);
                long[] rowShape = _layout.Representation switch
                {
                    RotationRepresentation.Matrix => [_joints.Length, 3, 3],
                    _ => [_joints.Length, _layout.ComponentCount],
                };
                _rotationRows = [.. _layout.Spaces.Select(space => _npz.AddGrowingArray(RotationLayout.SpaceName(space) + "_rotations", rowShape, rows))];
                _takeRows = new NpzTakeRows(_npz, _joints, rows);
            }
            catch
            {
                _npz.Dispose();
                throw;
            }

            return;
        }

        _buffer = new Utf8Buffer(output);
        _names = _format == RotationFormat.Csv ? CsvNames() : TextNames();
        if (_format == RotationFormat.Csv)
        {
            byte[][] labels = [.. _names.SelectMany((name, k) => _layout.Spaces.Select(space => CsvLabel(name, space, k)))];
            _csvLabelLengths = [.. labels.Select(label => label.Length)];

            // Padded to whole blocks for CopyPadded.
            _csvLabels = [.. labels.Select(label => (byte[])[.. label, .. new byte[CopyBlock - (label.Length % CopyBlock)]])];
        }
    }

    /// <summary>The hierarchy written.</summary>
    public BvhSkeleton Skeleton { get; }

    /// <summary>What is written.</summary>
    public RotationWriteOptions Options { get; }

    /// <summary>The joints written, in HIERARCHY order: the selection (every node by default) without End Sites.</summary>
    public NodeSelection Joints => _layout.Selection;

    /// <summary>Whether <see cref="WriteFrame"/> needs the local translations: the npz's <c>local_translations</c> does.</summary>
    public bool NeedsTranslations => _npz is not null;

    /// <summary>Writes one frame's rotations.</summary>
    /// <param name="frame">The 0-based frame number.</param>
    /// <param name="time">The frame's time in seconds (the npz's <c>times</c>).</param>
    /// <param name="localRotations">Every node's local rotation, by <see cref="BvhJoint.Index"/>, as <see cref="ForwardKinematics.ComputeLocalRotations(ReadOnlySpan{double}, Span{Quaterniond})"/> gives them; world rotations are composed from them.</param>
    /// <param name="localTranslations">When <see cref="NeedsTranslations"/>, every node's local translation, as <see cref="ForwardKinematics.ComputeLocalTranslations(ReadOnlySpan{double}, Span{Vector3d})"/> gives them (the npz's <c>local_translations</c>); otherwise not read.</param>
    /// <exception cref="ArgumentException"><paramref name="localRotations"/> (or the translations needed) holds fewer values than the skeleton has nodes.</exception>
    /// <exception cref="BvhOverflowException">The time is not finite.</exception>
    /// <exception cref="IOException">Npz: a temporary file cannot be written (a full disk).</exception>
    public void WriteFrame(int frame, double time, ReadOnlySpan<Quaterniond> localRotations, ReadOnlySpan<Vector3d> localTranslations)
    {
        _kinematics.CheckBuffer(localRotations.Length, nameof(localRotations));
        if (NeedsTranslations)
        {
            _kinematics.CheckBuffer(localTranslations.Length, nameof(localTranslations));
        }

        BvhOverflowException.CheckTime(time, frame);
        ComposeWorld(localRotations, _world);

        if (_json is not null)
        {
            WriteJsonFrame(_json, frame, time, localRotations);
        }
        else if (_npz is not null)
        {
            WriteNpzFrame(frame, time, localRotations, localTranslations);
        }
        else if (_format == RotationFormat.Csv)
        {
            WriteCsvFrame(_buffer!, frame, time, localRotations, _world, _values);
        }
        else
        {
            WriteTextFrame(_buffer!, frame, time, localRotations, _world, _values);
        }
    }

    /// <summary>Writes what follows the last frame and flushes.</summary>
    /// <exception cref="IOException">Npz: the output or a temporary file cannot be written or read.</exception>
    public void Complete()
    {
        if (_json is not null)
        {
            JsonNumbers.EndDocument(_json, _output);
            return;
        }

        if (_npz is not null)
        {
            _npz.Complete(); // copies the growing arrays in, writes the zip's directory, flushes
            return;
        }

        _buffer!.Flush();
        _output.Flush();
    }

    /// <summary>Discards an unfinished <c>.npz</c>'s temporary files; nothing for the other formats. The output is not closed.</summary>
    public void Dispose() => _npz?.Dispose();

    private static Quaterniond Rotation(RotationSpace space, ReadOnlySpan<Quaterniond> local, ReadOnlySpan<Quaterniond> world, int node) =>
        space == RotationSpace.World ? world[node] : local[node];

    /// <summary>Composes the world rotations into <paramref name="world"/> when a space written needs them.</summary>
    private void ComposeWorld(ReadOnlySpan<Quaterniond> local, Span<Quaterniond> world)
    {
        if (_layout.NeedsWorld)
        {
            local[..world.Length].CopyTo(world);
            _kinematics.ComposeWorldRotations(world);
        }
    }

    /// <summary>Whether frames format apart, in any order and on several threads (<see cref="FormatFrame"/>): text, CSV and npz do (npz as records of its rows, which <see cref="WriteFormatted"/> puts in its arrays); JSON does not.</summary>
    internal bool CanFormatFramesApart => _json is null;

    /// <summary>An estimate of one text or CSV frame's bytes, to size the parallel pipeline's blocks.</summary>
    internal long FormattedFrameBytes => _npz is not null ? 8L * NpzRecordLength :
        (long)_joints.Length * _layout.Spaces.Length * ((_names.Length == 0 ? 0 : _names.Max(n => (long)n.Length)) + (_layout.ComponentCount * (_precision + 24L)) + 64);

    /// <summary>Formats one text or CSV frame into <paramref name="sink"/> with the caller's own buffers: thread-safe, as the writer's own state is only read.</summary>
    /// <param name="frame">The 0-based frame number.</param>
    /// <param name="time">The frame's time in seconds.</param>
    /// <param name="localRotations">Every node's local rotation.</param>
    /// <param name="localTranslations">Npz: every node's local translation (the archive's <c>local_translations</c>); otherwise not read.</param>
    /// <param name="world">Room for every node's world rotation.</param>
    /// <param name="values">Room for one rotation's components.</param>
    /// <param name="sink">Where the bytes go.</param>
    internal void FormatFrame(int frame, double time, ReadOnlySpan<Quaterniond> localRotations, ReadOnlySpan<Vector3d> localTranslations, Quaterniond[] world, double[] values, Utf8Buffer sink)
    {
        BvhOverflowException.CheckTime(time, frame);
        ComposeWorld(localRotations, world);
        if (_npz is not null)
        {
            FormatNpzRecord(frame, time, localRotations, localTranslations, world, values, sink);
        }
        else if (_format == RotationFormat.Csv)
        {
            WriteCsvFrame(sink, frame, time, localRotations, world, values);
        }
        else
        {
            WriteTextFrame(sink, frame, time, localRotations, world, values);
        }
    }

    /// <summary>Writes bytes <see cref="FormatFrame"/> made, in frame order: text and CSV as they are; npz records into their arrays.</summary>
    internal void WriteFormatted(ReadOnlySpan<byte> bytes)
    {
        if (_npz is null)
        {
            _buffer!.AppendLarge(bytes);
            return;
        }

        // Records of native doubles made in this process: frame, time, each space's rotation row, the translations' row.
        int rotationRow = _joints.Length * _layout.ComponentCount;
        foreach (ReadOnlySpan<double> record in new FrameRecords(bytes, NpzRecordLength))
        {
            _frameRows!.WriteRow([(long)record[0]]);
            for (int s = 0; s < _rotationRows.Length; s++)
            {
                _rotationRows[s].WriteRow(record.Slice(2 + (s * rotationRow), rotationRow));
            }

            _takeRows!.WriteRow(record[1], record[(2 + (_rotationRows.Length * rotationRow))..]);
        }
    }

    /// <summary>The doubles of one npz frame record: frame, time, every space's rotation row, the translations' row.</summary>
    private int NpzRecordLength => 2 + (_joints.Length * ((_layout.Spaces.Length * _layout.ComponentCount) + 3));

    /// <summary>One frame's npz rows as a record of doubles (<see cref="NpzRecordLength"/>), the same numbers <see cref="WriteNpzFrame"/> writes.</summary>
    private void FormatNpzRecord(int frame, double time, ReadOnlySpan<Quaterniond> local, ReadOnlySpan<Vector3d> translations, ReadOnlySpan<Quaterniond> world, double[] values, Utf8Buffer sink)
    {
        Span<double> head = [frame, time];
        sink.Append(MemoryMarshal.AsBytes(head));
        foreach (RotationSpace space in _layout.Spaces)
        {
            for (int k = 0; k < _joints.Length; k++)
            {
                _layout.Fill(Rotation(space, local, world, _joints[k]), k, values);
                sink.Append(MemoryMarshal.AsBytes(values.AsSpan()));
            }
        }

        Span<double> t = stackalloc double[3];
        foreach (int j in _joints)
        {
            (t[0], t[1], t[2]) = (translations[j].X, translations[j].Y, translations[j].Z);
            sink.Append(MemoryMarshal.AsBytes(t));
        }
    }

    /// <summary>Buffers of the right size for <see cref="FormatFrame"/>: every node's world rotation, one rotation's components.</summary>
    internal (Quaterniond[] World, double[] Values) CreateFormatBuffers() => (new Quaterniond[_world.Length], new double[_values.Length]);

    private bool IsEuler => _layout.Representation == RotationRepresentation.Euler;

    private byte[][] CsvNames()
    {
        string order = IsEuler ? ",order" : "";
        _buffer!.Append(Encoding.UTF8.GetBytes($"frame,time,joint,space{order},{string.Join(',', _layout.ComponentNames)}\n"));
        return [.. _joints.Select(i => Encoding.UTF8.GetBytes(CsvText.Quote(Skeleton.Joints[i].UniqueName)))];
    }

    /// <summary>What a CSV row holds between <c>frame,time,</c> and its numbers: the joint's quoted name, <c>,local</c> or <c>,world</c>, and with Euler angles <c>,</c> and the order.</summary>
    private byte[] CsvLabel(byte[] name, RotationSpace space, int k) =>
        [.. name, .. space == RotationSpace.World ? ",world"u8 : ",local"u8, .. IsEuler ? [(byte)',', .. _orders[k]] : (ReadOnlySpan<byte>)[]];

    private byte[][] TextNames()
    {
        string[] names = [.. _joints.Select(i => BvhText.EscapeControls(Skeleton.Joints[i].UniqueName))];
        int width = Math.Max("joint".Length, Math.Min(TextPositionWriter.MaxPaddedWidth, names.Max(n => n.Length <= TextPositionWriter.MaxPaddedWidth ? n.Length : 0)));
        var legend = new StringBuilder("  " + "joint".PadRight(width) + " space");
        if (IsEuler)
        {
            legend.Append(" order");
        }

        foreach (string component in _layout.ComponentNames)
        {
            legend.Append(' ').Append(component.PadLeft(TextWidth));
        }

        _buffer!.Append(Encoding.UTF8.GetBytes(legend.Append('\n').ToString()));
        return [.. names.Select(n => Encoding.UTF8.GetBytes("  " + n.PadRight(width)))];
    }

    private int TextWidth => _precision + 7;

    private void WriteJsonHead(Utf8JsonWriter json)
    {
        json.WriteString("representation", _layout.RepresentationName);
        json.WriteStartArray("components");
        foreach (string component in _layout.ComponentNames)
        {
            json.WriteStringValue(component);
        }

        json.WriteEndArray();
        json.WriteStartArray("spaces");
        foreach (RotationSpace space in _layout.Spaces)
        {
            json.WriteStringValue(RotationLayout.SpaceName(space));
        }

        json.WriteEndArray();
        if (IsEuler)
        {
            json.WriteStartArray("eulerOrders");
            foreach (EulerOrder order in _layout.Orders)
            {
                json.WriteStringValue(order.ToString());
            }

            json.WriteEndArray();
        }
    }

    /// <summary>The arrays that do not grow with the frames: the complete skeleton of the selection (End Sites too), then what the rotations are.</summary>
    private void WriteNpzHead(NpzWriter npz, NodeSelection selection, double frameTime)
    {
        NpzSkeleton.Write(npz, Skeleton, selection, frameTime);
        WriteNpzString(npz, "representation", _layout.RepresentationName);
        npz.WriteStrings("components", _layout.ComponentNames);
        if (IsEuler)
        {
            npz.WriteStrings("euler_orders", [.. _layout.Orders.Select(o => o.ToString())]);
        }
        else if (_layout.Representation == RotationRepresentation.Quaternion)
        {
            WriteNpzString(npz, "quaternion_order", _layout.QuaternionOrder == QuaternionOrder.Wxyz ? "wxyz" : "xyzw");
        }
    }

    private static void WriteNpzString(NpzWriter npz, string name, string value) =>
        npz.WriteArray(name, NpyDataType.Unicode(value.Length), [], writer => writer.Write(value));

    /// <summary>One row of each growing array: the frame number, per space every joint's components (the numbers the CSV rounds), the time and the local translations.</summary>
    private void WriteNpzFrame(int frame, double time, ReadOnlySpan<Quaterniond> local, ReadOnlySpan<Vector3d> translations)
    {
        _frameRows!.WriteRow([(long)frame]);
        int count = _layout.ComponentCount;
        for (int s = 0; s < _rotationRows.Length; s++)
        {
            RotationSpace space = _layout.Spaces[s];
            for (int k = 0; k < _joints.Length; k++)
            {
                _layout.Fill(Rotation(space, local, _world, _joints[k]), k, _row.AsSpan(k * count, count));
            }

            _rotationRows[s].WriteRow(_row);
        }

        _takeRows!.Write(time, translations);
    }

    private void WriteJsonFrame(Utf8JsonWriter json, int frame, double time, ReadOnlySpan<Quaterniond> local)
    {
        json.WriteStartObject();
        json.WriteNumber("frame", frame);
        JsonNumbers.WriteTime(json, frame, time, _precision);
        foreach (RotationSpace space in _layout.Spaces)
        {
            json.WriteStartArray(RotationLayout.SpaceName(space));
            for (int k = 0; k < _joints.Length; k++)
            {
                _layout.Fill(Rotation(space, local, _world, _joints[k]), k, _values);
                json.WriteStartArray();
                foreach (double value in _values)
                {
                    JsonNumbers.WriteFixed(json, value, _precision, Skeleton.Joints[_joints[k]].Name);
                }

                json.WriteEndArray();
            }

            json.WriteEndArray();
        }

        json.WriteEndObject();
        JsonNumbers.FlushIfFull(json);
    }

    /// <summary>The room a CSV row's number needs: its comma, <see cref="FixedFormatter.MaxLength"/>, and the row's newline.</summary>
    private const int CsvNumberRoom = FixedFormatter.MaxLength + 2;

    [MethodImpl(MethodImplOptions.AggressiveOptimization)]
    private void WriteCsvFrame(Utf8Buffer csv, int frame, double time, ReadOnlySpan<Quaterniond> local, ReadOnlySpan<Quaterniond> world, double[] values)
    {
        // The prefix's room is padded for CopyPadded, which reads whole blocks.
        Span<byte> prefix = stackalloc byte[CsvText.RowStartLength + CopyBlock];
        int prefixLength = CsvText.FormatRowStart(frame, time, _precision, prefix);
        ref byte prefixBytes = ref MemoryMarshal.GetReference(prefix);
        int precision = _precision;
        RotationSpace[] spaces = _layout.Spaces;
        byte[][] labels = _csvLabels;
        int[] labelLengths = _csvLabelLengths;
        int[] joints = _joints;
        for (int k = 0, row = 0; k < joints.Length; k++)
        {
            for (int s = 0; s < spaces.Length; s++, row++)
            {
                _layout.Fill(Rotation(spaces[s], local, world, joints[k]), k, values);

                // One row: frame,time, then the joint's ",name,space[,order]" made once, then the numbers, written into the
                // buffer's free room, which is asked for again only when a number might not fit what is left of it.
                int labelLength = labelLengths[row];
                Span<byte> free = csv.Free;
                int n = prefixLength + labelLength;
                if (n + (2 * CopyBlock) <= free.Length)
                {
                    ref byte start = ref MemoryMarshal.GetReference(free);
                    CopyPadded(ref prefixBytes, prefixLength, ref start);
                    CopyPadded(ref MemoryMarshal.GetArrayDataReference(labels[row]), labelLength, ref Unsafe.Add(ref start, prefixLength));
                }
                else
                {
                    csv.Append(prefix[..prefixLength]);
                    csv.Append(labels[row].AsSpan(0, labelLength));
                    free = csv.Free;
                    n = 0;
                }

                foreach (double value in values)
                {
                    if (free.Length - n < CsvNumberRoom)
                    {
                        csv.Advance(n);
                        free = csv.Free;
                        n = 0;
                    }

                    free[n] = (byte)',';
                    n += 1 + FixedFormatter.FormatInlined(value, precision, free[(n + 1)..]);
                }

                free[n] = (byte)'\n';
                csv.Advance(n + 1);
            }
        }
    }

    /// <summary>The block <see cref="CopyPadded"/> copies at a time.</summary>
    private const int CopyBlock = 16;

    /// <summary>
    /// Copies <paramref name="length"/> bytes a block of 16 at a time, with no call: <paramref name="source"/> must be readable and
    /// <paramref name="destination"/> writable up to <paramref name="length"/> rounded up to a whole block (the bytes after the
    /// copy's end are overwritten).
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static void CopyPadded(ref byte source, int length, ref byte destination)
    {
        for (nuint i = 0; i < (nuint)length; i += CopyBlock)
        {
            Vector128.LoadUnsafe(ref source, i).StoreUnsafe(ref destination, i);
        }
    }

    private void WriteTextFrame(Utf8Buffer text, int frame, double time, ReadOnlySpan<Quaterniond> local, ReadOnlySpan<Quaterniond> world, double[] values)
    {
        Span<byte> number = stackalloc byte[FixedFormatter.MaxLength];
        text.Append(Encoding.UTF8.GetBytes(string.Create(CultureInfo.InvariantCulture, $"Frame {frame} (t = ")));
        text.Append(number[..FixedFormatter.Format(time, Math.Max(_precision, 6), number)]);
        text.Append(" s)\n"u8);
        for (int k = 0; k < _joints.Length; k++)
        {
            foreach (RotationSpace space in _layout.Spaces)
            {
                text.Append(_names[k]);
                text.Append(space == RotationSpace.World ? " world"u8 : " local"u8);
                if (IsEuler)
                {
                    text.Append("   "u8);
                    text.Append(_orders[k]);
                }

                _layout.Fill(Rotation(space, local, world, _joints[k]), k, values);
                foreach (double value in values)
                {
                    int length = FixedFormatter.Format(value, _precision, number);
                    Span<byte> free = text.Free;
                    int pad = Math.Max(0, TextWidth - length) + 1;
                    free[..pad].Fill((byte)' ');
                    number[..length].CopyTo(free[pad..]);
                    text.Advance(pad + length);
                }

                text.Append((byte)'\n');
            }
        }

        text.Append((byte)'\n');
    }
}
