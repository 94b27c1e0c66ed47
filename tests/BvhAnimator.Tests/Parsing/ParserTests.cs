using System.Globalization;
using System.Text;

namespace BvhAnimator.Tests;

/// <summary>What <see cref="BvhParser"/> accepts: the classic example and every documented quirk.</summary>
public sealed class ParserTests
{
    /// <summary>The classic Biovision example (course slides): a spine to the head and one leg, 2 frames.</summary>
    internal const string ClassicExample = """
        HIERARCHY
        ROOT Hips
        {
            OFFSET 0.00 0.00 0.00
            CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
            JOINT Chest
            {
                OFFSET 0.00 5.21 0.00
                CHANNELS 3 Zrotation Xrotation Yrotation
                JOINT Neck
                {
                    OFFSET 0.00 18.65 0.00
                    CHANNELS 3 Zrotation Xrotation Yrotation
                    JOINT Head
                    {
                        OFFSET 0.00 5.45 0.00
                        CHANNELS 3 Zrotation Xrotation Yrotation
                        End Site
                        {
                            OFFSET 0.00 3.87 0.00
                        }
                    }
                }
            }
            JOINT LeftUpLeg
            {
                OFFSET 3.91 0.00 0.00
                CHANNELS 3 Zrotation Xrotation Yrotation
                JOINT LeftLowLeg
                {
                    OFFSET 0.00 -18.34 0.00
                    CHANNELS 3 Zrotation Xrotation Yrotation
                    JOINT LeftFoot
                    {
                        OFFSET 0.00 -17.37 0.00
                        CHANNELS 3 Zrotation Xrotation Yrotation
                        End Site
                        {
                            OFFSET 0.00 -3.46 0.00
                        }
                    }
                }
            }
        }
        MOTION
        Frames: 2
        Frame Time: 0.033333
        8.03 35.01 88.36 -3.41 14.78 -164.35 13.09 40.30 -24.60 7.88 43.80 0.00 -3.61 -41.45 5.82 10.08 0.00 10.21 97.95 -23.53 -2.14 -101.86 -80.77 -98.91
        7.81 35.10 86.47 -3.78 12.94 -166.97 12.64 42.57 -22.34 7.67 43.61 0.00 -4.23 -41.41 4.89 19.10 0.00 4.16 93.12 -9.69 -9.43 132.67 -81.86 136.80
        """;

    /// <summary>A small valid file: a root with 3 position channels and an End Site, 1 frame.</summary>
    internal const string Small = """
        HIERARCHY
        ROOT Hips
        {
            OFFSET 0 0 0
            CHANNELS 3 Xposition Yposition Zposition
            End Site
            {
                OFFSET 0 1 0
            }
        }
        MOTION
        Frames: 1
        Frame Time: 0.1
        1 2 3
        """;

    private static readonly double[] s_classicFrame0 =
    [
        8.03, 35.01, 88.36, -3.41, 14.78, -164.35, 13.09, 40.30, -24.60, 7.88, 43.80, 0.00,
        -3.61, -41.45, 5.82, 10.08, 0.00, 10.21, 97.95, -23.53, -2.14, -101.86, -80.77, -98.91,
    ];

    private static readonly double[] s_classicFrame1 =
    [
        7.81, 35.10, 86.47, -3.78, 12.94, -166.97, 12.64, 42.57, -22.34, 7.67, 43.61, 0.00,
        -4.23, -41.41, 4.89, 19.10, 0.00, 4.16, 93.12, -9.69, -9.43, 132.67, -81.86, 136.80,
    ];

    private static readonly BvhChannel[] s_zxy = [BvhChannel.ZRotation, BvhChannel.XRotation, BvhChannel.YRotation];

    // ---------------------------------------------------------------- the classic example

    [Fact]
    public void Parse_ClassicExample_ListsNodesInHierarchyOrder()
    {
        BvhData data = BvhParser.ParseText(ClassicExample, "classic.bvh");

        Assert.Equal(
            ["Hips", "Chest", "Neck", "Head", "Head_End", "LeftUpLeg", "LeftLowLeg", "LeftFoot", "LeftFoot_End"],
            data.Skeleton.Joints.Select(j => j.Name));
        Assert.Equal(
            [false, false, false, false, true, false, false, false, true],
            data.Skeleton.Joints.Select(j => j.IsEndSite));
        Assert.Equal([0, 1, 2, 3, 4, 5, 6, 7, 8], data.Skeleton.Joints.Select(j => j.Index));
        Assert.Equal([0, 1, 2, 3, 4, 1, 2, 3, 4], data.Skeleton.Joints.Select(j => j.Depth));
        Assert.Same(data.Skeleton.Joints[0], data.Skeleton.Root);
        Assert.Single(data.Skeleton.Roots);
        Assert.Equal("classic.bvh", data.SourceName);
    }

