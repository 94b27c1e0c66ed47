using System.Buffers.Binary;
using System.Globalization;
using System.Text;
using System.Text.Json;
using System.Text.RegularExpressions;
using BvhAnimator.Rendering;

namespace BvhAnimator.Tests;

/// <summary>The self-contained HTML player: no outside resources, the embedded JSON and positions, framing, escaping.</summary>
public sealed class HtmlAnimationTests
{
    private static readonly Regex s_metaElement = new(
        "<script type=\"application/json\" id=\"bvh-meta\">(.*?)</script>", RegexOptions.Singleline | RegexOptions.CultureInvariant);

    private static readonly Regex s_dataElement = new(
        "<script type=\"application/octet-stream\" id=\"bvh-data\">(.*?)</script>", RegexOptions.Singleline | RegexOptions.CultureInvariant);

    private static BvhData Kneel() => BvhParser.ParseFile(TestPaths.DataFile("opencollar_kneel.bvh"));

    [Fact]
    public void Page_RefersToNothingOutside()
    {
        string html = HtmlAnimationWriter.WriteToString(Kneel());

        Assert.StartsWith("<!DOCTYPE html>", html, StringComparison.Ordinal);
        Assert.DoesNotContain("http://", html, StringComparison.OrdinalIgnoreCase);
        Assert.DoesNotContain("https://", html, StringComparison.OrdinalIgnoreCase);
        Assert.DoesNotContain("<link", html, StringComparison.OrdinalIgnoreCase);
        Assert.DoesNotContain("src=", html, StringComparison.OrdinalIgnoreCase);
        Assert.DoesNotContain("url(", html, StringComparison.OrdinalIgnoreCase);
        Assert.DoesNotContain("@import", html, StringComparison.OrdinalIgnoreCase);
        Assert.DoesNotContain("<img", html, StringComparison.OrdinalIgnoreCase);
        Assert.DoesNotContain("<iframe", html, StringComparison.OrdinalIgnoreCase);
        Assert.Contains("<canvas id=\"view\" width=\"800\" height=\"800\"", html, StringComparison.Ordinal);

        // Exactly three scripts, all inline: the JSON, the positions and the player.
        Assert.Equal(3, Regex.Matches(html, "<script", RegexOptions.IgnoreCase).Count);
        Assert.Equal(3, Regex.Matches(html, "</script>", RegexOptions.IgnoreCase).Count);
    }

    [Fact]
    public void Meta_DescribesTheSkeletonAndTake()
    {
        BvhData data = Kneel();
        using JsonDocument meta = Meta(HtmlAnimationWriter.WriteToString(data));
        JsonElement root = meta.RootElement;

        Assert.Equal(data.FrameCount, root.GetProperty("frameCount").GetInt32());
        Assert.Equal(data.FrameTime, root.GetProperty("frameTime").GetDouble());
        Assert.Equal(data.Skeleton.Joints.Count, root.GetProperty("nodeCount").GetInt32());
        Assert.Equal(data.Skeleton.Joints.Select(j => j.Name), root.GetProperty("names").EnumerateArray().Select(e => e.GetString()));
        Assert.Equal(data.Skeleton.Joints.Select(j => j.Parent?.Index ?? -1), root.GetProperty("parents").EnumerateArray().Select(e => e.GetInt32()));
        Assert.Equal(data.Skeleton.Joints.Select(j => j.IsEndSite), root.GetProperty("isEndSite").EnumerateArray().Select(e => e.GetBoolean()));
        Assert.Equal(-1, root.GetProperty("parents")[0].GetInt32());
        Assert.Equal(data.Skeleton.FindJoint("head")!.Index, root.GetProperty("head").GetInt32());
        Assert.Equal("opencollar_kneel.bvh", root.GetProperty("title").GetString());
    }

