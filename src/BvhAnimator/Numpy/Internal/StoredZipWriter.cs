using System.Buffers.Binary;
using System.Text;

namespace BvhAnimator.Internal;

/// <summary>
/// A zip archive of stored (uncompressed) entries whose sizes are known when they start, written on a seekable stream: each
/// entry's place is reserved when it is added, so that several entries fill at once, each written straight where it belongs
/// (no temporary file, each byte written once). The CRCs are written into the local headers when the archive completes.
/// </summary>
/// <remarks>
/// Offsets count from the stream's position when the writer was made. Entries are dated 1980-01-01 00:00 and named in UTF-8
/// (flag bit 11). An entry, an offset or the directory beyond <c>0xFFFFFFFF</c> bytes, or more than
/// <c>0xFFFF</c> entries, use zip64 (version 4.5); the rest is version 2.0, as any zip reader takes it.
/// </remarks>
internal sealed class StoredZipWriter
{
    private const uint LocalHeaderSignature = 0x04034b50, CentralHeaderSignature = 0x02014b50, EndSignature = 0x06054b50;
    private const uint Zip64EndSignature = 0x06064b50, Zip64LocatorSignature = 0x07064b50;
    private const ushort DosDate1980 = (1 << 5) | 1; // 1980-01-01; the time is 00:00:00
    private const int UnixHost = 3 << 8; // "version made by": the external attributes are Unix's, on every system
    private const uint UnixRegularFile = 0x81A4; // S_IFREG | 0644, the external attributes' high half

    private readonly Stream _output;
    private readonly long _start;
    private readonly long _limit;
    private readonly List<Entry> _entries = [];
    private long _end;
    private bool _completed;

    /// <summary>Starts an archive at <paramref name="output"/>'s position.</summary>
    /// <param name="output">A seekable, writable stream.</param>
    /// <param name="zip64Limit">The largest value a 32-bit field holds before zip64 takes over (smaller only in tests).</param>
    public StoredZipWriter(Stream output, long zip64Limit = uint.MaxValue - 1)
    {
        _output = output;
        _start = output.Position;
        _limit = zip64Limit;
    }

    /// <summary>Reserves an entry of exactly <paramref name="size"/> bytes at the archive's end and writes its local header.</summary>
    /// <returns>The entry's stream: written forward only, exactly <paramref name="size"/> bytes by <see cref="Complete"/>.</returns>
    public Stream AddEntry(string name, long size)
    {
        ObjectDisposedException.ThrowIf(_completed, this);
        byte[] nameBytes = Encoding.UTF8.GetBytes(name);
        bool zip64 = size > _limit;
        var entry = new Entry(this, nameBytes, _end, size, zip64);
        byte[] header = new byte[30 + nameBytes.Length + (zip64 ? 20 : 0)];
        Span<byte> h = header;
        BinaryPrimitives.WriteUInt32LittleEndian(h, LocalHeaderSignature);
        BinaryPrimitives.WriteUInt16LittleEndian(h[4..], entry.Version);
        BinaryPrimitives.WriteUInt16LittleEndian(h[6..], entry.Flags);
        BinaryPrimitives.WriteUInt16LittleEndian(h[8..], 0); // stored
        BinaryPrimitives.WriteUInt16LittleEndian(h[10..], 0);
        BinaryPrimitives.WriteUInt16LittleEndian(h[12..], DosDate1980);
        // h[14..18] is the CRC, written by Complete.
        uint size32 = zip64 ? uint.MaxValue : (uint)size;
        BinaryPrimitives.WriteUInt32LittleEndian(h[18..], size32);
        BinaryPrimitives.WriteUInt32LittleEndian(h[22..], size32);
        BinaryPrimitives.WriteUInt16LittleEndian(h[26..], (ushort)nameBytes.Length);
        BinaryPrimitives.WriteUInt16LittleEndian(h[28..], (ushort)(zip64 ? 20 : 0));
        nameBytes.CopyTo(h[30..]);
        if (zip64)
        {
            Span<byte> extra = h[(30 + nameBytes.Length)..];
            BinaryPrimitives.WriteUInt16LittleEndian(extra, 1);
            BinaryPrimitives.WriteUInt16LittleEndian(extra[2..], 16);
            BinaryPrimitives.WriteInt64LittleEndian(extra[4..], size);
            BinaryPrimitives.WriteInt64LittleEndian(extra[12..], size);
        }

        WriteAt(_end, header);
        entry.DataOffset = _end + header.Length;
        _end = checked(entry.DataOffset + size);
        _entries.Add(entry);
        return entry;
    }

