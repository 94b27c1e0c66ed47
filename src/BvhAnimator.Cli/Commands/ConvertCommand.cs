using System.Globalization;
using BvhAnimator.ChannelTables;
using BvhAnimator.Gltf;

namespace BvhAnimator.Cli;

/// <summary><c>bvhanimator convert IN -o OUT [edits]</c>: rewrites a BVH file (<c>-o -</c>: to standard output).</summary>
internal static class ConvertCommand
{
    public static void Validate(ParsedArgs args)
    {
        if (args.Output is null)
        {
            throw new UsageException("convert needs -o OUT.bvh (or -o - for standard output)");
        }

        PositionsCommand.Validate(args);
        ValidateTables(args);
        GltfOutput.Validate(args);
    }

    /// <summary>Values read, edited and exported at a time when a glTF streams: 64 KiB of doubles, below the large-object heap's threshold, so each piece is cheap garbage.</summary>
    private const int ChunkValues = 8192;

    public static void Run(ParsedArgs args, FileJob job)
    {
        GltfFormat? gltf = GltfOutput.FormatOf(args, job.Output);
        // A lenient reader may end early, and resampling needs the frame count first: that one loads the take.
        if (gltf is GltfFormat streamed && args.Text("--hierarchy") is null && !(args.Lenient && args.Has("--fps")))
        {
            RunStreamed(args, job, streamed);
            return;
        }

        BvhData data = args.Text("--hierarchy") is string hierarchy ? LoadTable(job, hierarchy) : CliApp.Load(job.Input, job.Stdin, args.Lenient);
        job.Warn(data.Warnings);
        (data, BvhTranslationMode mode) = Edit(data, args);
        if (gltf is GltfFormat format)
        {
            using GltfStreamWriter writer = GltfOutput.Open(data, mode, args, format);
            GltfOutput.Add(writer, data);
            GltfOutput.Complete(writer, job);
            job.Frames = data.FrameCount;
            return;
        }

        // The whole input is in memory by now: convert may write over it (input: null).
        using var target = OutputTarget.Open(job.Output, job.Stdout, input: null);
        BvhWriter.Write(data, target.Stream, new BvhWriteOptions { Decimals = args.Int("--decimals") });
        job.Frames = data.FrameCount;
        target.Commit();
    }

    /// <summary>
    /// glTF from a BVH file: read, resampled (--fps), edited and exported <see cref="ChunkValues"/> values at a time,
    /// so memory stays bounded whatever the take's length.
    /// </summary>
    private static void RunStreamed(ParsedArgs args, FileJob job, GltfFormat format)
    {
        using BvhReader reader = CliApp.Open(job.Input, job.Stdin, args.Lenient);
        (int start, int end) = args.Frames.Resolve(reader.DeclaredFrameCount);
        end = Math.Min(end, reader.DeclaredFrameCount);
        int channels = reader.ChannelCount;
        int chunkFrames = Math.Max(1, ChunkValues / Math.Max(1, channels));
        while (reader.FramesRead < start && reader.ReadFrames(Math.Min(chunkFrames, start - reader.FramesRead)).FrameCount > 0)
        {
            job.Progress?.Report(reader.FramesRead);
        }

        BvhResampler? resampler = args.Number("--fps") is double rate
            ? new BvhResampler(reader.Skeleton, Math.Max(0, end - start), reader.FrameTime, rate, OptionValues.Interpolation(args))
            : null;
        double frameTime = resampler?.FrameTime ?? reader.FrameTime;
        (BvhData shape, BvhTranslationMode mode) = EditFrames(new BvhData(reader.Skeleton, 0, frameTime, [], reader.SourceName), args);
        using GltfStreamWriter writer = GltfOutput.Open(shape, mode, args, format);
        long frames = resampler?.FrameCount ?? end - start;
        if (frames > writer.MaxFrames)
        {
            string atRate = resampler is null ? "" : string.Create(CultureInfo.InvariantCulture, $" at {args.Number("--fps"):R} fps");
            throw new CliErrorException($"{reader.SourceName}: error: {frames} frames{atRate} do not fit one glTF of this skeleton (at most {writer.MaxFrames}: its buffer's lengths are 32-bit); export fewer frames (--frames) or a lower rate (--fps)");
        }

        void Export(BvhData piece, int first)
        {
            BvhData edited = EditFrames(piece, args).Data;
            ThrowIfTranslationsOverflow(edited, mode, first);
            GltfOutput.Add(writer, edited);
        }

        double[] resampled = new double[chunkFrames * channels];
        int held = 0;
        while (reader.ReadFrames(Math.Min(chunkFrames, Math.Max(0, end - reader.FramesRead))) is { FrameCount: > 0 } chunk)
        {
            if (resampler is null)
            {
                Export(chunk, reader.FramesRead - chunk.FrameCount);
            }

            for (int f = 0; resampler is not null && f < chunk.FrameCount; f++)
            {
                resampler.Add(chunk.GetFrame(f));
                while (resampler.TryRead(resampled.AsSpan(held * channels, channels)))
                {
                    if (++held == chunkFrames)
                    {
                        Export(new BvhData(reader.Skeleton, held, frameTime, resampled, reader.SourceName), (int)resampler.FramesRead - held);
                        held = 0;
                    }
                }
            }

            job.Progress?.Report(reader.FramesRead);
        }

        if (held > 0)
        {
            Export(new BvhData(reader.Skeleton, held, frameTime, resampled[..(held * channels)], reader.SourceName), (int)resampler!.FramesRead - held);
        }

        job.Warn(reader.Warnings);
        GltfOutput.Complete(writer, job);
        job.Frames = writer.FrameCount;
    }

