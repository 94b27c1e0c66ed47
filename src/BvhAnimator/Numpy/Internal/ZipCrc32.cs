using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
using System.Runtime.Intrinsics;
using System.Runtime.Intrinsics.X86;

namespace BvhAnimator.Internal;

/// <summary>
/// The CRC-32 of zip (and gzip, PNG, zlib's <c>crc32</c>): reflected polynomial <c>0xEDB88320</c>, initial value and final xor
/// <c>0xFFFFFFFF</c>. <see cref="Update"/> continues a CRC over more bytes: <c>Update(Update(0, a), b) == Update(0, a + b)</c>.
/// </summary>
/// <remarks>
/// On x86 with carry-less multiplication it folds 64 bytes per step (Gopal, Ozturk et al., "Fast CRC Computation for Generic
/// Polynomials Using PCLMULQDQ Instruction", Intel, 2009), and 256 bytes per step with the 512-bit form (VPCLMULQDQ, .NET 10),
/// so that an archive's checksum costs little beside writing it; elsewhere, and for the last few bytes, it reads eight bytes
/// per step through eight tables.
/// </remarks>
internal static class ZipCrc32
{
    private const uint Polynomial = 0xEDB88320;

    private static readonly uint[] s_tables = CreateTables();

    /// <summary>Whether <see cref="Update"/> uses carry-less multiplication here.</summary>
    public static bool IsAccelerated => Pclmulqdq.IsSupported && Sse2.IsSupported;

    /// <summary>The CRC of the bytes given so far (<paramref name="crc"/>, 0 before any) continued over <paramref name="bytes"/>.</summary>
    public static uint Update(uint crc, ReadOnlySpan<byte> bytes)
    {
        uint state = ~crc;
        if (IsAccelerated && bytes.Length >= 64)
        {
            int folded = bytes.Length & ~15;
            state = Fold(bytes[..folded], state);
            bytes = bytes[folded..];
        }

        return ~UpdateByTables(state, bytes);
    }

    /// <summary>The portable path over every byte (for tests, to check the accelerated one against).</summary>
    internal static uint UpdatePortable(uint crc, ReadOnlySpan<byte> bytes) => ~UpdateByTables(~crc, bytes);

    private static uint UpdateByTables(uint state, ReadOnlySpan<byte> bytes)
    {
        uint[] t = s_tables;
        while (bytes.Length >= 8)
        {
            uint low = MemoryMarshal.Read<uint>(bytes);
            uint high = MemoryMarshal.Read<uint>(bytes[4..]);
            if (!BitConverter.IsLittleEndian)
            {
                low = System.Buffers.Binary.BinaryPrimitives.ReverseEndianness(low);
                high = System.Buffers.Binary.BinaryPrimitives.ReverseEndianness(high);
            }

            low ^= state;
            state = t[(7 * 256) + (low & 0xFF)] ^ t[(6 * 256) + ((low >> 8) & 0xFF)] ^ t[(5 * 256) + ((low >> 16) & 0xFF)] ^ t[(4 * 256) + (low >> 24)]
                ^ t[(3 * 256) + (high & 0xFF)] ^ t[(2 * 256) + ((high >> 8) & 0xFF)] ^ t[256 + ((high >> 16) & 0xFF)] ^ t[high >> 24];
            bytes = bytes[8..];
        }

        foreach (byte b in bytes)
        {
            state = t[(state ^ b) & 0xFF] ^ (state >> 8);
        }

        return state;
    }

    private static uint[] CreateTables()
    {
        uint[] tables = new uint[8 * 256];
        for (uint n = 0; n < 256; n++)
        {
            uint c = n;
            for (int k = 0; k < 8; k++)
            {
                c = (c & 1) != 0 ? Polynomial ^ (c >> 1) : c >> 1;
            }

            tables[n] = c;
        }

        for (int table = 1; table < 8; table++)
        {
            for (int n = 0; n < 256; n++)
            {
                uint previous = tables[((table - 1) * 256) + n];
                tables[(table * 256) + n] = tables[previous & 0xFF] ^ (previous >> 8);
            }
        }

        return tables;
    }

