using System.Text;
using BvhAnimator.Internal;

namespace BvhAnimator.Tests;

/// <summary>The frame lines a block of the pipeline holds: every line and its position kept as the block grows past its first sizes.</summary>
public sealed class FrameLinesTests
{
    [Theory]
    [InlineData(1, 1 << 16)]
    [InlineData(256, 1 << 16)]
    [InlineData(257, 1 << 16)]
    [InlineData(513, 1 << 16)]
    [InlineData(5000, 1 << 16)]
    [InlineData(300, 1)]
    [InlineData(300, 1 << 21)]
    public void Add_ManyLines_KeepsEveryLineAndPosition(int count, int byteCapacity)
    {
        var lines = new FrameLines(byteCapacity);
        for (int round = 0; round < 2; round++)
        {
            lines.Clear();
            for (int i = 0; i < count; i++)
            {
                lines.Add(Encoding.ASCII.GetBytes(new string('7', i % 97) + i), i + 10, (i % 5) + 1);
            }

            Assert.Equal(count, lines.Count);
            for (int i = 0; i < count; i++)
            {
                Assert.Equal(new string('7', i % 97) + i, Encoding.ASCII.GetString(lines.Text(i)));
                Assert.Equal((i + 10, (i % 5) + 1), lines.Position(i));
            }
        }
    }
}
