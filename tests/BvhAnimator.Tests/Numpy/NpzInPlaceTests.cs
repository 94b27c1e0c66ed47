using System.IO.Compression;
using System.Text;
using BvhAnimator.Internal;
using BvhAnimator.Numpy;

namespace BvhAnimator.Tests;

/// <summary>
/// The archive written in place (<see cref="NpzWriter.WritesInPlace"/>: stored entries on a seekable stream): the zip CRC, the
/// stored zip writer with and without zip64, arrays declared with their rows going straight to their places, and the same bytes
/// as the forward-only path.
/// </summary>
public sealed class NpzInPlaceTests
{
    [Fact]
    public void Update_CheckString_GivesTheStandardCrc()
    {
        byte[] check = Encoding.ASCII.GetBytes("123456789");
        Assert.Equal(0xCBF43926u, ZipCrc32.Update(0, check));
        Assert.Equal(0xCBF43926u, ZipCrc32.UpdatePortable(0, check));
        Assert.Equal(0u, ZipCrc32.Update(0, []));
    }

    [Fact]
    public void Update_AnyLengthAndSplit_AgreesWithTheBitwiseDefinition()
    {
        var random = new Random(24);
        byte[] bytes = new byte[1200];
        random.NextBytes(bytes);
        foreach (int length in Enumerable.Range(0, 300).Concat([511, 512, 513, 1024, 1199, 1200]))
        {
            ReadOnlySpan<byte> data = bytes.AsSpan(bytes.Length - length); // every alignment of the end
            uint expected = Bitwise(data);
            Assert.Equal(expected, ZipCrc32.Update(0, data));
            Assert.Equal(expected, ZipCrc32.UpdatePortable(0, data));
            int split = length * 3 / 7;
            Assert.Equal(expected, ZipCrc32.Update(ZipCrc32.Update(0, data[..split]), data[split..]));
        }
    }

    [Fact]
    public void Complete_EntriesPastTheZip64Limit_ReadBackWithTheirCrcs()
    {
        using var output = new MemoryStream();
        output.Write("prefix"u8); // offsets count from where the archive starts
        var zip = new StoredZipWriter(output, zip64Limit: 100);
        byte[][] contents = [new byte[40], new byte[300], new byte[7], new byte[250]];
        var random = new Random(7);
        var entries = new List<Stream>();
        for (int i = 0; i < contents.Length; i++)
        {
            random.NextBytes(contents[i]);
            entries.Add(zip.AddEntry(i == 2 ? "é.npy" : $"e{i}.npy", contents[i].Length));
        }

        for (int at = 0; at < 300; at += 13) // interleaved, as rows of arrays that grow together
        {
            for (int i = 0; i < contents.Length; i++)
            {
                entries[i].Write(contents[i].AsSpan(Math.Min(at, contents[i].Length), Math.Clamp(contents[i].Length - at, 0, 13)));
            }
        }

        zip.Complete();
        byte[] archive = output.ToArray()[6..];
        using var read = new ZipArchive(new MemoryStream(archive), ZipArchiveMode.Read);
        Assert.Equal(["e0.npy", "e1.npy", "é.npy", "e3.npy"], read.Entries.Select(e => e.FullName));
        for (int i = 0; i < contents.Length; i++)
        {
            ZipArchiveEntry entry = read.Entries[i];
            Assert.Equal(ZipCrc32.UpdatePortable(0, contents[i]), entry.Crc32);
            using var copy = new MemoryStream();
            using (Stream data = entry.Open())
            {
                data.CopyTo(copy);
            }

            Assert.Equal(contents[i], copy.ToArray());
        }

        Assert.True(archive.AsSpan().IndexOf((ReadOnlySpan<byte>)[0x50, 0x4b, 0x06, 0x06]) > 0, "no zip64 end record");
        if (Numpy.Python is not null)
        {
            // Python's zipfile (what np.load uses) reads the zip64 fields and checks every CRC.
            string path = Path.Combine(Path.GetTempPath(), $"bvhanimator-zip64-{Guid.NewGuid():N}.zip");
            File.WriteAllBytes(path, archive);
            try
            {
                string report = Numpy.Run("import sys, zipfile; z = zipfile.ZipFile(sys.argv[1]); print(z.testzip(), [i.file_size for i in z.infolist()])", path);
                Assert.Equal("None [40, 300, 7, 250]", report.Trim());
            }
            finally
            {
                File.Delete(path);
            }
        }
    }

    [Fact]
    public void Complete_FewerBytesThanAnEntryWasAddedWith_Throws()
    {
        var zip = new StoredZipWriter(new MemoryStream());
        Stream entry = zip.AddEntry("a.npy", 10);
        entry.Write(new byte[9]);
        Assert.Throws<InvalidOperationException>(() => entry.Write(new byte[2]));
        Assert.Throws<InvalidOperationException>(zip.Complete);
    }

