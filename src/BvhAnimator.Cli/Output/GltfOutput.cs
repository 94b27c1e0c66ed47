using System.Globalization;
using BvhAnimator.Gltf;
using BvhAnimator.IO;

namespace BvhAnimator.Cli;

/// <summary><c>convert IN -o OUT.glb|OUT.gltf</c> (or <c>--format glb|gltf</c>): the edited take as glTF 2.0 through a <see cref="GltfStreamWriter"/>, with <c>--bin</c> a side buffer.</summary>
internal static class GltfOutput
{
    /// <summary>The format an <c>-o</c> name implies by its extension (any case): bvh, glb or gltf; null when it implies none.</summary>
    private static string? FormatByName(string? output) => Path.GetExtension(output ?? "").ToLowerInvariant() switch
    {
        ".bvh" => "bvh",
        ".glb" => "glb",
        ".gltf" => "gltf",
        _ => null,
    };

    /// <summary>The glTF container convert writes to <paramref name="output"/>: <c>--format</c>, else the name's extension; null for BVH.</summary>
    public static GltfFormat? FormatOf(ParsedArgs args, string? output) => (args.Choice("--format") ?? FormatByName(output)) switch
    {
        "glb" => GltfFormat.Binary,
        "gltf" => args.Flag("--bin") ? GltfFormat.SeparateBuffer : GltfFormat.Embedded,
        _ => null,
    };

    /// <summary>The extension of each output in a folder: the --format given, else bvh.</summary>
    public static string Extension(ParsedArgs args) => "." + (args.Choice("--format") ?? "bvh");

    /// <summary>Refuses the options that make no sense for the output chosen, before any work.</summary>
    public static void Validate(ParsedArgs args)
    {
        string? named = FormatByName(args.Output);
        if (args.Choice("--format") is string chosen && named is not null && named != chosen)
        {
            throw new UsageException($"--format {chosen} does not match -o '{args.Output}', a .{named} name: change one of them");
        }

        GltfFormat? format = FormatOf(args, args.Output);
        if (format is null)
        {
            foreach (string option in (string[])["--bin", "--no-mesh"])
            {
                if (args.Has(option))
                {
                    throw new UsageException($"{option} is for glTF output: -o OUT.glb or -o OUT.gltf");
                }
            }

            return;
        }

        if (args.Flag("--bin") && format != GltfFormat.SeparateBuffer)
        {
            throw new UsageException("--bin writes a .gltf's buffer beside it: use -o OUT.gltf (a .glb holds its buffer)");
        }

        if (format == GltfFormat.SeparateBuffer && args.Output == "-")
        {
            throw new UsageException("--bin writes a second file beside the .gltf: use -o OUT.gltf, not standard output");
        }

        if (format == GltfFormat.Binary && args.Output == "-")
        {
            OutputTarget.RefuseTerminal(args.Output, "glb");
        }

        if (args.Text("--axes") == "unity")
        {
            throw new UsageException("--axes unity makes a left-handed take, and glTF is right-handed (+Y up): export without it and let the engine's glTF importer convert");
        }

        if (args.Has("--precision"))
        {
            throw new UsageException("--precision is for BVH output; glTF stores float32 values");
        }
    }

    /// <summary>
    /// Writes the frames of <paramref name="source"/> as glTF through a <see cref="GltfFrameSink"/>: refused at once when
    /// <paramref name="frames"/> (the count the source will give, when known) do not fit one glTF; the file (and with
    /// <c>--bin</c> its <c>.bin</c>) opened and written once the last frame is in, after <paramref name="beforeWriting"/>.
    /// </summary>
    /// <returns>The frames written.</returns>
    public static int Write(FrameSource source, long? frames, double frameTime, BvhTranslationMode mode, ParsedArgs args, GltfFormat format, FileJob job, Action beforeWriting)
    {
        using GltfStreamWriter writer = CreateWriter(source, frameTime, mode, args, format);
        CheckFits(writer, frames, args, source.SourceName);
        var sink = new GltfFrameSink(writer, written =>
        {
            beforeWriting();
            Complete(written, job.Output!, job.Stdout, job.Input);
        });
        int count = 0;
        Refused(source.SourceName, () => count = FramePipeline.Run(source, sink, job.Threads));
        return count;
    }

    /// <summary>The writer for <paramref name="source"/>'s skeleton (after its edits) and frame time, with the options the command line asks for.</summary>
    public static GltfStreamWriter CreateWriter(FrameSource source, double frameTime, BvhTranslationMode mode, ParsedArgs args, GltfFormat format)
    {
        var options = new GltfWriteOptions { Format = format, TranslationMode = mode, BoneMesh = !args.Flag("--no-mesh") };
        GltfStreamWriter? made = null;
        Refused(source.SourceName, () => made = new GltfStreamWriter(source.Skeleton, frameTime, source.SourceName, options));
        return made!;
    }

