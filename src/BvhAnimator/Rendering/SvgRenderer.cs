using System.Globalization;
using System.Text;
using System.Xml;
using BvhAnimator.Internal;

namespace BvhAnimator.Rendering;

/// <summary>What <see cref="SvgRenderer"/> draws, and how large.</summary>
/// <remarks>Sizes are in pixels. The image is framed on the whole take, so every frame of a take uses the same camera.</remarks>
public sealed class SvgRenderOptions : SkeletonRenderOptions
{
    /// <summary>Whether to draw a ground grid on the floor (the lowest height over the take); on by default.</summary>
    public bool Grid { get; init; } = true;

    /// <summary>Whether to write each joint's name as small text beside it; off by default.</summary>
    public bool Labels { get; init; }
}

/// <summary>Draws one frame of a BVH take as an SVG image: a ground grid, the bones, and a circle per joint.</summary>
/// <remarks>
/// <para>
/// The camera is orthographic (<see cref="SkeletonView"/>) and framed on the whole take
/// (<see cref="FrameView"/>), so a joint at world position <c>p</c> is drawn at
/// <c>FrameView(data, options).Project(p)</c>: pixels from the top-left corner, x to the right, y down.
/// </para>
/// <para>
/// The document: a white background; a grid of thin light-grey lines on the plane
/// <c>y = lowest y over the take</c>, spaced a round number of world units (1, 2 or 5 times a power
/// of ten) and covering the take's x/z extent with some margin, lines that project to a point
/// skipped and lines that project onto the same segment drawn once; a thick rounded line from every
/// node (End Sites included) to its parent; a circle at every joint that is not an End Site, with a
/// <c>data-joint</c> attribute and a <c>&lt;title&gt;</c> naming it; and a circle three times as large
/// for the head. Bones (at their midpoint) and joints are drawn far to near
/// (<see cref="SkeletonView.Depth"/>) so nearer parts cover farther ones; bones leaving the head are
/// drawn under the head circle. Everything sits in a group carrying <c>data-frame</c>.
/// </para>
/// <para>
/// The head is the first joint (not End Site) in HIERARCHY order whose name contains <c>head</c> in
/// any case; when there is none, the End Site highest in frame 0, drawn as an extra circle of class
/// <c>head end-site</c> with a <c>data-end-site</c> attribute instead of <c>data-joint</c>.
/// </para>
/// <para>
/// Numbers are written with two decimals in the invariant culture, whatever the current culture;
/// names are escaped for XML (characters XML cannot hold become U+FFFD). Elements carry classes for
/// styling and tests: <c>background</c>, <c>grid</c>, <c>skeleton</c>, <c>bone</c> (with
/// <c>data-bone</c>, the child's name), <c>joint</c>, <c>head</c>, <c>labels</c> and <c>label</c>
/// (with <c>data-label</c>).
/// </para>
/// </remarks>
public static class SvgRenderer
{
    private const string BackgroundColor = "#ffffff";
    private const string GridColor = "#d5d9de";
    private const string BoneColor = "#36475a";
    private const string JointColor = "#f0932b";
    private const string HeadColor = "#f6b26b";
    private const string OutlineColor = "#ffffff";
    private const string LabelColor = "#22313f";
    private const double GridStrokeWidth = 1.0;
    private const double BoneWidthPerHeight = 0.018;
    private const double MinBoneWidth = 3.0;
    private const double MaxBoneWidth = 14.0;
    private const double JointRadiusPerBoneWidth = 0.75;
    private const double HeadRadiusPerJointRadius = 3.0;
    private const double JointOutlineWidth = 1.0;
    private const double LabelFontSize = 11.0;
    private const double GridDivisions = 8.0;
    private const double GridMarginSteps = 1.5;
    private const int MaxGridLinesPerAxis = 1000;
    private const double MinGridLinePixels = 0.5;

    private static readonly UTF8Encoding s_utf8 = new(encoderShouldEmitUTF8Identifier: false);

