using System.Runtime.CompilerServices;

namespace BvhAnimator.Internal;

/// <summary>The one place that computes the sine and cosine of an angle in degrees.</summary>
internal static class Angles
{
    /// <summary>Degrees per radian.</summary>
    public const double DegreesPerRadian = 180.0 / Math.PI;

    /// <summary>Radians per degree.</summary>
    public const double RadiansPerDegree = Math.PI / 180.0;

    /// <summary>1.5 * 2^52: a double of magnitude up to 2^51 plus this is rounded to an integer (the sum's ulp is 1).</summary>
    private const double WholeShift = 6755399441055744.0;

    /// <summary>The sine and cosine of an angle in degrees, exact (0 and ±1) at multiples of 90 degrees.</summary>
    /// <param name="degrees">The angle in degrees.</param>
    /// <returns>The sine and the cosine.</returns>
    [MethodImpl(MethodImplOptions.AggressiveOptimization)]
    public static (double Sin, double Cos) SinCosDegrees(double degrees)
    {
        // Reduce to [-180, 180] exactly (IEEERemainder is exact); most angles already are.
        double r = Math.Abs(degrees) <= 180.0 ? degrees : Math.IEEERemainder(degrees, 360.0);

        // Whether r is a whole number, as r == Math.Floor(r) says but without a call: |r| <= 180 (or NaN), so r + 1.5 * 2^52
        // lies in [2^52, 2^53), where doubles are the integers, and the sum minus 1.5 * 2^52 is r rounded to an integer.
        if ((r + WholeShift) - WholeShift == r)
        {
            switch (r)
            {
                case 0.0:
                    return (0.0, 1.0);
                case 90.0:
                    return (1.0, 0.0);
                case -90.0:
                    return (-1.0, 0.0);
                case 180.0 or -180.0:
                    return (0.0, -1.0);
            }
        }

        double radians = r * RadiansPerDegree;
        return FusedSinCos.IsAvailable ? FusedSinCos.SinCos(radians) : Math.SinCos(radians);
    }
}
