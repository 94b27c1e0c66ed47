using System.Buffers;
using System.Buffers.Binary;
using System.Globalization;
using System.Net;
using System.Text;
using System.Text.Encodings.Web;
using System.Text.Json;
using BvhAnimator.Internal;
using BvhAnimator.IO;

namespace BvhAnimator.Rendering;

/// <summary>Writes one self-contained HTML page that plays a take on a canvas, with orbiting and a frame slider.</summary>
/// <remarks>
/// <para>
/// The page needs nothing else: its style and script (the library's resources
/// <c>Rendering/Assets/player.css</c> and <c>player.js</c>) are inline and it makes no network requests
/// (a Content-Security-Policy forbids them). Every node's world position in every frame is embedded in
/// <c>&lt;script type="application/octet-stream" id="bvh-data"&gt;</c> as base64 of little-endian
/// Int16 triples, frame after frame and node after node in <see cref="BvhJoint.Index"/> order. Each
/// coordinate is quantised against the take's bounding box,
/// <c>q = round((v - min) / (max - min) * 65535) - 32768</c> per axis, and restored as
/// <c>v = min + (q + 32768) / 65535 * (max - min)</c>: an error of at most half a step.
/// </para>
/// <para>
/// <c>&lt;script type="application/json" id="bvh-meta"&gt;</c> holds the rest: <c>names</c>,
/// <c>parents</c> (-1 for roots), <c>isEndSite</c>, <c>frameTime</c>, <c>frameCount</c>,
/// <c>nodeCount</c>, <c>bounds</c> (<c>min</c> and <c>max</c>, 3 numbers each: the box of every finite
/// coordinate, 0 on an axis without any), <c>head</c> (the node drawn with a head circle, chosen as
/// <see cref="SvgRenderer"/> does, or -1) and <c>view</c>: <c>yaw</c>, <c>pitch</c>, <c>width</c>,
/// <c>height</c>, and the <c>center</c> and <c>scale</c> of
/// <see cref="SkeletonView.FitTake(BvhData, SkeletonView, double, double, double, BvhTranslationMode)"/>,
/// so that at the initial camera the page draws each node where <see cref="SkeletonView.Project(Vector3d)"/> says.
/// </para>
/// <para>
/// The canvas sits at the page's top-left corner. For automated checks, the page reads <c>#frame=N</c>
/// (start paused at frame N) and <c>#play</c> (autoplay, the default) from the URL; keeps
/// <c>document.body.dataset.frame</c> at the frame shown and sets <c>document.body.dataset.ready</c> to
/// <c>"1"</c> once it has drawn; and exposes <c>window.bvhViewer</c> with <c>frame</c>,
/// <c>project(i)</c> (canvas pixels of node i), <c>nodeCount</c> and <c>names</c>. Playback falls back
/// from <c>requestAnimationFrame</c> to 16 ms timers when the page is hidden or frames do not come,
/// so it advances under headless Chromium's virtual time too.
/// </para>
/// </remarks>
public static class HtmlAnimationWriter
{
    /// <summary>The id of the element holding the base64 positions.</summary>
    internal const string DataElementId = "bvh-data";

    /// <summary>The id of the element holding the JSON description.</summary>
    internal const string MetaElementId = "bvh-meta";

    /// <summary>Quantisation steps per axis: 65535 intervals over the bounding box.</summary>
    internal const double QuantizationSteps = 65535.0;

    // Input bytes per base64 chunk: a multiple of 3, so chunks join without padding, and of 6, one node's values.
    private const int ChunkBytes = 6 * 8192;

    private static readonly UTF8Encoding s_utf8 = new(encoderShouldEmitUTF8Identifier: false);

    private static readonly HtmlRenderOptions s_defaultOptions = new();

    private static readonly JsonWriterOptions s_jsonOptions = new()
    {
        // The default encoder escapes <, >, &, quotes and everything outside ASCII, so "</script>" cannot appear.
        Encoder = JavaScriptEncoder.Default,
        Indented = false,
    };