    [Fact]
    public void AddStreamedArray_DeclaredRowsOnAFile_WritesInPlaceTheBytesZipArchiveWritesThere()
    {
        string path = Path.Combine(Path.GetTempPath(), $"bvhanimator-inplace-{Guid.NewGuid():N}.npz");
        try
        {
            using (var file = new FileStream(path, FileMode.CreateNew))
            {
                WriteSample(file, expectInPlace: true);
            }

            byte[] inPlace = File.ReadAllBytes(path);
            Dictionary<string, NpyArray> arrays = NpyReader.ReadArchive(inPlace);
            Assert.Equal(["scale", "rows", "frames", "flags"], arrays.Keys);
            Assert.Equal([3, 2], arrays["rows"].Shape);
            Assert.Equal([0.0, 0.5, 1.0, 1.5, 2.0, 2.5], arrays["rows"].Doubles());
            Assert.Equal([0, 1, 2], arrays["frames"].Int64s());
            Assert.Equal([0, 1, 0], arrays["flags"].Data);

            // System.IO.Compression, given the same entries on a seekable stream, lays them out byte for byte the same.
            using var reference = new MemoryStream();
            using (var zip = new ZipArchive(reference, ZipArchiveMode.Create, leaveOpen: true, entryNameEncoding: Encoding.UTF8))
            {
                foreach ((string name, NpyArray array) in arrays)
                {
                    ZipArchiveEntry entry = zip.CreateEntry(name + ".npy", CompressionLevel.NoCompression);
                    entry.LastWriteTime = new DateTimeOffset(1980, 1, 1, 0, 0, 0, TimeSpan.Zero);
                    using Stream data = entry.Open();
                    data.Write(NpyBytes(inPlace, name));
                }
            }

            Assert.Equal(reference.ToArray(), inPlace);

            // Forward only (a pipe), the rows wait in temporary files: other zip bytes, the same arrays in the same order.
            var pipe = new CappedStream(long.MaxValue);
            WriteSample(pipe, expectInPlace: false);
            Dictionary<string, NpyArray> piped = NpyReader.ReadArchive(pipe.ToArray());
            Assert.Equal(arrays.Keys, piped.Keys);
            Assert.All(arrays, pair => Assert.Equal(pair.Value.Data, piped[pair.Key].Data));
        }
        finally
        {
            File.Delete(path);
        }
    }

    [Fact]
    public void AddStreamedArray_DeclaredRows_RefusesOneMoreAndCompletesOnlyWithAll()
    {
        foreach (bool seekable in new[] { true, false })
        {
            Stream output = seekable ? new MemoryStream() : new CappedStream(long.MaxValue);
            using var npz = new NpzWriter(output);
            Assert.Equal(seekable, npz.WritesInPlace);
            NpzStreamedArray rows = npz.AddStreamedArray("rows", NpyDataType.Float64, [2], 2);
            Assert.Equal(2, rows.DeclaredRows);
            rows.WriteRow([1.0, 2.0]);
            Assert.Throws<InvalidOperationException>(npz.Complete);
            Assert.Throws<ArgumentOutOfRangeException>(() => npz.AddStreamedArray("negative", NpyDataType.Float64, [2], -1));
        }

        using var full = new NpzWriter(new MemoryStream());
        NpzStreamedArray two = full.AddStreamedArray("two", NpyDataType.Int64, [], 2);
        two.WriteRow([1L]);
        two.WriteRow([2L]);
        Assert.Throws<InvalidOperationException>(() => two.WriteRow([3L]));
        full.Complete();
    }

    [Fact]
    public void Complete_Deflated_WritesForwardOnlyAsBefore()
    {
        using var output = new MemoryStream();
        using (var npz = new NpzWriter(output, CompressionLevel.Optimal))
        {
            Assert.False(npz.WritesInPlace);
            NpzStreamedArray rows = npz.AddStreamedArray("rows", NpyDataType.Float64, [1], 2);
            rows.WriteRow([1.0]);
            rows.WriteRow([2.0]);
            npz.Complete();
        }

        using var read = new ZipArchive(new MemoryStream(output.ToArray()), ZipArchiveMode.Read);
        Assert.NotEqual(read.Entries[0].Length, read.Entries[0].CompressedLength); // deflated
        Assert.Equal([1.0, 2.0], NpyReader.ReadArchive(output.ToArray())["rows"].Doubles());
    }

    /// <summary>A fixed array, then three declared arrays growing together: the order is the same on both paths.</summary>
    private static void WriteSample(Stream output, bool expectInPlace)
    {
        using var npz = new NpzWriter(output);
        Assert.Equal(expectInPlace, npz.WritesInPlace);
        npz.WriteScalar("scale", 0.5);
        NpzStreamedArray rows = npz.AddStreamedArray("rows", NpyDataType.Float64, [2], 3);
        NpzStreamedArray frames = npz.AddStreamedArray("frames", NpyDataType.Int64, [], 3);
        NpzStreamedArray flags = npz.AddStreamedArray("flags", NpyDataType.UInt8, [], 3);
        Assert.Equal(expectInPlace, rows.WritesInPlace);
        for (int frame = 0; frame < 3; frame++)
        {
            rows.WriteRow([frame, frame + 0.5]);
            frames.WriteRow([(long)frame]);
            flags.WriteRow([(byte)(frame % 2)]);
        }

        npz.Complete();
    }

    /// <summary>The <c>.npy</c> stream of one entry, as stored.</summary>
    private static byte[] NpyBytes(byte[] archive, string name)
    {
        using var zip = new ZipArchive(new MemoryStream(archive), ZipArchiveMode.Read);
        using Stream data = zip.GetEntry(name + ".npy")!.Open();
        using var copy = new MemoryStream();
        data.CopyTo(copy);
        return copy.ToArray();
    }

    private static uint Bitwise(ReadOnlySpan<byte> data)
    {
        uint crc = ~0u;
        foreach (byte b in data)
        {
            crc ^= b;
            for (int k = 0; k < 8; k++)
            {
                crc = (crc & 1) != 0 ? 0xEDB88320 ^ (crc >> 1) : crc >> 1;
            }
        }

        return ~crc;
    }
}
