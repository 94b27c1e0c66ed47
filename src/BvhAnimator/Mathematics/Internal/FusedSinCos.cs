using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;

namespace BvhAnimator.Internal;

/// <summary>
/// The C library's <c>sincos</c> on glibc (Linux, x64): the sine and cosine of one angle in one call, with the very bits of its
/// <c>sin</c> and <c>cos</c> (which <see cref="Math.Sin"/> and <see cref="Math.Cos"/> call) and of the JIT's <see cref="Math.SinCos"/>
/// (which calls <c>sincos</c> there), where a Native AOT build's <see cref="Math.SinCos"/> calls <c>sin</c> and <c>cos</c> apart.
/// </summary>
/// <remarks>
/// Used only when found and when it agrees bit for bit with <see cref="Math.Sin"/> and <see cref="Math.Cos"/> on a spread of angles
/// checked once; everywhere else <see cref="IsAvailable"/> is false and callers use <see cref="Math.SinCos"/>.
/// </remarks>
internal static unsafe class FusedSinCos
{
    private static readonly delegate* unmanaged[SuppressGCTransition]<double, double*, double*, void> s_sincos = Resolve();

    /// <summary>Whether <see cref="SinCos"/> may be called.</summary>
    public static bool IsAvailable
    {
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        get => s_sincos != null;
    }

    /// <summary>The sine and cosine of <paramref name="radians"/>; only when <see cref="IsAvailable"/>.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static (double Sin, double Cos) SinCos(double radians)
    {
        double sin, cos;
        s_sincos(radians, &sin, &cos);
        return (sin, cos);
    }

    private static delegate* unmanaged[SuppressGCTransition]<double, double*, double*, void> Resolve()
    {
        if (!OperatingSystem.IsLinux() || RuntimeInformation.ProcessArchitecture != Architecture.X64
            || !NativeLibrary.TryLoad("libm.so.6", out IntPtr library) || !NativeLibrary.TryGetExport(library, "sincos", out IntPtr export))
        {
            return null;
        }

        var sincos = (delegate* unmanaged[SuppressGCTransition]<double, double*, double*, void>)export;
        for (int i = -400; i <= 400; i++)
        {
            // Radians of every degree step the channels give, halves and odd fractions included, and a few large ones.
            double x = i * 0.0087266462599716477 * (1.0 + (i % 7 * 1e-7)) + (i % 13 == 0 ? i * 1e3 : 0.0);
            double sin, cos;
            sincos(x, &sin, &cos);
            if (BitConverter.DoubleToInt64Bits(sin) != BitConverter.DoubleToInt64Bits(Math.Sin(x))
                || BitConverter.DoubleToInt64Bits(cos) != BitConverter.DoubleToInt64Bits(Math.Cos(x)))
            {
                return null;
            }
        }

        return sincos;
    }
}