    /// <summary>Writes the page for <paramref name="data"/> to <paramref name="destination"/> as UTF-8 (no byte-order mark), then flushes the stream.</summary>
    /// <param name="data">The take.</param>
    /// <param name="destination">A writable stream, written from its current position; it is left open.</param>
    /// <param name="options">The canvas size, margin, initial camera, translation mode and title; the defaults when <see langword="null"/>.</param>
    /// <exception cref="ArgumentNullException"><paramref name="data"/> or <paramref name="destination"/> is null.</exception>
    /// <exception cref="ArgumentOutOfRangeException">The size is under 1 pixel or not finite, or the margin is negative, not finite or half the size or more; nothing has been written then.</exception>
    /// <exception cref="ArgumentException">The stream is not writable.</exception>
    /// <exception cref="BvhOverflowException">A position, the bounding box or the take's duration overflows; nothing has been written then.</exception>
    public static void Write(BvhData data, Stream destination, HtmlRenderOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(data);
        ArgumentNullException.ThrowIfNull(destination);
        if (!destination.CanWrite)
        {
            throw new ArgumentException("The stream is not writable.", nameof(destination));
        }

        Page page = Prepare(data, options ?? s_defaultOptions);
        WriteUtf8(page, destination);
        destination.Flush();
    }

    /// <summary>Writes the page for <paramref name="data"/> to <paramref name="destination"/> as text.</summary>
    /// <param name="data">The take.</param>
    /// <param name="destination">Where the text goes; it is left open and not flushed. The page declares UTF-8 whatever the writer's encoding.</param>
    /// <param name="options">The canvas size, margin, initial camera, translation mode and title; the defaults when <see langword="null"/>.</param>
    /// <exception cref="ArgumentNullException"><paramref name="data"/> or <paramref name="destination"/> is null.</exception>
    /// <exception cref="ArgumentOutOfRangeException">The options are invalid (see <see cref="Write(BvhData, Stream, HtmlRenderOptions?)"/>); nothing has been written then.</exception>
    /// <exception cref="BvhOverflowException">A position, the bounding box or the take's duration overflows; nothing has been written then.</exception>
    public static void Write(BvhData data, TextWriter destination, HtmlRenderOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(data);
        ArgumentNullException.ThrowIfNull(destination);
        WritePage(Prepare(data, options ?? s_defaultOptions), destination);
    }

    /// <summary>Writes the page for <paramref name="data"/> to a UTF-8 file, atomically: to a temporary file in the same folder that then replaces <paramref name="path"/> in one rename, as every file the library writes by path.</summary>
    /// <param name="data">The take.</param>
    /// <param name="path">The file's path; an existing file is replaced. Its folder must exist.</param>
    /// <param name="options">The canvas size, margin, initial camera, translation mode and title; the defaults when <see langword="null"/>.</param>
    /// <exception cref="ArgumentNullException"><paramref name="data"/> or <paramref name="path"/> is null.</exception>
    /// <exception cref="ArgumentException">The path is empty or the options are invalid; nothing has been written then.</exception>
    /// <exception cref="BvhOverflowException">A position, the bounding box or the take's duration overflows; nothing has been written then.</exception>
    /// <exception cref="IOException">The file cannot be written or replaced.</exception>
    /// <exception cref="UnauthorizedAccessException">The file, or for a new file its folder, may not be written.</exception>
    public static void WriteFile(BvhData data, string path, HtmlRenderOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(data);
        ArgumentException.ThrowIfNullOrEmpty(path);
        Page page = Prepare(data, options ?? s_defaultOptions);
        using var output = SafeFileOutput.Open(path);
        WriteUtf8(page, output.Stream);
        output.Commit(flushToDisk: true);
    }

    /// <summary>The page for <paramref name="data"/> as a string.</summary>
    /// <param name="data">The take.</param>
    /// <param name="options">The layout; the defaults when <see langword="null"/>.</param>
    /// <returns>The HTML.</returns>
    /// <exception cref="ArgumentNullException"><paramref name="data"/> is null.</exception>
    /// <exception cref="ArgumentOutOfRangeException">The options are invalid (see <see cref="Write(BvhData, Stream, HtmlRenderOptions?)"/>).</exception>
    /// <exception cref="BvhOverflowException">A position, the bounding box or the take's duration overflows.</exception>
    public static string WriteToString(BvhData data, HtmlRenderOptions? options = null)
    {
        using var writer = new StringWriter(CultureInfo.InvariantCulture);
        Write(data, writer, options);
        return writer.ToString();
    }