    [Fact]
    public void Parse_ClassicExample_LinksParentsAndChildren()
    {
        BvhData data = BvhParser.ParseText(ClassicExample, "classic.bvh");
        BvhJoint hips = data.Skeleton.Root;

        Assert.Null(hips.Parent);
        Assert.True(hips.IsRoot);
        Assert.Equal(["Chest", "LeftUpLeg"], hips.Children.Select(j => j.Name));
        Assert.Equal(
            [null, "Hips", "Chest", "Neck", "Head", "Hips", "LeftUpLeg", "LeftLowLeg", "LeftFoot"],
            data.Skeleton.Joints.Select(j => j.Parent?.Name));
        Assert.Equal([2, 1, 1, 1, 0, 1, 1, 1, 0], data.Skeleton.Joints.Select(j => j.Children.Count));

        BvhJoint head = data.Skeleton.Joints[3];
        BvhJoint headEnd = Assert.Single(head.Children);
        Assert.Equal("Head_End", headEnd.Name);
        Assert.True(headEnd.IsEndSite);
        Assert.Same(head, headEnd.Parent);
        Assert.Same(data.Skeleton.Joints[4], headEnd);
        Assert.Same(data.Skeleton.Joints[7], data.Skeleton.Joints[8].Parent);
        Assert.Same(hips, data.Skeleton.Joints[5].Parent);
        Assert.Same(data.Skeleton.Joints[2], data.Skeleton.FindJoint("Neck"));
        Assert.Same(data.Skeleton.Joints[8], data.Skeleton.FindJoint("LeftFoot_End"));
    }

    [Fact]
    public void Parse_ClassicExample_ReadsOffsets()
    {
        BvhData data = BvhParser.ParseText(ClassicExample, "classic.bvh");

        Vector3d[] expected =
        [
            new(0, 0, 0), new(0, 5.21, 0), new(0, 18.65, 0), new(0, 5.45, 0), new(0, 3.87, 0),
            new(3.91, 0, 0), new(0, -18.34, 0), new(0, -17.37, 0), new(0, -3.46, 0),
        ];
        Assert.Equal(expected.Length, data.Skeleton.Joints.Count);
        for (int i = 0; i < expected.Length; i++)
        {
            Assert.Equal(expected[i], data.Skeleton.Joints[i].Offset);
        }
    }

    [Fact]
    public void Parse_ClassicExample_ReadsChannelsAndChannelOffsets()
    {
        BvhData data = BvhParser.ParseText(ClassicExample, "classic.bvh");

        Assert.Equal(
            [
                BvhChannel.XPosition, BvhChannel.YPosition, BvhChannel.ZPosition,
                BvhChannel.ZRotation, BvhChannel.XRotation, BvhChannel.YRotation,
            ],
            data.Skeleton.Root.Channels);
        Assert.True(data.Skeleton.Root.HasPositionChannels);
        foreach (int i in new[] { 1, 2, 3, 5, 6, 7 })
        {
            Assert.Equal(s_zxy, data.Skeleton.Joints[i].Channels);
            Assert.False(data.Skeleton.Joints[i].HasPositionChannels);
        }

        Assert.Empty(data.Skeleton.Joints[4].Channels);
        Assert.Empty(data.Skeleton.Joints[8].Channels);
        Assert.Equal([EulerOrder.ZXY, EulerOrder.ZXY, EulerOrder.ZXY, EulerOrder.ZXY, null, EulerOrder.ZXY, EulerOrder.ZXY, EulerOrder.ZXY, null], data.Skeleton.Joints.Select(j => j.RotationOrder));
        Assert.Equal([0, 6, 9, 12, 15, 15, 18, 21, 24], data.Skeleton.Joints.Select(j => j.ChannelOffset));
        Assert.Equal(24, data.Skeleton.ChannelCount);
    }

    [Fact]
    public void Parse_ClassicExample_ReadsMotion()
    {
        BvhData data = BvhParser.ParseText(ClassicExample, "classic.bvh");

        Assert.Equal(2, data.FrameCount);
        Assert.Equal(0.033333, data.FrameTime);
        Assert.Equal(24, data.Skeleton.ChannelCount);
        Assert.Equal(s_classicFrame0, data.GetFrame(0).ToArray());
        Assert.Equal(s_classicFrame1, data.GetFrame(1).ToArray());
        Assert.Equal([.. s_classicFrame0, .. s_classicFrame1], data.Motion.ToArray());
        Assert.Empty(data.Warnings);
    }

    [Fact]
    public void Parse_ClassicExample_FrameColumnsMatchChannelOffsets()
    {
        BvhData data = BvhParser.ParseText(ClassicExample, "classic.bvh");
        BvhJoint leftFoot = data.Skeleton.Joints[7];

        ReadOnlySpan<double> frame = data.GetFrame(1);
        Assert.Equal(132.67, frame[leftFoot.ChannelOffset]);
        Assert.Equal(-81.86, frame[leftFoot.ChannelOffset + 1]);
        Assert.Equal(136.80, frame[leftFoot.ChannelOffset + 2]);
        Assert.Equal(7.67, frame[data.Skeleton.Joints[2].ChannelOffset]);
        Assert.Equal(-166.97, frame[data.Skeleton.Root.ChannelOffset + 5]);
    }

    // ---------------------------------------------------------------- channels

