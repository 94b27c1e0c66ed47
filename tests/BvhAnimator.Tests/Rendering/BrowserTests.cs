using System.Globalization;
using System.Text;
using System.Text.RegularExpressions;
using BvhAnimator.Rendering;
using Xunit.Abstractions;

namespace BvhAnimator.Tests;

/// <summary>
/// The renders in a real browser: headless Chromium draws the SVG poses and plays the HTML page, and
/// the screenshots must show the skeleton where the library projects it. Skipped without Chromium
/// (see <see cref="Chromium"/>); every screenshot is kept in <c>artifacts/screenshots</c>.
/// </summary>
public sealed partial class BrowserTests(ITestOutputHelper output)
{
    /// <summary>A pixel is ink when some channel is darker than this: darker than the white background and the light-grey grid.</summary>
    private const int InkThreshold = 200;

    /// <summary>A pixel is plain background when every channel is at least this.</summary>
    private const int WhiteThreshold = 250;

    /// <summary>How far from a projected joint (in pixels) the ink may be.</summary>
    private const int JointRadius = 3;

    /// <summary>The share of joints that must be drawn where they project.</summary>
    private const double RequiredShare = 0.9;

    /// <summary>Pixels farther than this from every bone, and <see cref="FarFromJoint"/> from every joint, must not be ink.</summary>
    private const double FarFromBone = 12.0;

    /// <summary>Covers the head circle (at most 3 x 0.75 x 14 px, plus its outline) and the joint circles.</summary>
    private const double FarFromJoint = 40.0;

    /// <summary>The largest canvas offset searched for in the HTML page's screenshot, in pixels.</summary>
    private const int MaxCanvasOffset = 100;

    private static string ScreenshotDir => Path.Combine(TestPaths.RepoRoot, "artifacts", "screenshots");

    [ChromiumTheory]
    [InlineData("opencollar_kneel.bvh", "front", true)]
    [InlineData("opencollar_kneel.bvh", "three-quarter", true)]
    [InlineData("threejs_pirouette.bvh", "three-quarter", true)]
    [InlineData("threejs_pirouette.bvh", "side", false)]
    public void Svg_DrawsEveryJointWhereFrameViewProjectsIt(string file, string view, bool grid)
    {
        BvhData data = BvhParser.ParseFile(TestPaths.DataFile(file));
        int frame = data.FrameCount / 2;
        var options = new SvgRenderOptions { Width = 800, Height = 800, Margin = 40, View = TestViews.Named(view), Grid = grid };
        string svg = SvgRenderer.WriteToString(data, frame, options);
        SkeletonView camera = SvgRenderer.FrameView(data, options);
        (double X, double Y)[] projected = Project(data, frame, camera);

        string name = $"{nameof(Svg_DrawsEveryJointWhereFrameViewProjectsIt)}_{Path.GetFileNameWithoutExtension(file)}_{view}{(grid ? string.Empty : "_nogrid")}";
        PngImage image = WithTempDir(dir =>
        {
            string svgPath = Path.Combine(dir, "pose.svg");
            File.WriteAllText(svgPath, svg, new UTF8Encoding(encoderShouldEmitUTF8Identifier: false));
            return Shoot(name, Chromium.FileUrl(svgPath), 800, 800);
        });

        Assert.Equal(800, image.Width);
        Assert.Equal(800, image.Height);

        (int drawn, int total, List<string> missing) = CountDrawnJoints(image, data, projected, 0, 0);
        output.WriteLine($"{file} frame {frame}, {view} view{(grid ? string.Empty : ", no grid")}: {drawn} of {total} joints have ink within {JointRadius} px of where FrameView projects them");
        if (missing.Count > 0)
        {
            output.WriteLine("  not found: " + string.Join(", ", missing));
        }

        Assert.True(total > 10, $"only {total} joints in {file}");
        Assert.True(drawn >= RequiredShare * total, $"{drawn} of {total} joints drawn where projected; missing {string.Join(", ", missing)}");

        // Far from the skeleton there is only background (or, with the grid, its light-grey lines).
        (int checkedPixels, int inkPixels, (int X, int Y)? firstInk) = CountInkFarFromSkeleton(image, data, projected);
        output.WriteLine($"  {checkedPixels} pixels far from every joint and bone: {inkPixels} ink");
        Assert.True(checkedPixels > image.Width * image.Height / 2, $"only {checkedPixels} pixels are far from the skeleton");
        Assert.True(inkPixels == 0, $"{inkPixels} ink pixels far from the skeleton, the first at {firstInk}");

        foreach ((int x, int y) in Corners(image))
        {
            (byte r, byte g, byte b, _) = image[x, y];
            Assert.True(grid ? !IsInk(image[x, y]) : IsWhite(image[x, y]), $"corner ({x}, {y}) is ({r}, {g}, {b}), not background");
        }
    }

