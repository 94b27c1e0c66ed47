using BvhAnimator.Output;

namespace BvhAnimator.Cli;

/// <summary><c>convert IN -o OUT.glb|OUT.gltf</c>: the edited take as glTF 2.0 (<see cref="GltfWriter"/>), with <c>--bin</c> a side buffer.</summary>
internal static class GltfOutput
{
    /// <summary>The glTF container an <c>-o</c> name asks for, by its extension (any case); null for BVH.</summary>
    public static GltfFormat? FormatOf(string? output, bool sideBuffer) =>
        Path.GetExtension(output ?? "").ToLowerInvariant() switch
        {
            ".glb" => GltfFormat.Binary,
            ".gltf" => sideBuffer ? GltfFormat.SeparateBuffer : GltfFormat.Embedded,
            _ => null,
        };

    /// <summary>Refuses the options that make no sense for the output chosen, before any work.</summary>
    public static void Validate(ParsedArgs args)
    {
        GltfFormat? format = FormatOf(args.Output, args.Flag("--bin"));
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

        if (args.Text("--axes") == "unity")
        {
            throw new UsageException("--axes unity makes a left-handed take, and glTF is right-handed (+Y up): export without it and let the engine's glTF importer convert");
        }

        if (args.Has("--decimals"))
        {
            throw new UsageException("--decimals is for BVH output; glTF stores float32 values");
        }
    }

    /// <summary>Writes the glTF (and with <c>--bin</c> its <c>.bin</c>), each through a temporary file renamed only when all is written.</summary>
    public static void Write(BvhData data, BvhTranslationMode mode, ParsedArgs args, FileJob job, GltfFormat format)
    {
        var options = new GltfWriteOptions { Format = format, TranslationMode = mode, BoneMesh = !args.Flag("--no-mesh") };
        string output = job.Output!;
        try
        {
            if (format != GltfFormat.SeparateBuffer)
            {
                using var target = OutputTarget.Open(output, job.Stdout, job.Input);
                GltfWriter.Write(data, target.Stream, options);
                target.Commit();
                return;
            }

            string binPath = Path.ChangeExtension(output, ".bin");
            using var bin = OutputTarget.Open(binPath, job.Stdout, job.Input);
            using var json = OutputTarget.Open(output, job.Stdout, job.Input);
            GltfWriter.Write(data, json.Stream, bin.Stream, Path.GetFileName(binPath), options);
            bin.Commit();
            json.Commit();
        }
        catch (ArgumentException e)
        {
            throw new CliErrorException(e.Message.StartsWith(data.SourceName + ":", StringComparison.Ordinal) ? e.Message : $"{data.SourceName}: error: {e.Message}");
        }
    }
}