    [Theory]
    [InlineData("Xrotation Yrotation Zrotation", "XYZ")]
    [InlineData("Xrotation Zrotation Yrotation", "XZY")]
    [InlineData("Yrotation Xrotation Zrotation", "YXZ")]
    [InlineData("Yrotation Zrotation Xrotation", "YZX")]
    [InlineData("Zrotation Xrotation Yrotation", "ZXY")]
    [InlineData("Zrotation Yrotation Xrotation", "ZYX")]
    public void Parse_AnyRotationOrder_KeepsListedOrderPerJoint(string channels, string order)
    {
        string text = $$"""
            HIERARCHY
            ROOT Hips
            {
                OFFSET 0 0 0
                CHANNELS 3 {{channels}}
                JOINT Chest
                {
                    OFFSET 0 1 0
                    CHANNELS 3 Yrotation Xrotation Zrotation
                    End Site
                    {
                        OFFSET 0 1 0
                    }
                }
            }
            MOTION
            Frames: 1
            Frame Time: 0.1
            1 2 3 4 5 6
            """;

        BvhData data = BvhParser.ParseText(text, "order.bvh");

        Assert.Equal(EulerOrders.Parse(order), data.Skeleton.Root.RotationOrder);
        Assert.Equal(order.Select(axis => (BvhChannel)(3 + axis - 'X')), data.Skeleton.Root.Channels);
        Assert.Equal(EulerOrder.YXZ, data.Skeleton.Joints[1].RotationOrder);
        Assert.Equal([BvhChannel.YRotation, BvhChannel.XRotation, BvhChannel.ZRotation], data.Skeleton.Joints[1].Channels);
        Assert.Equal([1.0, 2, 3, 4, 5, 6], data.GetFrame(0).ToArray());
    }

    [Theory]
    [InlineData(0)]
    [InlineData(1)]
    [InlineData(2)]
    [InlineData(3)]
    [InlineData(4)]
    [InlineData(5)]
    [InlineData(6)]
    public void Parse_JointWithZeroToSixChannels_ReadsThem(int count)
    {
        string[] names = ["Zrotation", "Xrotation", "Yrotation", "Xposition", "Yposition", "Zposition"];
        string values = string.Join(" ", Enumerable.Range(1, count).Select(i => (i * 10).ToString(CultureInfo.InvariantCulture)));
        string text = $$"""
            HIERARCHY
            ROOT Hips
            {
                OFFSET 0 0 0
                CHANNELS 1 Yposition
                JOINT Chest
                {
                    OFFSET 0 1 0
                    CHANNELS {{count}} {{string.Join(" ", names.Take(count))}}
                    End Site
                    {
                        OFFSET 0 1 0
                    }
                }
            }
            MOTION
            Frames: 1
            Frame Time: 0.1
            7 {{values}}
            """;

        BvhData data = BvhParser.ParseText(text, "count.bvh");
        BvhJoint chest = data.Skeleton.Joints[1];

        Assert.Equal(names.Take(count).Select(ParseChannelName), chest.Channels);
        Assert.Equal(1, chest.ChannelOffset);
        Assert.Equal(1 + count, data.Skeleton.Joints[2].ChannelOffset);
        Assert.Equal(1 + count, data.Skeleton.ChannelCount);
        Assert.Equal([7.0, .. Enumerable.Range(1, count).Select(i => i * 10.0)], data.GetFrame(0).ToArray());
    }

    [Theory]
    [InlineData("CHANNELS 0")]
    [InlineData("")]
    public void Parse_ZeroChannelJoint_TakesNoColumns(string channelsLine)
    {
        string text = $$"""
            HIERARCHY
            ROOT Hips
            {
                OFFSET 0 0 0
                CHANNELS 3 Xposition Yposition Zposition
                JOINT Spine
                {
                    OFFSET 0 1 0
                    {{channelsLine}}
                    JOINT Chest
                    {
                        OFFSET 0 2 0
                        CHANNELS 3 Zrotation Xrotation Yrotation
                        End Site
                        {
                            OFFSET 0 3 0
                        }
                    }
                }
            }
            MOTION
            Frames: 1
            Frame Time: 0.1
            1 2 3 4 5 6
            """;

        BvhData data = BvhParser.ParseText(text, "zero.bvh");
        BvhJoint spine = data.Skeleton.Joints[1];

        Assert.Equal("Spine", spine.Name);
        Assert.Empty(spine.Channels);
        Assert.Null(spine.RotationOrder);
        Assert.False(spine.HasRotationChannels);
        Assert.Equal(3, spine.ChannelOffset);
        Assert.Equal(new Vector3d(0, 1, 0), spine.Offset);
        Assert.Equal(3, data.Skeleton.Joints[2].ChannelOffset);
        Assert.Equal(6, data.Skeleton.ChannelCount);
        Assert.Equal([4.0, 5, 6], data.GetFrame(0)[data.Skeleton.Joints[2].ChannelOffset..].ToArray());
    }

    [Fact]
    public void Parse_JointWithTwoRotationChannels_ReadsBoth()
    {
        const string Text = """
            HIERARCHY
            ROOT Hips
            {
                OFFSET 0 0 0
                CHANNELS 3 Xposition Yposition Zposition
                JOINT Knee
                {
                    OFFSET 0 -1 0
                    CHANNELS 2 Zrotation Xrotation
                    End Site
                    {
                        OFFSET 0 -1 0
                    }
                }
            }
            MOTION
            Frames: 1
            Frame Time: 0.1
            1 2 3 45 -30
            """;

        BvhData data = BvhParser.ParseText(Text, "two.bvh");
        BvhJoint knee = data.Skeleton.Joints[1];

        Assert.Equal([BvhChannel.ZRotation, BvhChannel.XRotation], knee.Channels);
        Assert.Null(knee.RotationOrder);
        Assert.True(knee.HasRotationChannels);
        Assert.Equal(3, knee.ChannelOffset);
        Assert.Equal(5, data.Skeleton.ChannelCount);
        Assert.Equal(45.0, data.GetFrame(0)[3]);
        Assert.Equal(-30.0, data.GetFrame(0)[4]);
    }