    [Fact]
    public void Positions_DecodeToEveryNodeOfEveryFrame()
    {
        BvhData data = Kneel();
        string html = HtmlAnimationWriter.WriteToString(data);
        using JsonDocument meta = Meta(html);
        double[] min = Vector(meta.RootElement.GetProperty("bounds").GetProperty("min"));
        double[] max = Vector(meta.RootElement.GetProperty("bounds").GetProperty("max"));
        byte[] bytes = Convert.FromBase64String(s_dataElement.Match(html).Groups[1].Value);

        var kinematics = new ForwardKinematics(data.Skeleton);
        var positions = new Vector3d[kinematics.NodeCount];
        Assert.Equal(data.FrameCount * kinematics.NodeCount * 3 * 2, bytes.Length);

        double[] trueMin = [double.PositiveInfinity, double.PositiveInfinity, double.PositiveInfinity];
        double[] trueMax = [double.NegativeInfinity, double.NegativeInfinity, double.NegativeInfinity];
        int offset = 0;
        for (int frame = 0; frame < data.FrameCount; frame++)
        {
            kinematics.ComputePositions(data.GetFrame(frame), positions);
            for (int node = 0; node < positions.Length; node++)
            {
                for (int axis = 0; axis < 3; axis++)
                {
                    short stored = BinaryPrimitives.ReadInt16LittleEndian(bytes.AsSpan(offset, 2));
                    offset += 2;
                    double decoded = min[axis] + ((stored + 32768) / 65535.0 * (max[axis] - min[axis]));
                    double expected = positions[node][axis];
                    double tolerance = ((max[axis] - min[axis]) / 65535.0) + 1e-12;
                    Assert.True(
                        Math.Abs(decoded - expected) <= tolerance,
                        $"frame {frame}, node {data.Skeleton.Joints[node].Name}, axis {axis}: decoded {decoded}, expected {expected}, tolerance {tolerance}");
                    trueMin[axis] = Math.Min(trueMin[axis], expected);
                    trueMax[axis] = Math.Max(trueMax[axis], expected);
                }
            }
        }

        Assert.Equal(trueMin, min);
        Assert.Equal(trueMax, max);
        Assert.True(max[1] - min[1] > 1.0, "the take should move in Y");
    }

    [Theory]
    [InlineData("front", 800, 800, 40)]
    [InlineData("three-quarter", 640, 480, 25)]
    [InlineData("top", 300, 900, 0)]
    public void View_IsFitTakes(string viewName, double width, double height, double margin)
    {
        BvhData data = Kneel();
        var options = new HtmlRenderOptions { View = TestViews.Named(viewName), Width = width, Height = height, Margin = margin };
        var fitted = SkeletonView.FitTake(data, options.View, width, height, margin);

        string html = HtmlAnimationWriter.WriteToString(data, options);
        using JsonDocument meta = Meta(html);
        JsonElement view = meta.RootElement.GetProperty("view");

        Assert.Equal(fitted.Scale, view.GetProperty("scale").GetDouble());
        Assert.Equal([fitted.Center.X, fitted.Center.Y, fitted.Center.Z], Vector(view.GetProperty("center")));
        Assert.Equal(fitted.Yaw, view.GetProperty("yaw").GetDouble());
        Assert.Equal(fitted.Pitch, view.GetProperty("pitch").GetDouble());
        Assert.Equal(width, view.GetProperty("width").GetDouble());
        Assert.Equal(height, view.GetProperty("height").GetDouble());
        Assert.Equal([fitted.Right.X, fitted.Right.Y, fitted.Right.Z], Vector(view.GetProperty("right")));
        Assert.Equal([fitted.Up.X, fitted.Up.Y, fitted.Up.Z], Vector(view.GetProperty("up")));
        Assert.Contains(
            string.Create(CultureInfo.InvariantCulture, $"<canvas id=\"view\" width=\"{width}\" height=\"{height}\""),
            html,
            StringComparison.Ordinal);

        // The page's formula on the decoded positions lands where SkeletonView.Project says, to within the quantisation.
        double[] min = Vector(meta.RootElement.GetProperty("bounds").GetProperty("min"));
        double[] max = Vector(meta.RootElement.GetProperty("bounds").GetProperty("max"));
        byte[] bytes = Convert.FromBase64String(s_dataElement.Match(html).Groups[1].Value);
        var kinematics = new ForwardKinematics(data.Skeleton);
        var positions = new Vector3d[kinematics.NodeCount];
        int frame = data.FrameCount / 2;
        kinematics.ComputePositions(data.GetFrame(frame), positions);
        double pixelTolerance = fitted.Scale * (max[0] - min[0] + max[1] - min[1] + max[2] - min[2]) / 65535.0;
        for (int node = 0; node < positions.Length; node++)
        {
            int at = ((frame * positions.Length) + node) * 6;
            var p = new Vector3d(
                min[0] + ((BinaryPrimitives.ReadInt16LittleEndian(bytes.AsSpan(at, 2)) + 32768) / 65535.0 * (max[0] - min[0])),
                min[1] + ((BinaryPrimitives.ReadInt16LittleEndian(bytes.AsSpan(at + 2, 2)) + 32768) / 65535.0 * (max[1] - min[1])),
                min[2] + ((BinaryPrimitives.ReadInt16LittleEndian(bytes.AsSpan(at + 4, 2)) + 32768) / 65535.0 * (max[2] - min[2])));
            Vector3d d = p - fitted.Center;
            double px = (width / 2.0) + (Vector3d.Dot(d, fitted.Right) * fitted.Scale);
            double py = (height / 2.0) - (Vector3d.Dot(d, fitted.Up) * fitted.Scale);
            (double ex, double ey) = fitted.Project(positions[node]);
            Assert.True(Math.Abs(px - ex) <= pixelTolerance && Math.Abs(py - ey) <= pixelTolerance, $"node {node}: ({px}, {py}) vs ({ex}, {ey})");
            Assert.InRange(ex, margin - 1e-6, width - margin + 1e-6);
            Assert.InRange(ey, margin - 1e-6, height - margin + 1e-6);
        }
    }