    [ChromiumTheory]
    [InlineData("opencollar_kneel.bvh", "front")]
    [InlineData("threejs_pirouette.bvh", "three-quarter")]
    public void Html_PausedFrame_DrawsJointsWhereFitTakeProjectsThem(string file, string view)
    {
        BvhData data = BvhParser.ParseFile(TestPaths.DataFile(file));
        int frame = data.FrameCount / 3;
        var options = new HtmlRenderOptions { Width = 800, Height = 800, Margin = 40, View = TestViews.Named(view) };
        string html = HtmlAnimationWriter.WriteToString(data, options);
        var camera = SkeletonView.FitTake(data, options.View, options.Width, options.Height, options.Margin);
        (double X, double Y)[] projected = Project(data, frame, camera);

        string name = $"{nameof(Html_PausedFrame_DrawsJointsWhereFitTakeProjectsThem)}_{Path.GetFileNameWithoutExtension(file)}_{view}";
        PngImage image = WithTempDir(dir =>
        {
            string htmlPath = Path.Combine(dir, "take.html");
            File.WriteAllText(htmlPath, html, new UTF8Encoding(encoderShouldEmitUTF8Identifier: false));
            return Shoot(name, Chromium.FileUrl(htmlPath, $"frame={frame}"), 800 + MaxCanvasOffset, 800 + MaxCanvasOffset, virtualTimeBudgetMs: 1000);
        });

        // Where is the canvas in the page? The translation that puts the most joints on ink.
        (int dx, int dy, int score) = FindCanvasOffset(image, data, projected);
        (int drawn, int total, List<string> missing) = CountDrawnJoints(image, data, projected, dx, dy);
        output.WriteLine($"{file} #frame={frame}, {view} view: canvas found at ({dx}, {dy}) (joints exactly on ink there: {score}); {drawn} of {total} joints have ink within {JointRadius} px");
        if (missing.Count > 0)
        {
            output.WriteLine("  not found: " + string.Join(", ", missing));
        }

        Assert.True(total > 10, $"only {total} joints in {file}");
        Assert.True(drawn >= RequiredShare * total, $"{drawn} of {total} joints drawn where projected (canvas at {dx}, {dy}); missing {string.Join(", ", missing)}");

        // The canvas corners are background (the grid is light grey at most).
        foreach ((int x, int y) in new[] { (dx + 2, dy + 2), (dx + 797, dy + 2) })
        {
            Assert.False(IsInk(image[x, y]), $"canvas corner ({x}, {y}) is ink");
        }
    }

    [ChromiumFact]
    public void Html_FrameHash_StartsPausedThereAndViewerProjectsLikeTheLibrary()
    {
        BvhData data = BvhParser.ParseFile(TestPaths.DataFile("opencollar_kneel.bvh"));
        int frame = 30;
        var options = new HtmlRenderOptions { View = SkeletonView.FromPreset(SkeletonViewPreset.ThreeQuarter) };
        string html = HtmlAnimationWriter.WriteToString(data, options);

        // A script after the page's own writes window.bvhViewer.project(i) of every node into the DOM.
        const string Probe = """
            <script>
            (function () {
              var v = window.bvhViewer, out = [];
              for (var i = 0; i < v.nodeCount; i++) { var p = v.project(i); out.push(p[0].toFixed(3) + ' ' + p[1].toFixed(3)); }
              document.body.dataset.projected = out.join(';');
            })();
            </script>
            </body>
            """;
        int end = html.LastIndexOf("</body>", StringComparison.Ordinal);
        Assert.True(end > 0, "the page has no </body>");
        string probed = string.Concat(html.AsSpan(0, end), Probe, html.AsSpan(end + "</body>".Length));

        string dom = WithTempDir(dir =>
        {
            string htmlPath = Path.Combine(dir, "take.html");
            File.WriteAllText(htmlPath, probed, new UTF8Encoding(encoderShouldEmitUTF8Identifier: false));
            return Chromium.DumpDom(Chromium.FileUrl(htmlPath, $"frame={frame}"), virtualTimeBudgetMs: 2000);
        });

        Dictionary<string, string> body = BodyAttributes(dom);
        output.WriteLine($"#frame={frame}: <body> data-frame={body.GetValueOrDefault("data-frame")} data-ready={body.GetValueOrDefault("data-ready")}");
        Assert.Equal("1", body.GetValueOrDefault("data-ready"));
        Assert.Equal(frame.ToString(CultureInfo.InvariantCulture), body.GetValueOrDefault("data-frame"));

        var camera = SkeletonView.FitTake(data, options.View, options.Width, options.Height, options.Margin);
        (double X, double Y)[] expected = Project(data, frame, camera);
        string[] pairs = body.GetValueOrDefault("data-projected", string.Empty).Split(';');
        Assert.Equal(expected.Length, pairs.Length);
        double worst = 0.0;
        for (int i = 0; i < pairs.Length; i++)
        {
            string[] xy = pairs[i].Split(' ');
            double x = double.Parse(xy[0], CultureInfo.InvariantCulture);
            double y = double.Parse(xy[1], CultureInfo.InvariantCulture);
            worst = Math.Max(worst, Math.Max(Math.Abs(x - expected[i].X), Math.Abs(y - expected[i].Y)));
        }

        output.WriteLine($"window.bvhViewer.project(i) vs SkeletonView.FitTake(...).Project: worst difference {worst:F4} px over {pairs.Length} nodes");
        Assert.True(worst < 0.5, $"the page projects up to {worst:F3} px away from the library");
    }

