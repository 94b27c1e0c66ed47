using System.Globalization;
using System.Text;
using System.Text.RegularExpressions;
using System.Xml.Linq;
using BvhAnimator.Rendering;

namespace BvhAnimator.Tests;

/// <summary>The SVG pose renderer: document shape, pixel positions, painter order, culture independence.</summary>
public sealed partial class SvgRendererTests
{
    private const double PixelTolerance = 0.01;

    private static readonly XNamespace s_svg = "http://www.w3.org/2000/svg";

    // Hips at the root translation, Head 10 up (End Site 2 further up), Hand at (4, 5) with an
    // End Site 2 along +X, Foot at (-2, -3) with an End Site 1 down. Frame 0 at the origin,
    // frame 1 moved 2 along X. Over the take: x in [-2, 8], y in [-4, 12], z = 0.
    private static string Tiny =>
        TestBvh.Root(
                "Hips",
                (0, 0, 0),
                TestBvh.Positions,
                TestBvh.Joint("Head", (0, 10, 0), "", TestBvh.EndSite(0, 2, 0)),
                TestBvh.Joint("Hand", (4, 5, 0), "", TestBvh.EndSite(2, 0, 0)),
                TestBvh.Joint("Foot", (-2, -3, 0), "", TestBvh.EndSite(0, -1, 0)))
            .Frames([0, 0, 0], [2, 0, 0])
            .ToString();

    // No joint named like "head": the head is the highest End Site (Top_End at y = 9). The HTML tests share it.
    internal static string Headless =>
        TestBvh.Root(
                "Base",
                (0, 0, 0),
                TestBvh.Positions,
                TestBvh.Joint("Top", (0, 6, 0), "", TestBvh.EndSite(0, 3, 0)),
                TestBvh.Joint("Side", (3, 1, 0), "", TestBvh.EndSite(1, 0, 0)))
            .Frame(0, 0, 0)
            .ToString();

    // Named views, and "yaw/pitch" in degrees.
    public static TheoryData<string> Views => ["front", "side", "top", "three-quarter", "30/-15", "215/50"];

    private static BvhData Kneel => BvhParser.ParseFile(TestPaths.DataFile("opencollar_kneel.bvh"));

    [Fact]
    public void WriteToString_ParsesAsXml_WithSizeAndViewBox()
    {
        var options = new SvgRenderOptions { Width = 640, Height = 480, Margin = 20 };

        var doc = XDocument.Parse(SvgRenderer.WriteToString(Kneel, 0, options));

        XElement root = doc.Root!;
        Assert.Equal(s_svg + "svg", root.Name);
        Assert.Equal("640.00", (string?)root.Attribute("width"));
        Assert.Equal("480.00", (string?)root.Attribute("height"));
        Assert.Equal("0 0 640.00 480.00", (string?)root.Attribute("viewBox"));
        XElement background = Assert.Single(root.Descendants(s_svg + "rect"));
        Assert.Equal("#ffffff", (string?)background.Attribute("fill"));
        Assert.Equal(640.0, Number(background, "width"));
        Assert.Equal(480.0, Number(background, "height"));
    }

    [Fact]
    public void WriteToString_DefaultOptions_Are800Square()
    {
        XElement root = XDocument.Parse(SvgRenderer.WriteToString(Kneel, 0)).Root!;

        Assert.Equal("0 0 800.00 800.00", (string?)root.Attribute("viewBox"));
    }

    [Fact]
    public void Write_RootGroup_CarriesTheFrameIndex()
    {
        XElement root = XDocument.Parse(SvgRenderer.WriteToString(Kneel, 42)).Root!;

        XElement group = Assert.Single(root.Elements(s_svg + "g"));
        Assert.Equal("42", (string?)group.Attribute("data-frame"));
    }

