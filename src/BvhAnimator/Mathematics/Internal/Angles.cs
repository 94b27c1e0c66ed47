using System.Runtime.CompilerServices;

namespace BvhAnimator.Internal;

/// <summary>The one place that computes the sine and cosine of an angle in degrees.</summary>
internal static class Angles
{
    /// <summary>Degrees per radian.</summary>
    public const double DegreesPerRadian = 180.0 / Math.PI;

    /// <summary>Radians per degree.</summary>
    public const double RadiansPerDegree = Math.PI / 180.0;

    /// <summary>The sine and cosine of an angle in degrees, exact (0 and ±1) at multiples of 90 degrees.</summary>
    /// <param name="degrees">The angle in degrees.</param>
    /// <returns>The sine and the cosine.</returns>
    [MethodImpl(MethodImplOptions.AggressiveOptimization)]
    public static (double Sin, double Cos) SinCosDegrees(double degrees)
    {
        // Reduce to [-180, 180] exactly (IEEERemainder is exact); most angles already are.
        double r = Math.Abs(degrees) <= 180.0 ? degrees : Math.IEEERemainder(degrees, 360.0);
        if (r == Math.Floor(r))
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

        return Math.SinCos(r * RadiansPerDegree);
    }
}