    [Fact]
    public void View_FollowsTheTranslationMode()
    {
        BvhData data = Kneel();
        var options = new HtmlRenderOptions { TranslationMode = BvhTranslationMode.Add };
        var fitted = SkeletonView.FitTake(data, options.View, 800, 800, 40, BvhTranslationMode.Add);
        using JsonDocument meta = Meta(HtmlAnimationWriter.WriteToString(data, options));

        Assert.Equal(fitted.Scale, meta.RootElement.GetProperty("view").GetProperty("scale").GetDouble());
        Assert.Equal([fitted.Center.X, fitted.Center.Y, fitted.Center.Z], Vector(meta.RootElement.GetProperty("view").GetProperty("center")));
    }

    [Fact]
    public void HostileNames_AreEscaped()
    {
        const string Hostile = "</script><b>x&y'\"";
        var root = new BvhJoint("Hips", Vector3d.Zero, [BvhChannel.YPosition]);
        BvhJoint limb = root.AddChild(new BvhJoint(Hostile, new Vector3d(0, 10, 0), []));
        limb.AddEndSite(new Vector3d(0, 5, 0));
        var data = new BvhData(new BvhSkeleton([root]), 2, 0.5, [0.0, 1.0], sourceName: "/tmp/<i>take.bvh");

        string html = HtmlAnimationWriter.WriteToString(data, new HtmlRenderOptions { Title = "<b>walk</b> & run" });

        Assert.DoesNotContain("</script><b>", html, StringComparison.OrdinalIgnoreCase);
        Assert.DoesNotContain("<b>", html, StringComparison.OrdinalIgnoreCase);
        Assert.DoesNotContain("<i>", html, StringComparison.OrdinalIgnoreCase);
        Assert.Equal(3, Regex.Matches(html, "</script>", RegexOptions.IgnoreCase).Count);
        Assert.Contains("<title>&lt;b&gt;walk&lt;/b&gt; &amp; run</title>", html, StringComparison.Ordinal);

        using JsonDocument meta = Meta(html);
        Assert.Equal(["Hips", Hostile, Hostile + "_End"], meta.RootElement.GetProperty("names").EnumerateArray().Select(e => e.GetString()));
        Assert.Equal("<b>walk</b> & run", meta.RootElement.GetProperty("title").GetString());
        // No joint is named like "head": the head is the End Site highest in frame 0, as in the SVG picture.
        Assert.Equal(2, meta.RootElement.GetProperty("head").GetInt32());

        // Without a title, the source file's name is used, escaped too.
        string untitled = HtmlAnimationWriter.WriteToString(data);
        Assert.Contains("<title>&lt;i&gt;take.bvh</title>", untitled, StringComparison.Ordinal);
        Assert.DoesNotContain("<i>", untitled, StringComparison.Ordinal);
    }