    [Fact]
    public void Parse_PositionChannelsOnNonRootAfterRotations_KeepsListedOrder()
    {
        const string Text = """
            HIERARCHY
            ROOT Hips
            {
                OFFSET 0 0 0
                CHANNELS 3 Zrotation Xrotation Yrotation
                JOINT Chest
                {
                    OFFSET 0 1 0
                    CHANNELS 6 Zrotation Xrotation Yrotation Xposition Yposition Zposition
                    End Site
                    {
                        OFFSET 0 1 0
                    }
                }
            }
            MOTION
            Frames: 1
            Frame Time: 0.1
            1 2 3 4 5 6 7 8 9
            """;

        BvhData data = BvhParser.ParseText(Text, "pos.bvh");
        BvhJoint chest = data.Skeleton.Joints[1];

        Assert.False(data.Skeleton.Root.HasPositionChannels);
        Assert.True(chest.HasPositionChannels);
        Assert.Equal(
            [
                BvhChannel.ZRotation, BvhChannel.XRotation, BvhChannel.YRotation,
                BvhChannel.XPosition, BvhChannel.YPosition, BvhChannel.ZPosition,
            ],
            chest.Channels);
        Assert.Equal(EulerOrder.ZXY, chest.RotationOrder);
        Assert.Equal(3, chest.ChannelOffset);
        Assert.Equal([7.0, 8, 9], data.GetFrame(0)[(chest.ChannelOffset + 3)..].ToArray());
    }

    // ---------------------------------------------------------------- keywords and names

    [Theory]
    [InlineData("End Site")]
    [InlineData("end site")]
    [InlineData("END SITE")]
    [InlineData("End\tSite")]
    [InlineData("End Site {")]
    [InlineData("End Site{")]
    public void Parse_EndSiteSpelling_ReadsEndSite(string endSite)
    {
        string text = Small.ReplaceLineEndings("\n").Replace("End Site", endSite, StringComparison.Ordinal);
        if (endSite.EndsWith('{'))
        {
            text = text.Replace($"{endSite}\n    {{\n", $"{endSite}\n", StringComparison.Ordinal);
        }

        BvhData data = BvhParser.ParseText(text, "end.bvh");

        BvhJoint endNode = Assert.Single(data.Skeleton.Root.Children);
        Assert.True(endNode.IsEndSite);
        Assert.Equal("Hips_End", endNode.Name);
        Assert.Equal(new Vector3d(0, 1, 0), endNode.Offset);
        Assert.Equal(2, data.Skeleton.Joints.Count);
    }

    [Theory]
    [InlineData(false)]
    [InlineData(true)]
    public void Parse_KeywordsInAnyCase_SameAsClassic(bool upper)
    {
        string text = ClassicExample
            .Replace("HIERARCHY", upper ? "HIERARCHY" : "hierarchy", StringComparison.Ordinal)
            .Replace("ROOT", upper ? "ROOT" : "root", StringComparison.Ordinal)
            .Replace("JOINT", upper ? "JOINT" : "joint", StringComparison.Ordinal)
            .Replace("OFFSET", upper ? "OFFSET" : "offset", StringComparison.Ordinal)
            .Replace("CHANNELS", upper ? "CHANNELS" : "channels", StringComparison.Ordinal)
            .Replace("End Site", upper ? "END SITE" : "end site", StringComparison.Ordinal)
            .Replace("MOTION", upper ? "MOTION" : "motion", StringComparison.Ordinal)
            .Replace("Frames:", upper ? "FRAMES:" : "frames:", StringComparison.Ordinal)
            .Replace("Frame Time:", upper ? "FRAME TIME:" : "frame time:", StringComparison.Ordinal);
        Assert.NotEqual(ClassicExample, text);

        BvhData data = BvhParser.ParseText(text, "case.bvh");

        AssertSameData(BvhParser.ParseText(ClassicExample, "case.bvh"), data);
    }

    [Fact]
    public void Parse_MixedCaseKeywords_Parse()
    {
        const string Text = """
            Hierarchy
            Root Hips
            {
                Offset 0 0 0
                Channels 3 Xposition Yposition Zposition
                Joint Chest
                {
                    oFFSET 0 1 0
                    cHANNELS 1 Yrotation
                    End SITE
                    {
                        OffSet 0 2 0
                    }
                }
            }
            Motion
            fRAMES: 1
            Frame time: 0.5
            1 2 3 4
            """;

        BvhData data = BvhParser.ParseText(Text, "mixed.bvh");

        Assert.Equal(["Hips", "Chest", "Chest_End"], data.Skeleton.Joints.Select(j => j.Name));
        Assert.Equal(new Vector3d(0, 2, 0), data.Skeleton.Joints[2].Offset);
        Assert.Equal(1, data.FrameCount);
        Assert.Equal(0.5, data.FrameTime);
        Assert.Equal([1.0, 2, 3, 4], data.GetFrame(0).ToArray());
    }

