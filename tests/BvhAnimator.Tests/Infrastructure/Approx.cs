using System.Globalization;
using Xunit.Sdk;

namespace BvhAnimator.Tests;

/// <summary>Tolerance assertions that name the element that failed.</summary>
internal static class Approx
{
    public static void Equal(double expected, double actual, double tolerance, string what)
    {
        if (!(Math.Abs(expected - actual) <= tolerance))
        {
            throw new XunitException(string.Create(
                CultureInfo.InvariantCulture,
                $"{what}: expected {expected:R}, got {actual:R} (difference {Math.Abs(expected - actual):G3}, tolerance {tolerance:G3})"));
        }
    }

    public static void Equal(Vector3d expected, Vector3d actual, double tolerance, string what)
    {
        Equal(expected.X, actual.X, tolerance, what + ".X");
        Equal(expected.Y, actual.Y, tolerance, what + ".Y");
        Equal(expected.Z, actual.Z, tolerance, what + ".Z");
    }

    public static void Equal(in Matrix4d expected, in Matrix4d actual, double tolerance, string what)
    {
        for (int r = 0; r < 4; r++)
        {
            for (int c = 0; c < 4; c++)
            {
                if (!(Math.Abs(expected[r, c] - actual[r, c]) <= tolerance))
                {
                    throw new XunitException(string.Create(
                        CultureInfo.InvariantCulture,
                        $"{what}: element M{r + 1}{c + 1} expected {expected[r, c]:R}, got {actual[r, c]:R}\nexpected:\n{expected}\nactual:\n{actual}"));
                }
            }
        }
    }
}
