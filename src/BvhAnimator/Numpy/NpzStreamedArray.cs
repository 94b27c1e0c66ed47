using System.Buffers.Binary;
using System.Runtime.InteropServices;
using BvhAnimator.Internal;

namespace BvhAnimator.Numpy;

/// <summary>
/// A float64, int64 or uint8 array of an <see cref="NpzWriter"/> that grows along its first axis, one row at a time, and is
/// written as an entry when the writer completes, with the number of rows it then holds.
/// </summary>
/// <remarks>
/// Several such arrays can grow together (positions and rotations, one row each per frame) although each must be one
/// contiguous entry: the rows go to a temporary file in the system's temporary folder (<c>TMPDIR</c>) and are copied into the
/// archive at the end, so memory stays at a few buffers whatever the length, and the disk holds the rows once meanwhile.
/// The file is removed when the array is written or its writer disposed (on Unix it never has a name).
/// A row of an empty <see cref="RowShape"/> is one element: the array is then one-dimensional, <c>[rows]</c>.
/// </remarks>
public sealed class NpzStreamedArray : IDisposable
{
    private readonly long[] _rowShape;
    private readonly SpillFile _rows;
    private byte[] _scratch = [];

    internal NpzStreamedArray(string name, NpyDataType dataType, ReadOnlySpan<long> rowShape)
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
        _rows = new SpillFile(); // last: nothing above may throw once the file exists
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

    /// <summary>Appends one row of a float64 array, in C order.</summary>
    /// <param name="row">Exactly <see cref="RowLength"/> elements.</param>
    /// <exception cref="InvalidOperationException">The array holds int64 elements.</exception>
    /// <exception cref="ArgumentException">The row has another length.</exception>
    /// <exception cref="IOException">The temporary file cannot be written (a full disk).</exception>
    /// <exception cref="ObjectDisposedException">The array was written or discarded.</exception>
    public void WriteRow(ReadOnlySpan<double> row)
    {
        CheckRow(NpyElementKind.Float64, row.Length, nameof(row));
        Append(MemoryMarshal.Cast<double, long>(row)); // the same 8 bytes, so the same little-endian order
    }

    /// <summary>Appends one row of an int64 array, in C order.</summary>
    /// <param name="row">Exactly <see cref="RowLength"/> elements.</param>
    /// <exception cref="InvalidOperationException">The array holds float64 elements.</exception>
    /// <exception cref="ArgumentException">The row has another length.</exception>
    /// <exception cref="IOException">The temporary file cannot be written (a full disk).</exception>
    /// <exception cref="ObjectDisposedException">The array was written or discarded.</exception>
    public void WriteRow(ReadOnlySpan<long> row)
    {
        CheckRow(NpyElementKind.Int64, row.Length, nameof(row));
        Append(row);
    }

    /// <summary>Appends one row of a uint8 array, in C order.</summary>
    /// <param name="row">Exactly <see cref="RowLength"/> elements.</param>
    /// <exception cref="InvalidOperationException">The array holds other elements.</exception>
    /// <exception cref="ArgumentException">The row has another length.</exception>
    /// <exception cref="IOException">The temporary file cannot be written (a full disk).</exception>
    /// <exception cref="ObjectDisposedException">The array was written or discarded.</exception>
    public void WriteRow(ReadOnlySpan<byte> row)
    {
        CheckRow(NpyElementKind.UInt8, row.Length, nameof(row));
        _rows.Write(row);
        Rows++;
    }

    /// <summary>Appends a checked row of 8-byte elements, little-endian.</summary>
    private void Append(ReadOnlySpan<long> row)
    {
        if (BitConverter.IsLittleEndian)
        {
            _rows.Write(MemoryMarshal.AsBytes(row));
        }
        else
        {
            Span<byte> bytes = Scratch(row.Length);
            for (int i = 0; i < row.Length; i++)
            {
                BinaryPrimitives.WriteInt64LittleEndian(bytes[(i * 8)..], row[i]);
            }

            _rows.Write(bytes);
        }

        Rows++;
    }

    /// <exception cref="ArgumentException">The type is not float64, int64 or uint8.</exception>
    internal static void CheckDataType(NpyDataType dataType)
    {
        if (dataType.Kind is not (NpyElementKind.Float64 or NpyElementKind.Int64 or NpyElementKind.UInt8))
        {
            throw new ArgumentException($"A streamed array holds float64, int64 or uint8 elements, not {dataType.Descr}.", nameof(dataType));
        }
    }

    /// <summary>Discards the rows and removes the temporary file.</summary>
    public void Dispose() => _rows.Dispose();

    /// <summary>Writes the array as a <c>.npy</c> stream, shape <c>[Rows, RowShape...]</c>.</summary>
    internal void WriteTo(Stream output)
    {
        long[] shape = [Rows, .. _rowShape];
        var writer = NpyWriter.Create(output, DataType, shape);
        _rows.CopyTo(writer);
        writer.Complete();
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
