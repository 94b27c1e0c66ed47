using System.Buffers.Binary;
using System.Runtime.InteropServices;

namespace BvhAnimator.Internal;

/// <summary>
/// Where every animation's key blocks wait for the file to be written: the first <see cref="MemoryLimit"/> bytes in
/// memory, the rest in one <see cref="SpillFile"/>, for all of a writer's animations together (so that many takes in
/// one glTF hold no more memory than one).
/// </summary>
internal sealed class GltfKeyStore : IDisposable
{
    /// <summary>The bytes of blocks kept in memory before the rest go to a temporary file.</summary>
    public const long MemoryLimit = 8L << 20;

    private long _inMemory;
    private SpillFile? _spill;

    /// <summary>Keeps the first <paramref name="length"/> floats of <paramref name="keys"/>: the array itself while memory allows (then the caller must not reuse it), else a copy in the temporary file.</summary>
    /// <returns>The array kept, or null when the floats went to the file at <paramref name="offset"/>.</returns>
    public float[]? Keep(float[] keys, int length, out long offset)
    {
        if (_inMemory + (4L * keys.Length) <= MemoryLimit)
        {
            _inMemory += 4L * keys.Length;
            offset = -1;
            return keys;
        }

        _spill ??= new SpillFile();
        offset = _spill.Length;
        Span<float> used = keys.AsSpan(0, length);
        if (!BitConverter.IsLittleEndian)
        {
            ReverseEndianness(used);
        }

        _spill.Write(MemoryMarshal.AsBytes(used));
        return null;
    }

    /// <summary>Reads floats kept in the temporary file at <paramref name="offset"/> (bytes) into <paramref name="destination"/>.</summary>
    public void Read(long offset, Span<float> destination)
    {
        _spill!.Read(offset, MemoryMarshal.AsBytes(destination));
        if (!BitConverter.IsLittleEndian)
        {
            ReverseEndianness(destination);
        }
    }

    public void Dispose() => _spill?.Dispose();

    private static void ReverseEndianness(Span<float> values)
    {
        Span<int> bits = MemoryMarshal.Cast<float, int>(values);
        BinaryPrimitives.ReverseEndianness(bits, bits);
    }
}