    [ChromiumTheory]
    [InlineData(900, 800, false)]
    [InlineData(1200, 1000, true)]
    [InlineData(500, 700, false)]
    public void Html_WindowSize_CanvasAndControlsFitTheWindow(int windowWidth, int windowHeight, bool roomForFullSize)
    {
        BvhData data = BvhParser.ParseFile(TestPaths.DataFile("opencollar_kneel.bvh"));
        string html = HtmlAnimationWriter.WriteToString(data, new HtmlRenderOptions { Width = 800, Height = 800 });

        // A script after the page's own writes where the canvas and the controls ended up, in CSS pixels.
        const string Probe = """
            <script>
            (function () {
              function box(id) { var r = document.getElementById(id).getBoundingClientRect(); return [r.left, r.top, r.right, r.bottom].map(function (v) { return v.toFixed(1); }).join(' '); }
              document.body.dataset.window = window.innerWidth + ' ' + window.innerHeight;
              document.body.dataset.canvas = box('view');
              document.body.dataset.bar = box('bar');
              document.body.dataset.play = box('play');
            })();
            </script>
            </body>
            """;
        int end = html.LastIndexOf("</body>", StringComparison.Ordinal);
        string probed = string.Concat(html.AsSpan(0, end), Probe, html.AsSpan(end + "</body>".Length));
        string dom = WithTempDir(dir =>
        {
            string htmlPath = Path.Combine(dir, "take.html");
            File.WriteAllText(htmlPath, probed, new UTF8Encoding(encoderShouldEmitUTF8Identifier: false));
            return Chromium.DumpDom(Chromium.FileUrl(htmlPath, "frame=0"), virtualTimeBudgetMs: 1000, windowWidth, windowHeight);
        });

        Dictionary<string, string> body = BodyAttributes(dom);
        double[] Box(string name) => [.. body.GetValueOrDefault("data-" + name, "").Split(' ', StringSplitOptions.RemoveEmptyEntries).Select(v => double.Parse(v, CultureInfo.InvariantCulture))];
        double[] window = Box("window"), canvas = Box("canvas"), bar = Box("bar"), play = Box("play");
        output.WriteLine($"window {windowWidth}x{windowHeight} (inner {string.Join('x', window)}): canvas {string.Join(' ', canvas)}, bar {string.Join(' ', bar)}, play button {string.Join(' ', play)}");
        Assert.Equal(2, window.Length);
        Assert.True(canvas.Length == 4 && bar.Length == 4 && play.Length == 4, "the probe found no layout");
        double width = canvas[2] - canvas[0], height = canvas[3] - canvas[1];
        Assert.True(bar[3] <= window[1] + 0.5, $"the controls end at {bar[3]} px, below the window's {window[1]} px");
        Assert.True(play[3] <= window[1] && play[2] <= window[0], "the play button is outside the window");
        Assert.True(canvas[2] <= window[0] + 0.5, $"the canvas ends at {canvas[2]} px, right of the window's {window[0]} px");
        Assert.True(Math.Abs(width - height) <= 1.0, $"the 800x800 canvas shows as {width}x{height}: its shape changed");
        if (roomForFullSize)
        {
            Assert.Equal(800.0, width, 0.5);
        }
        else
        {
            Assert.True(width < 800.0, $"the canvas kept {width} px in a {windowWidth}x{windowHeight} window");
        }
    }

