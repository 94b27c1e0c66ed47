using System.Runtime.CompilerServices;

namespace BvhAnimator.Internal;

/// <summary>Argument checks the public API shares.</summary>
internal static class Guard
{
    /// <summary>Returns <paramref name="value"/>, or throws <see cref="ArgumentOutOfRangeException"/> when it is not a defined value of its enum.</summary>
    public static T Defined<T>(T value, [CallerArgumentExpression(nameof(value))] string? name = null)
        where T : struct, Enum =>
        Enum.IsDefined(value) ? value : throw new ArgumentOutOfRangeException(name, value, $"Not a defined {typeof(T).Name} value.");

    /// <summary>The most decimals any writer takes (public as <c>MotionWriteOptions.MaxPrecision</c>; <c>BvhWriteOptions.Precision</c> and <c>RotationWriteOptions.Precision</c> take the same): what a double's 17 significant digits leave after the point for values near 1.</summary>
    public const int MaxPrecision = 15;

    /// <summary>Returns <paramref name="value"/>, or throws <see cref="ArgumentOutOfRangeException"/> when it is not a number of decimals, 0 to <see cref="MaxPrecision"/>: the one rule for every writer's precision.</summary>
    public static int Precision(int value, [CallerArgumentExpression(nameof(value))] string? name = null)
    {
        ArgumentOutOfRangeException.ThrowIfNegative(value, name);
        ArgumentOutOfRangeException.ThrowIfGreaterThan(value, MaxPrecision, name);
        return value;
    }
}