    /// <summary>
    /// Adds <paramref name="source"/>'s frames to <paramref name="writer"/> as one more animation named <paramref name="name"/>
    /// (<c>convert --merge</c>): refused at once when <paramref name="frames"/> (when known) do not fit what is left of the glTF.
    /// </summary>
    /// <returns>The frames added.</returns>
    public static int Append(GltfStreamWriter writer, FrameSource source, long? frames, ParsedArgs args, string name)
    {
        int count = 0;
        Refused(source.SourceName, () =>
        {
            writer.BeginAnimation(name, source.FrameTime, source.Skeleton);
            CheckFits(writer, frames, args, source.SourceName);
            count = FramePipeline.Run(source, new GltfFrameSink(writer, complete: _ => { }), threads: 1); // the file is written after the last input

        });
        return count;
    }

    private static void CheckFits(GltfStreamWriter writer, long? frames, ParsedArgs args, string sourceName)
    {
        if (frames > writer.MaxFrames)
        {
            string atRate = args.Number("--fps") is double rate ? string.Create(CultureInfo.InvariantCulture, $" at {rate:R} fps") : "";
            throw new CliErrorException($"{sourceName}: error: {frames} frames{atRate} do not fit {(writer.AnimationCount > 1 ? "what is left of " : "")}one glTF of this skeleton (at most {writer.MaxFrames}: its buffer's lengths are 32-bit); export fewer frames (--frames) or a lower rate (--fps)");
        }
    }

    /// <summary>Writes the glTF (and with <c>--bin</c> its <c>.bin</c>), each through a temporary file renamed only when all is written.</summary>
    /// <param name="writer">The frames' keys.</param>
    /// <param name="output">The <c>-o</c> value.</param>
    /// <param name="stdout">Standard output.</param>
    /// <param name="input">The input, which the output may not be, and which messages name; for several inputs read to their end already, the first.</param>
    public static void Complete(GltfStreamWriter writer, string output, Stream stdout, string input)
    {
        if (writer.Options.Format != GltfFormat.SeparateBuffer)
        {
            using var target = OutputTarget.Open(output, stdout, input, writer.Options.Format == GltfFormat.Binary ? "glb" : null);
            Refused(input, () => writer.Complete(target.Stream));
            target.Commit();
            return;
        }

        string binPath = BufferPath(output);
        if (writer.BufferLength == 0)
        {
            // Nothing to buffer (no frames or no channels, and no bone mesh): the .gltf names no buffer, so no .bin is written.
            using var alone = OutputTarget.Open(output, stdout, input);
            Refused(input, () => writer.Complete(alone.Stream, Stream.Null, Path.GetFileName(binPath)));
            alone.Commit();
            return;
        }

        using var bin = OutputTarget.Open(binPath, stdout, input);
        using var json = OutputTarget.Open(output, stdout, input);
        Refused(input, () => writer.Complete(json.Stream, bin.Stream, Path.GetFileName(binPath)));
        bin.Commit();
        json.Commit();
    }

    /// <summary>
    /// Where <c>--bin</c> writes the buffer of <paramref name="gltf"/>: beside it, named after it with <c>.bin</c>;
    /// for a symbolic link, beside the link's final target and named after the target, so that the glTF's
    /// reference to it holds where the file really is.
    /// </summary>
    public static string BufferPath(string gltf)
    {
        string target = SafeFileOutput.ResolveTarget(Path.GetFullPath(gltf));
        return Path.ChangeExtension(string.Equals(target, Path.GetFullPath(gltf), StringComparison.Ordinal) ? gltf : target, ".bin");
    }

    /// <summary>
    /// Runs <paramref name="work"/>, turning the library's "does not fit glTF" (<see cref="ArgumentException"/>) into the
    /// input's error, in the form <c>file: error: ...</c>, without .NET's "(Parameter ...)".
    /// </summary>
    private static void Refused(string source, Action work)
    {
        try
        {
            work();
        }
        catch (ArgumentException e)
        {
            string message = e.ParamName is string name && e.Message.EndsWith($" (Parameter '{name}')", StringComparison.Ordinal)
                ? e.Message[..^$" (Parameter '{name}')".Length]
                : e.Message;
            string prefix = source + ": ";
            message = message.StartsWith(prefix + "error: ", StringComparison.Ordinal) ? message[(prefix.Length + "error: ".Length)..]
                : message.StartsWith(prefix, StringComparison.Ordinal) ? message[prefix.Length..]
                : message;
            throw new CliErrorException($"{prefix}error: {message}");
        }
    }
}
