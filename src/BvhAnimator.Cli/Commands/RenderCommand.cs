using BvhAnimator.Rendering;

namespace BvhAnimator.Cli;

/// <summary><c>bvhanimator render FILE -o pose.svg|walk.html [options]</c>: a picture of a pose, or a page that plays the take.</summary>
internal static class RenderCommand
{
    /// <summary>The extension of each output in a folder: the --format given, else svg.</summary>
    public static string Extension(ParsedArgs args) => "." + (args.Choice("--format") ?? "svg");

    public static void Run(ParsedArgs args, FileJob job)
    {
        string output = job.Output ?? "-";
        string format = args.Choice("--format")
            ?? (output.EndsWith(".html", StringComparison.OrdinalIgnoreCase) || output.EndsWith(".htm", StringComparison.OrdinalIgnoreCase) ? "html"
            : output.EndsWith(".svg", StringComparison.OrdinalIgnoreCase) ? "svg"
            : throw new UsageException($"cannot tell the format from '{output}': name it .svg or .html, or give --format svg|html"));
        int? frame = args.IntOrNull("--frame");
        if (format == "html" && frame is not null)
        {
            throw new UsageException("--frame is for SVG pictures; the HTML page plays every frame (open it with #frame=N to start at N)");
        }

        BvhData data = CliApp.Load(job.Input, job.Stdin, args.Lenient);
        job.Warn(data.Warnings);
        if (data.FrameCount == 0)
        {
            throw new CliErrorException($"{job.Input}: error: the file has no frames to draw");
        }

        double width = args.Int("--width");
        double height = args.Int("--height");

        double? yaw = args.Number("--yaw");
        double? pitch = args.Number("--pitch");
        SkeletonView camera = yaw is not null || pitch is not null ? new SkeletonView(yaw ?? 0.0, pitch ?? 0.0) : OptionValues.View(args);
        BvhTranslationMode translation = OptionValues.Translation(args);
        using var target = OutputTarget.Open(job.Output, job.Stdout, job.Input);
        if (format == "svg")
        {
            int n = frame ?? 0;
            n = n < 0 ? data.FrameCount + n : n;
            if (n < 0 || n >= data.FrameCount)
            {
                throw new UsageException($"--frame {frame} is outside the file's {data.FrameCount} frames (0 to {data.FrameCount - 1})");
            }

            var options = new SvgRenderOptions { Width = width, Height = height, View = camera, Labels = args.Flag("--labels"), Grid = !args.Flag("--no-grid"), TranslationMode = translation };
            SvgRenderer.Write(data, n, target.Stream, options);
            job.Frames = 1;
        }
        else
        {
            var options = new HtmlRenderOptions { Width = width, Height = height, View = camera, TranslationMode = translation, Title = Path.GetFileName(job.Input) };
            HtmlAnimationWriter.Write(data, target.Stream, options);
            job.Frames = data.FrameCount;
        }

        target.Commit();
    }
}