    /// <summary>Quantises one coordinate against its axis's range, as the page stores it.</summary>
    /// <param name="value">The coordinate.</param>
    /// <param name="min">The axis minimum.</param>
    /// <param name="max">The axis maximum.</param>
    /// <returns>The stored value, -32768 to 32767; -32768 for a non-finite coordinate or an empty range.</returns>
    internal static short Quantize(double value, double min, double max)
    {
        double range = max - min;
        if (!(range > 0.0) || !double.IsFinite(value))
        {
            return short.MinValue;
        }

        double steps = Math.Round(((value - min) / range) * QuantizationSteps, MidpointRounding.AwayFromZero);
        return (short)((int)Math.Clamp(steps, 0.0, QuantizationSteps) - 32768);
    }

    /// <summary>Restores a quantised coordinate, as the page does.</summary>
    /// <param name="stored">The stored value.</param>
    /// <param name="min">The axis minimum.</param>
    /// <param name="max">The axis maximum.</param>
    /// <returns>The coordinate, within half a step of the original.</returns>
    internal static double Dequantize(short stored, double min, double max) =>
        min + ((stored + 32768) / QuantizationSteps * (max - min));

    /// <summary>Everything the page needs but the positions, computed (and every argument checked) before anything is written.</summary>
    private static Page Prepare(BvhData data, HtmlRenderOptions options)
    {
        options.Validate();
        if (!double.IsFinite(Math.Max(0, data.FrameCount - 1) * data.FrameTime))
        {
            throw new BvhOverflowException(data.SourceName, data.FrameCount - 1, null, "time"); // the page shows times
        }

        var kinematics = new ForwardKinematics(data.Skeleton, options.TranslationMode);
        (Vector3d min, Vector3d max) = Bounds(data, kinematics);
        var view = SkeletonView.FitTake(data, options.View, options.Width, options.Height, options.Margin, options.TranslationMode);
        string title = options.Title ?? DefaultTitle(data.SourceName);
        return new Page(data, kinematics, view, min, max, title, SkeletonHead.Find(data, kinematics));
    }

    private static void WriteUtf8(Page page, Stream destination)
    {
        using var writer = new StreamWriter(destination, s_utf8, bufferSize: 1 << 16, leaveOpen: true);
        WritePage(page, writer);
    }

    /// <summary>The player's page (<see cref="PlayerPage"/>) with this take's title, size, description and positions in its placeholders.</summary>
    private static void WritePage(Page page, TextWriter destination)
    {
        string encodedTitle = WebUtility.HtmlEncode(page.Title);
        foreach (PlayerPage.Part part in PlayerPage.Instance.Parts)
        {
            destination.Write(part.Text);
            switch (part.Then)
            {
                case PlayerPage.Slot.Title:
                    destination.Write(encodedTitle);
                    break;
                case PlayerPage.Slot.Width:
                    destination.Write(WholePixels(page.View.Width));
                    break;
                case PlayerPage.Slot.Height:
                    destination.Write(WholePixels(page.View.Height));
                    break;
                case PlayerPage.Slot.Meta:
                    destination.Write(Meta(page));
                    break;
                case PlayerPage.Slot.Data:
                    WritePositions(page, destination);
                    break;
            }
        }
    }

    private static string WholePixels(double size) => Math.Max(1, (int)Math.Round(size)).ToString(CultureInfo.InvariantCulture);

    private static string DefaultTitle(string sourceName)
    {
        string name = Path.GetFileName(sourceName);
        return name.Length > 0 ? name : "BVH animation";
    }

    /// <summary>The bounding box of every finite coordinate of every node in every frame; zero on an axis without any.</summary>
    private static (Vector3d Min, Vector3d Max) Bounds(BvhData data, ForwardKinematics kinematics)
    {
        (Vector3d min, Vector3d max, _) = TakeBounds.Measure(data, kinematics, stride: 1);
        static (double, double) OrZero(double lo, double hi) => lo <= hi ? (lo, hi) : (0.0, 0.0);
        (double minX, double maxX) = OrZero(min.X, max.X);
        (double minY, double maxY) = OrZero(min.Y, max.Y);
        (double minZ, double maxZ) = OrZero(min.Z, max.Z);
        return (new Vector3d(minX, minY, minZ), new Vector3d(maxX, maxY, maxZ));
    }

