using System.Text;

namespace BvhAnimator.Tests;

/// <summary>The one table of channel names in <see cref="BvhChannelExtensions"/>.</summary>
public sealed class BvhChannelTests
{
    [Theory]
    [InlineData(BvhChannel.XPosition, "Xposition")]
    [InlineData(BvhChannel.YPosition, "Yposition")]
    [InlineData(BvhChannel.ZPosition, "Zposition")]
    [InlineData(BvhChannel.XRotation, "Xrotation")]
    [InlineData(BvhChannel.YRotation, "Yrotation")]
    [InlineData(BvhChannel.ZRotation, "Zrotation")]
    public void ToBvhName_EachChannel_IsTheFileName(BvhChannel channel, string name)
    {
        Assert.Equal(name, channel.ToBvhName());
        Assert.Equal(name, Encoding.ASCII.GetString(channel.ToBvhNameUtf8()));
    }

    [Theory]
    [InlineData("Zrotation", BvhChannel.ZRotation)]
    [InlineData("ZROTATION", BvhChannel.ZRotation)]
    [InlineData("xPosition", BvhChannel.XPosition)]
    [InlineData("yrotation", BvhChannel.YRotation)]
    public void TryParse_AnyAsciiCase_FindsTheChannel(string name, BvhChannel expected)
    {
        Assert.True(BvhChannelExtensions.TryParse(name, out BvhChannel fromString));
        Assert.Equal(expected, fromString);
        Assert.True(BvhChannelExtensions.TryParse(Encoding.UTF8.GetBytes(name), out BvhChannel fromBytes));
        Assert.Equal(expected, fromBytes);
    }

    [Theory]
    [InlineData("")]
    [InlineData("Wrotation")]
    [InlineData("Xrot")]
    [InlineData("Xrotations")]
    [InlineData(" Xrotation")]
    [InlineData("Xrotatıon")]
    public void TryParse_NotAName_ReturnsFalse(string name)
    {
        Assert.False(BvhChannelExtensions.TryParse(name, out _));
        Assert.False(BvhChannelExtensions.TryParse(Encoding.UTF8.GetBytes(name), out _));
    }

    [Fact]
    public void ToBvhNameUtf8_UndefinedChannel_ThrowsArgumentOutOfRange()
    {
        Assert.Throws<ArgumentOutOfRangeException>(() => ((BvhChannel)42).ToBvhNameUtf8().Length);
    }
}
