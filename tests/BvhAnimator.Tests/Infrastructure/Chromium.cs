using System.Buffers.Binary;
using System.Diagnostics;
using System.IO.Compression;

namespace BvhAnimator.Tests;

/// <summary>A headless Chromium found on this machine, run once per page: screenshots and DOM dumps.</summary>
internal static class Chromium
{
    /// <summary>How long one Chromium run may take before it is killed.</summary>
    public static readonly TimeSpan Timeout = TimeSpan.FromSeconds(60);

    private static readonly string[] s_names = ["chromium", "chromium-browser", "google-chrome", "google-chrome-stable"];

    private static readonly Lazy<string?> s_executable = new(Find);

    /// <summary>The browser's executable, or null when there is none.</summary>
    public static string? Executable => s_executable.Value;

    /// <summary>Why the browser tests are skipped, naming where they looked.</summary>
    public static string SkipReason =>
        Environment.GetEnvironmentVariable("BVHANIMATOR_CHROMIUM") is { Length: > 0 } configured
            ? $"no Chromium: BVHANIMATOR_CHROMIUM is '{configured}', which is not an executable file"
            : $"no Chromium: none of {string.Join(", ", s_names)} is on PATH; install chromium or set BVHANIMATOR_CHROMIUM to run the browser tests";

    /// <summary>Opens <paramref name="url"/> in a <paramref name="width"/> x <paramref name="height"/> window and saves a PNG of it.</summary>
    /// <param name="url">The page (a file:// URL).</param>
    /// <param name="pngPath">Where the screenshot goes.</param>
    /// <param name="width">The window width in pixels.</param>
    /// <param name="height">The window height in pixels.</param>
    /// <param name="virtualTimeBudgetMs">Virtual milliseconds the page may run before the shot, or null.</param>
    /// <returns>The browser's outputs, for messages.</returns>
    public static string Screenshot(string url, string pngPath, int width, int height, int? virtualTimeBudgetMs = null)
    {
        File.Delete(pngPath);
        var arguments = new List<string> { $"--window-size={width},{height}", $"--screenshot={pngPath}" };
        if (virtualTimeBudgetMs is int budget)
        {
            arguments.Add($"--virtual-time-budget={budget}");
        }

        arguments.Add(url);
        (int exitCode, string stdout, string stderr) = Run(arguments);
        if (!File.Exists(pngPath))
        {
            throw new InvalidOperationException($"Chromium wrote no screenshot (exit code {exitCode}).\nstdout:\n{stdout}\nstderr:\n{stderr}");
        }

        return stdout + stderr;
    }

    /// <summary>Opens <paramref name="url"/>, lets it run <paramref name="virtualTimeBudgetMs"/> virtual milliseconds and returns the serialised DOM.</summary>
    /// <param name="url">The page (a file:// URL).</param>
    /// <param name="virtualTimeBudgetMs">Virtual milliseconds the page may run before the dump.</param>
    /// <param name="width">The window's width in CSS pixels.</param>
    /// <param name="height">The window's height in CSS pixels.</param>
    /// <returns>The DOM as HTML.</returns>
    public static string DumpDom(string url, int virtualTimeBudgetMs, int width = 1000, int height = 1000)
    {
        (int exitCode, string stdout, string stderr) = Run([$"--window-size={width},{height}", $"--virtual-time-budget={virtualTimeBudgetMs}", "--dump-dom", url]);
        if (exitCode != 0 || stdout.Length == 0)
        {
            throw new InvalidOperationException($"Chromium dumped no DOM (exit code {exitCode}).\nstderr:\n{stderr}");
        }

        return stdout;
    }

    /// <summary>A file:// URL for a local path, with an optional fragment (without '#').</summary>
    public static string FileUrl(string path, string? fragment = null)
    {
        string url = new Uri(Path.GetFullPath(path)).AbsoluteUri;
        return fragment is null ? url : url + "#" + fragment;
    }

    private static (int ExitCode, string Stdout, string Stderr) Run(IReadOnlyList<string> arguments)
    {
        string executable = Executable ?? throw new InvalidOperationException(SkipReason);
        string profile = Directory.CreateTempSubdirectory("bvhanimator-chromium-").FullName;
        try
        {
            var start = new ProcessStartInfo(executable)
            {
                RedirectStandardOutput = true,
                RedirectStandardError = true,
                RedirectStandardInput = true,
                UseShellExecute = false,
            };
            foreach (string flag in (string[])[
                "--headless",
                "--no-sandbox",
                "--disable-gpu",
                "--disable-quic",
                "--no-first-run",
                "--disable-background-networking",
                "--disable-component-update",
                "--disable-sync",
                "--disable-dev-shm-usage",
                "--hide-scrollbars",
                "--force-device-scale-factor=1",
                $"--user-data-dir={profile}",
            ])
            {
                start.ArgumentList.Add(flag);
            }

            foreach (string argument in arguments)
            {
                start.ArgumentList.Add(argument);
            }

            using Process process = Process.Start(start) ?? throw new InvalidOperationException($"could not start {executable}");
            process.StandardInput.Close();
            Task<string> stdout = process.StandardOutput.ReadToEndAsync();
            Task<string> stderr = process.StandardError.ReadToEndAsync();
            if (!process.WaitForExit(Timeout))
            {
                process.Kill(entireProcessTree: true);
                process.WaitForExit();
                throw new TimeoutException($"{executable} {string.Join(' ', arguments)} did not finish in {Timeout.TotalSeconds:0} s and was killed");
            }

            process.WaitForExit();
            return (process.ExitCode, stdout.Result, stderr.Result);
        }
        finally
        {
            try
            {
                Directory.Delete(profile, recursive: true);
            }
            catch (IOException)
            {
                // A helper process may still hold a file; the temp folder is cleaned up later.
            }
            catch (UnauthorizedAccessException)
            {
            }
        }
    }

