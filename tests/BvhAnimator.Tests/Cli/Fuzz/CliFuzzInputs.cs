using System.Text;

namespace BvhAnimator.Tests;

/// <summary>
/// The files a command-line fuzz run reads and writes, in a temporary folder removed on dispose:
/// <c>in/</c> small hostile and real BVH files, <c>huge/</c> the ones whose declared frame count far
/// exceeds their bytes, <c>out/</c> where every <c>-o</c> points, and a few paths that are not files.
/// </summary>
internal sealed class CliFuzzInputs : IDisposable
{
    private const int RealFrames = 3;

    private const string Small = """
        HIERARCHY
        ROOT hip
        {
          OFFSET 0 0 0
          CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
          JOINT chest
          {
            OFFSET 0 10 0
            CHANNELS 3 Zrotation Xrotation Yrotation
            End Site
            {
              OFFSET 0 5 0
            }
          }
        }
        MOTION
        Frames: 2
        Frame Time: 0.033333
        0 0 0 0 0 0 10 20 30
        1 2 3 4 5 6 7 8 9

        """;

    public CliFuzzInputs()
    {
        Root = Path.Combine(Path.GetTempPath(), "bvhanimator-clifuzz-" + Path.GetRandomFileName());
        Directory.CreateDirectory(InFolder);
        Directory.CreateDirectory(HugeFolder);
        Directory.CreateDirectory(OutFolder);
        Directory.CreateDirectory(EmptyFolder);
        Directory.CreateDirectory(Path.Combine(Root, "folder.bvh"));
        Restore();

        foreach ((string name, string text) in HugeDeclared())
        {
            File.WriteAllText(Path.Combine(HugeFolder, name), text);
        }

        Bounded = [.. Directory.EnumerateFiles(InFolder).Order(StringComparer.Ordinal)];
        Huge = [.. Directory.EnumerateFiles(HugeFolder).Order(StringComparer.Ordinal)];
        HugeDuration = Path.Combine(InFolder, "frametime-1e308.bvh");
        SmallFile = Path.Combine(InFolder, "small.bvh");
    }

    public string Root { get; }

    /// <summary>Writes the small inputs (again): after a run that wrote over one, the next runs read what they expect.</summary>
    public void Restore()
    {
        foreach ((string name, byte[] bytes) in Hostile().Concat(RealCuts()))
        {
            File.WriteAllBytes(Path.Combine(InFolder, name), bytes);
        }
    }

    public string InFolder => Path.Combine(Root, "in");

    public string HugeFolder => Path.Combine(Root, "huge");

    public string OutFolder => Path.Combine(Root, "out");

    public string EmptyFolder => Path.Combine(Root, "empty");

    /// <summary>Files whose work is bounded by their size (a few frames at most, whatever they declare).</summary>
    public string[] Bounded { get; }

    /// <summary>Files that declare 2,147,483,647 frames of zero channels: today's code works through every one.</summary>
    public string[] Huge { get; }

    /// <summary>A two-frame file whose frame time is 1e308 s: resampling it asks for endless frames.</summary>
    public string HugeDuration { get; }

    public string SmallFile { get; }

    public static byte[] SmallBytes => Encoding.UTF8.GetBytes(Small);

    public void Dispose()
    {
        try
        {
            Directory.Delete(Root, recursive: true);
        }
        catch (IOException)
        {
            // Best effort: a temp folder.
        }
    }