    /// <summary>The camera the renderer draws with: <paramref name="options"/>' view direction framed on the whole take.</summary>
    /// <param name="data">The take.</param>
    /// <param name="options">The image size, margin, view direction and translation mode.</param>
    /// <returns><c>SkeletonView.FitTake(data, options.View, options.Width, options.Height, options.Margin, options.TranslationMode)</c>.</returns>
    /// <exception cref="ArgumentException">The size or margin is not finite, the size is not positive, or the margins leave no room.</exception>
    public static SkeletonView FrameView(BvhData data, SvgRenderOptions options)
    {
        ArgumentNullException.ThrowIfNull(data);
        ArgumentNullException.ThrowIfNull(options);
        options.Validate();
        return SkeletonView.FitTake(data, options.View, options.Width, options.Height, options.Margin, options.TranslationMode);
    }

    /// <summary>Writes frame <paramref name="frame"/> of <paramref name="data"/> to <paramref name="output"/> as a UTF-8 SVG document (no byte order mark).</summary>
    /// <param name="data">The take.</param>
    /// <param name="frame">The 0-based frame index.</param>
    /// <param name="options">What to draw and how large.</param>
    /// <param name="output">A writable stream; it is left open.</param>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="frame"/> is not in <c>[0, FrameCount)</c>.</exception>
    /// <exception cref="ArgumentException">The options are invalid (see <see cref="FrameView"/>) or the stream is not writable.</exception>
    public static void Render(BvhData data, int frame, SvgRenderOptions options, Stream output)
    {
        ArgumentNullException.ThrowIfNull(data);
        ArgumentNullException.ThrowIfNull(options);
        ArgumentNullException.ThrowIfNull(output);
        if (!output.CanWrite)
        {
            throw new ArgumentException("The stream is not writable.", nameof(output));
        }

        Scene scene = Prepare(data, frame, options);
        using var writer = new StreamWriter(output, s_utf8, bufferSize: 1 << 16, leaveOpen: true);
        Write(scene, writer);
    }

    /// <summary>Renders frame <paramref name="frame"/> of <paramref name="data"/> as SVG text.</summary>
    /// <param name="data">The take.</param>
    /// <param name="frame">The 0-based frame index.</param>
    /// <param name="options">What to draw and how large; the defaults when <see langword="null"/>.</param>
    /// <returns>The SVG document.</returns>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="frame"/> is not in <c>[0, FrameCount)</c>.</exception>
    /// <exception cref="ArgumentException">The options are invalid (see <see cref="FrameView"/>).</exception>
    public static string RenderToString(BvhData data, int frame, SvgRenderOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(data);
        Scene scene = Prepare(data, frame, options ?? new SvgRenderOptions());
        using var writer = new StringWriter(CultureInfo.InvariantCulture);
        Write(scene, writer);
        return writer.ToString();
    }

    private static Scene Prepare(BvhData data, int frame, SvgRenderOptions options)
    {
        options.Validate();
        if ((uint)frame >= (uint)data.FrameCount)
        {
            throw new ArgumentOutOfRangeException(nameof(frame), frame, $"The frame index must be in [0, {data.FrameCount}).");
        }

        SkeletonView view = FrameView(data, options);
        var kinematics = new ForwardKinematics(data.Skeleton, options.TranslationMode);
        var positions = new Vector3d[kinematics.NodeCount];
        (Vector3d min, Vector3d max, bool any) = TakeBounds.Measure(data, kinematics, TakeBounds.SampleStride(data));
        int head = FindHead(data, kinematics, positions);
        TakeBounds.ComputePositions(data, kinematics, frame, positions);

        double heightPixels = any ? (max.Y - min.Y) * view.Scale : 0.0;
        double boneWidth = BoneWidthPerHeight * heightPixels;
        boneWidth = double.IsFinite(boneWidth) ? Math.Clamp(boneWidth, MinBoneWidth, MaxBoneWidth) : MinBoneWidth;
        List<Segment> grid = options.Grid && any ? GridLines(min, max, view) : [];
        return new Scene(data, frame, options, view, positions, head, boneWidth, grid);
    }

    /// <summary>The first non-End-Site joint named like "head", else the End Site highest in frame 0, else -1.</summary>
    private static int FindHead(BvhData data, ForwardKinematics kinematics, Vector3d[] positions)
    {
        foreach (BvhJoint joint in data.Joints)
        {
            if (!joint.IsEndSite && joint.Name.Contains("head", StringComparison.OrdinalIgnoreCase))
            {
                return joint.Index;
            }
        }

        TakeBounds.ComputePositions(data, kinematics, 0, positions);
        int best = -1;
        double bestY = double.NegativeInfinity;
        foreach (BvhJoint joint in data.Joints)
        {
            Vector3d p = positions[joint.Index];
            if (joint.IsEndSite && IsFinite(p) && p.Y > bestY)
            {
                best = joint.Index;
                bestY = p.Y;
            }
        }

        return best;
    }

