using BvhAnimator.Internal;

namespace BvhAnimator.Tests;

/// <summary>The one sine-and-cosine rule (<see cref="Angles.SinCosDegrees"/>) and the C library's fused <c>sincos</c> it uses where that gives the very bits of <see cref="Math.Sin"/> and <see cref="Math.Cos"/>.</summary>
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
    public void SinCosDegrees_OtherAngles_AreMathSinCosOfTheReducedRadians()
    {
        foreach (double degrees in new[] { 1e-9, 0.5, 33.3333, -179.99999, 359.0, -725.25, 1e6 + 0.1 })
        {
            double reduced = Math.Abs(degrees) <= 180.0 ? degrees : Math.IEEERemainder(degrees, 360.0);
            (double sin, double cos) = Math.SinCos(reduced * Angles.RadiansPerDegree);
            (double s, double c) = Angles.SinCosDegrees(degrees);
            Assert.Equal(BitConverter.DoubleToInt64Bits(sin), BitConverter.DoubleToInt64Bits(s));
            Assert.Equal(BitConverter.DoubleToInt64Bits(cos), BitConverter.DoubleToInt64Bits(c));
        }
    }
}