    [Fact]
    public void Write_OneCirclePerJoint_NamedByDataJointAndTitle()
    {
        BvhData data = Kneel;

        var doc = XDocument.Parse(SvgRenderer.WriteToString(data, 10));

        List<XElement> circles = JointCircles(doc);
        string[] expected = [.. data.Skeleton.Joints.Where(j => !j.IsEndSite).Select(j => j.Name).Order(StringComparer.Ordinal)];
        Assert.Equal(expected, circles.Select(c => (string)c.Attribute("data-joint")!).Order(StringComparer.Ordinal));
        Assert.All(circles, c => Assert.Equal((string?)c.Attribute("data-joint"), (string?)c.Element(s_svg + "title")));
        Assert.Equal(expected.Length, doc.Descendants(s_svg + "circle").Count());
    }

    [Fact]
    public void Write_OneRoundedBonePerNonRootNode_EndSitesIncluded()
    {
        BvhData data = Kneel;

        var doc = XDocument.Parse(SvgRenderer.WriteToString(data, 10));

        List<XElement> bones = [.. doc.Descendants(s_svg + "line").Where(l => (string?)l.Attribute("class") == "bone")];
        string[] expected = [.. data.Skeleton.Joints.Where(j => j.Parent is not null).Select(j => j.Name).Order(StringComparer.Ordinal)];
        Assert.Equal(expected, bones.Select(b => (string)b.Attribute("data-bone")!).Order(StringComparer.Ordinal));
        Assert.Contains(bones, b => ((string)b.Attribute("data-bone")!).EndsWith("_End", StringComparison.Ordinal));
        Assert.All(bones, b => Assert.Equal("round", (string?)b.Attribute("stroke-linecap")));
        double width = Number(bones[0], "stroke-width");
        Assert.InRange(width, 3.0, 14.0);
        Assert.All(JointCircles(doc), c => Assert.True(Number(c, "r") * 2.0 > width));
    }

    [Theory]
    [MemberData(nameof(Views))]
    public void Write_CircleCentres_AreTheFramedProjectionOfEachJoint(string view)
    {
        BvhData data = Kneel;
        var options = new SvgRenderOptions
        {
            Width = 900,
            Height = 700,
            Margin = 30,
            View = ParseView(view),
        };
        SkeletonView framed = SvgRenderer.FrameView(data, options);
        var kinematics = new ForwardKinematics(data.Skeleton);
        var positions = new Vector3d[kinematics.NodeCount];

        foreach (int frame in new[] { 0, 37, data.FrameCount - 1 })
        {
            kinematics.ComputePositions(data.GetFrame(frame), positions);
            var doc = XDocument.Parse(SvgRenderer.WriteToString(data, frame, options));

            List<XElement> circles = JointCircles(doc);
            Assert.Equal(data.Skeleton.Joints.Count(j => !j.IsEndSite), circles.Count);
            foreach (XElement circle in circles)
            {
                BvhJoint joint = data.Skeleton.Joints.Single(j => j.Name == (string)circle.Attribute("data-joint")!);
                (double x, double y) = framed.Project(positions[joint.Index]);
                Assert.Equal(x, Number(circle, "cx"), PixelTolerance);
                Assert.Equal(y, Number(circle, "cy"), PixelTolerance);
            }
        }
    }

    [Fact]
    public void FrameView_IsFitTakeWithTheOptions()
    {
        BvhData data = Kneel;
        var options = new SvgRenderOptions { Width = 500, Height = 300, Margin = 10, View = SkeletonView.FromPreset(SkeletonViewPreset.ThreeQuarter) };

        SkeletonView framed = SvgRenderer.FrameView(data, options);

        var expected = SkeletonView.FitTake(data, SkeletonView.FromPreset(SkeletonViewPreset.ThreeQuarter), 500, 300, 10);
        Assert.Equal(expected.Scale, framed.Scale);
        Assert.Equal(expected.Center, framed.Center);
        Assert.Equal(500.0, framed.Width);
        Assert.Equal(300.0, framed.Height);
    }

