namespace BvhAnimator.Internal;

/// <summary>One accessor and its own buffer view: where its bytes sit in the one buffer and what they hold.</summary>
/// <param name="Offset">Byte offset in the buffer (a multiple of 4).</param>
/// <param name="Length">Byte length.</param>
/// <param name="Target">The buffer view's target (34962 for vertex attributes), or null.</param>
/// <param name="ComponentType">5126 float, 5123 unsigned short.</param>
/// <param name="Count">The number of elements.</param>
/// <param name="Type">"SCALAR", "VEC3", "VEC4" or "MAT4".</param>
/// <param name="Min">The per-component minimum (the float32 values written), or null.</param>
/// <param name="Max">The per-component maximum, or null.</param>
internal sealed record GltfBlock(long Offset, long Length, int? Target, int ComponentType, long Count, string Type, double[]? Min, double[]? Max);