    [ChromiumFact]
    public void Html_Play_AdvancesFrames()
    {
        BvhData data = BvhParser.ParseFile(TestPaths.DataFile("threejs_pirouette.bvh"));
        string html = HtmlAnimationWriter.WriteToString(data, new HtmlRenderOptions());
        string dom = WithTempDir(dir =>
        {
            string htmlPath = Path.Combine(dir, "take.html");
            File.WriteAllText(htmlPath, html, new UTF8Encoding(encoderShouldEmitUTF8Identifier: false));
            return Chromium.DumpDom(Chromium.FileUrl(htmlPath, "play"), virtualTimeBudgetMs: 3000);
        });

        Dictionary<string, string> body = BodyAttributes(dom);
        string frameText = body.GetValueOrDefault("data-frame", "(none)");
        output.WriteLine($"#play after 3000 virtual ms: <body> data-frame={frameText} data-ready={body.GetValueOrDefault("data-ready")} ({data.FrameCount} frames at {data.FrameTime:F4} s)");
        Assert.Equal("1", body.GetValueOrDefault("data-ready"));
        Assert.True(int.TryParse(frameText, NumberStyles.None, CultureInfo.InvariantCulture, out int shown), $"data-frame is '{frameText}'");
        Assert.InRange(shown, 1, data.FrameCount - 1);
    }

    private PngImage Shoot(string name, string url, int width, int height, int? virtualTimeBudgetMs = null)
    {
        Directory.CreateDirectory(ScreenshotDir);
        string png = Path.Combine(ScreenshotDir, name + ".png");
        Chromium.Screenshot(url, png, width, height, virtualTimeBudgetMs);
        output.WriteLine($"screenshot: {png} (folder {ScreenshotDir})");
        return PngImage.Load(png);
    }

    private static T WithTempDir<T>(Func<string, T> body)
    {
        string dir = Directory.CreateTempSubdirectory("bvhanimator-browser-").FullName;
        try
        {
            return body(dir);
        }
        finally
        {
            Directory.Delete(dir, recursive: true);
        }
    }

    /// <summary>Every node's image position at <paramref name="frame"/>, by <see cref="BvhJoint.Index"/>.</summary>
    private static (double X, double Y)[] Project(BvhData data, int frame, SkeletonView camera)
    {
        var kinematics = new ForwardKinematics(data.Skeleton);
        var positions = new Vector3d[kinematics.NodeCount];
        kinematics.ComputePositions(data.GetFrame(frame), positions);
        var projected = new (double X, double Y)[positions.Length];
        for (int i = 0; i < positions.Length; i++)
        {
            projected[i] = camera.Project(positions[i]);
        }

        return projected;
    }

    private static (int Drawn, int Total, List<string> Missing) CountDrawnJoints(PngImage image, BvhData data, (double X, double Y)[] projected, int dx, int dy)
    {
        int drawn = 0, total = 0;
        var missing = new List<string>();
        foreach (BvhJoint joint in data.Skeleton.Joints)
        {
            if (joint.IsEndSite)
            {
                continue;
            }

            total++;
            (double x, double y) = projected[joint.Index];
            if (HasInkNear(image, (int)Math.Round(x) + dx, (int)Math.Round(y) + dy, JointRadius))
            {
                drawn++;
            }
            else
            {
                missing.Add($"{joint.Name} at ({x + dx:F1}, {y + dy:F1})");
            }
        }

        return (drawn, total, missing);
    }

    /// <summary>The translation, 0 to <see cref="MaxCanvasOffset"/> each way, that puts the most joints exactly on ink; the smallest on ties.</summary>
    private static (int Dx, int Dy, int Score) FindCanvasOffset(PngImage image, BvhData data, (double X, double Y)[] projected)
    {
        var points = new List<(int X, int Y)>();
        foreach (BvhJoint joint in data.Skeleton.Joints)
        {
            if (!joint.IsEndSite)
            {
                points.Add(((int)Math.Round(projected[joint.Index].X), (int)Math.Round(projected[joint.Index].Y)));
            }
        }

        (int Dx, int Dy, int Score) best = (0, 0, -1);
        for (int sum = 0; sum <= 2 * MaxCanvasOffset; sum++)
        {
            for (int dx = Math.Max(0, sum - MaxCanvasOffset); dx <= Math.Min(sum, MaxCanvasOffset); dx++)
            {
                int dy = sum - dx;
                int score = 0;
                foreach ((int x, int y) in points)
                {
                    if (image.Contains(x + dx, y + dy) && IsInk(image[x + dx, y + dy]))
                    {
                        score++;
                    }
                }

                if (score > best.Score)
                {
                    best = (dx, dy, score);
                }
            }
        }

        return best;
    }