    [Theory]
    [MemberData(nameof(Views))]
    public void Write_EveryJointAndBone_IsInsideTheMargins(string view)
    {
        BvhData data = Kneel;
        var options = new SvgRenderOptions { Width = 600, Height = 400, Margin = 25, View = ParseView(view) };

        for (int frame = 0; frame < data.FrameCount; frame += 11)
        {
            var doc = XDocument.Parse(SvgRenderer.WriteToString(data, frame, options));

            foreach (XElement circle in JointCircles(doc))
            {
                Assert.InRange(Number(circle, "cx"), 25.0 - PixelTolerance, 575.0 + PixelTolerance);
                Assert.InRange(Number(circle, "cy"), 25.0 - PixelTolerance, 375.0 + PixelTolerance);
            }

            foreach (XElement bone in doc.Descendants(s_svg + "line").Where(l => (string?)l.Attribute("class") == "bone"))
            {
                Assert.InRange(Number(bone, "x1"), 25.0 - PixelTolerance, 575.0 + PixelTolerance);
                Assert.InRange(Number(bone, "x2"), 25.0 - PixelTolerance, 575.0 + PixelTolerance);
                Assert.InRange(Number(bone, "y1"), 25.0 - PixelTolerance, 375.0 + PixelTolerance);
                Assert.InRange(Number(bone, "y2"), 25.0 - PixelTolerance, 375.0 + PixelTolerance);
            }
        }
    }

    [Fact]
    public void Write_HeadCircle_IsTheLargest()
    {
        var doc = XDocument.Parse(SvgRenderer.WriteToString(Kneel, 20, new SvgRenderOptions { View = SkeletonView.FromPreset(SkeletonViewPreset.Side) }));

        List<XElement> circles = JointCircles(doc);
        XElement largest = circles.MaxBy(c => Number(c, "r"))!;
        Assert.Equal("head", (string?)largest.Attribute("data-joint"));
        Assert.Contains("head", ((string)largest.Attribute("class")!).Split(' '));
        double others = circles.Where(c => c != largest).Max(c => Number(c, "r"));
        Assert.Equal(3.0 * others, Number(largest, "r"), 0.011);
    }

    [Fact]
    public void Write_NoHeadJoint_MarksTheHighestEndSite()
    {
        BvhData data = BvhParser.ParseText(Headless);

        var doc = XDocument.Parse(SvgRenderer.WriteToString(data, 0));

        XElement head = Assert.Single(doc.Descendants(s_svg + "circle"), c => ((string?)c.Attribute("class"))?.Split(' ').Contains("head") == true);
        Assert.Equal("Top_End", (string?)head.Attribute("data-end-site"));
        Assert.Null(head.Attribute("data-joint"));
        Assert.Equal(["Base", "Side", "Top"], JointCircles(doc).Select(c => (string)c.Attribute("data-joint")!).Order(StringComparer.Ordinal));
        Assert.True(JointCircles(doc).All(c => Number(c, "r") < Number(head, "r")));
    }

    [Fact]
    public void Write_JointsAreDrawnFarToNear()
    {
        BvhData data = Kneel;
        var options = new SvgRenderOptions { View = SkeletonView.FromPreset(SkeletonViewPreset.Side) };
        SkeletonView view = SvgRenderer.FrameView(data, options);
        var kinematics = new ForwardKinematics(data.Skeleton);
        var positions = new Vector3d[kinematics.NodeCount];
        kinematics.ComputePositions(data.GetFrame(30), positions);

        var doc = XDocument.Parse(SvgRenderer.WriteToString(data, 30, options));

        double[] depths = [.. JointCircles(doc).Select(c => view.Depth(positions[data.Skeleton.Joints.Single(j => j.Name == (string)c.Attribute("data-joint")!).Index]))];
        Assert.True(depths.Max() - depths.Min() > 1.0, "the side view should spread the joints in depth");
        for (int i = 1; i < depths.Length; i++)
        {
            Assert.True(depths[i] <= depths[i - 1], $"circle {i} (depth {depths[i]}) is drawn after a nearer one (depth {depths[i - 1]})");
        }
    }

    [Fact]
    public void Write_BoneOutOfTheHead_IsDrawnUnderTheHeadCircle()
    {
        // Looking down (pitch 20), head_End is nearer than the head joint, yet the skull bone stays under the head.
        var doc = XDocument.Parse(SvgRenderer.WriteToString(Kneel, 60, new SvgRenderOptions { View = SkeletonView.FromPreset(SkeletonViewPreset.ThreeQuarter) }));

        List<XElement> drawn = [.. doc.Descendants().Where(e => e.Name == s_svg + "line" || e.Name == s_svg + "circle")];
        Assert.True(drawn.IndexOf(Bone(doc, "head_End")) < drawn.IndexOf(Circle(doc, "head")));
    }

