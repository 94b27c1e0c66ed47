using System.Text.Encodings.Web;
using System.Text.Json;

namespace BvhAnimator.Internal;

/// <summary>The JSON both JSON writers (positions and world matrices) share: the document's head and fixed-digit numbers.</summary>
internal static class JsonNumbers
{
    /// <summary>Starts the JSON document the JSON writers share: source, frame time, the selected nodes' names and parents (nearest selected ancestor, else -1), what <paramref name="head"/> adds, then opens "frames".</summary>
    public static Utf8JsonWriter StartDocument(Stream output, NodeSelection nodes, double frameTime, string sourceName, Action<Utf8JsonWriter>? head = null)
    {
        var json = new Utf8JsonWriter(output, new JsonWriterOptions { Indented = false, Encoder = JavaScriptEncoder.UnsafeRelaxedJsonEscaping });
        json.WriteStartObject();
        json.WriteString("source", sourceName);
        json.WriteNumber("frameTime", frameTime);
        json.WriteStartArray("joints");
        foreach (int i in nodes.IndexArray)
        {
            json.WriteStringValue(nodes.Skeleton.Joints[i].UniqueName);
        }

        json.WriteEndArray();
        json.WriteStartArray("parents");
        foreach (int parent in nodes.ParentArray)
        {
            json.WriteNumberValue(parent);
        }

        json.WriteEndArray();
        head?.Invoke(json);
        json.WriteStartArray("frames");
        return json;
    }

    /// <summary>Writes <c>"time": seconds</c> with the decimals of the text and CSV formats (at least 6).</summary>
    public static void WriteTime(Utf8JsonWriter json, int frame, double time, int precision)
    {
        BvhOverflowException.CheckTime(time, frame);
        json.WritePropertyName("time"u8);
        WriteFixed(json, time, Math.Max(precision, 6), jointName: null);
    }

    /// <summary>
    /// Writes a number with the very digits the text and CSV formats give (<see cref="FixedFormatter"/>,
    /// correctly rounded like <c>"F" + decimals</c>), trailing zeros dropped: the shortest form of that value.
    /// </summary>
    /// <exception cref="BvhOverflowException">The value is not finite (JSON has no infinity).</exception>
    public static void WriteFixed(Utf8JsonWriter json, double value, int decimals, string? jointName)
    {
        if (!double.IsFinite(value))
        {
            throw new BvhOverflowException(null, -1, jointName, jointName is null ? "time" : "world position");
        }

        Span<byte> digits = stackalloc byte[FixedFormatter.MaxLength];
        int length = FixedFormatter.Format(value, decimals, digits);
        if (decimals > 0)
        {
            while (digits[length - 1] == (byte)'0')
            {
                length--;
            }

            if (digits[length - 1] == (byte)'.')
            {
                length--;
            }
        }

        json.WriteRawValue(digits[..length], skipInputValidation: true);
    }

    /// <summary>Hands what the writer holds to its stream once it passes 64 KiB, so memory stays bounded.</summary>
    public static void FlushIfFull(Utf8JsonWriter json)
    {
        if (json.BytesPending > 1 << 16)
        {
            json.Flush();
        }
    }

    /// <summary>Closes "frames" and the document, ends it with a line break and flushes <paramref name="output"/>.</summary>
    public static void EndDocument(Utf8JsonWriter json, Stream output)
    {
        json.WriteEndArray();
        json.WriteEndObject();
        json.Flush();
        output.Write("\n"u8);
        output.Flush();
    }
}