    private static IEnumerable<(string Name, byte[] Bytes)> Hostile()
    {
        static (string, byte[]) Text(string name, string text) => (name, Encoding.UTF8.GetBytes(text));
        yield return Text("small.bvh", Small);
        yield return Text("crlf.bvh", Small.ReplaceLineEndings("\r\n"));
        yield return Text("cr-only.bvh", Small.ReplaceLineEndings("\r"));
        yield return ("bom.bvh", [0xEF, 0xBB, 0xBF, .. Encoding.UTF8.GetBytes(Small)]);
        yield return ("empty.bvh", []);
        yield return Text("whitespace.bvh", " \n\t\r\n  ");
        yield return ("binary.bvh", [0x00, 0xFF, 0xFE, 0x1B, 0x5B, 0x32, 0x4A, 0xC3, 0x28, 0x0A, 0x00]);
        yield return Text("truncated-hierarchy.bvh", Small[..Small.IndexOf("JOINT", StringComparison.Ordinal)]);
        yield return Text("truncated-in-number.bvh", Small[..(Small.LastIndexOf('8') + 1)].Replace("8", "8.", StringComparison.Ordinal));
        yield return Text("truncated-motion.bvh", Small[..(Small.IndexOf("MOTION", StringComparison.Ordinal) + 6)]);
        yield return Text("no-motion.bvh", Small[..Small.IndexOf("MOTION", StringComparison.Ordinal)]);
        yield return Text("offsets-1e308.bvh", Small.Replace("OFFSET 0 10 0", "OFFSET 1e308 1e308 -1e308", StringComparison.Ordinal).Replace("OFFSET 0 5 0", "OFFSET 1e308 1e308 -1e308", StringComparison.Ordinal));
        yield return Text("offsets-1e309.bvh", Small.Replace("OFFSET 0 10 0", "OFFSET 1e309 0 0", StringComparison.Ordinal));
        yield return Text("values-1e308.bvh", Small.Replace("1 2 3 4 5 6 7 8 9", "1e308 -1e308 1e308 1e308 1e308 1e308 1e308 -1e308 1e308", StringComparison.Ordinal));
        yield return Text("values-nan.bvh", Small.Replace("1 2 3 4 5 6 7 8 9", "nan inf -inf NaN Infinity 1e999 0 0 0", StringComparison.Ordinal));
        yield return Text("frametime-1e308.bvh", Small.Replace("0.033333", "1e308", StringComparison.Ordinal));
        yield return Text("frametime-1e-310.bvh", Small.Replace("0.033333", "1e-310", StringComparison.Ordinal));
        yield return Text("frametime-0.bvh", Small.Replace("0.033333", "0", StringComparison.Ordinal));
        yield return Text("frametime-negative.bvh", Small.Replace("0.033333", "-0.5", StringComparison.Ordinal));
        yield return Text("frametime-nan.bvh", Small.Replace("0.033333", "NaN", StringComparison.Ordinal));
        yield return Text("frames-0.bvh", Small.Replace("Frames: 2", "Frames: 0", StringComparison.Ordinal).Replace("0 0 0 0 0 0 10 20 30\n1 2 3 4 5 6 7 8 9\n", "", StringComparison.Ordinal));
        yield return Text("frames-1.bvh", Small.Replace("Frames: 2", "Frames: 1", StringComparison.Ordinal).Replace("1 2 3 4 5 6 7 8 9\n", "", StringComparison.Ordinal));
        yield return Text("frames-negative.bvh", Small.Replace("Frames: 2", "Frames: -1", StringComparison.Ordinal));
        yield return Text("frames-huge-2-lines.bvh", Small.Replace("Frames: 2", "Frames: 2147483647", StringComparison.Ordinal));
        yield return Text("frames-overflow.bvh", Small.Replace("Frames: 2", "Frames: 2147483648", StringComparison.Ordinal));
        yield return Text("frames-extra-lines.bvh", Small + "9 9 9 9 9 9 9 9 9\n");
        yield return Text("short-line.bvh", Small.Replace("1 2 3 4 5 6 7 8 9", "1 2 3", StringComparison.Ordinal));
        yield return Text("channels-huge.bvh", Small.Replace("CHANNELS 3 Zrotation", "CHANNELS 2000000000 Zrotation", StringComparison.Ordinal));
        yield return Text("channels-bad.bvh", Small.Replace("Zrotation Xrotation Yrotation\n", "Wrotation Xrotation Yrotation\n", StringComparison.Ordinal));
        yield return Text("name-escape.bvh", Small.Replace("ROOT hip", "ROOT \u001b]0;x\u0007", StringComparison.Ordinal));
        yield return Text("name-ansi.bvh", Small.Replace("JOINT chest", "JOINT \u001b[2J\u001b[31mred\r", StringComparison.Ordinal));
        yield return Text("name-brace.bvh", Small.Replace("ROOT hip", "ROOT hip{", StringComparison.Ordinal));
        yield return Text("name-quote-comma.bvh", Small.Replace("JOINT chest", "JOINT \"a,b\"<x>&", StringComparison.Ordinal));
        yield return Text("name-unicode.bvh", Small.Replace("JOINT chest", "JOINT h\u00fcfte\u202e\u0130", StringComparison.Ordinal));
        yield return Text("name-nul.bvh", Small.Replace("JOINT chest", "JOINT ch\0est", StringComparison.Ordinal));
        yield return Text("name-long.bvh", Small.Replace("JOINT chest", "JOINT " + new string('n', 10_000), StringComparison.Ordinal));
        yield return Text("name-end-clash.bvh", Small.Replace("JOINT chest", "JOINT X", StringComparison.Ordinal).Replace("    End Site", "    JOINT X_End\n    {\n      OFFSET 1 0 0\n      CHANNELS 0\n    }\n    End Site", StringComparison.Ordinal));
        yield return Text("name-duplicate.bvh", Small.Replace("JOINT chest", "JOINT hip", StringComparison.Ordinal));
        yield return Text("multi-root.bvh", Small.Replace("MOTION", "ROOT hip2\n{\n  OFFSET 1 1 1\n  CHANNELS 0\n}\nMOTION", StringComparison.Ordinal));
        yield return Text("unclosed-braces.bvh", Small[..Small.IndexOf("MOTION", StringComparison.Ordinal)].Replace("}", "", StringComparison.Ordinal) + string.Concat(Enumerable.Repeat("{\n", 50)));
        yield return Text("deep-chain.bvh", DeepChain(500));
        yield return Text("positions-and-offset.bvh", Small.Replace("OFFSET 0 0 0", "OFFSET 5 5 5", StringComparison.Ordinal));
        yield return Text("end-site-channels.bvh", Small.Replace("      OFFSET 0 5 0", "      OFFSET 0 5 0\n      CHANNELS 1 Xrotation", StringComparison.Ordinal));
    }

