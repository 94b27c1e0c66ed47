namespace BvhAnimator.Internal;

/// <summary>Byte buffers that are only read where they were written, so they are never zeroed.</summary>
internal static class ByteArrays
{
    /// <summary>A new buffer of <paramref name="length"/> bytes, not zeroed.</summary>
    public static byte[] Create(int length) => GC.AllocateUninitializedArray<byte>(length);

    /// <summary>A buffer of <paramref name="length"/> bytes (not zeroed) holding the first <paramref name="used"/> bytes of <paramref name="bytes"/>.</summary>
    public static byte[] Grow(byte[] bytes, int used, int length)
    {
        byte[] larger = Create(length);
        bytes.AsSpan(0, used).CopyTo(larger);
        return larger;
    }
}