    /// <summary>Writes the CRCs and the central directory, leaves the stream at the archive's end and flushes it.</summary>
    /// <exception cref="InvalidOperationException">An entry holds fewer bytes than it was added with.</exception>
    public void Complete()
    {
        ObjectDisposedException.ThrowIf(_completed, this);
        Span<byte> crc = stackalloc byte[4];
        foreach (Entry entry in _entries)
        {
            entry.FlushBuffer();
            if (entry.Written != entry.Size)
            {
                throw new InvalidOperationException($"The entry '{Encoding.UTF8.GetString(entry.Name)}' holds {entry.Size} bytes; {entry.Written} were written.");
            }

            BinaryPrimitives.WriteUInt32LittleEndian(crc, entry.Crc);
            WriteAt(entry.HeaderOffset + 14, crc);
        }

        _completed = true;
        using var directory = new MemoryStream();
        foreach (Entry entry in _entries)
        {
            WriteCentralHeader(directory, entry);
        }

        long directoryOffset = _end;
        long directorySize = directory.Length;
        bool zip64 = _entries.Count >= ushort.MaxValue || directoryOffset > _limit || directorySize > _limit;
        Span<byte> record = stackalloc byte[56];
        if (zip64)
        {
            record.Clear();
            BinaryPrimitives.WriteUInt32LittleEndian(record, Zip64EndSignature);
            BinaryPrimitives.WriteInt64LittleEndian(record[4..], 44); // the record's size after this field
            BinaryPrimitives.WriteUInt16LittleEndian(record[12..], 45);
            BinaryPrimitives.WriteUInt16LittleEndian(record[14..], 45);
            BinaryPrimitives.WriteInt64LittleEndian(record[24..], _entries.Count);
            BinaryPrimitives.WriteInt64LittleEndian(record[32..], _entries.Count);
            BinaryPrimitives.WriteInt64LittleEndian(record[40..], directorySize);
            BinaryPrimitives.WriteInt64LittleEndian(record[48..], directoryOffset);
            directory.Write(record);
            Span<byte> locator = record[..20];
            locator.Clear();
            BinaryPrimitives.WriteUInt32LittleEndian(locator, Zip64LocatorSignature);
            BinaryPrimitives.WriteInt64LittleEndian(locator[8..], directoryOffset + directorySize);
            BinaryPrimitives.WriteUInt32LittleEndian(locator[16..], 1);
            directory.Write(locator);
        }

        Span<byte> end = record[..22];
        end.Clear();
        ushort count = (ushort)Math.Min(_entries.Count, ushort.MaxValue);
        BinaryPrimitives.WriteUInt32LittleEndian(end, EndSignature);
        BinaryPrimitives.WriteUInt16LittleEndian(end[8..], count);
        BinaryPrimitives.WriteUInt16LittleEndian(end[10..], count);
        BinaryPrimitives.WriteUInt32LittleEndian(end[12..], zip64 ? uint.MaxValue : (uint)directorySize);
        BinaryPrimitives.WriteUInt32LittleEndian(end[16..], zip64 ? uint.MaxValue : (uint)directoryOffset);
        directory.Write(end);
        WriteAt(_end, directory.GetBuffer().AsSpan(0, (int)directory.Length));
        _output.Position = _start + _end + directory.Length;
        _output.Flush();
    }

    private void WriteCentralHeader(Stream directory, Entry entry)
    {
        bool bigSize = entry.Zip64;
        bool bigOffset = entry.HeaderOffset > _limit;
        int extraLength = (bigSize ? 16 : 0) + (bigOffset ? 8 : 0);
        byte[] header = new byte[46 + entry.Name.Length + (extraLength > 0 ? 4 + extraLength : 0)];
        Span<byte> h = header;
        ushort version = bigSize || bigOffset ? (ushort)45 : (ushort)20;
        BinaryPrimitives.WriteUInt32LittleEndian(h, CentralHeaderSignature);
        BinaryPrimitives.WriteUInt16LittleEndian(h[4..], (ushort)(UnixHost | version)); // made by: Unix, this version
        BinaryPrimitives.WriteUInt16LittleEndian(h[6..], version);
        BinaryPrimitives.WriteUInt16LittleEndian(h[8..], entry.Flags);
        BinaryPrimitives.WriteUInt16LittleEndian(h[14..], DosDate1980);
        BinaryPrimitives.WriteUInt32LittleEndian(h[16..], entry.Crc);
        uint size32 = bigSize ? uint.MaxValue : (uint)entry.Size;
        BinaryPrimitives.WriteUInt32LittleEndian(h[20..], size32);
        BinaryPrimitives.WriteUInt32LittleEndian(h[24..], size32);
        BinaryPrimitives.WriteUInt16LittleEndian(h[28..], (ushort)entry.Name.Length);
        BinaryPrimitives.WriteUInt16LittleEndian(h[30..], (ushort)(extraLength > 0 ? 4 + extraLength : 0));
        BinaryPrimitives.WriteUInt32LittleEndian(h[38..], UnixRegularFile << 16);
        BinaryPrimitives.WriteUInt32LittleEndian(h[42..], bigOffset ? uint.MaxValue : (uint)entry.HeaderOffset);
        entry.Name.CopyTo(h[46..]);
        if (extraLength > 0)
        {
            // The zip64 fields, in this order, for exactly the 32-bit fields above that hold 0xFFFFFFFF.
            Span<byte> extra = h[(46 + entry.Name.Length)..];
            BinaryPrimitives.WriteUInt16LittleEndian(extra, 1);
            BinaryPrimitives.WriteUInt16LittleEndian(extra[2..], (ushort)extraLength);
            int at = 4;
            if (bigSize)
            {
                BinaryPrimitives.WriteInt64LittleEndian(extra[at..], entry.Size);
                BinaryPrimitives.WriteInt64LittleEndian(extra[(at + 8)..], entry.Size);
                at += 16;
            }

            if (bigOffset)
            {
                BinaryPrimitives.WriteInt64LittleEndian(extra[at..], entry.HeaderOffset);
            }
        }

        directory.Write(header);
    }