    /// <summary>Whether an input is a channel table: a .csv file (standard input is one when --hierarchy is given).</summary>
    private static bool IsTable(string input) => input.EndsWith(".csv", StringComparison.OrdinalIgnoreCase);

    /// <summary>A channel table needs --hierarchy, and --hierarchy needs channel tables.</summary>
    private static void ValidateTables(ParsedArgs args)
    {
        string? hierarchy = args.Text("--hierarchy");
        if (hierarchy is null)
        {
            if (args.Inputs.FirstOrDefault(IsTable) is string table)
            {
                throw new UsageException($"'{table}' is a channel table: convert needs --hierarchy FILE.bvh, the BVH file it was written from");
            }

            return;
        }

        if (hierarchy.Length == 0)
        {
            throw new UsageException("--hierarchy needs a file name, not an empty string");
        }

        if (args.Inputs.FirstOrDefault(i => !IsTable(i) && i != "-") is string other)
        {
            throw new UsageException($"--hierarchy goes with channel tables (.csv) as input; '{other}' is not a .csv file (a BVH file has its own hierarchy)");
        }

        if (hierarchy == "-" && args.Inputs.Contains("-"))
        {
            throw new UsageException("the channel table and --hierarchy cannot both be standard input ('-')");
        }

        if (args.Lenient)
        {
            throw new UsageException("--lenient salvages damaged BVH motion; a channel table is read strictly");
        }
    }

    /// <summary>Rebuilds a take from a channel table on the hierarchy and frame time of <paramref name="hierarchy"/> (only its header is read).</summary>
    private static BvhData LoadTable(FileJob job, string hierarchy)
    {
        BvhSkeleton skeleton;
        double frameTime;
        using (BvhReader bvh = CliApp.Open(hierarchy, job.Stdin))
        {
            skeleton = bvh.Skeleton;
            frameTime = bvh.FrameTime;
            job.Warn(bvh.Warnings);
        }

        return CliApp.WithFileErrors(job.Input, () => job.Input == "-"
            ? ChannelTableReader.Read(job.Stdin, skeleton, frameTime, "<stdin>")
            : ChannelTableReader.ReadFile(job.Input, skeleton, frameTime));
    }

