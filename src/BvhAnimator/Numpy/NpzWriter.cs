using System.IO.Compression;
using System.Text;
using BvhAnimator.Internal;

namespace BvhAnimator.Numpy;

/// <summary>Writes named NumPy arrays into one <c>.npz</c> archive, as <c>np.savez</c> lays it out.</summary>
/// <remarks>
/// <para>
/// The archive is a zip file with one entry <c>NAME.npy</c> per array (a <c>.npy</c> stream as <see cref="NpyWriter"/>
/// writes it); <c>np.load(path)</c> gives a mapping from each NAME to its array. Entries are stored
/// (<see cref="CompressionLevel.NoCompression"/>, the default, as <c>np.savez</c>) or deflated (as <c>np.savez_compressed</c>),
/// each dated 1980-01-01 so that the same arrays give the same bytes. Entries above 4 GiB use zip64.
/// </para>
/// <para>
/// Arrays whose size is known are written at once (<see cref="WriteArray"/>, <see cref="WriteFloat64"/>, <see cref="WriteInt64"/>,
/// <see cref="WriteScalar"/>, <see cref="WriteStrings"/>), streamed from the caller in any number of pieces. Arrays that
/// grow together, a row each at a time, are <see cref="NpzStreamedArray"/>s (float64, int64 or uint8). Entries come in the order
/// written, except that a streamed array whose number of rows is not declared is written by <see cref="Complete"/>, after the rest.
/// </para>
/// <para>
/// Stored on a seekable stream (a file), with the number of rows declared
/// (<see cref="AddStreamedArray(string, NpyDataType, ReadOnlySpan{long}, long)"/>), a streamed array's entry is reserved at once and
/// its rows go straight to their place, so every byte is written once; the checksums are filled in by <see cref="Complete"/>.
/// Otherwise (a pipe, or deflated entries) the output is written forward only and streamed arrays wait in temporary files until
/// <see cref="Complete"/> copies them. Either way the output is flushed, not closed, by <see cref="Complete"/>; without it,
/// <see cref="Dispose"/> leaves an unfinished archive and discards the streamed arrays.
/// </para>
/// </remarks>
public sealed class NpzWriter : IDisposable
{
    private static readonly DateTimeOffset s_entryTime = new(1980, 1, 1, 0, 0, 0, TimeSpan.Zero);

    private readonly Stream _output;
    private readonly ZipArchive? _archive;
    private readonly StoredZipWriter? _stored;
    private readonly CompressionLevel _compression;
    private readonly HashSet<string> _names = new(StringComparer.Ordinal);
    private readonly List<NpzStreamedArray> _streamed = [];
    private bool _completed;
    private bool _disposed;

    /// <summary>Starts an archive on <paramref name="output"/>.</summary>
    /// <param name="output">A writable stream, written from its current position; left open. Seekable, with stored entries, it is written in place (see the remarks).</param>
    /// <param name="compression">How entries are compressed: stored by default.</param>
    /// <exception cref="ArgumentNullException"><paramref name="output"/> is null.</exception>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="compression"/> is not a defined level.</exception>
    public NpzWriter(Stream output, CompressionLevel compression = CompressionLevel.NoCompression)
    {
        ArgumentNullException.ThrowIfNull(output);
        _compression = Internal.Guard.Defined(compression);
        _output = output;
        if (_compression == CompressionLevel.NoCompression && output.CanSeek)
        {
            _stored = new StoredZipWriter(output);
        }
        else
        {
            _archive = new ZipArchive(output, ZipArchiveMode.Create, leaveOpen: true, entryNameEncoding: Encoding.UTF8);
        }
    }

    /// <summary>Whether the archive is written in place (stored entries on a seekable stream; see the remarks).</summary>
    public bool WritesInPlace => _stored is not null;

