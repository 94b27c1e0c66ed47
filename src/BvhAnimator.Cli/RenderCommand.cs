using System.Globalization;
using System.Text;
using BvhAnimator.Rendering;

namespace BvhAnimator.Cli;

/// <summary><c>bvhanimator render FILE -o pose.svg|walk.html [options]</c>: a picture of a pose, or a page that plays the take.</summary>
internal static class RenderCommand
{
    public static readonly string[] Options =
        ["--output", "-o", "--format", "-f", "--frame", "--view", "--yaw", "--pitch", "--width", "--height", "--labels", "--no-grid", "--translation", "-t", "--lenient", "--help", "-h"];

    public static int Run(string[] args, Stream stdin, Stream stdout, TextWriter stderr)
    {
        var reader = new ArgumentReader(args);
        string? input = null;
        string? output = null;
        string? format = null;
        int? frame = null;
        var presetView = SkeletonView.FromPreset(SkeletonViewPreset.Front);
        double? yaw = null;
        double? pitch = null;
        double width = 800;
        double height = 800;
        bool labels = false;
        bool grid = true;
        bool lenient = false;
        BvhTranslationMode translation = BvhTranslationMode.Replace;
        while (!reader.AtEnd)
        {
            string arg = reader.Next();
            switch (arg)
            {
                case "-h" or "--help":
                    stdout.Write(Encoding.UTF8.GetBytes(HelpText.Render));
                    return CliApp.Success;
                case "-o" or "--output":
                    output = reader.TakeValue(arg);
                    break;
                case "-f" or "--format":
                    format = reader.TakeValue(arg).ToUpperInvariant() switch
                    {
                        "SVG" => "svg",
                        "HTML" => "html",
                        string other => throw new UsageException($"render --format takes svg or html, not '{other.ToLowerInvariant()}'"),
                    };
                    break;
                case "--frame":
                    frame = reader.TakeInt(arg, int.MinValue, int.MaxValue);
                    break;
                case "--view":
                    string name = reader.TakeValue(arg);
                    if (!SkeletonView.TryParse(name, out presetView))
                    {
                        throw new UsageException($"--view takes front, side, top or three-quarter (or use --yaw and --pitch), not '{name}'");
                    }

                    break;
                case "--yaw":
                    yaw = Number(arg, reader.TakeValue(arg), -3600, 3600);
                    break;
                case "--pitch":
                    pitch = Number(arg, reader.TakeValue(arg), -90, 90);
                    break;
                case "--width":
                    width = reader.TakeInt(arg, 64, 8192);
                    break;
                case "--height":
                    height = reader.TakeInt(arg, 64, 8192);
                    break;
                case "--labels":
                    reader.RejectInlineValue(arg);
                    labels = true;
                    break;
                case "--no-grid":
                    reader.RejectInlineValue(arg);
                    grid = false;
                    break;
                case "-t" or "--translation":
                    translation = CommonOptions.ParseTranslation(arg, reader.TakeValue(arg));
                    break;
                case "--lenient":
                    reader.RejectInlineValue(arg);
                    lenient = true;
                    break;
                default:
                    if (arg != "-" && ArgumentReader.IsOption(arg))
                    {
                        throw Suggest.UnknownOption(arg, Options);
                    }

                    if (input is not null)
                    {
                        throw new UsageException($"render takes one file, but '{input}' and '{arg}' were given");
                    }

                    input = arg;
                    break;
            }
        }

        if (input is null)
        {
            throw new UsageException("render needs an input file");
        }

        if (output is null)
        {
            throw new UsageException("render needs -o pose.svg or -o take.html");
        }

        format ??= output.EndsWith(".html", StringComparison.OrdinalIgnoreCase) || output.EndsWith(".htm", StringComparison.OrdinalIgnoreCase) ? "html"
            : output.EndsWith(".svg", StringComparison.OrdinalIgnoreCase) ? "svg"
            : throw new UsageException($"cannot tell the format from '{output}': name it .svg or .html, or give --format svg|html");

        if (format == "html" && frame is not null)
        {
            throw new UsageException("--frame is for SVG pictures; the HTML page plays every frame (open it with #frame=N to start at N)");
        }

        BvhData data = CliApp.Load(input, stdin, lenient);
        CliApp.WriteWarnings(data.Warnings, stderr);
        if (data.FrameCount == 0)
        {
            throw new CliErrorException($"{input}: error: the file has no frames to draw");
        }

        // The library's 40-pixel margin, narrowed on small pictures so that it always leaves room.
        double margin = Math.Min(40.0, Math.Min(width, height) / 8.0);
        SkeletonView camera = yaw is not null || pitch is not null ? new SkeletonView(yaw ?? 0.0, pitch ?? 0.0) : presetView;
        using var target = OutputTarget.Open(output, stdout, input);
        if (format == "svg")
        {
            int n = frame ?? 0;
            n = n < 0 ? data.FrameCount + n : n;
            if (n < 0 || n >= data.FrameCount)
            {
                throw new UsageException($"--frame {frame} is outside the file's {data.FrameCount} frames (0 to {data.FrameCount - 1})");
            }

            var options = new SvgRenderOptions { Width = width, Height = height, Margin = margin, View = camera, Labels = labels, Grid = grid, TranslationMode = translation };
            SvgRenderer.Write(data, n, target.Stream, options);
        }
        else
        {
            var options = new HtmlRenderOptions { Width = width, Height = height, Margin = margin, View = camera, TranslationMode = translation, Title = Path.GetFileName(input) };
            HtmlAnimationWriter.Write(data, target.Stream, options);
        }

        target.Commit();
        return CliApp.Success;
    }

    private static double Number(string option, string text, double min, double max) =>
        double.TryParse(text, NumberStyles.Float, CultureInfo.InvariantCulture, out double value) && value >= min && value <= max
            ? value
            : throw new UsageException(string.Create(CultureInfo.InvariantCulture, $"{option} takes degrees from {min} to {max}, not '{text}'"));
}