    /// <summary>The projected grid on the floor plane, degenerate lines left out and coincident ones drawn once.</summary>
    private static List<Segment> GridLines(Vector3d min, Vector3d max, SkeletonView view)
    {
        var lines = new List<Segment>();
        double size = Math.Max(max.X - min.X, max.Z - min.Z);
        if (!(size > 0.0) || !double.IsFinite(size))
        {
            double height = max.Y - min.Y;
            size = height > 0.0 && double.IsFinite(height) ? height : 1.0;
        }

        double step = NiceStep(size / GridDivisions);
        double half = (size / 2.0) + (GridMarginSteps * step);
        Vector3d center = TakeBounds.Center(min, max);
        double centerX = center.X;
        double centerZ = center.Z;
        double firstX = Math.Ceiling((centerX - half) / step);
        double lastX = Math.Floor((centerX + half) / step);
        double firstZ = Math.Ceiling((centerZ - half) / step);
        double lastZ = Math.Floor((centerZ + half) / step);
        if (!double.IsFinite(step) || step <= 0.0
            || !(lastX - firstX < MaxGridLinesPerAxis) || !(lastZ - firstZ < MaxGridLinesPerAxis)
            || !(lastX > firstX) || !(lastZ > firstZ))
        {
            return lines;
        }

        double floor = min.Y;
        double x0 = firstX * step, x1 = lastX * step;
        double z0 = firstZ * step, z1 = lastZ * step;
        var seen = new HashSet<string>(StringComparer.Ordinal);
        for (double i = firstX; i <= lastX; i++)
        {
            AddGridLine(lines, seen, view, new Vector3d(i * step, floor, z0), new Vector3d(i * step, floor, z1));
        }

        for (double k = firstZ; k <= lastZ; k++)
        {
            AddGridLine(lines, seen, view, new Vector3d(x0, floor, k * step), new Vector3d(x1, floor, k * step));
        }

        return lines;
    }

    private static void AddGridLine(List<Segment> lines, HashSet<string> seen, SkeletonView view, Vector3d a, Vector3d b)
    {
        (double ax, double ay) = view.Project(a);
        (double bx, double by) = view.Project(b);
        if (!double.IsFinite(ax) || !double.IsFinite(ay) || !double.IsFinite(bx) || !double.IsFinite(by)
            || Math.Sqrt(((bx - ax) * (bx - ax)) + ((by - ay) * (by - ay))) < MinGridLinePixels)
        {
            return;
        }

        string first = Format(ax) + "," + Format(ay);
        string second = Format(bx) + "," + Format(by);
        string key = string.CompareOrdinal(first, second) <= 0 ? first + " " + second : second + " " + first;
        if (seen.Add(key))
        {
            lines.Add(new Segment(ax, ay, bx, by));
        }
    }

    /// <summary>1, 2 or 5 times a power of ten, near <paramref name="raw"/>.</summary>
    private static double NiceStep(double raw)
    {
        double power = Math.Pow(10.0, Math.Floor(Math.Log10(raw)));
        double fraction = raw / power;
        double nice = fraction < 1.5 ? 1.0 : fraction < 3.5 ? 2.0 : fraction < 7.5 ? 5.0 : 10.0;
        return nice * power;
    }