    [Theory]
    [InlineData("JOINT  Left Arm.001 ", "Left Arm.001")]
    [InlineData("JOINT\tLeft Arm.001\t", "Left Arm.001")]
    [InlineData("JOINT mixamorig:LeftArm", "mixamorig:LeftArm")]
    [InlineData("JOINT a b  c", "a b  c")]
    [InlineData("JOINT R_Hand.L.002", "R_Hand.L.002")]
    public void Parse_JointName_IsRestOfLineTrimmed(string jointLine, string expected)
    {
        string text = "HIERARCHY\n"
            + "ROOT mixamorig:Hips\n"
            + "{\n"
            + "  OFFSET 0 0 0\n"
            + "  CHANNELS 3 Xposition Yposition Zposition\n"
            + "  " + jointLine + "\n"
            + "  {\n"
            + "    OFFSET 0 1 0\n"
            + "    CHANNELS 1 Zrotation\n"
            + "    End Site\n"
            + "    {\n"
            + "      OFFSET 0 1 0\n"
            + "    }\n"
            + "  }\n"
            + "}\n"
            + "MOTION\n"
            + "Frames: 1\n"
            + "Frame Time: 0.1\n"
            + "1 2 3 4\n";

        BvhData data = BvhParser.ParseText(text, "names.bvh");

        Assert.Equal("mixamorig:Hips", data.Skeleton.Root.Name);
        Assert.Equal(expected, data.Skeleton.Joints[1].Name);
        Assert.Equal(expected + "_End", data.Skeleton.Joints[2].Name);
        Assert.Same(data.Skeleton.Joints[1], data.Skeleton.FindJoint(expected));
    }

    [Theory]
    [InlineData("JOINT Neck {", "Neck")]
    [InlineData("JOINT Neck{", "Neck")]
    [InlineData("JOINT Left Neck\t{", "Left Neck")]
    public void Parse_OpenBraceOnNameLine_IsNotPartOfName(string jointLine, string expected)
    {
        string text = $$"""
            HIERARCHY
            ROOT Hips {
                OFFSET 0 0 0
                CHANNELS 3 Xposition Yposition Zposition
                {{jointLine}}
                    OFFSET 0 1 0
                    CHANNELS 1 Zrotation
                    End Site
                    {
                        OFFSET 0 1 0
                    }
                }
            }
            MOTION
            Frames: 1
            Frame Time: 0.1
            1 2 3 4
            """;

        BvhData data = BvhParser.ParseText(text, "brace.bvh");

        Assert.Equal("Hips", data.Skeleton.Root.Name);
        Assert.Equal(expected, data.Skeleton.Joints[1].Name);
        Assert.Equal(new Vector3d(0, 1, 0), data.Skeleton.Joints[1].Offset);
        Assert.Equal([BvhChannel.ZRotation], data.Skeleton.Joints[1].Channels);
    }

    // ---------------------------------------------------------------- layout

    [Theory]
    [InlineData("\n")]
    [InlineData("\r\n")]
    [InlineData("\r")]
    public void Parse_LineEnds_GiveSameResult(string lineEnd)
    {
        string text = ClassicExample.ReplaceLineEndings(lineEnd) + lineEnd;
        Assert.Equal(lineEnd.Contains('\r', StringComparison.Ordinal), text.Contains('\r', StringComparison.Ordinal));
        Assert.Equal(lineEnd.Contains('\n', StringComparison.Ordinal), text.Contains('\n', StringComparison.Ordinal));

        BvhData data = BvhParser.ParseText(text, "ends.bvh");

        AssertSameData(BvhParser.ParseText(ClassicExample.ReplaceLineEndings("\n"), "ends.bvh"), data);
        Assert.Equal(s_classicFrame1, data.GetFrame(1).ToArray());
    }

    [Fact]
    public void Parse_TabsEverywhere_SameAsSpaces()
    {
        string text = ClassicExample.Replace("    ", "\t", StringComparison.Ordinal).Replace(' ', '\t');
        Assert.DoesNotContain(' ', text);

        BvhData data = BvhParser.ParseText(text, "tabs.bvh");

        AssertSameData(BvhParser.ParseText(ClassicExample, "tabs.bvh"), data);
    }

    [Fact]
    public void Parse_Utf8ByteOrderMarkInString_IsSkipped()
    {
        BvhData data = BvhParser.ParseText("\uFEFF" + ClassicExample, "bom.bvh");

        AssertSameData(BvhParser.ParseText(ClassicExample, "bom.bvh"), data);
    }

    [Fact]
    public void Parse_Utf8ByteOrderMarkInStream_IsSkipped()
    {
        byte[] bytes = [0xEF, 0xBB, 0xBF, .. Encoding.UTF8.GetBytes(ClassicExample)];
        using var stream = new MemoryStream(bytes);

        BvhData data = BvhParser.Parse(stream, "bom.bvh");

        AssertSameData(BvhParser.ParseText(ClassicExample, "bom.bvh"), data);
    }

    [Fact]
    public void Parse_BlankLinesBetweenSectionsAndFramesAndAtEnd_AreIgnored()
    {
        const string Text = """

            HIERARCHY

            ROOT Hips

            {

                OFFSET 0 0 0

                CHANNELS 3 Xposition Yposition Zposition

                End Site
                {
                    OFFSET 0 1 0
                }

            }

            MOTION

            Frames: 3

            Frame Time: 0.1

            1 2 3

            4 5 6

            7 8 9


            """;
        string text = Text.ReplaceLineEndings("\n").Replace("4 5 6\n", "4 5 6\n \t \n", StringComparison.Ordinal) + "\n\t \n";

        BvhData data = BvhParser.ParseText(text, "blank.bvh");

        Assert.Equal(3, data.FrameCount);
        Assert.Equal([1.0, 2, 3, 4, 5, 6, 7, 8, 9], data.Motion.ToArray());
        Assert.Equal(["Hips", "Hips_End"], data.Skeleton.Joints.Select(j => j.Name));
        Assert.Empty(data.Warnings);
    }

