using System.Text;
using BvhAnimator.IO;

namespace BvhAnimator.Internal;

/// <summary>
/// The one place that turns a writer that writes UTF-8 to a stream into its other targets: a
/// <see cref="TextWriter"/>, a file (through <see cref="SafeFileOutput"/>) and a string.
/// </summary>
internal static class OutputTargets
{
    /// <summary>Runs <paramref name="write"/> over a stream that decodes into <paramref name="destination"/>.</summary>
    public static void ToTextWriter(TextWriter destination, Action<Stream> write)
    {
        using var stream = new TextWriterStream(destination);
        write(stream);
    }

    /// <summary>Runs <paramref name="write"/> over a safe file output, then commits it; on failure the file is left as it was.</summary>
    public static void ToFile(string path, Action<Stream> write)
    {
        using var output = SafeFileOutput.Open(path);
        write(output.Stream);
        output.Commit(flushToDisk: true);
    }

    /// <summary>Runs <paramref name="write"/> over a memory stream and returns what it wrote as text.</summary>
    public static string ToText(Action<Stream> write)
    {
        using var stream = new MemoryStream();
        write(stream);
        return Encoding.UTF8.GetString(stream.GetBuffer(), 0, checked((int)stream.Length));
    }
}