    private static void Write(Scene scene, TextWriter w)
    {
        SvgRenderOptions options = scene.Options;
        SkeletonView view = scene.View;
        IReadOnlyList<BvhJoint> joints = scene.Data.Joints;
        Vector3d[] positions = scene.Positions;
        double jointRadius = JointRadiusPerBoneWidth * scene.BoneWidth;
        double headRadius = HeadRadiusPerJointRadius * jointRadius;

        w.Write("<?xml version=\"1.0\" encoding=\"utf-8\"?>\n");
        w.Write("<svg xmlns=\"http://www.w3.org/2000/svg\"");
        WriteAttribute(w, "width", options.Width);
        WriteAttribute(w, "height", options.Height);
        w.Write(" viewBox=\"0 0 ");
        WriteNumber(w, options.Width);
        w.Write(' ');
        WriteNumber(w, options.Height);
        w.Write("\">\n");

        w.Write("  <g class=\"pose\" data-frame=\"");
        w.Write(scene.Frame.ToString(CultureInfo.InvariantCulture));
        w.Write("\">\n");

        w.Write("    <rect class=\"background\"");
        WriteAttribute(w, "x", 0.0);
        WriteAttribute(w, "y", 0.0);
        WriteAttribute(w, "width", options.Width);
        WriteAttribute(w, "height", options.Height);
        w.Write(" fill=\"" + BackgroundColor + "\"/>\n");

        if (options.Grid)
        {
            w.Write("    <g class=\"grid\" fill=\"none\" stroke=\"" + GridColor + "\"");
            WriteAttribute(w, "stroke-width", GridStrokeWidth);
            w.Write(">\n");
            foreach (Segment line in scene.Grid)
            {
                w.Write("      <line");
                WriteAttribute(w, "x1", line.X1);
                WriteAttribute(w, "y1", line.Y1);
                WriteAttribute(w, "x2", line.X2);
                WriteAttribute(w, "y2", line.Y2);
                w.Write("/>\n");
            }

            w.Write("    </g>\n");
        }

        w.Write("    <g class=\"skeleton\">\n");
        foreach (Item item in SortedItems(scene))
        {
            BvhJoint joint = joints[item.Index];
            (double x, double y) = view.Project(positions[item.Index]);
            if (item.Kind == ItemKind.Bone)
            {
                (double px, double py) = view.Project(positions[joint.Parent!.Index]);
                w.Write("      <line class=\"bone\"");
                WriteAttribute(w, "data-bone", joint.UniqueName);
                WriteAttribute(w, "x1", px);
                WriteAttribute(w, "y1", py);
                WriteAttribute(w, "x2", x);
                WriteAttribute(w, "y2", y);
                w.Write(" stroke=\"" + BoneColor + "\"");
                WriteAttribute(w, "stroke-width", scene.BoneWidth);
                w.Write(" stroke-linecap=\"round\"/>\n");
                continue;
            }

            bool isHead = item.Index == scene.Head;
            w.Write(joint.IsEndSite ? "      <circle class=\"head end-site\"" : isHead ? "      <circle class=\"joint head\"" : "      <circle class=\"joint\"");
            WriteAttribute(w, joint.IsEndSite ? "data-end-site" : "data-joint", joint.UniqueName);
            WriteAttribute(w, "cx", x);
            WriteAttribute(w, "cy", y);
            WriteAttribute(w, "r", isHead ? headRadius : jointRadius);
            w.Write(isHead ? " fill=\"" + HeadColor + "\"" : " fill=\"" + JointColor + "\"");
            w.Write(" stroke=\"" + OutlineColor + "\"");
            WriteAttribute(w, "stroke-width", JointOutlineWidth);
            w.Write("><title>");
            WriteEscaped(w, joint.UniqueName);
            w.Write("</title></circle>\n");
        }

        w.Write("    </g>\n");

        if (options.Labels)
        {
            w.Write("    <g class=\"labels\" font-family=\"sans-serif\"");
            WriteAttribute(w, "font-size", LabelFontSize);
            w.Write(" fill=\"" + LabelColor + "\">\n");
            foreach (BvhJoint joint in joints)
            {
                if ((joint.IsEndSite && joint.Index != scene.Head) || !IsFinite(positions[joint.Index]))
                {
                    continue;
                }

                (double x, double y) = view.Project(positions[joint.Index]);
                double r = joint.Index == scene.Head ? headRadius : jointRadius;
                w.Write("      <text class=\"label\"");
                WriteAttribute(w, "data-label", joint.UniqueName);
                WriteAttribute(w, "x", x + r + 2.0);
                WriteAttribute(w, "y", y - r - 2.0);
                w.Write('>');
                WriteEscaped(w, joint.UniqueName);
                w.Write("</text>\n");
            }

            w.Write("    </g>\n");
        }

        w.Write("  </g>\n</svg>\n");
    }