    [Fact]
    public void Parse_TabAfterFramesAndFrameTime_ReadsValues()
    {
        string frames = string.Concat(Enumerable.Range(0, 10).Select(i => string.Create(CultureInfo.InvariantCulture, $"{i} {i + 0.5} -{i}\n")));
        string text = Small.Replace("Frames: 1", "Frames:\t10", StringComparison.Ordinal)
            .Replace("Frame Time: 0.1", "Frame Time:\t0.01", StringComparison.Ordinal)
            .Replace("1 2 3", frames, StringComparison.Ordinal);

        BvhData data = BvhParser.ParseText(text, "tab.bvh");

        Assert.Equal(10, data.FrameCount);
        Assert.Equal(0.01, data.FrameTime);
        Assert.Equal([9.0, 9.5, -9.0], data.GetFrame(9).ToArray());
        Assert.Empty(data.Warnings);
    }

    [Theory]
    [InlineData("Frames:2", "Frame Time: 0.25")]
    [InlineData("Frames:2", "Frame Time:0.25")]
    [InlineData("Frames:   2", "Frame   Time:   0.25")]
    public void Parse_FramesValueGluedOrSpaced_ReadsCount(string framesLine, string frameTimeLine)
    {
        string text = Small.Replace("Frames: 1", framesLine, StringComparison.Ordinal)
            .Replace("Frame Time: 0.1", frameTimeLine, StringComparison.Ordinal)
            .Replace("1 2 3", "1 2 3\n4 5 6", StringComparison.Ordinal);

        BvhData data = BvhParser.ParseText(text, "glued.bvh");

        Assert.Equal(2, data.FrameCount);
        Assert.Equal(0.25, data.FrameTime);
        Assert.Equal([4.0, 5, 6], data.GetFrame(1).ToArray());
    }

    // ---------------------------------------------------------------- numbers

    [Theory]
    [InlineData(".0083333", 0.0083333)]
    [InlineData("-0.000000", 0.0)]
    [InlineData("2.18715e-15", 2.18715e-15)]
    [InlineData("1E+2", 100.0)]
    [InlineData("+5", 5.0)]
    [InlineData("-.5", -0.5)]
    [InlineData("7.", 7.0)]
    [InlineData("1e-5", 0.00001)]
    [InlineData("-123.456789012345678", -123.456789012345678)]
    [InlineData("0.1", 0.1)]
    public void Parse_NumberSyntax_ReadsValueInOffsetAndFrame(string token, double expected)
    {
        string text = Small.Replace("OFFSET 0 0 0", $"OFFSET {token} 0 0", StringComparison.Ordinal)
            .Replace("1 2 3", $"1 {token} 3", StringComparison.Ordinal);

        BvhData data = BvhParser.ParseText(text, "numbers.bvh");

        Assert.Equal(expected, data.Skeleton.Root.Offset.X);
        Assert.Equal(expected, data.GetFrame(0)[1]);
    }

    [Fact]
    public void Parse_FrameTimeWithoutLeadingZero_ReadsValue()
    {
        string text = Small.Replace("Frame Time: 0.1", "Frame Time: .0083333", StringComparison.Ordinal);

        BvhData data = BvhParser.ParseText(text, "time.bvh");

        Assert.Equal(0.0083333, data.FrameTime);
    }

    [Theory]
    [InlineData("de-DE")]
    [InlineData("tr-TR")]
    [InlineData("fr-FR")]
    public void Parse_UnderOtherCurrentCulture_GivesIdenticalValues(string cultureName)
    {
        BvhData expected = BvhParser.ParseText(ClassicExample, "culture.bvh");
        var culture = CultureInfo.GetCultureInfo(cultureName);
        Assert.Equal(",", culture.NumberFormat.NumberDecimalSeparator);
        using var scope = new CultureScope(culture);

        BvhData data = BvhParser.ParseText(ClassicExample, "culture.bvh");

        AssertSameData(expected, data);
    }

    [Theory]
    [InlineData(false)]
    [InlineData(true)]
    public void Parse_KeywordsWithLetterIUnderTurkishCulture_Parse(bool upper)
    {
        string K(string keyword) => upper ? keyword.ToUpperInvariant() : keyword;
        string text = $$"""
            {{K("hierarchy")}}
            {{K("root")}} Hips
            {
                {{K("offset")}} 0 0 0
                {{K("channels")}} 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
                {{K("joint")}} Chest
                {
                    {{K("offset")}} 0 1 0
                    {{K("channels")}} 1 Xrotation
                    {{K("end site")}}
                    {
                        {{K("offset")}} 0 1 0
                    }
                }
            }
            {{K("motion")}}
            {{K("frames:")}} 1
            {{K("frame time:")}} 0.5
            1 2 3 4 5 6 7
            """;

        var turkish = CultureInfo.GetCultureInfo("tr-TR");
        Assert.NotEqual("HIERARCHY", "hierarchy".ToUpper(turkish));
        Assert.NotEqual("hierarchy", "HIERARCHY".ToLower(turkish));
        using var scope = new CultureScope(turkish);

        BvhData data = BvhParser.ParseText(text, "turkish.bvh");

        Assert.Equal(["Hips", "Chest", "Chest_End"], data.Skeleton.Joints.Select(j => j.Name));
        Assert.Equal(
            [
                BvhChannel.XPosition, BvhChannel.YPosition, BvhChannel.ZPosition,
                BvhChannel.ZRotation, BvhChannel.XRotation, BvhChannel.YRotation,
            ],
            data.Skeleton.Root.Channels);
        Assert.Equal([BvhChannel.XRotation], data.Skeleton.Joints[1].Channels);
        Assert.True(data.Skeleton.Joints[2].IsEndSite);
        Assert.Equal(1, data.FrameCount);
        Assert.Equal(0.5, data.FrameTime);
        Assert.Equal([1.0, 2, 3, 4, 5, 6, 7], data.GetFrame(0).ToArray());
    }

