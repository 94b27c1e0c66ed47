using System.Globalization;
using BvhAnimator.ChannelTables;
using BvhAnimator.Gltf;
using BvhAnimator.IO;

namespace BvhAnimator.Cli;

/// <summary><c>bvhanimator convert IN -o OUT [edits]</c>: rewrites a BVH file (<c>-o -</c>: to standard output).</summary>
internal static class ConvertCommand
{
    public static void Validate(ParsedArgs args)
    {
        PositionsCommand.Validate(args);
        ValidateTables(args);
        ValidateMirror(args);
        GltfOutput.Validate(args);
        ConvertMerge.Validate(args);
        JointEditOptions.Validate(args);
    }

    public static void Run(ParsedArgs args, FileJob job)
    {
        GltfFormat? gltf = GltfOutput.FormatOf(args, job.Output);
        if (gltf is GltfFormat format)
        {
            using BvhReader? reader = StreamsBvh(args) ? CliApp.Open(job.Input, job.Stdin, args.Lenient) : null;
            using Edited frames = Edit(Source(args, job, reader), args, bvhOutput: false, job);
            job.Frames = GltfOutput.Write(frames.Source, frames.Frames, frames.FrameTime, frames.Mode, args, format, job, beforeWriting: () => Warn(job, reader));
            frames.RootMotion?.Commit();
            return;
        }

        // The output may be the input. Through a temporary file renamed at the end, the input is read as it was: it streams.
        // Written in place (standard output or /dev/fd/N on the input itself), the whole take is read first.
        bool overInput = job.Input != "-" && SafeFileOutput.IsSameFile(job.Input, job.Output is null or "-" ? "/dev/stdout" : job.Output);
        OutputTarget? target = overInput ? OutputTarget.Open(job.Output, job.Stdout, input: null) : null;
        try
        {
            bool load = target?.IsInPlace ?? false;
            using (BvhReader? reader = StreamsBvh(args) && !load ? CliApp.Open(job.Input, job.Stdin, args.Lenient) : null)
            using (Edited frames = Edit(Source(args, job, reader), args, bvhOutput: true, job))
            {
                target ??= OutputTarget.Open(job.Output, job.Stdout, input: null);
                using var sink = new BvhFrameSink(target.Stream, new BvhWriteOptions { Precision = args.Int("--precision") });
                job.Frames = FramePipeline.Run(frames.Source, new FinitePosesSink(sink, frames.Mode, frames.First), threads: 1);
                Warn(job, reader);
                frames.RootMotion?.Commit();
            }

            target.Commit();
        }
        finally
        {
            target?.Dispose();
        }
    }

    /// <summary>--mirror-axis and --mirror-pairs go with --mirror; the pairs' syntax is checked before any work (their names, per input).</summary>
    private static void ValidateMirror(ParsedArgs args)
    {
        if (!args.Flag("--mirror") && (args.Has("--mirror-axis") || args.Has("--mirror-pairs")))
        {
            throw new UsageException($"{(args.Has("--mirror-axis") ? "--mirror-axis" : "--mirror-pairs")} goes with --mirror");
        }

        OptionValues.MirrorOverrides(args);
    }

    /// <summary>Whether the input is a BVH file read as a stream: not a channel table, and not a lenient one resampled (a lenient reader may end early, and resampling needs the frame count first: that one loads the take).</summary>
    internal static bool StreamsBvh(ParsedArgs args) => args.Text("--hierarchy") is null && !(args.Lenient && args.Has("--fps"));

    internal static void Warn(FileJob job, BvhReader? reader)
    {
        if (reader is not null)
        {
            job.Warn(reader.Warnings);
        }
    }

    /// <summary>
    /// The input's frames in the range asked for: the reader's, streamed; else a channel table's, streamed unless a range or
    /// rate needs its frame count; else the loaded take.
    /// </summary>
    internal static Edited Source(ParsedArgs args, FileJob job, BvhReader? reader)
    {
        if (reader is not null)
        {
            (int start, int end) = args.Frames.Resolve(reader.DeclaredFrameCount);
            var source = FrameSource.FromReader(reader, start, end, job.Progress);
            return new(source, start, source.FrameCount ?? Math.Max(0, end - start));
        }

        if (args.Text("--hierarchy") is string hierarchy)
        {
            (BvhSkeleton skeleton, double frameTime) = ReadHierarchy(job, hierarchy);
            if (!args.Has("--frames") && !args.Has("--fps"))
            {
                return new(CliApp.WithFileErrors(job.Input, () => job.Input == "-"
                    ? ChannelTableReader.Open(job.Stdin, skeleton, frameTime, "<stdin>")
                    : ChannelTableReader.OpenFile(job.Input, skeleton, frameTime)), 0, null);
            }

            return Slice(args, CliApp.WithFileErrors(job.Input, () => job.Input == "-"
                ? ChannelTableReader.Read(job.Stdin, skeleton, frameTime, "<stdin>")
                : ChannelTableReader.ReadFile(job.Input, skeleton, frameTime)));
        }

        BvhData data = CliApp.Load(job.Input, job.Stdin, args.Lenient);
        job.Warn(data.Warnings);
        return Slice(args, data);
    }