    /// <summary>Writes an array whose elements <paramref name="writeElements"/> writes.</summary>
    /// <param name="name">The array's name: <c>np.load</c>'s key; the entry is <c>name.npy</c>.</param>
    /// <param name="dataType">The element type.</param>
    /// <param name="shape">The shape (empty for a scalar).</param>
    /// <param name="writeElements">Writes exactly the shape's element count, in C order.</param>
    /// <exception cref="ArgumentException">The name is empty, holds '/' or '\', or was used before.</exception>
    /// <exception cref="InvalidOperationException">The callback wrote another number of elements, or the archive is complete.</exception>
    public void WriteArray(string name, NpyDataType dataType, ReadOnlySpan<long> shape, Action<NpyWriter> writeElements)
    {
        ArgumentNullException.ThrowIfNull(writeElements);
        (Stream entry, NpyWriter writer) = OpenArray(name, dataType, shape);
        using (entry)
        {
            writeElements(writer);
            writer.Complete();
        }
    }

    /// <summary>
    /// Starts the entry <c>name.npy</c> and its header, for elements written over time (by a frame sink): the caller writes them,
    /// calls <see cref="NpyWriter.Complete"/> and disposes the entry before any other entry is written.
    /// </summary>
    internal (Stream Entry, NpyWriter Writer) OpenArray(string name, NpyDataType dataType, ReadOnlySpan<long> shape)
    {
        Stream entry = OpenEntry(name, NpyWriter.StreamLength(dataType, shape));
        try
        {
            return (entry, NpyWriter.Create(entry, dataType, shape));
        }
        catch
        {
            entry.Dispose();
            throw;
        }
    }

    /// <summary>Writes a float64 array.</summary>
    /// <param name="name">The array's name (see <see cref="WriteArray"/>).</param>
    /// <param name="values">Its elements in C order, as many as the shape holds.</param>
    /// <param name="shape">The shape; empty for a scalar.</param>
    /// <exception cref="InvalidOperationException">The element count does not match the shape.</exception>
    public void WriteFloat64(string name, ReadOnlySpan<double> values, ReadOnlySpan<long> shape)
    {
        using Stream entry = OpenEntry(name, NpyWriter.StreamLength(NpyDataType.Float64, shape));
        var writer = NpyWriter.Create(entry, NpyDataType.Float64, shape);
        writer.Write(values);
        writer.Complete();
    }

    /// <summary>Writes an int64 array.</summary>
    /// <param name="name">The array's name (see <see cref="WriteArray"/>).</param>
    /// <param name="values">Its elements in C order, as many as the shape holds.</param>
    /// <param name="shape">The shape; empty for a scalar.</param>
    /// <exception cref="InvalidOperationException">The element count does not match the shape.</exception>
    public void WriteInt64(string name, ReadOnlySpan<long> values, ReadOnlySpan<long> shape)
    {
        using Stream entry = OpenEntry(name, NpyWriter.StreamLength(NpyDataType.Int64, shape));
        var writer = NpyWriter.Create(entry, NpyDataType.Int64, shape);
        writer.Write(values);
        writer.Complete();
    }

    /// <summary>Writes a uint8 array (flags: 0 or 1).</summary>
    /// <param name="name">The array's name (see <see cref="WriteArray"/>).</param>
    /// <param name="values">Its elements in C order, as many as the shape holds.</param>
    /// <param name="shape">The shape; empty for a scalar.</param>
    /// <exception cref="InvalidOperationException">The element count does not match the shape.</exception>
    public void WriteUInt8(string name, ReadOnlySpan<byte> values, ReadOnlySpan<long> shape)
    {
        using Stream entry = OpenEntry(name, NpyWriter.StreamLength(NpyDataType.UInt8, shape));
        var writer = NpyWriter.Create(entry, NpyDataType.UInt8, shape);
        writer.Write(values);
        writer.Complete();
    }

    /// <summary>Writes a float64 scalar (shape <c>()</c>; <c>float(np.load(path)[name])</c> reads it).</summary>
    /// <param name="name">The array's name (see <see cref="WriteArray"/>).</param>
    /// <param name="value">The value.</param>
    public void WriteScalar(string name, double value) => WriteFloat64(name, [value], []);