    [Fact]
    public void Write_UnderGermanCulture_WritesInvariantTwoDecimalNumbers()
    {
        using var scope = new CultureScope("de-DE");
        Assert.Equal(",", CultureInfo.CurrentCulture.NumberFormat.NumberDecimalSeparator);

        var doc = XDocument.Parse(SvgRenderer.WriteToString(Kneel, 5, new SvgRenderOptions { View = new SkeletonView(33.3, 12.5), Labels = true }));

        string[] numeric = ["cx", "cy", "r", "x1", "y1", "x2", "y2", "stroke-width", "width", "height", "x", "y", "font-size"];
        int checkedCount = 0;
        foreach (XAttribute attribute in doc.Descendants().Attributes().Where(a => numeric.Contains(a.Name.LocalName)))
        {
            Assert.Matches(TwoDecimals(), attribute.Value);
            checkedCount++;
        }

        Assert.True(checkedCount > 100);
        Assert.DoesNotContain(",", (string)doc.Root!.Attribute("viewBox")!, StringComparison.Ordinal);
    }

    [Fact]
    public void Write_FrameOutOfRange_Throws()
    {
        BvhData data = Kneel;

        Assert.Throws<ArgumentOutOfRangeException>(() => SvgRenderer.WriteToString(data, -1));
        Assert.Throws<ArgumentOutOfRangeException>(() => SvgRenderer.WriteToString(data, data.FrameCount));
        using var stream = new MemoryStream();
        Assert.Throws<ArgumentOutOfRangeException>(() => SvgRenderer.Write(data, data.FrameCount, stream, new SvgRenderOptions()));
        Assert.Equal(0, stream.Length);
        SvgRenderer.WriteToString(data, data.FrameCount - 1);
    }

    [Fact]
    public void Margin_Default_IsFortyNarrowedOnSmallPictures()
    {
        Assert.Equal(40.0, new SvgRenderOptions().Margin);
        Assert.Equal(40.0, new SvgRenderOptions { Width = 320, Height = 1000 }.Margin);
        Assert.Equal(8.0, new HtmlRenderOptions { Width = 64, Height = 100 }.Margin);
        Assert.Equal(50.0, new SvgRenderOptions { Width = 64, Margin = 50 }.Margin); // given: kept, and refused when written
        Assert.Equal("svg", XDocument.Parse(SvgRenderer.WriteToString(Kneel, 0, new SvgRenderOptions { Width = 64, Height = 64 })).Root!.Name.LocalName);
    }

    [Fact]
    public void Write_InvalidOptions_Throw()
    {
        BvhData data = Kneel;

        Assert.ThrowsAny<ArgumentException>(() => SvgRenderer.WriteToString(data, 0, new SvgRenderOptions { Width = 0 }));
        Assert.ThrowsAny<ArgumentException>(() => SvgRenderer.WriteToString(data, 0, new SvgRenderOptions { Height = double.NaN }));
        Assert.ThrowsAny<ArgumentException>(() => SvgRenderer.WriteToString(data, 0, new SvgRenderOptions { Width = 100, Margin = 50 }));
    }

    [Fact]
    public void Write_Stream_IsUtf8WithoutBom_AndEqualsTheString()
    {
        BvhData data = Kneel;
        var options = new SvgRenderOptions { Labels = true };
        using var stream = new MemoryStream();

        SvgRenderer.Write(data, 3, stream, options);

        byte[] bytes = stream.ToArray();
        Assert.NotEqual(0xEF, bytes[0]);
        Assert.Equal(SvgRenderer.WriteToString(data, 3, options), Encoding.UTF8.GetString(bytes));
        Assert.True(stream.CanWrite, "the stream is left open");
    }