    [Fact]
    public void Head_WithoutAJointNamedHead_IsTheHighestEndSite_AsInTheSvg()
    {
        // SvgRendererTests' skeleton: Base at the origin, Top 6 up with its End Site 3 further (y = 9),
        // Side at (3, 1) with its End Site at (4, 1).
        BvhData data = BvhParser.ParseText(SvgRendererTests.Headless);

        using JsonDocument meta = Meta(HtmlAnimationWriter.WriteToString(data));

        Assert.Equal(data.Skeleton.FindJoint("Top_End")!.Index, meta.RootElement.GetProperty("head").GetInt32());
        Assert.Contains("data-end-site=\"Top_End\"", SvgRenderer.WriteToString(data, 0), StringComparison.Ordinal);
    }

    [Fact]
    public void Head_EmptyTakeWithoutAHeadJoint_IsNone()
    {
        var root = new BvhJoint("Hips", Vector3d.Zero, [BvhChannel.XPosition]);
        root.AddEndSite(new Vector3d(0, 1, 0));
        var data = new BvhData(new BvhSkeleton([root]), 0, 0.1, []);

        using JsonDocument meta = Meta(HtmlAnimationWriter.WriteToString(data));

        Assert.Equal(-1, meta.RootElement.GetProperty("head").GetInt32());
    }

    [Fact]
    public void Output_DoesNotDependOnTheCulture()
    {
        BvhData data = Kneel();
        var options = new HtmlRenderOptions { View = new SkeletonView(12.5, -7.25), Width = 640.5, Height = 480, Margin = 12.25 };
        string invariant = RenderIn("", data, options);
        string german = RenderIn("de-DE", data, options);

        Assert.Equal(invariant, german);
        using JsonDocument meta = Meta(german);
        Assert.Equal(0.1, meta.RootElement.GetProperty("frameTime").GetDouble());
        Assert.Equal(12.5, meta.RootElement.GetProperty("view").GetProperty("yaw").GetDouble());
        Assert.Equal(640.5, meta.RootElement.GetProperty("view").GetProperty("width").GetDouble());
    }

    [Fact]
    public void LongTakes_StayCompact()
    {
        BvhData kneel = Kneel();
        const int Frames = 1000;
        double[] motion = new double[Frames * kneel.Skeleton.ChannelCount];
        ReadOnlySpan<double> source = kneel.Motion.Span;
        for (int frame = 0; frame < Frames; frame++)
        {
            source.Slice((frame % kneel.FrameCount) * kneel.Skeleton.ChannelCount, kneel.Skeleton.ChannelCount).CopyTo(motion.AsSpan(frame * kneel.Skeleton.ChannelCount));
        }

        var data = new BvhData(kneel.Skeleton, Frames, kneel.FrameTime, motion);
        Assert.InRange(data.Skeleton.Joints.Count, 20, 30);

        using var output = new MemoryStream();
        HtmlAnimationWriter.Write(data, output, new HtmlRenderOptions());

        Assert.True(output.Length < 300L * Frames, $"{output.Length} bytes for {Frames} frames of {data.Skeleton.Joints.Count} nodes");
        using JsonDocument meta = Meta(Encoding.UTF8.GetString(output.ToArray()));
        Assert.Equal(Frames, meta.RootElement.GetProperty("frameCount").GetInt32());
    }