    // ---------------------------------------------------------------- several roots

    [Fact]
    public void Parse_TwoRoots_ReadsBothSkeletonsAndTheirColumnsInOrder()
    {
        const string Text = """
            HIERARCHY
            ROOT Hips
            {
                OFFSET 0 0 0
                CHANNELS 3 Xposition Yposition Zposition
                JOINT Chest
                {
                    OFFSET 0 1 0
                    CHANNELS 1 Zrotation
                    End Site
                    {
                        OFFSET 0 1 0
                    }
                }
            }
            ROOT Prop
            {
                OFFSET 5 0 0
                CHANNELS 2 Xposition Yrotation
                End Site
                {
                    OFFSET 0 0 1
                }
            }
            MOTION
            Frames: 2
            Frame Time: 0.1
            1 2 3 4 5 6
            11 12 13 14 15 16
            """;

        BvhData data = BvhParser.ParseText(Text, "roots.bvh");

        Assert.Equal(2, data.Skeleton.Roots.Count);
        Assert.Equal(["Hips", "Prop"], data.Skeleton.Roots.Select(r => r.Name));
        Assert.Same(data.Skeleton.Roots[0], data.Skeleton.Root);
        Assert.Equal(["Hips", "Chest", "Chest_End", "Prop", "Prop_End"], data.Skeleton.Joints.Select(j => j.Name));
        Assert.Null(data.Skeleton.Roots[1].Parent);
        Assert.Equal(0, data.Skeleton.Roots[1].Depth);
        Assert.Equal(3, data.Skeleton.Roots[1].Index);
        Assert.Equal(new Vector3d(5, 0, 0), data.Skeleton.Roots[1].Offset);
        Assert.Equal([0, 3, 4, 4, 6], data.Skeleton.Joints.Select(j => j.ChannelOffset));
        Assert.Equal(6, data.Skeleton.ChannelCount);
        Assert.Equal([11.0, 12, 13, 14, 15, 16], data.GetFrame(1).ToArray());
        Assert.Equal(15.0, data.GetFrame(1)[data.Skeleton.Roots[1].ChannelOffset]);
    }

    // ---------------------------------------------------------------- entry points

    [Fact]
    public void Parse_TextReader_SameAsString()
    {
        using var reader = new StringReader(ClassicExample);

        BvhData data = BvhParser.Parse(reader, "reader.bvh");

        AssertSameData(BvhParser.ParseText(ClassicExample, "reader.bvh"), data);
        Assert.Equal("reader.bvh", data.SourceName);
    }

    [Fact]
    public void Parse_Stream_SameAsStringAndLeavesStreamOpen()
    {
        using var stream = new MemoryStream(Encoding.UTF8.GetBytes(ClassicExample));

        BvhData data = BvhParser.Parse(stream, "stream.bvh");

        AssertSameData(BvhParser.ParseText(ClassicExample, "stream.bvh"), data);
        Assert.True(stream.CanRead);
        Assert.Equal("stream.bvh", data.SourceName);
    }

    [Fact]
    public void Parse_StreamDeliveringOneByteAtATime_SameAsString()
    {
        string text = "\uFEFF" + ClassicExample.ReplaceLineEndings("\r\n");
        using var stream = new OneByteAtATimeStream(Encoding.UTF8.GetBytes(text));

        BvhData data = BvhParser.Parse(stream, "trickle.bvh");

        AssertSameData(BvhParser.ParseText(ClassicExample, "trickle.bvh"), data);
    }

    [Fact]
    public void Parse_FrameLineLongerThanReadBuffer_ReadsValues()
    {
        string padding = new(' ', 200_000);
        string text = Small.Replace("1 2 3", $"1{padding}2{padding}3", StringComparison.Ordinal);

        BvhData data = BvhParser.ParseText(text, "long.bvh");

        Assert.Equal([1.0, 2, 3], data.GetFrame(0).ToArray());
    }

    [Fact]
    public void ParseFile_TempFile_UsesPathAsSourceName()
    {
        string path = Path.Combine(Path.GetTempPath(), $"bvhanimator-parser-{Guid.NewGuid():N}.bvh");
        try
        {
            File.WriteAllText(path, ClassicExample);

            BvhData data = BvhParser.ParseFile(path);

            Assert.Equal(path, data.SourceName);
            AssertSameData(BvhParser.ParseText(ClassicExample, path), data);
        }
        finally
        {
            File.Delete(path);
        }
    }

    [Fact]
    public void ParseFile_MissingFile_ThrowsIOException()
    {
        string path = Path.Combine(Path.GetTempPath(), $"bvhanimator-missing-{Guid.NewGuid():N}.bvh");

        Assert.ThrowsAny<IOException>(() => BvhParser.ParseFile(path));
    }

    // ---------------------------------------------------------------- warnings

