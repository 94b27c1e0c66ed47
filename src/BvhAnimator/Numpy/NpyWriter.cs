using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
using System.Text;
using BvhAnimator.Internal;

namespace BvhAnimator.Numpy;

/// <summary>Writes one NumPy array as a <c>.npy</c> stream: the header first, then the elements, in any number of calls.</summary>
/// <remarks>
/// <para>
/// The format is NumPy's <c>.npy</c>, version 1.0 (2.0 only for a header above 64 KiB), as <c>np.save</c> writes it:
/// C order (the last index varies fastest), little-endian elements of <see cref="DataType"/>, data aligned
/// to 64 bytes. The shape is fixed by <see cref="Create"/>, so the element count is known before the first
/// element; <see cref="Complete"/> checks that exactly that many were written.
/// </para>
/// <para>
/// Memory is one 64 KiB buffer whatever the array's size: the elements stream to the output as they come.
/// The output is written forward only (it need not be seekable), and is neither flushed nor closed before <see cref="Complete"/>.
/// The writer only borrows the stream and holds nothing else (no temporary file, no pooled buffer), so it is not
/// <see cref="IDisposable"/>: the stream's owner closes it.
/// </para>
/// </remarks>
public sealed class NpyWriter
{
    private const int BufferSize = 1 << 16;

    private readonly Stream _output;
    private readonly long[] _shape;
    private readonly byte[] _buffer = new byte[BufferSize];
    private int _used;

    private NpyWriter(Stream output, NpyDataType dataType, long[] shape, long count)
    {
        _output = output;
        DataType = dataType;
        _shape = shape;
        ElementCount = count;
    }

    /// <summary>The element type.</summary>
    public NpyDataType DataType { get; }

    /// <summary>The array's shape; empty for a scalar.</summary>
    public IReadOnlyList<long> Shape => _shape;

    /// <summary>The number of elements the shape holds (1 for a scalar).</summary>
    public long ElementCount { get; }

    /// <summary>The number of elements written so far.</summary>
    public long ElementsWritten { get; private set; }

    /// <summary>Writes the header of an array and returns the writer for its elements.</summary>
    /// <param name="output">The stream written to, from its current position.</param>
    /// <param name="dataType">The element type.</param>
    /// <param name="shape">The shape, each dimension 0 or more; empty for a scalar (shape <c>()</c>).</param>
    /// <returns>The writer, positioned at the first element.</returns>
    /// <exception cref="ArgumentNullException"><paramref name="output"/> is null.</exception>
    /// <exception cref="ArgumentOutOfRangeException">A dimension is negative, or the shape holds more than 2^62 bytes.</exception>
    public static NpyWriter Create(Stream output, NpyDataType dataType, ReadOnlySpan<long> shape)
    {
        ArgumentNullException.ThrowIfNull(output);
        long count = ElementCountOf(dataType, shape);
        output.Write(NpyHeader.Create(dataType.Descr, shape));
        return new NpyWriter(output, dataType, shape.ToArray(), count);
    }

    /// <summary>The bytes of the whole <c>.npy</c> stream of such an array: its header and its elements.</summary>
    /// <exception cref="ArgumentOutOfRangeException">A dimension is negative, or the array would hold more than 2^62 bytes.</exception>
    internal static long StreamLength(NpyDataType dataType, ReadOnlySpan<long> shape) =>
        NpyHeader.Create(dataType.Descr, shape).Length + (ElementCountOf(dataType, shape) * dataType.ItemSize);

    private static long ElementCountOf(NpyDataType dataType, ReadOnlySpan<long> shape)
    {
        long count = 1;
        foreach (long dimension in shape)
        {
            ArgumentOutOfRangeException.ThrowIfNegative(dimension, nameof(shape));
            count = dimension == 0 || count == 0 ? 0 : count <= (1L << 62) / dimension / dataType.ItemSize ? count * dimension
                : throw new ArgumentOutOfRangeException(nameof(shape), "The array would hold more than 2^62 bytes.");
        }

        return count;
    }

    /// <summary>Writes float64 elements, in C order.</summary>
    /// <param name="values">The next elements.</param>
    /// <exception cref="InvalidOperationException">The type is not <see cref="NpyDataType.Float64"/>, or the shape holds fewer elements.</exception>
    public void Write(ReadOnlySpan<double> values) => WriteLittleEndian(NpyElementKind.Float64, values);

    /// <summary>Writes int64 elements, in C order.</summary>
    /// <param name="values">The next elements.</param>
    /// <exception cref="InvalidOperationException">The type is not <see cref="NpyDataType.Int64"/>, or the shape holds fewer elements.</exception>
    public void Write(ReadOnlySpan<long> values) => WriteLittleEndian(NpyElementKind.Int64, values);

