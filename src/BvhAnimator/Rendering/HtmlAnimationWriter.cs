using System.Buffers;
using System.Buffers.Binary;
using System.Buffers.Text;
using System.Globalization;
using System.Net;
using System.Text;
using System.Text.Encodings.Web;
using System.Text.Json;
using BvhAnimator.Internal;

namespace BvhAnimator.Rendering;

/// <summary>How <see cref="HtmlAnimationWriter"/> lays out its page.</summary>
public sealed class HtmlRenderOptions : SkeletonRenderOptions
{
    /// <summary>The page title; the file name of <see cref="BvhData.SourceName"/> when <see langword="null"/>.</summary>
    public string? Title { get; init; }
}

/// <summary>Writes one self-contained HTML page that plays a take on a canvas, with orbiting and a frame slider.</summary>
/// <remarks>
/// <para>
/// The page needs nothing else: its style and script are inline and it makes no network requests (a
/// Content-Security-Policy forbids them). Every node's world position in every frame is embedded in
/// <c>&lt;script type="application/octet-stream" id="bvh-data"&gt;</c> as base64 of little-endian
/// Int16 triples, frame after frame and node after node in <see cref="BvhJoint.Index"/> order. Each
/// coordinate is quantised against the take's bounding box,
/// <c>q = round((v - min) / (max - min) * 65535) - 32768</c> per axis, and restored as
/// <c>v = min + (q + 32768) / 65535 * (max - min)</c>: an error of at most half a step.
/// </para>
/// <para>
/// <c>&lt;script type="application/json" id="bvh-meta"&gt;</c> holds the rest: <c>names</c>,
/// <c>parents</c> (-1 for roots), <c>isEndSite</c>, <c>frameTime</c>, <c>frameCount</c>,
/// <c>nodeCount</c>, <c>bounds</c> (<c>min</c> and <c>max</c>, 3 numbers each), <c>head</c> (the node
/// drawn with a head circle, or -1) and <c>view</c>: <c>yaw</c>, <c>pitch</c>, <c>width</c>,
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

    private static readonly JsonWriterOptions s_jsonOptions = new()
    {
        // The default encoder escapes <, >, &, quotes and everything outside ASCII.
        Encoder = JavaScriptEncoder.Default,
        Indented = false,
    };

    /// <summary>Writes the page for <paramref name="data"/> to <paramref name="output"/> as UTF-8 (no byte-order mark).</summary>
    /// <param name="data">The take.</param>
    /// <param name="options">The canvas size, margin, initial camera, translation mode and title.</param>
    /// <param name="output">Where the page goes; left open.</param>
    /// <exception cref="ArgumentOutOfRangeException">The size is under 1 pixel or not finite, or the margin is negative, not finite or half the size or more.</exception>
    public static void Write(BvhData data, HtmlRenderOptions options, Stream output)
    {
        ArgumentNullException.ThrowIfNull(data);
        ArgumentNullException.ThrowIfNull(options);
        ArgumentNullException.ThrowIfNull(output);
        options.Validate();
        try
        {
            BvhOverflowException.CheckTime(Math.Max(0, data.FrameCount - 1) * data.FrameTime, data.FrameCount - 1); // the page shows times
        }
        catch (BvhOverflowException e)
        {
            throw e.At(data.SourceName, data.FrameCount - 1);
        }

        var kinematics = new ForwardKinematics(data.Skeleton, options.TranslationMode);
        var positions = new Vector3d[kinematics.NodeCount];
        (Vector3d min, Vector3d max) = Bounds(data, kinematics);
        var view = SkeletonView.FitTake(data, options.View, options.Width, options.Height, options.Margin, options.TranslationMode);
        string title = options.Title ?? DefaultTitle(data.SourceName);

        WriteText(output, PageStart(title, options.Width, options.Height));
        WriteText(output, $"<script type=\"application/json\" id=\"{MetaElementId}\">");
        output.Write(Meta(data, view, min, max, title));
        WriteText(output, $"</script>\n<script type=\"application/octet-stream\" id=\"{DataElementId}\">");
        WritePositions(output, data, kinematics, positions, min, max);
        WriteText(output, "</script>\n<script>\n");
        WriteText(output, Script);
        WriteText(output, "</script>\n</body>\n</html>\n");
    }

    /// <summary>The page for <paramref name="data"/> as a string.</summary>
    /// <param name="data">The take.</param>
    /// <param name="options">The layout; the defaults when <see langword="null"/>.</param>
    /// <returns>The HTML.</returns>
    public static string WriteToString(BvhData data, HtmlRenderOptions? options = null)
    {
        using var buffer = new MemoryStream();
        Write(data, options ?? new HtmlRenderOptions(), buffer);
        return s_utf8.GetString(buffer.GetBuffer(), 0, (int)buffer.Length);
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

    private static void WritePositions(Stream output, BvhData data, ForwardKinematics kinematics, Vector3d[] positions, Vector3d min, Vector3d max)
    {
        byte[] chunk = new byte[ChunkBytes];
        byte[] encoded = new byte[Base64.GetMaxEncodedToUtf8Length(ChunkBytes)];
        int filled = 0;

        void Flush(bool final)
        {
            OperationStatus status = Base64.EncodeToUtf8(chunk.AsSpan(0, filled), encoded, out int consumed, out int written, isFinalBlock: final);
            if (status != OperationStatus.Done || consumed != filled)
            {
                throw new InvalidOperationException("Base64 encoding stopped early.");
            }

            output.Write(encoded, 0, written);
            filled = 0;
        }

        for (int frame = 0; frame < data.FrameCount; frame++)
        {
            TakeBounds.ComputePositions(data, kinematics, frame, positions);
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
                    Flush(final: false);
                }
            }
        }

        Flush(final: true);
    }

    private static byte[] Meta(BvhData data, SkeletonView view, Vector3d min, Vector3d max, string title)
    {
        var buffer = new ArrayBufferWriter<byte>();
        using (var json = new Utf8JsonWriter(buffer, s_jsonOptions))
        {
            IReadOnlyList<BvhJoint> joints = data.Joints;
            json.WriteStartObject();
            json.WriteNumber("version", 1);
            json.WriteString("title", title);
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
            json.WriteNumber("head", HeadIndex(joints));
            json.WriteStartObject("bounds");
            WriteVector(json, "min", min);
            WriteVector(json, "max", max);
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

        return buffer.WrittenSpan.ToArray();
    }

    private static void WriteVector(Utf8JsonWriter json, string name, Vector3d v)
    {
        json.WriteStartArray(name);
        json.WriteNumberValue(v.X);
        json.WriteNumberValue(v.Y);
        json.WriteNumberValue(v.Z);
        json.WriteEndArray();
    }

    /// <summary>The first joint, not an End Site, whose name contains "head" in any case; -1 when there is none.</summary>
    private static int HeadIndex(IReadOnlyList<BvhJoint> joints)
    {
        foreach (BvhJoint joint in joints)
        {
            if (!joint.IsEndSite && joint.Name.Contains("head", StringComparison.OrdinalIgnoreCase))
            {
                return joint.Index;
            }
        }

        return -1;
    }

    private static void WriteText(Stream output, string text) => output.Write(s_utf8.GetBytes(text));

    private static string PageStart(string title, double width, double height)
    {
        string w = Math.Max(1, (int)Math.Round(width)).ToString(CultureInfo.InvariantCulture);
        string h = Math.Max(1, (int)Math.Round(height)).ToString(CultureInfo.InvariantCulture);
        string encodedTitle = WebUtility.HtmlEncode(title);
        return $$"""
            <!DOCTYPE html>
            <html lang="en">
            <head>
            <meta charset="utf-8">
            <meta name="viewport" content="width=device-width, initial-scale=1">
            <meta http-equiv="Content-Security-Policy" content="default-src 'none'; script-src 'unsafe-inline'; style-src 'unsafe-inline'; img-src data: blob:">
            <meta name="generator" content="BvhAnimator">
            <title>{{encodedTitle}}</title>
            <style>
            html, body { margin: 0; padding: 0; background: #fff; color: #222; }
            body { font: 14px/1.4 system-ui, -apple-system, "Segoe UI", Roboto, "Helvetica Neue", Arial, sans-serif; }
            #stage { position: relative; width: {{w}}px; max-width: 100%; }
            #view { display: block; width: 100%; height: auto; background: #fff; cursor: grab; touch-action: none; user-select: none; }
            #view.dragging { cursor: grabbing; }
            #tip { position: absolute; display: none; pointer-events: none; padding: 2px 6px; border-radius: 3px; background: rgba(30, 30, 30, 0.85); color: #fff; font-size: 12px; white-space: nowrap; }
            #bar { display: flex; flex-wrap: wrap; align-items: center; gap: 8px 12px; box-sizing: border-box; width: {{w}}px; max-width: 100%; padding: 8px 10px; border-top: 1px solid #ddd; }
            #bar button, #bar select { font: inherit; }
            #play { min-width: 5.5em; }
            #slider { flex: 1 1 200px; min-width: 120px; }
            #readout { font-variant-numeric: tabular-nums; white-space: nowrap; }
            #about { box-sizing: border-box; width: {{w}}px; max-width: 100%; padding: 0 10px 10px; color: #666; font-size: 12px; }
            #about strong { color: #222; font-weight: 600; }
            </style>
            </head>
            <body>
            <div id="stage"><canvas id="view" width="{{w}}" height="{{h}}" aria-label="Animated skeleton"></canvas><div id="tip"></div></div>
            <div id="bar">
            <button type="button" id="play">Pause</button>
            <input type="range" id="slider" min="0" max="0" step="1" value="0" aria-label="Frame">
            <label>Speed <select id="speed"><option value="0.25">0.25&#215;</option><option value="0.5">0.5&#215;</option><option value="1" selected>1&#215;</option><option value="2">2&#215;</option><option value="4">4&#215;</option></select></label>
            <span id="readout"></span>
            </div>
            <div id="about"><strong>{{encodedTitle}}</strong> &#183; drag to orbit, double-click to reset the view, space to play or pause, arrow keys to step</div>

            """;
    }

    private const string Script = """
        (function () {
          'use strict';
          var meta = JSON.parse(document.getElementById('bvh-meta').textContent);
          var n = meta.nodeCount, frames = meta.frameCount;
          var ft = meta.frameTime > 0 ? meta.frameTime : 1 / 30;
          var names = meta.names, parents = meta.parents, isEnd = meta.isEndSite;
          var bmin = meta.bounds.min, bmax = meta.bounds.max;
          var W = meta.view.width, H = meta.view.height;
          var center = meta.view.center, scale = meta.view.scale;
          var yaw0 = meta.view.yaw, pitch0 = meta.view.pitch;

          function decode(text) {
            text = text.trim();
            var bytes;
            if (typeof Uint8Array.fromBase64 === 'function') {
              try { bytes = Uint8Array.fromBase64(text); } catch (e) { bytes = null; }
            }
            if (!bytes) {
              var s = atob(text), len = s.length;
              bytes = new Uint8Array(len);
              for (var i = 0; i < len; i++) { bytes[i] = s.charCodeAt(i); }
            }
            var count = n * 3 * frames;
            if (bytes.length < count * 2) { throw new Error('bvh-data holds ' + bytes.length + ' bytes; ' + count * 2 + ' are needed'); }
            var little = new Uint8Array(new Uint16Array([1]).buffer)[0] === 1;
            if (little && bytes.byteOffset % 2 === 0) { return new Int16Array(bytes.buffer, bytes.byteOffset, count); }
            var out = new Int16Array(count), dv = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
            for (var k = 0; k < count; k++) { out[k] = dv.getInt16(k * 2, true); }
            return out;
          }
          var dataElement = document.getElementById('bvh-data');
          var q = decode(dataElement.textContent);
          // The text is no longer needed: drop it, which also keeps DOM dumps small.
          dataElement.textContent = '';
          var step = [(bmax[0] - bmin[0]) / 65535, (bmax[1] - bmin[1]) / 65535, (bmax[2] - bmin[2]) / 65535];

          var canvas = document.getElementById('view'), ctx = canvas.getContext('2d');
          var tip = document.getElementById('tip'), playButton = document.getElementById('play');
          var slider = document.getElementById('slider'), speedSelect = document.getElementById('speed');
          var readout = document.getElementById('readout');
          slider.max = String(Math.max(0, frames - 1));

          // The camera: SkeletonView's orientation RotateY(yaw) * RotateX(-pitch), entry by entry.
          function sinCosDeg(d) {
            var r = Math.abs(d) <= 180 ? d : d - 360 * Math.round(d / 360);
            if (r === Math.floor(r)) {
              if (r === 0) { return [0, 1]; }
              if (r === 90) { return [1, 0]; }
              if (r === -90) { return [-1, 0]; }
              if (r === 180 || r === -180) { return [0, -1]; }
            }
            var a = r * (Math.PI / 180);
            return [Math.sin(a), Math.cos(a)];
          }
          var yaw = yaw0, pitch = pitch0, right, up, fwd;
          function setCamera(y, p) {
            yaw = y;
            pitch = Math.max(-90, Math.min(90, p));
            var a = sinCosDeg(yaw), b = sinCosDeg(-pitch);
            var s1 = a[0], c1 = a[1], s2 = b[0], c2 = b[1];
            right = [c1, 0, -s1];
            up = [s1 * s2, c2, c1 * s2];
            fwd = [-(s1 * c2), s2, -(c1 * c2)];
          }
          setCamera(yaw0, pitch0);

          var frame = 0, world = new Float64Array(n * 3), worldFrame = -1;
          var sx = new Float64Array(n), sy = new Float64Array(n), depth = new Float64Array(n);
          function loadFrame(f) {
            if (worldFrame === f) { return; }
            var base = f * n * 3;
            for (var i = 0; i < n; i++) {
              for (var k = 0; k < 3; k++) {
                world[i * 3 + k] = bmin[k] + (q[base + i * 3 + k] + 32768) * step[k];
              }
            }
            worldFrame = f;
          }
          function projectPoint(x, y, z) {
            var dx = x - center[0], dy = y - center[1], dz = z - center[2];
            return [W / 2 + (dx * right[0] + dy * right[1] + dz * right[2]) * scale,
                    H / 2 - (dx * up[0] + dy * up[1] + dz * up[2]) * scale];
          }
          function projectAll() {
            for (var i = 0; i < n; i++) {
              var x = world[i * 3], y = world[i * 3 + 1], z = world[i * 3 + 2];
              var p = projectPoint(x, y, z);
              sx[i] = p[0]; sy[i] = p[1];
              depth[i] = x * fwd[0] + y * fwd[1] + z * fwd[2];
            }
          }

          // Left and right limbs get their own hues; depth sets the lightness (near is darker).
          function side(name) {
            if (/left/i.test(name) || /^[lL][A-Z_]/.test(name) || /[._][lL]$/.test(name)) { return 1; }
            if (/right/i.test(name) || /^[rR][A-Z_]/.test(name) || /[._][rR]$/.test(name)) { return 2; }
            return 0;
          }
          var sides = names.map(side), hues = [222, 212, 4], sats = [14, 62, 62];
          function color(i, t) {
            var s = sides[i];
            return 'hsl(' + hues[s] + ',' + sats[s] + '%,' + (28 + 32 * t).toFixed(1) + '%)';
          }

          var lineWidth = Math.max(2, Math.round(Math.min(W, H) / 130));
          var head = meta.head, headChild = -1;
          for (var c = 0; c < n; c++) { if (parents[c] === head && head >= 0) { headChild = c; break; } }

          function niceStep(x) {
            var e = Math.pow(10, Math.floor(Math.log(x) / Math.LN10)), m = x / e;
            return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * e;
          }
          function drawGrid() {
            var xr = bmax[0] - bmin[0], yr = bmax[1] - bmin[1], zr = bmax[2] - bmin[2];
            var extent = Math.max(xr, zr, yr * 0.5);
            if (!(extent > 0)) { return; }
            var pad = extent * 0.25, g = niceStep(extent / 8), y0 = bmin[1];
            var x0 = Math.floor((bmin[0] - pad) / g) * g, x1 = Math.ceil((bmax[0] + pad) / g) * g;
            var z0 = Math.floor((bmin[2] - pad) / g) * g, z1 = Math.ceil((bmax[2] + pad) / g) * g;
            if ((x1 - x0) / g > 400 || (z1 - z0) / g > 400) { return; }
            ctx.save();
            ctx.lineWidth = 1;
            ctx.strokeStyle = '#e4e6ea';
            ctx.beginPath();
            for (var x = x0; x <= x1 + g * 1e-6; x += g) {
              var a = projectPoint(x, y0, z0), b = projectPoint(x, y0, z1);
              ctx.moveTo(a[0], a[1]); ctx.lineTo(b[0], b[1]);
            }
            for (var z = z0; z <= z1 + g * 1e-6; z += g) {
              var d = projectPoint(x0, y0, z), e = projectPoint(x1, y0, z);
              ctx.moveTo(d[0], d[1]); ctx.lineTo(e[0], e[1]);
            }
            ctx.stroke();
            ctx.restore();
          }

          function render() {
            ctx.setTransform(canvas.width / W, 0, 0, canvas.height / H, 0, 0);
            ctx.fillStyle = '#fff';
            ctx.fillRect(0, 0, W, H);
            drawGrid();
            if (frames > 0 && n > 0) {
              loadFrame(frame);
              projectAll();
              var dmin = Infinity, dmax = -Infinity, i;
              for (i = 0; i < n; i++) { dmin = Math.min(dmin, depth[i]); dmax = Math.max(dmax, depth[i]); }
              var span = dmax - dmin > 1e-12 ? dmax - dmin : 1;
              // Bones (kind 0), joint dots (1) and the head (2), drawn from far to near.
              var items = [];
              for (i = 0; i < n; i++) {
                if (parents[i] >= 0) { items.push([(depth[i] + depth[parents[i]]) / 2, 0, i]); }
                if (!isEnd[i] && i !== head) { items.push([depth[i] - span * 1e-6, 1, i]); }
              }
              var hx = 0, hy = 0, hr = 0;
              if (head >= 0) {
                var h3 = head * 3, wx = world[h3], wy = world[h3 + 1], wz = world[h3 + 2], len;
                if (headChild >= 0) {
                  var c3 = headChild * 3, cx = world[c3], cy = world[c3 + 1], cz = world[c3 + 2];
                  len = Math.hypot(cx - wx, cy - wy, cz - wz) * 0.55;
                  wx = (wx + cx) / 2; wy = (wy + cy) / 2; wz = (wz + cz) / 2;
                } else if (parents[head] >= 0) {
                  var p3 = parents[head] * 3;
                  len = Math.hypot(world[p3] - wx, world[p3 + 1] - wy, world[p3 + 2] - wz) * 0.4;
                } else {
                  len = 0;
                }
                var hp = projectPoint(wx, wy, wz);
                hx = hp[0]; hy = hp[1];
                hr = Math.max(lineWidth * 1.6, Math.min(len * scale, Math.min(W, H) / 6));
                items.push([wx * fwd[0] + wy * fwd[1] + wz * fwd[2], 2, head]);
              }
              items.sort(function (a, b) { return b[0] - a[0] || a[1] - b[1] || a[2] - b[2]; });
              ctx.lineCap = 'round';
              ctx.lineJoin = 'round';
              for (var k = 0; k < items.length; k++) {
                var it = items[k], j = it[2], t = Math.max(0, Math.min(1, (it[0] - dmin) / span));
                if (it[1] === 0) {
                  ctx.strokeStyle = color(j, t);
                  ctx.lineWidth = lineWidth;
                  ctx.beginPath();
                  ctx.moveTo(sx[parents[j]], sy[parents[j]]);
                  ctx.lineTo(sx[j], sy[j]);
                  ctx.stroke();
                } else if (it[1] === 1) {
                  ctx.fillStyle = color(j, Math.max(0, t - 0.15));
                  ctx.beginPath();
                  ctx.arc(sx[j], sy[j], lineWidth * 0.85, 0, Math.PI * 2);
                  ctx.fill();
                } else {
                  ctx.fillStyle = color(j, Math.min(1, t + 0.35));
                  ctx.strokeStyle = color(j, t);
                  ctx.lineWidth = Math.max(1.5, lineWidth * 0.5);
                  ctx.beginPath();
                  ctx.arc(hx, hy, hr, 0, Math.PI * 2);
                  ctx.fill();
                  ctx.stroke();
                }
              }
            }
            if (String(slider.value) !== String(frame)) { slider.value = String(frame); }
            readout.textContent = 'Frame ' + frame + ' / ' + Math.max(0, frames - 1) + ' \u00b7 ' +
              (frame * ft).toFixed(2) + ' s / ' + (frames * ft).toFixed(2) + ' s';
            document.body.dataset.frame = String(frame);
            if (document.body.dataset.ready !== '1') { document.body.dataset.ready = '1'; }
          }

          // Playback: requestAnimationFrame, or 16 ms timers when the page is hidden or frames do not come.
          var playing = false, speed = 1, playTime = 0, lastNow = null, tickToken = 0, rafWorks = true;
          function requestTick() {
            var token = ++tickToken;
            function run() {
              if (token !== tickToken) { return; }
              tickToken++;
              tick();
            }
            if (rafWorks && document.visibilityState !== 'hidden' && typeof requestAnimationFrame === 'function') {
              requestAnimationFrame(function () { rafWorks = true; run(); });
              setTimeout(function () { if (token === tickToken) { rafWorks = false; run(); } }, 100);
            } else {
              setTimeout(run, 16);
            }
          }
          function tick() {
            if (!playing) { return; }
            var now = performance.now();
            if (lastNow !== null) { playTime += Math.min(Math.max(0, now - lastNow), 1000) / 1000 * speed; }
            lastNow = now;
            var total = frames * ft;
            if (playTime >= total) { playTime %= total; }
            var f = Math.min(frames - 1, Math.max(0, Math.floor(playTime / ft + 1e-9)));
            if (f !== frame) { frame = f; render(); }
            requestTick();
          }
          function play() {
            if (frames < 2) { pause(); return; }
            if (!playing) { playing = true; lastNow = null; playTime = frame * ft; requestTick(); }
            playButton.textContent = 'Pause';
          }
          function pause() {
            playing = false;
            tickToken++;
            playButton.textContent = 'Play';
          }
          function setFrame(f) {
            f = Math.floor(Number(f));
            if (!isFinite(f)) { f = 0; }
            frame = Math.max(0, Math.min(Math.max(0, frames - 1), f));
            playTime = frame * ft;
            lastNow = null;
            render();
          }
          document.addEventListener('visibilitychange', function () {
            rafWorks = true;
            if (playing) { lastNow = null; requestTick(); }
          });

          playButton.addEventListener('click', function () { if (playing) { pause(); } else { play(); } });
          slider.addEventListener('input', function () { setFrame(slider.value); });
          speedSelect.addEventListener('change', function () {
            var s = Number(speedSelect.value);
            speed = s > 0 ? s : 1;
            playTime = frame * ft;
          });
          document.addEventListener('keydown', function (e) {
            var t = e.target;
            if (t && (t.tagName === 'INPUT' || t.tagName === 'SELECT' || t.tagName === 'BUTTON')) { return; }
            if (e.key === ' ') { if (playing) { pause(); } else { play(); } e.preventDefault(); }
            else if (e.key === 'ArrowRight') { pause(); setFrame(frame + 1); e.preventDefault(); }
            else if (e.key === 'ArrowLeft') { pause(); setFrame(frame - 1); e.preventDefault(); }
          });

          // Orbit by dragging, reset by double-clicking, joint names on hover.
          var drag = null;
          function canvasPoint(e) {
            var r = canvas.getBoundingClientRect();
            return [(e.clientX - r.left) * W / (r.width || W), (e.clientY - r.top) * H / (r.height || H), r];
          }
          canvas.addEventListener('pointerdown', function (e) {
            if (e.button !== 0) { return; }
            drag = { x: e.clientX, y: e.clientY, yaw: yaw, pitch: pitch };
            canvas.classList.add('dragging');
            tip.style.display = 'none';
            if (canvas.setPointerCapture) { try { canvas.setPointerCapture(e.pointerId); } catch (err) { } }
          });
          function endDrag() { drag = null; canvas.classList.remove('dragging'); }
          canvas.addEventListener('pointerup', endDrag);
          canvas.addEventListener('pointercancel', endDrag);
          canvas.addEventListener('pointermove', function (e) {
            if (drag) {
              var p = Math.max(-89, Math.min(89, drag.pitch + (e.clientY - drag.y) * 0.5));
              setCamera(drag.yaw - (e.clientX - drag.x) * 0.5, p);
              render();
              return;
            }
            var pt = canvasPoint(e), best = -1, bestD = 100;
            for (var i = 0; i < n && frames > 0; i++) {
              var dx = sx[i] - pt[0], dy = sy[i] - pt[1], d = dx * dx + dy * dy;
              if (d <= bestD) { bestD = d; best = i; }
            }
            if (best < 0) { tip.style.display = 'none'; return; }
            var k = pt[2].width / W || 1;
            tip.textContent = names[best];
            tip.style.left = (sx[best] * k + 12) + 'px';
            tip.style.top = (sy[best] * (pt[2].height / H || 1) - 28) + 'px';
            tip.style.display = 'block';
          });
          canvas.addEventListener('pointerleave', function () { tip.style.display = 'none'; });
          canvas.addEventListener('dblclick', function () { setCamera(yaw0, pitch0); render(); });

          // #frame=N starts paused at N; #play plays (the default without #frame).
          function applyHash() {
            var h = location.hash || '';
            var m = /(?:^#|[&;,])frame=(-?\d+)/.exec(h);
            var autoplay = /(?:^#|[&;,])play(?:$|[&;,=])/.test(h);
            if (m) {
              pause();
              setFrame(parseInt(m[1], 10));
              if (autoplay) { play(); }
            } else {
              pause();
              setFrame(0);
              play();
            }
          }
          window.addEventListener('hashchange', applyHash);

          window.bvhViewer = {
            get frame() { return frame; },
            set frame(f) { setFrame(f); },
            get playing() { return playing; },
            get yaw() { return yaw; },
            get pitch() { return pitch; },
            nodeCount: n,
            frameCount: frames,
            frameTime: ft,
            names: names.slice(),
            project: function (i) {
              if (!(i >= 0 && i < n) || frames === 0) { return [NaN, NaN]; }
              loadFrame(frame);
              var p = projectPoint(world[i * 3], world[i * 3 + 1], world[i * 3 + 2]);
              return canvas.width === W && canvas.height === H ? p : [p[0] * canvas.width / W, p[1] * canvas.height / H];
            },
            setFrame: function (f) { pause(); setFrame(f); },
            setView: function (y, p) { setCamera(Number(y), Number(p)); render(); },
            resetView: function () { setCamera(yaw0, pitch0); render(); },
            play: play,
            pause: pause
          };

          applyHash();
        })();

        """;
}