    [Fact]
    public void Write_LeavesTheStreamOpen_WithoutAByteOrderMark()
    {
        using var output = new MemoryStream();
        HtmlAnimationWriter.Write(Kneel(), output, new HtmlRenderOptions());

        Assert.True(output.CanWrite);
        byte[] bytes = output.ToArray();
        Assert.Equal((byte)'<', bytes[0]);
        Assert.Equal(HtmlAnimationWriter.WriteToString(Kneel()), Encoding.UTF8.GetString(bytes));
    }

    [Fact]
    public void EmptyTake_StillWritesAPage()
    {
        var root = new BvhJoint("Hips", Vector3d.Zero, [BvhChannel.XPosition]);
        var data = new BvhData(new BvhSkeleton([root]), 0, 1.0 / 30.0, []);

        string html = HtmlAnimationWriter.WriteToString(data);

        using JsonDocument meta = Meta(html);
        Assert.Equal(0, meta.RootElement.GetProperty("frameCount").GetInt32());
        Assert.Equal([0.0, 0.0, 0.0], Vector(meta.RootElement.GetProperty("bounds").GetProperty("min")));
        Assert.Equal(string.Empty, s_dataElement.Match(html).Groups[1].Value);
    }

    [Fact]
    public void Quantize_RoundsToTheNearestStep_AndClamps()
    {
        Assert.Equal(short.MinValue, HtmlAnimationWriter.Quantize(-5.0, -5.0, 5.0));
        Assert.Equal(short.MaxValue, HtmlAnimationWriter.Quantize(5.0, -5.0, 5.0));
        Assert.Equal(short.MaxValue, HtmlAnimationWriter.Quantize(7.0, -5.0, 5.0));
        Assert.Equal(short.MinValue, HtmlAnimationWriter.Quantize(3.0, 3.0, 3.0));
        Assert.Equal(short.MinValue, HtmlAnimationWriter.Quantize(double.NaN, 0.0, 1.0));
        Assert.Equal(0, HtmlAnimationWriter.Quantize(32768.0 / 65535.0, 0.0, 1.0));
        Assert.Equal(0.25, HtmlAnimationWriter.Dequantize(HtmlAnimationWriter.Quantize(0.25, 0.0, 1.0), 0.0, 1.0), 1.0 / 65535.0);
    }

    [Theory]
    [InlineData(0.0, 800.0, 40.0)]
    [InlineData(800.0, double.NaN, 40.0)]
    [InlineData(800.0, 800.0, -1.0)]
    public void BadOptions_Throw(double width, double height, double margin)
    {
        var options = new HtmlRenderOptions { Width = width, Height = height, Margin = margin };
        Assert.Throws<ArgumentOutOfRangeException>(() => HtmlAnimationWriter.WriteToString(Kneel(), options));
    }

    [Fact]
    public void Script_HasTheHooksAutomatedTestsUse()
    {
        string html = HtmlAnimationWriter.WriteToString(Kneel());

        Assert.Contains("window.bvhViewer", html, StringComparison.Ordinal);
        Assert.Contains("document.body.dataset.frame", html, StringComparison.Ordinal);
        Assert.Contains("document.body.dataset.ready = '1'", html, StringComparison.Ordinal);
        Assert.Contains("requestAnimationFrame", html, StringComparison.Ordinal);
        Assert.Contains("setTimeout(run, 16)", html, StringComparison.Ordinal);
        Assert.Contains("frame=", html, StringComparison.Ordinal);
    }

    private static string RenderIn(string culture, BvhData data, HtmlRenderOptions options)
    {
        using var scope = new CultureScope(culture);
        Assert.Equal(culture, CultureInfo.CurrentCulture.Name);
        return HtmlAnimationWriter.WriteToString(data, options);
    }

    private static JsonDocument Meta(string html)
    {
        Match match = s_metaElement.Match(html);
        Assert.True(match.Success, "no bvh-meta element");
        return JsonDocument.Parse(match.Groups[1].Value);
    }

    private static double[] Vector(JsonElement array) => [.. array.EnumerateArray().Select(e => e.GetDouble())];
}