    /// <summary>Writes uint8 elements, in C order.</summary>
    /// <param name="values">The next elements.</param>
    /// <exception cref="InvalidOperationException">The type is not <see cref="NpyDataType.UInt8"/>, or the shape holds fewer elements.</exception>
    public void Write(ReadOnlySpan<byte> values)
    {
        Reserve(NpyElementKind.UInt8, values.Length);
        WriteBytes(values);
    }

    /// <summary>Writes one string element, padded with zeros to the type's length.</summary>
    /// <param name="value">The string; as UTF-32, at most the type's length in characters (a pair of UTF-16 surrogates is one).</param>
    /// <exception cref="ArgumentNullException"><paramref name="value"/> is null.</exception>
    /// <exception cref="ArgumentException">The string is longer than the type's length.</exception>
    /// <exception cref="InvalidOperationException">The type is not a <see cref="NpyDataType.Unicode"/> one, or the shape holds fewer elements.</exception>
    public void Write(string value)
    {
        ArgumentNullException.ThrowIfNull(value);
        byte[] bytes = new UTF32Encoding(bigEndian: false, byteOrderMark: false).GetBytes(value);
        if (bytes.Length > DataType.ItemSize)
        {
            throw new ArgumentException($"The string has {bytes.Length / 4} characters; the type {DataType.Descr} holds {DataType.ItemSize / 4}.", nameof(value));
        }

        Reserve(NpyElementKind.Unicode, 1);
        WriteBytes(bytes);
        Span<byte> zero = stackalloc byte[64];
        zero.Clear();
        for (int left = DataType.ItemSize - bytes.Length; left > 0; left -= zero.Length)
        {
            WriteBytes(zero[..Math.Min(left, zero.Length)]);
        }
    }

    /// <summary>Numbers as .npy stores them, little-endian whatever the machine: the bytes as they are, or each value's reversed.</summary>
    private void WriteLittleEndian<T>(NpyElementKind kind, ReadOnlySpan<T> values)
        where T : unmanaged
    {
        Reserve(kind, values.Length);
        if (BitConverter.IsLittleEndian)
        {
            WriteBytes(MemoryMarshal.AsBytes(values));
            return;
        }

        Span<byte> bytes = stackalloc byte[Unsafe.SizeOf<T>()];
        foreach (T value in values)
        {
            MemoryMarshal.Write(bytes, in value);
            bytes.Reverse();
            WriteBytes(bytes);
        }
    }

    /// <summary>Writes what is buffered to the output after checking that every element was written; the output is flushed, not closed.</summary>
    /// <exception cref="InvalidOperationException">Fewer elements than the shape holds were written.</exception>
    public void Complete()
    {
        if (ElementsWritten != ElementCount)
        {
            throw new InvalidOperationException($"The array of shape {NpyHeader.Shape(_shape)} holds {ElementCount} elements; {ElementsWritten} were written.");
        }

        FlushBuffer();
        _output.Flush();
    }

    /// <summary>Copies elements already in little-endian bytes (a whole number of them), for arrays spilled to a file.</summary>
    internal void WriteRaw(ReadOnlySpan<byte> bytes)
    {
        if (bytes.Length % DataType.ItemSize != 0)
        {
            throw new ArgumentException("Not a whole number of elements.", nameof(bytes));
        }

        Reserve(DataType.Kind, bytes.Length / DataType.ItemSize);
        WriteBytes(bytes);
    }

    private void Reserve(NpyElementKind kind, long count)
    {
        if (kind != DataType.Kind)
        {
            throw new InvalidOperationException($"The array holds {DataType.Descr} elements, not {kind}.");
        }

        if (count > ElementCount - ElementsWritten)
        {
            throw new InvalidOperationException($"The array of shape {NpyHeader.Shape(_shape)} holds {ElementCount} elements; {ElementsWritten + count} would be written.");
        }

        ElementsWritten += count;
    }

    private void WriteBytes(ReadOnlySpan<byte> bytes)
    {
        if (bytes.Length >= BufferSize)
        {
            FlushBuffer();
            _output.Write(bytes);
            return;
        }

        if (_used + bytes.Length > BufferSize)
        {
            FlushBuffer();
        }

        bytes.CopyTo(_buffer.AsSpan(_used));
        _used += bytes.Length;
    }

    private void FlushBuffer()
    {
        if (_used > 0)
        {
            _output.Write(_buffer, 0, _used);
            _used = 0;
        }
    }
}