    /// <summary>
    /// Bones (at their midpoint's depth) and joint circles, farthest first; at equal depth bones before
    /// circles, then HIERARCHY order. Bones from the head to its children are drawn under the head circle.
    /// </summary>
    private static List<Item> SortedItems(Scene scene)
    {
        SkeletonView view = scene.View;
        Vector3d[] positions = scene.Positions;
        var items = new List<Item>(positions.Length * 2);
        foreach (BvhJoint joint in scene.Data.Joints)
        {
            Vector3d p = positions[joint.Index];
            if (!IsFinite(p))
            {
                continue;
            }

            if (joint.Parent is { } parent && IsFinite(positions[parent.Index]))
            {
                // A bone's depth is its midpoint's; bones out of the head go under the head circle.
                double depth = (view.Depth(p) + view.Depth(positions[parent.Index])) / 2.0;
                if (parent.Index == scene.Head)
                {
                    depth = Math.Max(depth, view.Depth(positions[parent.Index]));
                }

                items.Add(new Item(depth, ItemKind.Bone, joint.Index));
            }

            if (!joint.IsEndSite || joint.Index == scene.Head)
            {
                items.Add(new Item(view.Depth(p), ItemKind.Joint, joint.Index));
            }
        }

        items.Sort(static (a, b) =>
        {
            int byDepth = b.Depth.CompareTo(a.Depth);
            if (byDepth != 0)
            {
                return byDepth;
            }

            int byKind = a.Kind.CompareTo(b.Kind);
            return byKind != 0 ? byKind : a.Index.CompareTo(b.Index);
        });
        return items;
    }

    private static bool IsFinite(Vector3d p) => double.IsFinite(p.X) && double.IsFinite(p.Y) && double.IsFinite(p.Z);

    private static void WriteAttribute(TextWriter w, string name, double value)
    {
        w.Write(' ');
        w.Write(name);
        w.Write("=\"");
        WriteNumber(w, value);
        w.Write('"');
    }

    private static void WriteAttribute(TextWriter w, string name, string value)
    {
        w.Write(' ');
        w.Write(name);
        w.Write("=\"");
        WriteEscaped(w, value);
        w.Write('"');
    }

    /// <summary>Two decimals, invariant culture, no minus sign on a value that rounds to zero.</summary>
    private static void WriteNumber(TextWriter w, double value)
    {
        Span<char> buffer = stackalloc char[64];
        if (value.TryFormat(buffer, out int written, "F2", CultureInfo.InvariantCulture))
        {
            ReadOnlySpan<char> text = buffer[..written];
            w.Write(text is "-0.00" ? "0.00" : text);
            return;
        }

        w.Write(Format(value));
    }

    private static string Format(double value)
    {
        string text = value.ToString("F2", CultureInfo.InvariantCulture);
        return text == "-0.00" ? "0.00" : text;
    }

    /// <summary>Escapes text for an attribute value or element content; characters XML 1.0 cannot hold become U+FFFD.</summary>
    private static void WriteEscaped(TextWriter w, string text)
    {
        for (int i = 0; i < text.Length; i++)
        {
            char c = text[i];
            switch (c)
            {
                case '&':
                    w.Write("&amp;");
                    break;
                case '<':
                    w.Write("&lt;");
                    break;
                case '>':
                    w.Write("&gt;");
                    break;
                case '"':
                    w.Write("&quot;");
                    break;
                case '\'':
                    w.Write("&apos;");
                    break;
                case '\t':
                    w.Write("&#9;");
                    break;
                case '\n':
                    w.Write("&#10;");
                    break;
                case '\r':
                    w.Write("&#13;");
                    break;
                default:
                    if (char.IsHighSurrogate(c) && i + 1 < text.Length && char.IsLowSurrogate(text[i + 1]))
                    {
                        w.Write(c);
                        w.Write(text[++i]);
                    }
                    else
                    {
                        w.Write(XmlConvert.IsXmlChar(c) ? c : '\uFFFD');
                    }

                    break;
            }
        }
    }

    private enum ItemKind
    {
        Bone,
        Joint,
    }

    private readonly record struct Item(double Depth, ItemKind Kind, int Index);

    private readonly record struct Segment(double X1, double Y1, double X2, double Y2);

    private sealed record Scene(
        BvhData Data,
        int Frame,
        SvgRenderOptions Options,
        SkeletonView View,
        Vector3d[] Positions,
        int Head,
        double BoneWidth,
        List<Segment> Grid);
}