    [Fact]
    public void Parse_MoreDataLinesThanDeclared_WarnsAndUsesDeclaredCount()
    {
        const string Text = """
            HIERARCHY
            ROOT Hips
            {
                OFFSET 0 0 0
                CHANNELS 3 Xposition Yposition Zposition
                End Site
                {
                    OFFSET 0 1 0
                }
            }
            MOTION
            Frames: 1
            Frame Time: 0.1
            1 2 3
              4 5 6
            7 8 9
            """;

        BvhData data = BvhParser.ParseText(Text, "extra.bvh");

        Assert.Equal(1, data.FrameCount);
        Assert.Equal([1.0, 2, 3], data.Motion.ToArray());
        BvhWarning warning = Assert.Single(data.Warnings);
        Assert.Equal("extra.bvh", warning.SourceName);
        Assert.Equal(15, warning.Line);
        Assert.Equal(3, warning.Column);
        Assert.Contains("2 more lines", warning.Message, StringComparison.Ordinal);
        Assert.Contains("Frames:", warning.Message, StringComparison.Ordinal);
        Assert.StartsWith("extra.bvh(15,3): warning: ", warning.ToString(), StringComparison.Ordinal);
    }

    [Theory]
    [InlineData("0")]
    [InlineData("0.0")]
    [InlineData("-0")]
    public void Parse_FrameTimeZero_Warns(string frameTime)
    {
        string text = Small.Replace("Frame Time: 0.1", $"Frame Time: {frameTime}", StringComparison.Ordinal);

        BvhData data = BvhParser.ParseText(text, "zero.bvh");

        Assert.Equal(0.0, data.FrameTime);
        Assert.Equal(1, data.FrameCount);
        BvhWarning warning = Assert.Single(data.Warnings);
        Assert.Equal(13, warning.Line);
        Assert.Equal(13, warning.Column);
        Assert.Contains("frame time is 0", warning.Message, StringComparison.Ordinal);
    }

    [Fact]
    public void Parse_ZeroFramesDeclared_HasNoFrames()
    {
        string text = Small.Replace("Frames: 1", "Frames: 0", StringComparison.Ordinal).Replace("1 2 3", "", StringComparison.Ordinal);

        BvhData data = BvhParser.ParseText(text, "none.bvh");

        Assert.Equal(0, data.FrameCount);
        Assert.Equal(3, data.Skeleton.ChannelCount);
        Assert.Empty(data.Warnings);
        Assert.Equal(0, data.Motion.Length);
    }

    // ---------------------------------------------------------------- helpers

    /// <summary>Asserts that two parses describe the same hierarchy and motion.</summary>
    internal static void AssertSameData(BvhData expected, BvhData actual)
    {
        Assert.Equal(expected.Skeleton.Joints.Count, actual.Skeleton.Joints.Count);
        for (int i = 0; i < expected.Skeleton.Joints.Count; i++)
        {
            BvhJoint e = expected.Skeleton.Joints[i];
            BvhJoint a = actual.Skeleton.Joints[i];
            Assert.Equal(e.Name, a.Name);
            Assert.Equal(e.Offset, a.Offset);
            Assert.Equal(e.Channels, a.Channels);
            Assert.Equal(e.ChannelOffset, a.ChannelOffset);
            Assert.Equal(e.Depth, a.Depth);
            Assert.Equal(e.IsEndSite, a.IsEndSite);
            Assert.Equal(e.Parent?.Index, a.Parent?.Index);
            Assert.Equal(e.Children.Select(c => c.Index), a.Children.Select(c => c.Index));
        }

        Assert.Equal(expected.Skeleton.Roots.Select(r => r.Index), actual.Skeleton.Roots.Select(r => r.Index));
        Assert.Equal(expected.Skeleton.ChannelCount, actual.Skeleton.ChannelCount);
        Assert.Equal(expected.FrameCount, actual.FrameCount);
        Assert.Equal(expected.FrameTime, actual.FrameTime);
        Assert.Equal(expected.Motion.ToArray(), actual.Motion.ToArray());
        Assert.Equal(expected.Warnings.Select(w => (w.Line, w.Column, w.Message)), actual.Warnings.Select(w => (w.Line, w.Column, w.Message)));
    }

    private static BvhChannel ParseChannelName(string name) =>
        Enum.GetValues<BvhChannel>().Single(c => c.ToBvhName() == name);
}

/// <summary>A read-only stream that returns one byte per read, to exercise every buffer boundary.</summary>
internal sealed class OneByteAtATimeStream : Stream
{
    private readonly byte[] _bytes;
    private int _position;

    public OneByteAtATimeStream(byte[] bytes)
    {
        _bytes = bytes;
    }

    public override bool CanRead => true;

    public override bool CanSeek => false;

    public override bool CanWrite => false;

    public override long Length => throw new NotSupportedException();

    public override long Position
    {
        get => throw new NotSupportedException();
        set => throw new NotSupportedException();
    }

    public override int Read(byte[] buffer, int offset, int count)
    {
        if (count == 0 || _position >= _bytes.Length)
        {
            return 0;
        }

        buffer[offset] = _bytes[_position++];
        return 1;
    }

    public override void Flush()
    {
    }

    public override long Seek(long offset, SeekOrigin origin) => throw new NotSupportedException();

    public override void SetLength(long value) => throw new NotSupportedException();

    public override void Write(byte[] buffer, int offset, int count) => throw new NotSupportedException();
}
