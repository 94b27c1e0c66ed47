using BvhAnimator.Internal;

namespace BvhAnimator.Tests;

/// <summary>The one sine-and-cosine rule (<see cref="Angles.SinCosDegrees"/>, from the half angle's <see cref="Angles.SinCosHalfDegrees"/>) and the C library's fused <c>sincos</c> it uses where that gives the very bits of <see cref="Math.Sin"/> and <see cref="Math.Cos"/>.</summary>
public sealed class SinCosTests
{
    [FusedSinCosFact]
    public void SinCos_WhereAvailable_GivesTheBitsOfSinAndCos()
    {
        var random = new Random(24);
        for (int i = 0; i < 200_000; i++)
        {
            // Channel angles as files hold them (a few decimals, any sign, some beyond a turn), their halves, and raw doubles.
            double degrees = i % 3 == 2 ? (random.NextDouble() - 0.5) * 4000.0 : Math.Round((random.NextDouble() - 0.5) * 720.0, i % 7);
            double radians = (i % 2 == 0 ? degrees : degrees * 0.5) * Angles.RadiansPerDegree;
            (double sin, double cos) = FusedSinCos.SinCos(radians);
            Assert.Equal(BitConverter.DoubleToInt64Bits(Math.Sin(radians)), BitConverter.DoubleToInt64Bits(sin));
            Assert.Equal(BitConverter.DoubleToInt64Bits(Math.Cos(radians)), BitConverter.DoubleToInt64Bits(cos));
        }
    }

    [Theory]
    [InlineData(0.0, 0.0, 1.0)]
    [InlineData(90.0, 1.0, 0.0)]
    [InlineData(-90.0, -1.0, 0.0)]
    [InlineData(180.0, 0.0, -1.0)]
    [InlineData(-540.0, 0.0, -1.0)]
    [InlineData(450.0, 1.0, 0.0)]
    public void SinCosDegrees_QuarterTurns_AreExact(double degrees, double sin, double cos)
    {
        Assert.Equal((sin, cos), Angles.SinCosDegrees(degrees));
    }

    [Fact]
    public void SinCosHalfDegrees_OtherAngles_AreMathSinCosOfTheReducedHalf()
    {
        foreach (double degrees in new[] { 2e-9, 1.0, 66.6666, -359.99998, 718.0, -1450.5, 2e6 + 0.2 })
        {
            double half = degrees * 0.5;
            double reduced = Math.Abs(half) <= 180.0 ? half : Math.IEEERemainder(half, 360.0);
            (double sin, double cos) = Math.SinCos(reduced * Angles.RadiansPerDegree);
            (double s, double c) = Angles.SinCosHalfDegrees(degrees);
            Assert.Equal(BitConverter.DoubleToInt64Bits(sin), BitConverter.DoubleToInt64Bits(s));
            Assert.Equal(BitConverter.DoubleToInt64Bits(cos), BitConverter.DoubleToInt64Bits(c));
        }
    }

    [Fact]
    public void SinCosDegrees_OtherAngles_AreTheHalfAnglesDoubledWithinAFewUlpsOfOne()
    {
        var random = new Random(25);
        double worst = 0.0;
        for (int i = 0; i < 200_000; i++)
        {
            // Channel angles as files hold them (a few decimals, any sign, some beyond a turn), and raw doubles.
            double degrees = i % 3 == 2 ? (random.NextDouble() - 0.5) * 4000.0 : Math.Round((random.NextDouble() - 0.5) * 720.0, i % 7);
            (double sh, double ch) = Angles.SinCosHalfDegrees(degrees);
            (double s, double c) = Angles.SinCosDegrees(degrees);
            if (Math.IEEERemainder(degrees, 90.0) != 0.0)
            {
                Assert.Equal(BitConverter.DoubleToInt64Bits(2.0 * sh * ch), BitConverter.DoubleToInt64Bits(s));
                Assert.Equal(BitConverter.DoubleToInt64Bits((ch - sh) * (ch + sh)), BitConverter.DoubleToInt64Bits(c));
            }

            // Against the sine and cosine evaluated directly (each within half an ulp of the true value).
            double reduced = Math.Abs(degrees) <= 180.0 ? degrees : Math.IEEERemainder(degrees, 360.0);
            (double sin, double cos) = Math.SinCos(reduced * Angles.RadiansPerDegree);
            worst = Math.Max(worst, Math.Max(Math.Abs(s - sin), Math.Abs(c - cos)));
            Assert.Equal(1.0, (s * s) + (c * c), 1e-15);
        }

        Assert.True(worst <= 4 * (Math.BitIncrement(1.0) - 1.0), $"worst difference {worst:R}");
    }
}