    private void WriteAt(long offset, ReadOnlySpan<byte> bytes)
    {
        _output.Position = _start + offset;
        _output.Write(bytes);
    }

    /// <summary>One entry's data: checked against its size, its CRC kept, written through a buffer at its place.</summary>
    private sealed class Entry(StoredZipWriter zip, byte[] name, long headerOffset, long size, bool zip64) : Stream
    {
        private const int BufferSize = 1 << 17, DirectWrite = 1 << 15;

        private byte[]? _buffer;
        private int _used;

        public byte[] Name { get; } = name;

        public long HeaderOffset { get; } = headerOffset;

        public long DataOffset { get; set; }

        public long Size { get; } = size;

        public bool Zip64 { get; } = zip64;

        public ushort Version => Zip64 ? (ushort)45 : (ushort)20;

        /// <summary>Bit 11: the name is UTF-8 (set for every name, as System.IO.Compression does with a UTF-8 name encoding).</summary>
        public ushort Flags => 0x0800;

        /// <summary>The bytes given so far (written or in the buffer).</summary>
        public long Written { get; private set; }

        public uint Crc { get; private set; }

        public override bool CanRead => false;

        public override bool CanSeek => false;

        public override bool CanWrite => !zip._completed;

        public override long Length => throw new NotSupportedException();

        public override long Position
        {
            get => Written;
            set => throw new NotSupportedException();
        }

        public override void Write(ReadOnlySpan<byte> buffer)
        {
            ObjectDisposedException.ThrowIf(zip._completed, this);
            if (buffer.Length > Size - Written)
            {
                throw new InvalidOperationException($"The entry '{Encoding.UTF8.GetString(Name)}' holds {Size} bytes; {Written + buffer.Length} would be written.");
            }

            if (buffer.Length >= DirectWrite)
            {
                FlushBuffer();
                WriteOut(buffer);
                return;
            }

            _buffer ??= new byte[(int)Math.Min(BufferSize, Size)];
            if (_used + buffer.Length > _buffer.Length)
            {
                FlushBuffer();
            }

            buffer.CopyTo(_buffer.AsSpan(_used));
            _used += buffer.Length;
            Written += buffer.Length;
        }

        public override void Write(byte[] buffer, int offset, int count) => Write(buffer.AsSpan(offset, count));

        public override void WriteByte(byte value) => Write([value]);

        /// <summary>Nothing: the buffer's last bytes go to their place when the archive completes (so disposing the entry on a failure writes nothing).</summary>
        public override void Flush()
        {
        }

        public void FlushBuffer()
        {
            if (_used > 0)
            {
                ReadOnlySpan<byte> bytes = _buffer.AsSpan(0, _used);
                Crc = ZipCrc32.Update(Crc, bytes);
                zip.WriteAt(DataOffset + Written - _used, bytes);
                _used = 0;
            }
        }

        public override int Read(byte[] buffer, int offset, int count) => throw new NotSupportedException();

        public override long Seek(long offset, SeekOrigin origin) => throw new NotSupportedException();

        public override void SetLength(long value) => throw new NotSupportedException();


        private void WriteOut(ReadOnlySpan<byte> bytes)
        {
            Crc = ZipCrc32.Update(Crc, bytes);
            zip.WriteAt(DataOffset + Written, bytes);
            Written += bytes.Length;
        }
    }
}
