using System.Runtime.CompilerServices;

namespace BvhAnimator.Internal;

/// <summary>The one place that computes the sine and cosine of an angle in degrees (and of its half, for quaternions).</summary>
internal static class Angles
{
    /// <summary>Degrees per radian.</summary>
    public const double DegreesPerRadian = 180.0 / Math.PI;

    /// <summary>Radians per degree.</summary>
    public const double RadiansPerDegree = Math.PI / 180.0;

    /// <summary>1.5 * 2^52: a double of magnitude up to 2^51 plus this is rounded to an integer (the sum's ulp is 1).</summary>
    private const double WholeShift = 6755399441055744.0;

    /// <summary>
    /// The sine and cosine of an angle in degrees: exact (0 and ±1) at multiples of 90 degrees, else from the half angle's
    /// (<see cref="SinCosHalfDegrees"/>) by the double-angle formulas (<see cref="FromHalf"/>), so that a rotation's matrix
    /// (these) and its quaternion (the half angle's) can come from one evaluation of the sine and cosine. Within a few units in
    /// the last place of 1 of the true values.
    /// </summary>
    /// <param name="degrees">The angle in degrees.</param>
    /// <returns>The sine and the cosine.</returns>
    [MethodImpl(MethodImplOptions.AggressiveOptimization)]
    public static (double Sin, double Cos) SinCosDegrees(double degrees)
    {
        (double s, double c) = SinCosHalfDegrees(degrees);
        return FromHalf(degrees, s, c);
    }

    /// <summary>The sine and cosine of half an angle in degrees (a rotation quaternion's), exact (0 and ±1) at multiples of 180 degrees.</summary>
    /// <param name="degrees">The whole angle in degrees.</param>
    /// <returns>The sine and the cosine of <c>degrees / 2</c>.</returns>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static (double Sin, double Cos) SinCosHalfDegrees(double degrees) => SinCosOf(degrees * 0.5);

    /// <summary>
    /// <see cref="SinCosDegrees"/> given the half angle's sine and cosine: exact (0 and ±1) at multiples of 90 degrees, else
    /// <c>sin = 2 sh ch</c> and <c>cos = (ch - sh)(ch + sh)</c>.
    /// </summary>
    /// <param name="degrees">The whole angle in degrees.</param>
    /// <param name="halfSin">The sine of <c>degrees / 2</c>, as <see cref="SinCosHalfDegrees"/> gives it.</param>
    /// <param name="halfCos">Its cosine.</param>
    /// <returns>The sine and the cosine of <paramref name="degrees"/>.</returns>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static (double Sin, double Cos) FromHalf(double degrees, double halfSin, double halfCos) =>
        QuarterTurn(degrees, out _, out double sin, out double cos)
            ? (sin, cos)
            : (2.0 * halfSin * halfCos, (halfCos - halfSin) * (halfCos + halfSin));

    /// <summary>The sine and cosine of an angle in degrees, evaluated, exact (0 and ±1) at multiples of 90 degrees.</summary>
    [MethodImpl(MethodImplOptions.AggressiveOptimization)]
    private static (double Sin, double Cos) SinCosOf(double degrees)
    {
        if (QuarterTurn(degrees, out double reduced, out double sin, out double cos))
        {
            return (sin, cos);
        }

        double radians = reduced * RadiansPerDegree;
        return FusedSinCos.IsAvailable ? FusedSinCos.SinCos(radians) : Math.SinCos(radians);
    }

    /// <summary>Reduces an angle to [-180, 180] degrees and says whether it is a multiple of 90, with its exact sine and cosine then.</summary>
    /// <param name="degrees">The angle in degrees.</param>
    /// <param name="reduced">The angle in [-180, 180] (IEEERemainder is exact; most angles already are); NaN for NaN or an infinity.</param>
    /// <param name="sin">The exact sine (0 or ±1) when the angle is a multiple of 90.</param>
    /// <param name="cos">The exact cosine.</param>
    /// <returns>Whether the angle is a multiple of 90 degrees.</returns>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static bool QuarterTurn(double degrees, out double reduced, out double sin, out double cos)
    {
        double r = Math.Abs(degrees) <= 180.0 ? degrees : Math.IEEERemainder(degrees, 360.0);
        reduced = r;

        // Whether r is a whole number, as r == Math.Floor(r) says but without a call: |r| <= 180 (or NaN), so r + 1.5 * 2^52
        // lies in [2^52, 2^53), where doubles are the integers, and the sum minus 1.5 * 2^52 is r rounded to an integer.
        if ((r + WholeShift) - WholeShift == r)
        {
            switch (r)
            {
                case 0.0:
                    (sin, cos) = (0.0, 1.0);
                    return true;
                case 90.0:
                    (sin, cos) = (1.0, 0.0);
                    return true;
                case -90.0:
                    (sin, cos) = (-1.0, 0.0);
                    return true;
                case 180.0 or -180.0:
                    (sin, cos) = (0.0, -1.0);
                    return true;
            }
        }

        (sin, cos) = (0.0, 0.0);
        return false;
    }
}
