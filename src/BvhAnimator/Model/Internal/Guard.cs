using System.Runtime.CompilerServices;

namespace BvhAnimator.Internal;

/// <summary>Argument checks the public API shares.</summary>
internal static class Guard
{
    /// <summary>Returns <paramref name="value"/>, or throws <see cref="ArgumentOutOfRangeException"/> when it is not a defined value of its enum.</summary>
    public static T Defined<T>(T value, [CallerArgumentExpression(nameof(value))] string? name = null)
        where T : struct, Enum =>
        Enum.IsDefined(value) ? value : throw new ArgumentOutOfRangeException(name, value, $"Not a defined {typeof(T).Name} value.");
}