    /// <summary>Writes a one-dimensional unicode array, <c>&lt;U<i>n</i></c> with <i>n</i> the longest string's length in characters (at least 1).</summary>
    /// <param name="name">The array's name (see <see cref="WriteArray"/>).</param>
    /// <param name="values">The strings.</param>
    /// <exception cref="ArgumentNullException"><paramref name="values"/> or one of them is null.</exception>
    public void WriteStrings(string name, IReadOnlyList<string> values)
    {
        ArgumentNullException.ThrowIfNull(values);
        int length = 1;
        foreach (string value in values)
        {
            ArgumentNullException.ThrowIfNull(value, nameof(values));
            length = Math.Max(length, new UTF32Encoding(bigEndian: false, byteOrderMark: false).GetByteCount(value) / 4);
        }

        WriteArray(name, NpyDataType.Unicode(length), [values.Count], writer =>
        {
            foreach (string value in values)
            {
                writer.Write(value);
            }
        });
    }

    /// <summary>Adds a float64 array that grows by rows; it is written by <see cref="Complete"/>, with the rows it then holds.</summary>
    /// <param name="name">The array's name (see <see cref="WriteArray"/>).</param>
    /// <param name="rowShape">One row's shape: the array is <c>[rows, rowShape...]</c>.</param>
    /// <returns>The array, to <see cref="NpzStreamedArray.WriteRow(ReadOnlySpan{double})"/> into; this writer disposes it.</returns>
    /// <exception cref="IOException">The temporary file cannot be created.</exception>
    public NpzStreamedArray AddStreamedArray(string name, ReadOnlySpan<long> rowShape) => AddStreamedArray(name, NpyDataType.Float64, rowShape);

    /// <summary>Adds a float64, int64 or uint8 array that grows by rows; it is written by <see cref="Complete"/>, with the rows it then holds.</summary>
    /// <param name="name">The array's name (see <see cref="WriteArray"/>).</param>
    /// <param name="dataType">The element type: <see cref="NpyDataType.Float64"/>, <see cref="NpyDataType.Int64"/> or <see cref="NpyDataType.UInt8"/>.</param>
    /// <param name="rowShape">One row's shape: the array is <c>[rows, rowShape...]</c>; empty for one element per row (<c>[rows]</c>).</param>
    /// <returns>The array, to <see cref="NpzStreamedArray.WriteRow(ReadOnlySpan{double})"/> (or the int64 overload) into; this writer disposes it.</returns>
    /// <exception cref="ArgumentException"><paramref name="dataType"/> is a string type, or the name is empty, holds '/' or '\', or was used before.</exception>
    /// <exception cref="IOException">The temporary file cannot be created.</exception>
    public NpzStreamedArray AddStreamedArray(string name, NpyDataType dataType, ReadOnlySpan<long> rowShape)
    {
        NpzStreamedArray.CheckDataType(dataType);
        Reserve(name);
        var array = new NpzStreamedArray(name, dataType, rowShape);
        _streamed.Add(array);
        return array;
    }

    /// <summary>
    /// Adds a float64, int64 or uint8 array of exactly <paramref name="rows"/> rows, written a row at a time: in place when the
    /// archive is (<see cref="WritesInPlace"/>), its entry then coming here among the others; otherwise by <see cref="Complete"/>.
    /// </summary>
    /// <param name="name">The array's name (see <see cref="WriteArray"/>).</param>
    /// <param name="dataType">The element type: <see cref="NpyDataType.Float64"/>, <see cref="NpyDataType.Int64"/> or <see cref="NpyDataType.UInt8"/>.</param>
    /// <param name="rowShape">One row's shape: the array is <c>[rows, rowShape...]</c>; empty for one element per row (<c>[rows]</c>).</param>
    /// <param name="rows">The number of rows that will be written: one more is refused, and <see cref="Complete"/> refuses fewer.</param>
    /// <returns>The array, to write the rows into; this writer disposes it.</returns>
    /// <exception cref="ArgumentException"><paramref name="dataType"/> is a string type, or the name is empty, holds '/' or '\', or was used before.</exception>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="rows"/> is negative, or the array would hold more than 2^62 bytes.</exception>
    /// <exception cref="IOException">The archive cannot be written, or (not in place) the temporary file cannot be created.</exception>
    public NpzStreamedArray AddStreamedArray(string name, NpyDataType dataType, ReadOnlySpan<long> rowShape, long rows)
    {
        NpzStreamedArray.CheckDataType(dataType);
        ArgumentOutOfRangeException.ThrowIfNegative(rows);
        long[] shape = [rows, .. rowShape];
        long length = NpyWriter.StreamLength(dataType, shape); // checks the shape before the name is taken
        Reserve(name);
        NpzStreamedArray array;
        if (_stored is null)
        {
            array = new NpzStreamedArray(name, dataType, rowShape, rows);
        }
        else
        {
            Stream entry = _stored.AddEntry(name + ".npy", length);
            array = new NpzStreamedArray(name, dataType, rowShape, rows, entry);
        }

        _streamed.Add(array);
        return array;
    }

