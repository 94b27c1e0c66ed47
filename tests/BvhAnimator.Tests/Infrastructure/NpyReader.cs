using System.Buffers.Binary;
using System.Globalization;
using System.IO.Compression;
using System.Text;
using System.Text.RegularExpressions;

namespace BvhAnimator.Tests;

/// <summary>One array read from a <c>.npy</c> stream: its header's fields and its raw data.</summary>
internal sealed record NpyArray(int MajorVersion, string Descr, bool FortranOrder, long[] Shape, byte[] Data)
{
    public long ElementCount => Shape.Aggregate(1L, (a, b) => a * b);

    public double[] Doubles()
    {
        Assert.Equal("<f8", Descr);
        double[] values = new double[Data.Length / 8];
        for (int i = 0; i < values.Length; i++)
        {
            values[i] = BinaryPrimitives.ReadDoubleLittleEndian(Data.AsSpan(8 * i));
        }

        return values;
    }

    public long[] Int64s()
    {
        Assert.Equal("<i8", Descr);
        long[] values = new long[Data.Length / 8];
        for (int i = 0; i < values.Length; i++)
        {
            values[i] = BinaryPrimitives.ReadInt64LittleEndian(Data.AsSpan(8 * i));
        }

        return values;
    }

    /// <summary>The elements of a <c>&lt;U<i>n</i></c> array, trailing NULs dropped as NumPy drops them.</summary>
    public byte[] Bytes()
    {
        Assert.Equal("|u1", Descr);
        return Data;
    }

    public string[] Strings()
    {
        Assert.StartsWith("<U", Descr, StringComparison.Ordinal);
        int size = 4 * int.Parse(Descr[2..], CultureInfo.InvariantCulture);
        var utf32 = new UTF32Encoding(bigEndian: false, byteOrderMark: false, throwOnInvalidCharacters: true);
        return [.. Enumerable.Range(0, Data.Length / size).Select(i => utf32.GetString(Data, i * size, size).TrimEnd('\0'))];
    }
}

/// <summary>
/// A strict reader of NumPy's <c>.npy</c> format (and <c>.npz</c> archives of them), for the tests: it checks the
/// magic, the version, the header's length, alignment and dict (<c>descr</c>, <c>fortran_order</c>, <c>shape</c>),
/// and that the data holds exactly the elements the shape says.
/// </summary>
internal static partial class NpyReader
{
    public static NpyArray Read(byte[] bytes)
    {
        Assert.True(bytes.Length >= 10, $"a .npy needs at least 10 bytes, got {bytes.Length}");
        Assert.Equal([0x93, (byte)'N', (byte)'U', (byte)'M', (byte)'P', (byte)'Y'], bytes[..6]);
        int major = bytes[6];
        Assert.True(major is 1 or 2, $"version {major}.{bytes[7]}");
        Assert.Equal(0, bytes[7]);
        int prefix = major == 1 ? 10 : 12;
        long headerLength = major == 1 ? BinaryPrimitives.ReadUInt16LittleEndian(bytes.AsSpan(8)) : BinaryPrimitives.ReadUInt32LittleEndian(bytes.AsSpan(8));
        long dataStart = prefix + headerLength;
        Assert.True(dataStart % 64 == 0, $"the data starts at byte {dataStart}, not a multiple of 64");
        Assert.True(dataStart <= bytes.Length, "the header runs past the end");
        string header = Encoding.ASCII.GetString(bytes, prefix, (int)headerLength);
        Assert.EndsWith("\n", header, StringComparison.Ordinal);
        Match match = HeaderPattern().Match(header);
        Assert.True(match.Success, $"not a header dict: {header}");
        long[] shape = [.. match.Groups["shape"].Value.Split(',', StringSplitOptions.RemoveEmptyEntries | StringSplitOptions.TrimEntries).Select(d => long.Parse(d, CultureInfo.InvariantCulture))];
        string descr = match.Groups["descr"].Value;
        var array = new NpyArray(major, descr, match.Groups["fortran"].Value == "True", shape, bytes[(int)dataStart..]);
        long itemSize = descr.StartsWith("<U", StringComparison.Ordinal) ? 4 * long.Parse(descr[2..], CultureInfo.InvariantCulture) : descr == "|u1" ? 1 : 8;
        Assert.True(array.ElementCount * itemSize == array.Data.Length, $"shape ({string.Join(", ", shape)}) of {descr} needs {array.ElementCount * itemSize} bytes of data; there are {array.Data.Length}");
        return array;
    }

    /// <summary>Every array of an <c>.npz</c>, by name (the entry's name without <c>.npy</c>), in entry order.</summary>
    public static Dictionary<string, NpyArray> ReadArchive(byte[] bytes)
    {
        using var zip = new ZipArchive(new MemoryStream(bytes), ZipArchiveMode.Read);
        var arrays = new Dictionary<string, NpyArray>(StringComparer.Ordinal);
        foreach (ZipArchiveEntry entry in zip.Entries)
        {
            Assert.EndsWith(".npy", entry.FullName, StringComparison.Ordinal);
            using Stream stream = entry.Open();
            using var copy = new MemoryStream();
            stream.CopyTo(copy);
            arrays.Add(entry.FullName[..^4], Read(copy.ToArray()));
        }

        return arrays;
    }

    [GeneratedRegex(@"^\{'descr': '(?<descr><f8|<i8|\|u1|<U[1-9][0-9]*)', 'fortran_order': (?<fortran>True|False), 'shape': \((?<shape>[0-9, ]*)\), \} *\n$")]
    private static partial Regex HeaderPattern();
}
