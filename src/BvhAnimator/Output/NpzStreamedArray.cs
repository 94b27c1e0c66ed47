using System.Buffers.Binary;
using System.Runtime.InteropServices;
using BvhAnimator.Internal;

namespace BvhAnimator.Output;

/// <summary>
/// A float64 array of an <see cref="NpzWriter"/> that grows along its first axis, one row at a time, and is
/// written as an entry when the writer completes, with the number of rows it then holds.
/// </summary>
/// <remarks>
/// Several such arrays can grow together (positions and rotations, one row each per frame) although each must be one
/// contiguous entry: the rows go to a temporary file in the system's temporary folder (<c>TMPDIR</c>) and are copied into the
/// archive at the end, so memory stays at a few buffers whatever the length, and the disk holds the rows once meanwhile.
/// The file is removed when the array is written or its writer disposed (on Unix it never has a name).
/// </remarks>
public sealed class NpzStreamedArray : IDisposable
{
    private readonly long[] _rowShape;
    private readonly SpillFile _rows = new();
    private byte[] _scratch = [];

    internal NpzStreamedArray(string name, ReadOnlySpan<long> rowShape)
    {
        Name = name;
        _rowShape = rowShape.ToArray();
        long length = 1;
        foreach (long dimension in rowShape)
        {
            ArgumentOutOfRangeException.ThrowIfNegative(dimension, nameof(rowShape));
            length = checked(length * dimension);
        }

        RowLength = length;
    }

    /// <summary>The array's name in the archive (the entry is <c>Name.npy</c>).</summary>
    public string Name { get; }

    /// <summary>The shape of one row (the array's shape without its first axis).</summary>
    public IReadOnlyList<long> RowShape => _rowShape;

    /// <summary>Elements per row: the product of <see cref="RowShape"/>.</summary>
    public long RowLength { get; }

    /// <summary>Rows written so far: the array's first dimension.</summary>
    public long Rows { get; private set; }

    /// <summary>Appends one row, in C order.</summary>
    /// <param name="row">Exactly <see cref="RowLength"/> elements.</param>
    /// <exception cref="ArgumentException">The row has another length.</exception>
    /// <exception cref="IOException">The temporary file cannot be written (a full disk).</exception>
    /// <exception cref="ObjectDisposedException">The array was written or discarded.</exception>
    public void WriteRow(ReadOnlySpan<double> row)
    {
        if (row.Length != RowLength)
        {
            throw new ArgumentException($"A row of '{Name}' holds {RowLength} elements, not {row.Length}.", nameof(row));
        }

        if (BitConverter.IsLittleEndian)
        {
            _rows.Write(MemoryMarshal.AsBytes(row));
        }
        else
        {
            _scratch = _scratch.Length == row.Length * 8 ? _scratch : new byte[row.Length * 8];
            for (int i = 0; i < row.Length; i++)
            {
                BinaryPrimitives.WriteDoubleLittleEndian(_scratch.AsSpan(i * 8), row[i]);
            }

            _rows.Write(_scratch);
        }

        Rows++;
    }

    /// <summary>Discards the rows and removes the temporary file.</summary>
    public void Dispose() => _rows.Dispose();

    /// <summary>Writes the array as a <c>.npy</c> stream, shape <c>[Rows, RowShape...]</c>.</summary>
    internal void WriteTo(Stream output)
    {
        long[] shape = [Rows, .. _rowShape];
        var writer = NpyWriter.Create(output, NpyDataType.Float64, shape);
        _rows.CopyTo(writer);
        writer.Complete();
    }
}