    /// <summary>A growing array declared with <paramref name="rows"/> when the frame count is known, else undeclared: the rule every archive sink follows.</summary>
    internal NpzStreamedArray AddGrowingArray(string name, ReadOnlySpan<long> rowShape, int? rows, NpyDataType? dataType = null) =>
        rows is int count ? AddStreamedArray(name, dataType ?? NpyDataType.Float64, rowShape, count) : AddStreamedArray(name, dataType ?? NpyDataType.Float64, rowShape);

    /// <summary>Writes the streamed arrays, then the zip's central directory, and flushes the output.</summary>
    /// <exception cref="InvalidOperationException">Already complete, or an array declared with more rows than it holds.</exception>
    public void Complete()
    {
        ObjectDisposedException.ThrowIf(_disposed, this);
        if (_completed)
        {
            throw new InvalidOperationException("The archive is already complete.");
        }

        foreach (NpzStreamedArray array in _streamed)
        {
            if (array.WritesInPlace)
            {
                array.CompleteInPlace();
                continue;
            }

            using (Stream entry = CreateEntry(array.Name, array.StreamLength))
            {
                array.WriteTo(entry);
            }

            array.Dispose();
        }

        _completed = true;
        if (_stored is not null)
        {
            _stored.Complete();
        }
        else
        {
            _archive!.Dispose(); // writes the central directory
        }

        _output.Flush();
    }

    /// <summary>Discards the streamed arrays' temporary files and closes the archive (finished only after <see cref="Complete"/>).</summary>
    public void Dispose()
    {
        if (_disposed)
        {
            return;
        }

        _disposed = true;
        foreach (NpzStreamedArray array in _streamed)
        {
            array.Dispose();
        }

        if (!_completed && _archive is not null)
        {
            try
            {
                _archive.Dispose();
            }
            catch (IOException)
            {
                // A failure is already on its way out (this runs on the failure path): the archive is unfinished anyway.
            }
        }
    }

    private Stream OpenEntry(string name, long length)
    {
        Reserve(name);
        return CreateEntry(name, length);
    }

    private void Reserve(string name)
    {
        ArgumentException.ThrowIfNullOrEmpty(name);
        ObjectDisposedException.ThrowIf(_disposed, this);
        if (_completed)
        {
            throw new InvalidOperationException("The archive is complete.");
        }

        if (name.Contains('/', StringComparison.Ordinal) || name.Contains('\\', StringComparison.Ordinal))
        {
            throw new ArgumentException($"An array name may not hold '/' or '\\': '{name}'.", nameof(name));
        }

        if (!_names.Add(name))
        {
            throw new ArgumentException($"The archive already has an array '{name}'.", nameof(name));
        }
    }

    /// <summary>The entry <c>name.npy</c> of <paramref name="length"/> bytes, to write them into and dispose.</summary>
    private Stream CreateEntry(string name, long length)
    {
        if (_stored is not null)
        {
            return _stored.AddEntry(name + ".npy", length);
        }

        ZipArchiveEntry entry = _archive!.CreateEntry(name + ".npy", _compression);
        entry.LastWriteTime = s_entryTime;
        return entry.Open();
    }
}