    /// <summary>Applies convert's edits in their fixed order (range, rate, axes, rotation order, scale, translation) and checks the result's positions; returns the result's translation convention too.</summary>
    private static (BvhData Data, BvhTranslationMode Mode) Edit(BvhData data, ParsedArgs args)
    {
        (int start, int end) = args.Frames.Resolve(data.FrameCount);
        int first = start; // the input's number of the edited take's frame 0, for messages (none once resampled)
        try
        {
            if (start != 0 || end != data.FrameCount)
            {
                data = BvhEdit.Slice(data, start, end);
            }

            if (args.Number("--fps") is double rate)
            {
                long frames = BvhEdit.ResampledFrameCount(data, rate);
                if (frames > BvhEdit.MaxResampledFrames || frames * data.ChannelCount > BvhEdit.MaxResampledValues)
                {
                    throw new UsageException(string.Create(CultureInfo.InvariantCulture, $"--fps {rate:R} would make {(frames == long.MaxValue ? "more" : frames)} frames of {data.ChannelCount} channels; convert makes at most {BvhEdit.MaxResampledFrames} frames and {BvhEdit.MaxResampledValues} values"));
                }

                data = BvhEdit.Resample(data, rate, OptionValues.Interpolation(args));
                first = 0;
            }
        }
        catch (BvhOverflowException e)
        {
            throw e.At(data.SourceName, -1);
        }

        (data, BvhTranslationMode mode) = EditFrames(data, args);
        ThrowIfPositionsOverflow(data, mode, first);
        return (data, mode);
    }

    /// <summary>The edits that change each frame on its own (axes, rotation order, scale, translation), so that they apply to a whole take or to a piece of one alike.</summary>
    private static (BvhData Data, BvhTranslationMode Mode) EditFrames(BvhData data, ParsedArgs args)
    {
        BvhTranslationMode mode = OptionValues.Translation(args);
        try
        {
            if (OptionValues.Axes(args) is Matrix4d b)
            {
                data = BvhEdit.ChangeBasis(data, b, mode);
                mode = BvhTranslationMode.Replace;
            }

            if (OptionValues.Order(args) is EulerOrder o)
            {
                data = BvhEdit.ChangeRotationOrder(data, o);
            }

            if (args.Number("--scale") is double s)
            {
                data = BvhEdit.Scale(data, s);
            }

            if (args.Text("--to-translation") is string word && OptionValues.Translation(word) is var to && to != mode)
            {
                data = BvhEdit.ConvertTranslation(data, mode, to);
                mode = to;
            }
        }
        catch (BvhOverflowException e)
        {
            throw e.At(data.SourceName, -1);
        }

        return (data, mode);
    }

    /// <summary>Evaluates every frame of an edited take (frame 0 being frame <paramref name="first"/>), so that what convert writes has finite times and world positions (a scale can overflow).</summary>
    private static void ThrowIfPositionsOverflow(BvhData data, BvhTranslationMode mode, int first)
    {
        if (data.FrameCount > 0)
        {
            // Frame times grow with the frame: the last one is the largest (the positions output fails there too).
            int last = first + data.FrameCount - 1;
            try
            {
                BvhOverflowException.CheckTime(last * data.FrameTime, last);
            }
            catch (BvhOverflowException e)
            {
                throw e.At(data.SourceName, last);
            }
        }

        var kinematics = new ForwardKinematics(data.Skeleton, mode);
        var positions = new Vector3d[kinematics.NodeCount];
        for (int frame = 0; frame < data.FrameCount; frame++)
        {
            try
            {
                kinematics.ComputePositions(data.GetFrame(frame), positions);
            }
            catch (BvhOverflowException e)
            {
                throw e.At(data.SourceName, first + frame);
            }
        }
    }

    /// <summary>
    /// The streamed glTF's check, cheaper than <see cref="ThrowIfPositionsOverflow"/>: glTF stores local translations, not
    /// world positions, and a take whose local translations fit float32 (which the writer checks) has finite world
    /// positions. This names a translation an edit made infinite with the input's frame (frame 0 being <paramref name="first"/>).
    /// </summary>
    private static void ThrowIfTranslationsOverflow(BvhData data, BvhTranslationMode mode, int first)
    {
        var kinematics = new ForwardKinematics(data.Skeleton, mode);
        var translations = new Vector3d[kinematics.NodeCount];
        for (int frame = 0; frame < data.FrameCount; frame++)
        {
            kinematics.ComputeLocalTranslations(data.GetFrame(frame), translations);
            for (int i = 0; i < translations.Length; i++)
            {
                if (!double.IsFinite(translations[i].X) || !double.IsFinite(translations[i].Y) || !double.IsFinite(translations[i].Z))
                {
                    throw new BvhOverflowException(data.SourceName, first + frame, data.Joints[i].Name, "local translation");
                }
            }
        }
    }
}
