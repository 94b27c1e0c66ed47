using System.Globalization;

namespace BvhAnimator.Tests;

public class VectorTests
{
    [Fact]
    public void DotAndCross_HandComputed_CrossIsRightHanded()
    {
        Assert.Equal(12.0, Vector3d.Dot(new Vector3d(1, 2, 3), new Vector3d(4, -5, 6)));
        Assert.Equal(0.0, Vector3d.Dot(Vector3d.UnitX, Vector3d.UnitY));
        Assert.Equal(new Vector3d(-3, 6, -3), Vector3d.Cross(new Vector3d(1, 2, 3), new Vector3d(4, 5, 6)));
        Assert.Equal(Vector3d.Zero, Vector3d.Cross(new Vector3d(1, 2, 3), new Vector3d(-2, -4, -6)));
        Assert.Equal(Vector3d.UnitZ, Vector3d.Cross(Vector3d.UnitX, Vector3d.UnitY));
        Assert.Equal(Vector3d.UnitX, Vector3d.Cross(Vector3d.UnitY, Vector3d.UnitZ));
        Assert.Equal(Vector3d.UnitY, Vector3d.Cross(Vector3d.UnitZ, Vector3d.UnitX));
        Assert.Equal(-Vector3d.UnitZ, Vector3d.Cross(Vector3d.UnitY, Vector3d.UnitX));
    }

    [Fact]
    public void LengthAndNormalized_PythagoreanQuadruples_EqualHandComputed()
    {
        Assert.Equal(7.0, new Vector3d(2, -3, 6).Length);
        Assert.Equal(49.0, new Vector3d(2, -3, 6).LengthSquared);

        // Huge and tiny components neither overflow nor underflow.
        Assert.Equal(5e200, new Vector3d(3e200, 0, -4e200).Length, 1e186);
        Assert.Equal(5e-200, new Vector3d(0, 3e-200, 4e-200).Length, 1e-214);
        Assert.Equal(13.0, Vector3d.Distance(new Vector3d(1, 1, 1), new Vector3d(4, 5, 13)));
        Approx.Equal(new Vector3d(0.6, 0, -0.8), new Vector3d(3, 0, -4).Normalized(), 1e-15, "(3,0,-4)");
        Approx.Equal(new Vector3d(2.0 / 7.0, -3.0 / 7.0, 6.0 / 7.0), new Vector3d(20, -30, 60).Normalized(), 1e-15, "(20,-30,60)");
    }

    [Fact]
    public void Normalized_ZeroOrNaN_ThrowsInvalidOperationException()
    {
        Assert.Throws<InvalidOperationException>(() => Vector3d.Zero.Normalized());
        Assert.Throws<InvalidOperationException>(() => new Vector3d(double.NaN, 0, 0).Normalized());
    }

    [Fact]
    public void Lerp_Parameter_InterpolatesAndExtrapolates()
    {
        var a = new Vector3d(1, 2, -3);
        var b = new Vector3d(5, -2, 1);

        Assert.Equal(a, Vector3d.Lerp(a, b, 0));
        Assert.Equal(b, Vector3d.Lerp(a, b, 1));
        Assert.Equal(new Vector3d(3, 0, -1), Vector3d.Lerp(a, b, 0.5));
        Assert.Equal(new Vector3d(2, 1, -2), Vector3d.Lerp(a, b, 0.25));
        Assert.Equal(new Vector3d(9, -6, 5), Vector3d.Lerp(a, b, 2));
        Assert.Equal(new Vector3d(-3, 6, -7), Vector3d.Lerp(a, b, -1));
    }

    [Fact]
    public void Operators_Arithmetic_AreComponentWise()
    {
        var a = new Vector3d(1, -2, 3);
        var b = new Vector3d(0.5, 4, -1);

        Assert.Equal(new Vector3d(1.5, 2, 2), a + b);
        Assert.Equal(new Vector3d(0.5, -6, 4), a - b);
        Assert.Equal(new Vector3d(-1, 2, -3), -a);
        Assert.Equal(new Vector3d(2, -4, 6), a * 2.0);
        Assert.Equal(new Vector3d(-3, 6, -9), -3.0 * a);
        Assert.Equal(new Vector3d(0.25, -0.5, 0.75), a / 4.0);
    }

    [Fact]
    public void Equality_ComponentWise_MatchesOperatorsAndHash()
    {
        var a = new Vector3d(1, -2, 3);

        Assert.True(a == new Vector3d(1, -2, 3));
        Assert.False(a != new Vector3d(1, -2, 3));
        Assert.True(a != new Vector3d(0, -2, 3) && a != new Vector3d(1, 2, 3) && a != new Vector3d(1, -2, 3.5));
        Assert.True(a.Equals((object)new Vector3d(1, -2, 3)));
        Assert.False(a.Equals(null));
        Assert.Equal(a.GetHashCode(), new Vector3d(1, -2, 3).GetHashCode());
        Assert.Equal(Vector3d.Zero.GetHashCode(), new Vector3d(-0.0, 0, -0.0).GetHashCode());
    }

    [Fact]
    public void IndexerAndApproximatelyEquals_Components_BehaveAsDocumented()
    {
        var v = new Vector3d(7, 8, 9);

        Assert.Equal([7.0, 8.0, 9.0], new[] { v[0], v[1], v[2] });
        Assert.Throws<ArgumentOutOfRangeException>(() => v[3]);
        Assert.Throws<ArgumentOutOfRangeException>(() => v[-1]);
        Assert.True(v.ApproximatelyEquals(new Vector3d(7, 8, 9 + 5e-10)));
        Assert.False(v.ApproximatelyEquals(new Vector3d(7, 8, 9 + 5e-10), 1e-10));
        Assert.False(v.ApproximatelyEquals(new Vector3d(7, 8.1, 9), 0.05));
    }

    [Fact]
    public void ToString_GermanCurrentCulture_UsesInvariantDecimalPoint()
    {
        using var scope = new CultureScope(new CultureInfo("de-DE"));
        Assert.Equal("1,5", 1.5.ToString(CultureInfo.CurrentCulture)); // the swap took effect

        Assert.Equal("(1.5, -2.25, 3)", new Vector3d(1.5, -2.25, 3).ToString());
        Assert.Equal("(0.1, 0.30000000000000004, 1E-300)", new Vector3d(0.1, 0.1 + 0.2, 1e-300).ToString());
        Assert.Equal("(1.50, -2.25, 3.00)", new Vector3d(1.5, -2.25, 3).ToString("F2", null));
    }
}
