using System.Globalization;

namespace BvhAnimator.Numpy;

/// <summary>The element type of a NumPy array that <see cref="NpyWriter"/> writes: its <c>descr</c> and its size in bytes.</summary>
/// <remarks>
/// <c>default(NpyDataType)</c> is <see cref="Float64"/>. Every type is little-endian whatever the machine: <c>&lt;f8</c> (float64), <c>&lt;i8</c> (int64), <c>|u1</c> (uint8), and
/// <c>&lt;U<i>n</i></c>, a fixed-length unicode string of <i>n</i> UTF-32 code units (4 bytes each), shorter strings padded with zeros.
/// </remarks>
public readonly struct NpyDataType : IEquatable<NpyDataType>
{
    private readonly int _itemSize;
    private readonly string? _descr;

    private NpyDataType(NpyElementKind kind, int itemSize, string descr)
    {
        Kind = kind;
        _itemSize = itemSize;
        _descr = descr;
    }

    /// <summary>IEEE 754 double precision, <c>&lt;f8</c>.</summary>
    public static NpyDataType Float64 { get; } = new(NpyElementKind.Float64, 8, "<f8");

    /// <summary>Signed 64-bit integers, <c>&lt;i8</c>.</summary>
    public static NpyDataType Int64 { get; } = new(NpyElementKind.Int64, 8, "<i8");

    /// <summary>Unsigned bytes, <c>|u1</c> (0 or 1 for a flag).</summary>
    public static NpyDataType UInt8 { get; } = new(NpyElementKind.UInt8, 1, "|u1");

    /// <summary>What the elements are.</summary>
    public NpyElementKind Kind { get; }

    /// <summary>Bytes per element: 8 for float64 and int64, 1 for uint8, 4 per character for strings.</summary>
    public int ItemSize => _itemSize == 0 ? 8 : _itemSize; // default(NpyDataType) is Float64

    /// <summary>The type as the header's <c>descr</c> writes it, for example <c>&lt;f8</c> or <c>&lt;U12</c>.</summary>
    public string Descr => _descr ?? "<f8";

    /// <summary>Fixed-length unicode strings of <paramref name="length"/> characters (UTF-32 code units), <c>&lt;U<i>length</i></c>.</summary>
    /// <param name="length">Characters per element, 1 or more.</param>
    /// <returns>The type.</returns>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="length"/> is below 1 or above 2^28.</exception>
    public static NpyDataType Unicode(int length)
    {
        ArgumentOutOfRangeException.ThrowIfLessThan(length, 1);
        ArgumentOutOfRangeException.ThrowIfGreaterThan(length, 1 << 28);
        return new(NpyElementKind.Unicode, 4 * length, string.Create(CultureInfo.InvariantCulture, $"<U{length}"));
    }

    /// <inheritdoc/>
    public bool Equals(NpyDataType other) => Kind == other.Kind && ItemSize == other.ItemSize;

    /// <inheritdoc/>
    public override bool Equals(object? obj) => obj is NpyDataType other && Equals(other);

    /// <inheritdoc/>
    public override int GetHashCode() => HashCode.Combine(Kind, ItemSize);

    /// <summary>The <c>descr</c>.</summary>
    /// <returns><see cref="Descr"/>.</returns>
    public override string ToString() => Descr;

    /// <summary>Whether two types are the same.</summary>
    /// <param name="left">A type.</param>
    /// <param name="right">Another.</param>
    /// <returns>Whether they are equal.</returns>
    public static bool operator ==(NpyDataType left, NpyDataType right) => left.Equals(right);

    /// <summary>Whether two types differ.</summary>
    /// <param name="left">A type.</param>
    /// <param name="right">Another.</param>
    /// <returns>Whether they differ.</returns>
    public static bool operator !=(NpyDataType left, NpyDataType right) => !left.Equals(right);
}
