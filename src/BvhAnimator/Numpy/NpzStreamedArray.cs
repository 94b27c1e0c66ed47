using System.Buffers.Binary;
using System.Runtime.InteropServices;
using BvhAnimator.Internal;

namespace BvhAnimator.Numpy;

/// <summary>
/// A float64, int64 or uint8 array of an <see cref="NpzWriter"/> that grows along its first axis, one row at a time, and is
/// written as an entry of the archive.
/// </summary>
/// <remarks>
/// <para>
/// Several such arrays can grow together (positions and rotations, one row each per frame) although each must be one
/// contiguous entry. When its number of rows is declared
/// (<see cref="NpzWriter.AddStreamedArray(string, NpyDataType, ReadOnlySpan{long}, long)"/>) and the archive is stored on a
/// seekable stream (a file), the array's place is reserved when it is added and each row goes straight there: every byte is
/// written once. Otherwise the rows go to a temporary file in the system's temporary folder (<c>TMPDIR</c>) and are copied into
/// the archive when it completes, so memory stays at a few buffers whatever the length, and the disk holds the rows once
/// meanwhile; the file is removed when the array is written or its writer disposed (on Unix it never has a name).
/// </para>
/// <para>A row of an empty <see cref="RowShape"/> is one element: the array is then one-dimensional, <c>[rows]</c>.</para>
/// </remarks>
public sealed class NpzStreamedArray : IDisposable
{
    private readonly long[] _rowShape;
    private readonly SpillFile? _rows;
    private readonly Stream? _entry;
    private byte[] _scratch = [];

    /// <summary>An array whose rows wait in a temporary file; <paramref name="rows"/>, when given, is checked.</summary>
    internal NpzStreamedArray(string name, NpyDataType dataType, ReadOnlySpan<long> rowShape, long? rows = null)
        : this(name, dataType, rowShape, rows, null)
    {
    }

    /// <summary>An array of exactly <paramref name="rows"/> rows written in place through <paramref name="entry"/> (its entry of the archive, this array's to dispose).</summary>
    internal NpzStreamedArray(string name, NpyDataType dataType, ReadOnlySpan<long> rowShape, long rows, Stream entry)
        : this(name, dataType, rowShape, (long?)rows, entry)
    {
    }

    private NpzStreamedArray(string name, NpyDataType dataType, ReadOnlySpan<long> rowShape, long? rows, Stream? entry)
    {
        CheckDataType(dataType);
        Name = name;
        DataType = dataType;
        _rowShape = rowShape.ToArray();
        long length = 1;
        foreach (long dimension in rowShape)
        {
            ArgumentOutOfRangeException.ThrowIfNegative(dimension, nameof(rowShape));
            length = checked(length * dimension);
        }

        RowLength = length;
        if (rows is long declared)
        {
            ArgumentOutOfRangeException.ThrowIfNegative(declared, nameof(rows));
        }

        DeclaredRows = rows;
        if (entry is not null)
        {
            _entry = entry;
            entry.Write(NpyHeader.Create(dataType.Descr, [rows!.Value, .. _rowShape])); // the rows follow it, counted here
        }
        else
        {
            _rows = new SpillFile(); // last: nothing above may throw once the file exists
        }
    }

    /// <summary>The array's name in the archive (the entry is <c>Name.npy</c>).</summary>
    public string Name { get; }

    /// <summary>The element type: <see cref="NpyDataType.Float64"/>, <see cref="NpyDataType.Int64"/> or <see cref="NpyDataType.UInt8"/>.</summary>
    public NpyDataType DataType { get; }

    /// <summary>The shape of one row (the array's shape without its first axis).</summary>
    public IReadOnlyList<long> RowShape => _rowShape;

    /// <summary>Elements per row: the product of <see cref="RowShape"/>.</summary>
    public long RowLength { get; }

    /// <summary>Rows written so far: the array's first dimension.</summary>
    public long Rows { get; private set; }

    /// <summary>The number of rows declared when the array was added (the array then holds exactly these), or null.</summary>
    public long? DeclaredRows { get; }

    /// <summary>Whether the rows go straight to their place in the archive (else they wait in a temporary file).</summary>
    public bool WritesInPlace => _entry is not null;

    /// <summary>Appends one row of a float64 array, in C order.</summary>
    /// <param name="row">Exactly <see cref="RowLength"/> elements.</param>
    /// <exception cref="InvalidOperationException">The array holds int64 elements, or all its declared rows are written.</exception>
    /// <exception cref="ArgumentException">The row has another length.</exception>
    /// <exception cref="IOException">The archive or the temporary file cannot be written (a full disk).</exception>
    /// <exception cref="ObjectDisposedException">The array was written or discarded.</exception>
    public void WriteRow(ReadOnlySpan<double> row)
    {
        CheckRow(NpyElementKind.Float64, row.Length, nameof(row));
        Append(MemoryMarshal.Cast<double, long>(row)); // the same 8 bytes, so the same little-endian order
    }