    /// <summary>Folds a length of at least 64 bytes, a multiple of 16, into the (inverted) state.</summary>
    private static uint Fold(ReadOnlySpan<byte> bytes, uint state)
    {
        ref byte start = ref MemoryMarshal.GetReference(bytes);
        int length = bytes.Length;
        Vector128<ulong> x1 = Load(ref start, 0), x2 = Load(ref start, 16), x3 = Load(ref start, 32), x4 = Load(ref start, 48);
        x1 ^= Vector128.CreateScalar(state).AsUInt64();
        var k1k2 = Vector128.Create(0x0154442bd4UL, 0x01c6e41596UL);
        int offset = 64;
#if NET10_0_OR_GREATER
        if (Pclmulqdq.V512.IsSupported && length >= 256)
        {
            // Four 512-bit accumulators, each folded 256 bytes ahead (constants x^(2048+32) and x^(2048-32) mod P, reflected,
            // as the 128-bit ones below are for 64 bytes), then folded into one and split into the four 128-bit lanes below.
            var k2048 = Vector512.Create(Vector256.Create(Vector128.Create(0x011542778aUL, 0x01322d1430UL), Vector128.Create(0x011542778aUL, 0x01322d1430UL)),
                Vector256.Create(Vector128.Create(0x011542778aUL, 0x01322d1430UL), Vector128.Create(0x011542778aUL, 0x01322d1430UL)));
            var k512 = Vector512.Create(Vector256.Create(k1k2, k1k2), Vector256.Create(k1k2, k1k2));
            var a = Vector512.Create(Vector256.Create(x1, x2), Vector256.Create(x3, x4));
            Vector512<ulong> b = Load512(ref start, 64), c = Load512(ref start, 128), d = Load512(ref start, 192);
            for (offset = 256; length - offset >= 256; offset += 256)
            {
                a = Fold512(a, k2048) ^ Load512(ref start, offset);
                b = Fold512(b, k2048) ^ Load512(ref start, offset + 64);
                c = Fold512(c, k2048) ^ Load512(ref start, offset + 128);
                d = Fold512(d, k2048) ^ Load512(ref start, offset + 192);
            }

            a = Fold512(Fold512(Fold512(a, k512) ^ b, k512) ^ c, k512) ^ d;
            (x1, x2, x3, x4) = (a.GetLower().GetLower(), a.GetLower().GetUpper(), a.GetUpper().GetLower(), a.GetUpper().GetUpper());
        }
#endif

        for (; length - offset >= 64; offset += 64)
        {
            x1 = Pclmulqdq.CarrylessMultiply(x1, k1k2, 0x00) ^ Pclmulqdq.CarrylessMultiply(x1, k1k2, 0x11) ^ Load(ref start, offset);
            x2 = Pclmulqdq.CarrylessMultiply(x2, k1k2, 0x00) ^ Pclmulqdq.CarrylessMultiply(x2, k1k2, 0x11) ^ Load(ref start, offset + 16);
            x3 = Pclmulqdq.CarrylessMultiply(x3, k1k2, 0x00) ^ Pclmulqdq.CarrylessMultiply(x3, k1k2, 0x11) ^ Load(ref start, offset + 32);
            x4 = Pclmulqdq.CarrylessMultiply(x4, k1k2, 0x00) ^ Pclmulqdq.CarrylessMultiply(x4, k1k2, 0x11) ^ Load(ref start, offset + 48);
        }

        var k3k4 = Vector128.Create(0x01751997d0UL, 0x00ccaa009eUL);
        x1 = Pclmulqdq.CarrylessMultiply(x1, k3k4, 0x00) ^ Pclmulqdq.CarrylessMultiply(x1, k3k4, 0x11) ^ x2;
        x1 = Pclmulqdq.CarrylessMultiply(x1, k3k4, 0x00) ^ Pclmulqdq.CarrylessMultiply(x1, k3k4, 0x11) ^ x3;
        x1 = Pclmulqdq.CarrylessMultiply(x1, k3k4, 0x00) ^ Pclmulqdq.CarrylessMultiply(x1, k3k4, 0x11) ^ x4;
        for (; length - offset >= 16; offset += 16)
        {
            x1 = Pclmulqdq.CarrylessMultiply(x1, k3k4, 0x00) ^ Pclmulqdq.CarrylessMultiply(x1, k3k4, 0x11) ^ Load(ref start, offset);
        }

        // 128 bits to 64, then Barrett reduction to 32.
        Vector128<ulong> low32 = Vector128.Create(~0u, 0u, ~0u, 0u).AsUInt64();
        x2 = Pclmulqdq.CarrylessMultiply(x1, k3k4, 0x10);
        x1 = Sse2.ShiftRightLogical128BitLane(x1, 8) ^ x2;
        x2 = Sse2.ShiftRightLogical128BitLane(x1, 4);
        x1 = Pclmulqdq.CarrylessMultiply(x1 & low32, Vector128.CreateScalar(0x0163cd6124UL), 0x00) ^ x2;
        var poly = Vector128.Create(0x01db710641UL, 0x01f7011641UL);
        x2 = Pclmulqdq.CarrylessMultiply(x1 & low32, poly, 0x10);
        x2 = Pclmulqdq.CarrylessMultiply(x2 & low32, poly, 0x00);
        return (x1 ^ x2).AsUInt32().GetElement(1);
    }

#if NET10_0_OR_GREATER
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static Vector512<ulong> Fold512(Vector512<ulong> x, Vector512<ulong> k) =>
        Pclmulqdq.V512.CarrylessMultiply(x, k, 0x00) ^ Pclmulqdq.V512.CarrylessMultiply(x, k, 0x11);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static Vector512<ulong> Load512(ref byte start, int offset) =>
        Vector512.LoadUnsafe(ref Unsafe.Add(ref start, offset)).AsUInt64();
#endif

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static Vector128<ulong> Load(ref byte start, int offset) =>
        Vector128.LoadUnsafe(ref Unsafe.Add(ref start, offset)).AsUInt64();
}