    private static string? Find()
    {
        if (Environment.GetEnvironmentVariable("BVHANIMATOR_CHROMIUM") is { Length: > 0 } configured)
        {
            // An explicit choice is the only one: a path that does not exist means no browser.
            return IsExecutable(configured) ? Path.GetFullPath(configured) : null;
        }

        string[] directories = (Environment.GetEnvironmentVariable("PATH") ?? string.Empty).Split(Path.PathSeparator, StringSplitOptions.RemoveEmptyEntries);
        foreach (string name in s_names)
        {
            foreach (string directory in directories)
            {
                string candidate = Path.Combine(directory, name);
                if (IsExecutable(candidate))
                {
                    return candidate;
                }
            }
        }

        return null;
    }

    private static bool IsExecutable(string path)
    {
        if (!File.Exists(path))
        {
            return false;
        }

        return OperatingSystem.IsWindows()
            || (File.GetUnixFileMode(path) & (UnixFileMode.UserExecute | UnixFileMode.GroupExecute | UnixFileMode.OtherExecute)) != 0;
    }
}

/// <summary>An 8-bit RGB or RGBA PNG image decoded with the BCL only (zlib inflate and the five PNG filters).</summary>
internal sealed class PngImage
{
    private static readonly byte[] s_signature = [137, 80, 78, 71, 13, 10, 26, 10];

    private readonly byte[] _rgba;

    private PngImage(int width, int height, byte[] rgba)
    {
        Width = width;
        Height = height;
        _rgba = rgba;
    }

    public int Width { get; }

    public int Height { get; }

    /// <summary>The pixel at (<paramref name="x"/>, <paramref name="y"/>) from the top-left.</summary>
    public (byte R, byte G, byte B, byte A) this[int x, int y]
    {
        get
        {
            int i = ((y * Width) + x) * 4;
            return (_rgba[i], _rgba[i + 1], _rgba[i + 2], _rgba[i + 3]);
        }
    }

    public bool Contains(int x, int y) => x >= 0 && y >= 0 && x < Width && y < Height;

    public static PngImage Load(string path) => Decode(File.ReadAllBytes(path));

    public static PngImage Decode(ReadOnlySpan<byte> png)
    {
        if (png.Length < s_signature.Length || !png[..s_signature.Length].SequenceEqual(s_signature))
        {
            throw new InvalidDataException("not a PNG file");
        }

        int width = 0, height = 0, bitDepth = 0, colorType = 0, interlace = 0;
        using var idat = new MemoryStream();
        int at = s_signature.Length;
        while (at + 12 <= png.Length)
        {
            int length = checked((int)BinaryPrimitives.ReadUInt32BigEndian(png[at..]));
            string type = System.Text.Encoding.ASCII.GetString(png.Slice(at + 4, 4));
            ReadOnlySpan<byte> data = png.Slice(at + 8, length);
            at += 12 + length;
            if (type == "IHDR")
            {
                width = checked((int)BinaryPrimitives.ReadUInt32BigEndian(data));
                height = checked((int)BinaryPrimitives.ReadUInt32BigEndian(data[4..]));
                bitDepth = data[8];
                colorType = data[9];
                interlace = data[12];
            }
            else if (type == "IDAT")
            {
                idat.Write(data);
            }
            else if (type == "IEND")
            {
                break;
            }
        }

        if (width <= 0 || height <= 0)
        {
            throw new InvalidDataException("PNG without an IHDR chunk");
        }

        if (bitDepth != 8 || (colorType != 2 && colorType != 6) || interlace != 0)
        {
            throw new NotSupportedException($"PNG bit depth {bitDepth}, colour type {colorType}, interlace {interlace}: only 8-bit RGB or RGBA, not interlaced");
        }

        int channels = colorType == 6 ? 4 : 3;
        int stride = width * channels;
        byte[] raw = new byte[height * (stride + 1)];
        idat.Position = 0;
        using (var inflate = new ZLibStream(idat, CompressionMode.Decompress))
        {
            inflate.ReadExactly(raw);
        }

        byte[] previous = new byte[stride];
        byte[] current = new byte[stride];
        byte[] rgba = new byte[width * height * 4];
        for (int y = 0; y < height; y++)
        {
            int rowStart = y * (stride + 1);
            byte filter = raw[rowStart];
            for (int i = 0; i < stride; i++)
            {
                int x = raw[rowStart + 1 + i];
                int a = i >= channels ? current[i - channels] : 0;
                int b = previous[i];
                int c = i >= channels ? previous[i - channels] : 0;
                current[i] = filter switch
                {
                    0 => (byte)x,
                    1 => (byte)(x + a),
                    2 => (byte)(x + b),
                    3 => (byte)(x + ((a + b) >> 1)),
                    4 => (byte)(x + Paeth(a, b, c)),
                    _ => throw new InvalidDataException($"unknown PNG filter {filter} in row {y}"),
                };
            }

            for (int px = 0; px < width; px++)
            {
                int o = ((y * width) + px) * 4;
                int s = px * channels;
                rgba[o] = current[s];
                rgba[o + 1] = current[s + 1];
                rgba[o + 2] = current[s + 2];
                rgba[o + 3] = channels == 4 ? current[s + 3] : (byte)255;
            }

            (previous, current) = (current, previous);
        }

        return new PngImage(width, height, rgba);
    }

    private static int Paeth(int a, int b, int c)
    {
        int p = a + b - c;
        int pa = Math.Abs(p - a);
        int pb = Math.Abs(p - b);
        int pc = Math.Abs(p - c);
        return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
    }
}
