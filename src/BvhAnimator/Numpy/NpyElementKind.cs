namespace BvhAnimator.Numpy;

/// <summary>What the elements of an <see cref="NpyDataType"/> are.</summary>
public enum NpyElementKind
{
    /// <summary>IEEE 754 doubles, <c>&lt;f8</c>.</summary>
    Float64,

    /// <summary>Signed 64-bit integers, <c>&lt;i8</c>.</summary>
    Int64,

    /// <summary>Fixed-length UTF-32 strings, <c>&lt;U<i>n</i></c>.</summary>
    Unicode,

    /// <summary>Unsigned bytes, <c>|u1</c> (flags such as <c>is_end_site</c> and foot contacts).</summary>
    UInt8,
}
