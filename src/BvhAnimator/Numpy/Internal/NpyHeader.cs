using System.Buffers.Binary;
using System.Globalization;
using System.Text;

namespace BvhAnimator.Internal;

/// <summary>
/// The header of a <c>.npy</c> file: the magic <c>\x93NUMPY</c>, the format version, the header's length,
/// then a Python dict literal <c>{'descr': '&lt;f8', 'fortran_order': False, 'shape': (2, 3), }</c>, padded
/// with spaces and ended by a newline so that the data starts at a multiple of 64 bytes (as NumPy writes it).
/// </summary>
/// <remarks>Version 1.0 (a 2-byte length) when the header fits in 65,535 bytes, else 2.0 (4 bytes); the dict is ASCII.</remarks>
internal static class NpyHeader
{
    /// <summary>Where the data starts: a multiple of this many bytes.</summary>
    public const int Alignment = 64;

    private static readonly byte[] s_magic = [0x93, (byte)'N', (byte)'U', (byte)'M', (byte)'P', (byte)'Y'];

    /// <summary>The header for an array of <paramref name="descr"/> elements of shape <paramref name="shape"/>.</summary>
    public static byte[] Create(string descr, ReadOnlySpan<long> shape)
    {
        string dict = $"{{'descr': '{descr}', 'fortran_order': False, 'shape': {Shape(shape)}, }}";
        int prefix = 10;
        int total = Align(prefix + dict.Length + 1);
        if (total - prefix > ushort.MaxValue)
        {
            prefix = 12;
            total = Align(prefix + dict.Length + 1);
        }

        byte[] header = new byte[total];
        s_magic.CopyTo(header, 0);
        header[6] = prefix == 10 ? (byte)1 : (byte)2;
        header[7] = 0;
        if (prefix == 10)
        {
            BinaryPrimitives.WriteUInt16LittleEndian(header.AsSpan(8), (ushort)(total - prefix));
        }
        else
        {
            BinaryPrimitives.WriteUInt32LittleEndian(header.AsSpan(8), (uint)(total - prefix));
        }

        int length = Encoding.ASCII.GetBytes(dict, header.AsSpan(prefix));
        header.AsSpan(prefix + length, total - prefix - length - 1).Fill((byte)' ');
        header[^1] = (byte)'\n';
        return header;
    }

    /// <summary>A shape as a Python tuple: <c>()</c>, <c>(5,)</c>, <c>(5, 3)</c>.</summary>
    public static string Shape(ReadOnlySpan<long> shape)
    {
        var text = new StringBuilder("(");
        for (int i = 0; i < shape.Length; i++)
        {
            text.Append(i == 0 ? "" : ", ").Append(shape[i].ToString(CultureInfo.InvariantCulture));
        }

        return text.Append(shape.Length == 1 ? ",)" : ")").ToString();
    }

    private static int Align(int length) => checked((length + Alignment - 1) / Alignment * Alignment);
}
