using System.Globalization;
using System.Text;
using BvhAnimator.Internal;
using BvhAnimator.IO;

namespace BvhAnimator.Rendering;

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
/// <c>head end-site</c> with a <c>data-end-site</c> attribute instead of <c>data-joint</c>. The HTML player
/// (<see cref="HtmlAnimationWriter"/>) picks its head the same way.
/// </para>
/// <para>
/// Numbers are written with two decimals in the invariant culture, whatever the current culture;
/// names are escaped for XML (characters XML cannot hold become U+FFFD). Elements carry classes for
/// styling and tests: <c>background</c>, <c>grid</c>, <c>skeleton</c>, <c>bone</c> (with
/// <c>data-bone</c>, the child's name), <c>joint</c>, <c>head</c>, <c>labels</c> and <c>label</c>
/// (with <c>data-label</c>).
/// </para>
/// </remarks>
public static partial class SvgRenderer
{
    private static readonly UTF8Encoding s_utf8 = new(encoderShouldEmitUTF8Identifier: false);
    private static readonly SvgRenderOptions s_defaultOptions = new();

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

    /// <summary>Writes frame <paramref name="frame"/> of <paramref name="data"/> to <paramref name="destination"/> as a UTF-8 SVG document (no byte order mark), then flushes the stream.</summary>
    /// <param name="data">The take.</param>
    /// <param name="frame">The 0-based frame index.</param>
    /// <param name="destination">A writable stream, written from its current position; it is left open.</param>
    /// <param name="options">What to draw and how large; the defaults when <see langword="null"/>.</param>
    /// <exception cref="ArgumentNullException"><paramref name="data"/> or <paramref name="destination"/> is null.</exception>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="frame"/> is not in <c>[0, FrameCount)</c>.</exception>
    /// <exception cref="ArgumentException">The options are invalid (see <see cref="FrameView"/>) or the stream is not writable; nothing has been written then.</exception>
    public static void Write(BvhData data, int frame, Stream destination, SvgRenderOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(data);
        ArgumentNullException.ThrowIfNull(destination);
        if (!destination.CanWrite)
        {
            throw new ArgumentException("The stream is not writable.", nameof(destination));
        }

        Scene scene = Prepare(data, frame, options ?? s_defaultOptions);
        WriteUtf8(scene, destination);
        destination.Flush();
    }

    /// <summary>Writes frame <paramref name="frame"/> of <paramref name="data"/> to <paramref name="destination"/> as SVG text.</summary>
    /// <param name="data">The take.</param>
    /// <param name="frame">The 0-based frame index.</param>
    /// <param name="destination">Where the text goes; it is left open and not flushed. Its XML declaration says UTF-8 whatever the writer's encoding.</param>
    /// <param name="options">What to draw and how large; the defaults when <see langword="null"/>.</param>
    /// <exception cref="ArgumentNullException"><paramref name="data"/> or <paramref name="destination"/> is null.</exception>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="frame"/> is not in <c>[0, FrameCount)</c>.</exception>
    /// <exception cref="ArgumentException">The options are invalid (see <see cref="FrameView"/>); nothing has been written then.</exception>
    public static void Write(BvhData data, int frame, TextWriter destination, SvgRenderOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(data);
        ArgumentNullException.ThrowIfNull(destination);
        WriteScene(Prepare(data, frame, options ?? s_defaultOptions), destination);
    }

    /// <summary>Writes frame <paramref name="frame"/> of <paramref name="data"/> to a UTF-8 SVG file, atomically: to a temporary file in the same folder that then replaces <paramref name="path"/> in one rename, as every file the library writes by path.</summary>
    /// <param name="data">The take.</param>
    /// <param name="frame">The 0-based frame index.</param>
    /// <param name="path">The file's path; an existing file is replaced. Its folder must exist.</param>
    /// <param name="options">What to draw and how large; the defaults when <see langword="null"/>.</param>
    /// <exception cref="ArgumentNullException"><paramref name="data"/> or <paramref name="path"/> is null.</exception>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="frame"/> is not in <c>[0, FrameCount)</c>.</exception>
    /// <exception cref="ArgumentException">The path is empty or the options are invalid; nothing has been written then.</exception>
    /// <exception cref="IOException">The file cannot be written or replaced.</exception>
    /// <exception cref="UnauthorizedAccessException">The file, or for a new file its folder, may not be written.</exception>
    public static void WriteFile(BvhData data, int frame, string path, SvgRenderOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(data);
        ArgumentException.ThrowIfNullOrEmpty(path);
        Scene scene = Prepare(data, frame, options ?? s_defaultOptions);
        using var output = SafeFileOutput.Open(path);
        WriteUtf8(scene, output.Stream);
        output.Commit(flushToDisk: true);
    }

    /// <summary>Frame <paramref name="frame"/> of <paramref name="data"/> as SVG text.</summary>
    /// <param name="data">The take.</param>
    /// <param name="frame">The 0-based frame index.</param>
    /// <param name="options">What to draw and how large; the defaults when <see langword="null"/>.</param>
    /// <returns>The SVG document.</returns>
    /// <exception cref="ArgumentNullException"><paramref name="data"/> is null.</exception>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="frame"/> is not in <c>[0, FrameCount)</c>.</exception>
    /// <exception cref="ArgumentException">The options are invalid (see <see cref="FrameView"/>).</exception>
    public static string WriteToString(BvhData data, int frame, SvgRenderOptions? options = null)
    {
        using var writer = new StringWriter(CultureInfo.InvariantCulture);
        Write(data, frame, writer, options);
        return writer.ToString();
    }

    private static void WriteUtf8(Scene scene, Stream destination)
    {
        using var writer = new StreamWriter(destination, s_utf8, bufferSize: 1 << 16, leaveOpen: true);
        WriteScene(scene, writer);
    }

    /// <summary>Everything the drawing needs, computed (and every argument checked) before anything is written.</summary>
    private static Scene Prepare(BvhData data, int frame, SvgRenderOptions options)
    {
        options.Validate();
        if ((uint)frame >= (uint)data.FrameCount)
        {
            throw new ArgumentOutOfRangeException(nameof(frame), frame, $"The frame index must be in [0, {data.FrameCount}).");
        }

        var kinematics = new ForwardKinematics(data.Skeleton, options.TranslationMode);
        (Vector3d min, Vector3d max, bool any) bounds = TakeBounds.Measure(data, kinematics, TakeBounds.SampleStride(data));
        SkeletonView view = options.View.FitBounds(bounds, options.Width, options.Height, options.Margin);
        int head = SkeletonHead.Find(data, kinematics);
        var positions = new Vector3d[kinematics.NodeCount];
        TakeBounds.ComputePositions(data, kinematics, frame, positions);

        (Vector3d min, Vector3d max, bool any) = bounds;
        double heightPixels = any ? (max.Y - min.Y) * view.Scale : 0.0;
        double boneWidth = BoneWidthPerHeight * heightPixels;
        boneWidth = double.IsFinite(boneWidth) ? Math.Clamp(boneWidth, MinBoneWidth, MaxBoneWidth) : MinBoneWidth;
        List<FloorGrid.Segment> grid = options.Grid && any ? FloorGrid.Lines(min, max, view) : [];
        return new Scene(data, frame, options, view, positions, head, boneWidth, grid);
    }

    private sealed record Scene(
        BvhData Data,
        int Frame,
        SvgRenderOptions Options,
        SkeletonView View,
        Vector3d[] Positions,
        int Head,
        double BoneWidth,
        List<FloorGrid.Segment> Grid);
}