    [Fact]
    public void Write_TinySkeleton_FrontView_IsAtTheHandComputedPixels()
    {
        // Take bounds: x [-2, 8] (10 wide), y [-4, 12] (16 high), z 0. Image 400 x 300, margin 30:
        // scale = min(340 / 10, 240 / 16) = min(34, 15) = 15 px per unit; centre (3, 4, 0) at (200, 150).
        // X = 200 + 15 (x - 3), Y = 150 - 15 (y - 4).
        BvhData data = BvhParser.ParseText(Tiny);
        var options = new SvgRenderOptions { Width = 400, Height = 300, Margin = 30 };

        Assert.Equal(15.0, SvgRenderer.FrameView(data, options).Scale, 1e-12);
        AssertCentres(data, 0, options, new()
        {
            ["Hips"] = (155, 210),  // (0, 0)
            ["Head"] = (155, 60),   // (0, 10)
            ["Hand"] = (215, 135),  // (4, 5)
            ["Foot"] = (125, 255),  // (-2, -3)
        });
        AssertCentres(data, 1, options, new()
        {
            ["Hips"] = (185, 210),  // (2, 0)
            ["Head"] = (185, 60),   // (2, 10)
            ["Hand"] = (245, 135),  // (6, 5)
            ["Foot"] = (155, 255),  // (0, -3)
        });

        // End Sites: Head_End (2, 12) -> (185, 30), Hand_End (8, 5) -> (275, 135), Foot_End (0, -4) -> (155, 270).
        var doc = XDocument.Parse(SvgRenderer.WriteToString(data, 1, options));
        XElement hand = Bone(doc, "Hand_End");
        Assert.Equal((245.0, 135.0, 275.0, 135.0), (Number(hand, "x1"), Number(hand, "y1"), Number(hand, "x2"), Number(hand, "y2")));
        XElement head = Bone(doc, "Head_End");
        Assert.Equal((185.0, 60.0, 185.0, 30.0), (Number(head, "x1"), Number(head, "y1"), Number(head, "x2"), Number(head, "y2")));

        // Bone width: 0.018 * 16 units * 15 px = 4.32 px; joints 0.75 of that, the head 3 times a joint.
        Assert.Equal("4.32", (string?)hand.Attribute("stroke-width"));
        Assert.Equal("3.24", (string?)Circle(doc, "Hips").Attribute("r"));
        Assert.Equal("9.72", (string?)Circle(doc, "Head").Attribute("r"));
    }

    [Fact]
    public void Write_TinySkeleton_FrontView_FloorGridIsOneHorizontalLine()
    {
        // The floor y = -4 is seen edge-on: Y = 150 - 15 (-4 - 4) = 270.
        BvhData data = BvhParser.ParseText(Tiny);

        var doc = XDocument.Parse(SvgRenderer.WriteToString(data, 0, new SvgRenderOptions { Width = 400, Height = 300, Margin = 30 }));

        XElement line = Assert.Single(GridLines(doc));
        Assert.Equal(270.0, Number(line, "y1"));
        Assert.Equal(270.0, Number(line, "y2"));
        Assert.True(Math.Abs(Number(line, "x2") - Number(line, "x1")) > 150.0, "the floor line spans the take and more");
    }

    [Fact]
    public void Write_TopView_GridIsAboutTenRoundlySpacedLinesEachWay()
    {
        BvhData data = Kneel;
        var options = new SvgRenderOptions { View = SkeletonView.FromPreset(SkeletonViewPreset.Top) };
        SkeletonView view = SvgRenderer.FrameView(data, options);

        var doc = XDocument.Parse(SvgRenderer.WriteToString(data, 0, options));

        List<XElement> lines = GridLines(doc);
        List<XElement> vertical = [.. lines.Where(l => Number(l, "x1") == Number(l, "x2"))];
        List<XElement> horizontal = [.. lines.Where(l => Number(l, "y1") == Number(l, "y2"))];
        Assert.Equal(lines.Count, vertical.Count + horizontal.Count);
        Assert.InRange(vertical.Count, 6, 16);
        Assert.InRange(horizontal.Count, 6, 16);

        // Spacing: a round number of world units (1, 2 or 5 times a power of ten), the same both ways.
        double[] xs = [.. vertical.Select(l => Number(l, "x1")).Order()];
        double spacing = (xs[1] - xs[0]) / view.Scale;
        double mantissa = spacing / Math.Pow(10.0, Math.Floor(Math.Log10(spacing)));
        Assert.Contains([1.0, 2.0, 5.0], m => Math.Abs(m - mantissa) < 1e-3);
        double[] ys = [.. horizontal.Select(l => Number(l, "y1")).Order()];
        Assert.Equal(spacing, (ys[1] - ys[0]) / view.Scale, 1e-3);
    }