    /// <summary>Appends one row of an int64 array, in C order.</summary>
    /// <param name="row">Exactly <see cref="RowLength"/> elements.</param>
    /// <exception cref="InvalidOperationException">The array holds float64 elements, or all its declared rows are written.</exception>
    /// <exception cref="ArgumentException">The row has another length.</exception>
    /// <exception cref="IOException">The archive or the temporary file cannot be written (a full disk).</exception>
    /// <exception cref="ObjectDisposedException">The array was written or discarded.</exception>
    public void WriteRow(ReadOnlySpan<long> row)
    {
        CheckRow(NpyElementKind.Int64, row.Length, nameof(row));
        Append(row);
    }

    /// <summary>Appends one row of a uint8 array, in C order.</summary>
    /// <param name="row">Exactly <see cref="RowLength"/> elements.</param>
    /// <exception cref="InvalidOperationException">The array holds other elements, or all its declared rows are written.</exception>
    /// <exception cref="ArgumentException">The row has another length.</exception>
    /// <exception cref="IOException">The archive or the temporary file cannot be written (a full disk).</exception>
    /// <exception cref="ObjectDisposedException">The array was written or discarded.</exception>
    public void WriteRow(ReadOnlySpan<byte> row)
    {
        CheckRow(NpyElementKind.UInt8, row.Length, nameof(row));
        Out(row);
        Rows++;
    }

    /// <summary>Appends a checked row of 8-byte elements, little-endian.</summary>
    private void Append(ReadOnlySpan<long> row)
    {
        if (BitConverter.IsLittleEndian)
        {
            Out(MemoryMarshal.AsBytes(row));
        }
        else
        {
            Span<byte> bytes = Scratch(row.Length);
            for (int i = 0; i < row.Length; i++)
            {
                BinaryPrimitives.WriteInt64LittleEndian(bytes[(i * 8)..], row[i]);
            }

            Out(bytes);
        }

        Rows++;
    }

    /// <summary>A row's bytes to their place in the archive, or to the temporary file.</summary>
    private void Out(ReadOnlySpan<byte> bytes)
    {
        if (_entry is not null)
        {
            _entry.Write(bytes);
        }
        else
        {
            _rows!.Write(bytes);
        }
    }

    /// <exception cref="ArgumentException">The type is not float64, int64 or uint8.</exception>
    internal static void CheckDataType(NpyDataType dataType)
    {
        if (dataType.Kind is not (NpyElementKind.Float64 or NpyElementKind.Int64 or NpyElementKind.UInt8))
        {
            throw new ArgumentException($"A streamed array holds float64, int64 or uint8 elements, not {dataType.Descr}.", nameof(dataType));
        }
    }

    /// <summary>Discards the rows and removes the temporary file (an array written in place leaves its entry unfinished).</summary>
    public void Dispose()
    {
        _rows?.Dispose();
        _entry?.Dispose();
    }

    /// <summary>Writes the waiting rows as a <c>.npy</c> stream, shape <c>[Rows, RowShape...]</c>.</summary>
    /// <exception cref="InvalidOperationException">Fewer rows came than were declared.</exception>
    internal void WriteTo(Stream output)
    {
        CheckComplete();
        long[] shape = [Rows, .. _rowShape];
        var writer = NpyWriter.Create(output, DataType, shape);
        _rows!.CopyTo(writer);
        writer.Complete();
    }

    /// <summary>The <c>.npy</c> stream's bytes: its header and the rows (declared, or written so far).</summary>
    internal long StreamLength => NpyWriter.StreamLength(DataType, [DeclaredRows ?? Rows, .. _rowShape]);

    /// <summary>Finishes an array written in place: its last rows go to their place.</summary>
    /// <exception cref="InvalidOperationException">Fewer rows came than were declared.</exception>
    internal void CompleteInPlace()
    {
        CheckComplete();
        _entry!.Dispose();
    }

    private void CheckComplete()
    {
        if (DeclaredRows is long declared && Rows != declared)
        {
            throw new InvalidOperationException($"'{Name}' was declared with {declared} rows; {Rows} were written.");
        }
    }

    private void CheckRow(NpyElementKind kind, int length, string parameter)
    {
        if (kind != DataType.Kind)
        {
            throw new InvalidOperationException($"'{Name}' holds {DataType.Descr} elements, not {kind}.");
        }

        if (length != RowLength)
        {
            throw new ArgumentException($"A row of '{Name}' holds {RowLength} elements, not {length}.", parameter);
        }

        if (Rows == DeclaredRows)
        {
            throw new InvalidOperationException($"'{Name}' was declared with {DeclaredRows} rows; one more would be written.");
        }
    }

    /// <summary>A buffer for one row's little-endian bytes (big-endian machines only).</summary>
    private Span<byte> Scratch(int elements)
    {
        if (_scratch.Length != elements * 8)
        {
            _scratch = new byte[elements * 8];
        }

        return _scratch;
    }
}