    private static void WritePositions(Page page, TextWriter destination)
    {
        BvhData data = page.Data;
        (Vector3d min, Vector3d max) = (page.Min, page.Max);
        byte[] chunk = new byte[ChunkBytes];
        char[] encoded = new char[ChunkBytes / 3 * 4];
        int filled = 0;

        void Flush()
        {
            if (!Convert.TryToBase64Chars(chunk.AsSpan(0, filled), encoded, out int written))
            {
                throw new InvalidOperationException("Base64 encoding stopped early.");
            }

            destination.Write(encoded, 0, written);
            filled = 0;
        }

        PositionFrames.Visit(data, page.Kinematics, 0, data.FrameCount, stride: 1, (_, positions) =>
        {
            foreach (Vector3d p in positions)
            {
                // ChunkBytes is a multiple of 6, so a node's three values never straddle two chunks.
                Span<byte> node = chunk.AsSpan(filled, 6);
                BinaryPrimitives.WriteInt16LittleEndian(node, Quantize(p.X, min.X, max.X));
                BinaryPrimitives.WriteInt16LittleEndian(node[2..], Quantize(p.Y, min.Y, max.Y));
                BinaryPrimitives.WriteInt16LittleEndian(node[4..], Quantize(p.Z, min.Z, max.Z));
                filled += 6;
                if (filled == ChunkBytes)
                {
                    Flush();
                }
            }
        });

        Flush();
    }

    private static string Meta(Page page)
    {
        var buffer = new ArrayBufferWriter<byte>();
        using (var json = new Utf8JsonWriter(buffer, s_jsonOptions))
        {
            BvhData data = page.Data;
            SkeletonView view = page.View;
            IReadOnlyList<BvhJoint> joints = data.Skeleton.Joints;
            json.WriteStartObject();
            json.WriteNumber("version", 1);
            json.WriteString("title", page.Title);
            json.WriteNumber("nodeCount", joints.Count);
            json.WriteNumber("frameCount", data.FrameCount);
            json.WriteNumber("frameTime", data.FrameTime);
            json.WriteStartArray("names");
            foreach (BvhJoint joint in joints)
            {
                json.WriteStringValue(joint.UniqueName);
            }

            json.WriteEndArray();
            json.WriteStartArray("parents");
            foreach (BvhJoint joint in joints)
            {
                json.WriteNumberValue(joint.Parent?.Index ?? -1);
            }

            json.WriteEndArray();
            json.WriteStartArray("isEndSite");
            foreach (BvhJoint joint in joints)
            {
                json.WriteBooleanValue(joint.IsEndSite);
            }

            json.WriteEndArray();
            json.WriteNumber("head", page.Head);
            json.WriteStartObject("bounds");
            WriteVector(json, "min", page.Min);
            WriteVector(json, "max", page.Max);
            json.WriteEndObject();
            json.WriteStartObject("view");
            json.WriteNumber("yaw", view.Yaw);
            json.WriteNumber("pitch", view.Pitch);
            json.WriteNumber("width", view.Width);
            json.WriteNumber("height", view.Height);
            WriteVector(json, "center", view.Center);
            json.WriteNumber("scale", view.Scale);
            WriteVector(json, "right", view.Right);
            WriteVector(json, "up", view.Up);
            json.WriteEndObject();
            json.WriteEndObject();
        }

        return s_utf8.GetString(buffer.WrittenSpan);
    }

    private static void WriteVector(Utf8JsonWriter json, string name, Vector3d v)
    {
        json.WriteStartArray(name);
        json.WriteNumberValue(v.X);
        json.WriteNumberValue(v.Y);
        json.WriteNumberValue(v.Z);
        json.WriteEndArray();
    }

    private sealed record Page(BvhData Data, ForwardKinematics Kinematics, SkeletonView View, Vector3d Min, Vector3d Max, string Title, int Head);
}