    [Fact]
    public void Write_Options_GridAndLabelsCanBeSwitched()
    {
        BvhData data = Kneel;

        var plain = XDocument.Parse(SvgRenderer.WriteToString(data, 0, new SvgRenderOptions { Grid = false }));
        var labelled = XDocument.Parse(SvgRenderer.WriteToString(data, 0, new SvgRenderOptions { Labels = true, View = SkeletonView.FromPreset(SkeletonViewPreset.ThreeQuarter) }));

        Assert.Empty(GridLines(plain));
        Assert.Empty(plain.Descendants(s_svg + "text"));
        Assert.NotEmpty(GridLines(labelled));
        string[] expected = [.. data.Skeleton.Joints.Where(j => !j.IsEndSite).Select(j => j.Name).Order(StringComparer.Ordinal)];
        Assert.Equal(expected, labelled.Descendants(s_svg + "text").Select(t => t.Value).Order(StringComparer.Ordinal));
    }

    [Fact]
    public void Write_NamesNeedingEscapes_StayIntactInAttributesAndText()
    {
        string text = TestBvh.Root("a&b <\"c'd\">", (0, 0, 0), TestBvh.Positions, TestBvh.Joint("x>y", (0, 5, 0), "")).Frame(0, 0, 0).ToString();
        BvhData data = BvhParser.ParseText(text);
        Assert.Equal("a&b <\"c'd\">", data.Skeleton.Root.Name);

        var doc = XDocument.Parse(SvgRenderer.WriteToString(data, 0, new SvgRenderOptions { Labels = true }));

        XElement circle = Circle(doc, "a&b <\"c'd\">");
        Assert.Equal("a&b <\"c'd\">", (string?)circle.Element(s_svg + "title"));
        Assert.Contains(doc.Descendants(s_svg + "text"), t => t.Value == "x>y");
        Assert.Equal("x>y", (string?)Bone(doc, "x>y").Attribute("data-bone"));
    }

    private static SkeletonView ParseView(string spec)
    {
        string[] parts = spec.Split('/');
        return parts.Length == 2
            ? new SkeletonView(double.Parse(parts[0], CultureInfo.InvariantCulture), double.Parse(parts[1], CultureInfo.InvariantCulture))
            : TestViews.Named(spec);
    }

    private static void AssertCentres(BvhData data, int frame, SvgRenderOptions options, Dictionary<string, (double X, double Y)> expected)
    {
        var doc = XDocument.Parse(SvgRenderer.WriteToString(data, frame, options));
        Assert.Equal(expected.Count, JointCircles(doc).Count);
        foreach ((string name, (double x, double y)) in expected)
        {
            XElement circle = Circle(doc, name);
            Assert.Equal(x, Number(circle, "cx"), PixelTolerance);
            Assert.Equal(y, Number(circle, "cy"), PixelTolerance);
        }
    }

    private static List<XElement> JointCircles(XDocument doc) =>
        [.. doc.Descendants(s_svg + "circle").Where(c => c.Attribute("data-joint") is not null)];

    private static XElement Circle(XDocument doc, string joint) =>
        Assert.Single(JointCircles(doc), c => (string?)c.Attribute("data-joint") == joint);

    private static XElement Bone(XDocument doc, string child) =>
        Assert.Single(doc.Descendants(s_svg + "line"), l => (string?)l.Attribute("data-bone") == child);

    private static List<XElement> GridLines(XDocument doc) =>
        [.. doc.Descendants(s_svg + "g").Where(g => (string?)g.Attribute("class") == "grid").Elements(s_svg + "line")];

    private static double Number(XElement element, string attribute) =>
        double.Parse((string)element.Attribute(attribute)!, NumberStyles.Float, CultureInfo.InvariantCulture);

    [GeneratedRegex(@"^-?\d+\.\d\d$")]
    private static partial Regex TwoDecimals();
}