    /// <summary>Zero channels and 2,147,483,647 declared frames: no bytes bound the work.</summary>
    private static IEnumerable<(string Name, string Text)> HugeDeclared()
    {
        const string ZeroChannels = """
            HIERARCHY
            ROOT hip
            {
              OFFSET 0 0 0
              CHANNELS 0
              End Site
              {
                OFFSET 0 1 0
              }
            }
            MOTION
            Frames: 2147483647
            Frame Time: 0.1

            """;
        yield return ("zero-channels-huge-frames.bvh", ZeroChannels);
        yield return ("zero-channels-huge-frames-tiny-time.bvh", ZeroChannels.Replace("0.1", "1e-310", StringComparison.Ordinal));
        yield return ("zero-channels-huge-frames-huge-time.bvh", ZeroChannels.Replace("0.1", "1e308", StringComparison.Ordinal));
    }

    private static string DeepChain(int depth)
    {
        var text = new StringBuilder("HIERARCHY\nROOT j0\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n");
        for (int i = 1; i < depth; i++)
        {
            text.Append("JOINT j").Append(i).Append("\n{\nOFFSET 0 1 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n");
        }

        text.Append("End Site\n{\nOFFSET 0 1 0\n}\n").Append('}', depth).Append("\nMOTION\nFrames: 2\nFrame Time: 0.04\n");
        for (int f = 0; f < 2; f++)
        {
            text.Append("0 0 0 1 2 3");
            text.Insert(text.Length, " 1 2 3", depth - 1);
            text.Append('\n');
        }

        return text.ToString();
    }

    /// <summary>Each data file cut to its HIERARCHY and first frames, with <c>Frames:</c> set to match.</summary>
    private static IEnumerable<(string Name, byte[] Bytes)> RealCuts()
    {
        foreach (string path in Directory.EnumerateFiles(Path.Combine(TestPaths.DataDir, "bvh"), "*.bvh").Order(StringComparer.Ordinal))
        {
            string[] lines = File.ReadAllText(path).Split('\n');
            int frameTime = Array.FindIndex(lines, l => l.TrimStart().StartsWith("Frame Time", StringComparison.OrdinalIgnoreCase));
            int frames = Array.FindIndex(lines, l => l.TrimStart().StartsWith("Frames", StringComparison.OrdinalIgnoreCase));
            int keep = Math.Min(RealFrames, lines.Length - frameTime - 1);
            lines[frames] = $"Frames: {keep}";
            yield return ("real-" + Path.GetFileName(path), Encoding.UTF8.GetBytes(string.Join('\n', lines.Take(frameTime + 1 + keep)) + "\n"));
        }
    }
}