    private static (int Checked, int Ink, (int X, int Y)? FirstInk) CountInkFarFromSkeleton(PngImage image, BvhData data, (double X, double Y)[] projected)
    {
        var bones = new List<(double Ax, double Ay, double Bx, double By)>();
        foreach (BvhJoint joint in data.Skeleton.Joints)
        {
            if (joint.Parent is { } parent)
            {
                bones.Add((projected[parent.Index].X, projected[parent.Index].Y, projected[joint.Index].X, projected[joint.Index].Y));
            }
        }

        int checkedPixels = 0, ink = 0;
        (int X, int Y)? first = null;
        for (int y = 0; y < image.Height; y++)
        {
            for (int x = 0; x < image.Width; x++)
            {
                if (!IsFar(x, y, projected, bones))
                {
                    continue;
                }

                checkedPixels++;
                if (IsInk(image[x, y]))
                {
                    ink++;
                    first ??= (x, y);
                }
            }
        }

        return (checkedPixels, ink, first);
    }

    private static bool IsFar(int x, int y, (double X, double Y)[] joints, List<(double Ax, double Ay, double Bx, double By)> bones)
    {
        foreach ((double jx, double jy) in joints)
        {
            if (((x - jx) * (x - jx)) + ((y - jy) * (y - jy)) <= FarFromJoint * FarFromJoint)
            {
                return false;
            }
        }

        foreach ((double ax, double ay, double bx, double by) in bones)
        {
            double vx = bx - ax, vy = by - ay;
            double length2 = (vx * vx) + (vy * vy);
            double t = length2 > 0.0 ? Math.Clamp((((x - ax) * vx) + ((y - ay) * vy)) / length2, 0.0, 1.0) : 0.0;
            double ex = x - (ax + (t * vx)), ey = y - (ay + (t * vy));
            if ((ex * ex) + (ey * ey) <= FarFromBone * FarFromBone)
            {
                return false;
            }
        }

        return true;
    }

    private static bool HasInkNear(PngImage image, int cx, int cy, int radius)
    {
        for (int y = cy - radius; y <= cy + radius; y++)
        {
            for (int x = cx - radius; x <= cx + radius; x++)
            {
                if (((x - cx) * (x - cx)) + ((y - cy) * (y - cy)) <= radius * radius && image.Contains(x, y) && IsInk(image[x, y]))
                {
                    return true;
                }
            }
        }

        return false;
    }

    private static (int X, int Y)[] Corners(PngImage image)
    {
        int r = image.Width - 1, b = image.Height - 1;
        return [(0, 0), (3, 3), (r, 0), (r - 3, 3), (0, b), (3, b - 3), (r, b), (r - 3, b - 3)];
    }

    private static bool IsInk((byte R, byte G, byte B, byte A) p) => Math.Min(p.R, Math.Min(p.G, p.B)) < InkThreshold;

    private static bool IsWhite((byte R, byte G, byte B, byte A) p) => p.R >= WhiteThreshold && p.G >= WhiteThreshold && p.B >= WhiteThreshold;

    /// <summary>The attributes of the dumped DOM's &lt;body&gt; tag.</summary>
    private static Dictionary<string, string> BodyAttributes(string dom)
    {
        Match tag = BodyTag().Match(dom);
        Assert.True(tag.Success, "no <body> in the dumped DOM:\n" + dom[..Math.Min(dom.Length, 2000)]);
        var attributes = new Dictionary<string, string>(StringComparer.Ordinal);
        foreach (Match attribute in Attribute().Matches(tag.Groups[1].Value))
        {
            attributes[attribute.Groups[1].Value] = System.Net.WebUtility.HtmlDecode(attribute.Groups[2].Value);
        }

        return attributes;
    }

    [GeneratedRegex("<body([^>]*)>", RegexOptions.IgnoreCase)]
    private static partial Regex BodyTag();

    [GeneratedRegex("([a-zA-Z_:][-a-zA-Z0-9_:.]*)=\"([^\"]*)\"")]
    private static partial Regex Attribute();
}