    private static Edited Slice(ParsedArgs args, BvhData data)
    {
        (int start, int end) = args.Frames.Resolve(data.FrameCount);
        var source = FrameSource.FromData(data, start, end);
        return new(source, start, source.FrameCount);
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

    /// <summary>The hierarchy and frame time of <paramref name="hierarchy"/>, the BVH file a channel table was written from (only its header is read).</summary>
    private static (BvhSkeleton Skeleton, double FrameTime) ReadHierarchy(FileJob job, string hierarchy)
    {
        using BvhReader bvh = CliApp.Open(hierarchy, job.Stdin);
        job.Warn(bvh.Warnings);
        return (bvh.Skeleton, bvh.FrameTime);
    }

    /// <summary>
    /// Applies convert's edits to the input's frames in their fixed order (rate, mirror, axes, rotation order, scale, translation), each a
    /// <see cref="FrameSource"/> wrapping the one before; the result carries its translation convention.
    /// </summary>
    internal static Edited Edit(Edited input, ParsedArgs args, bool bvhOutput, FileJob job)
    {
        Edited edited = input;
        try
        {
            if (args.Number("--fps") is double rate)
            {
                long frames = BvhEdit.ResampledFrameCount(input.Source.FrameCount ?? 0, input.Source.FrameTime, rate);
                int channels = input.Source.Skeleton.ChannelCount;
                if (bvhOutput && (frames > BvhEdit.MaxResampledFrames || frames * channels > BvhEdit.MaxResampledValues))
                {
                    throw new UsageException(string.Create(CultureInfo.InvariantCulture, $"--fps {rate:R} would make {(frames == long.MaxValue ? "more" : frames)} frames of {channels} channels; convert makes at most {BvhEdit.MaxResampledFrames} frames and {BvhEdit.MaxResampledValues} values"));
                }

                // More frames than a source counts cannot fit one glTF either: the glTF check says so (the edits' skeleton is the same).
                edited = frames > int.MaxValue
                    ? edited with { Frames = frames, FrameTime = 1.0 / rate }
                    : new(input.Source.Resample(rate, OptionValues.Interpolation(args)), 0, frames);
            }

            // remove/keep: after fps, before mirror (issue 22's order); globs name the input's joints
            edited = edited.With(JointEditOptions.RemoveOrKeep(edited.Source, args, OptionValues.Translation(args)));

            BvhTranslationMode mode = OptionValues.Translation(args);

            // mirror: after remove/keep, before in-place; the partners by the input's names, and the translation convention kept
            if (args.Flag("--mirror"))
            {
                FrameSource source = edited.Source;
                edited = edited.With(source.Mirror(OptionValues.MirrorAxis(args), OptionValues.Mirror(args, source.Skeleton), mode));
            }

            // In place (after remove/keep and mirror, before rename): the root's path is measured first for --root-motion.
            if (args.Text("--root-motion") is string rootMotion)
            {
                var tap = new RootMotionTap(edited.Source, rootMotion, OptionValues.Up(args), mode, job, args.Int("--precision"));
                edited = edited.With(tap) with { RootMotion = tap };
            }

            if (args.Has("--in-place"))
            {
                edited = edited.With(edited.Source.InPlace(OptionValues.Up(args), mode));
            }

            // rename: after mirror and in-place, before axes; the pairs name (and are checked on) the input's joints
            if (JointEditOptions.Renames(args, input.Source.Skeleton) is { } renames)
            {
                edited = edited.With(JointEditOptions.Rename(edited.Source, renames));
            }

            if (OptionValues.Axes(args) is Matrix4d b)
            {
                edited = edited.With(edited.Source.ChangeBasis(b, mode));
                mode = BvhTranslationMode.Replace;
            }

            if (OptionValues.Order(args) is EulerOrder o)
            {
                edited = edited.With(edited.Source.ChangeRotationOrder(o));
            }

            if (args.Number("--scale") is double s)
            {
                edited = edited.With(edited.Source.Scale(s));
            }

            if (args.Text("--to-translation") is string word && OptionValues.Translation(word) is var to && to != mode)
            {
                edited = edited.With(edited.Source.ConvertTranslation(mode, to));
                mode = to;
            }

            return edited with { Mode = mode };
        }
        catch
        {
            edited.Dispose(); // each edit owns the source it wraps; one that failed leaves the last that was made
            throw;
        }
    }

    /// <summary>The frames convert writes: the source (which owns the ones it wraps), the input's number of its first frame, how many it will give when that is known, its frame time for the glTF check, and the translation convention.</summary>
    internal sealed record Edited(FrameSource Source, int First, long? Frames) : IDisposable
    {
        public double FrameTime { get; init; } = Source.FrameTime;

        public BvhTranslationMode Mode { get; init; }

        /// <summary>The <c>--root-motion</c> table, committed once the output is written.</summary>
        public RootMotionTap? RootMotion { get; init; }

        public Edited With(FrameSource edited) => this with { Source = edited };

        public void Dispose() => Source.Dispose();
    }
}
