using System.Globalization;
using System.Text;
using BvhAnimator.Internal;
using BvhAnimator.Output;

namespace BvhAnimator.Cli;

/// <summary><c>sample</c>, <c>matrices</c> and <c>convert</c>: poses at any time, world matrices, and BVH rewriting.</summary>
internal static class AnimationCommands
{
    /// <summary><c>bvhanimator sample FILE --time T [--time T2 ...] [options]</c>: positions at any playback time.</summary>
    public static int Sample(string[] args, Stream stdin, Stream stdout, TextWriter stderr)
    {
        var times = new List<double>();
        var common = new CommonOptions();
        var reader = new ArgumentReader(args);
        while (!reader.AtEnd)
        {
            string arg = reader.Next();
            if (arg is "-h" or "--help")
            {
                stdout.Write(Encoding.UTF8.GetBytes(HelpText.Sample));
                return CliApp.Success;
            }

            if (arg is "--time" or "-T")
            {
                string text = reader.TakeValue(arg);
                foreach (string part in text.Split(',', StringSplitOptions.RemoveEmptyEntries | StringSplitOptions.TrimEntries))
                {
                    times.Add(OptionRanges.Finite(arg, part));
                }

                continue;
            }

            common.Take(arg, reader, allowFormat: true);
        }

        string input = common.Input ?? throw new UsageException("sample needs an input file");
        if (times.Count == 0)
        {
            throw new UsageException("sample needs --time SECONDS (several: --time 0.5,1,1.5)");
        }

        BvhData data = CliApp.Load(input, stdin, common.Lenient);
        CliApp.WriteWarnings(data.Warnings, stderr);
        if (data.FrameCount == 0)
        {
            throw new CliErrorException($"{input}: error: the file has no frames to sample");
        }

        var sampler = new PoseSampler(data, common.Translation) { Interpolation = common.Interpolation, End = common.End, Speed = common.Speed };
        using var target = OutputTarget.Open(common.Output, stdout, input);
        var writer = BvhPositionWriter.Create(common.Format, target.Stream, data.Skeleton, data.FrameTime, data.SourceName, common.Precision);
        var positions = new Vector3d[sampler.NodeCount];
        for (int i = 0; i < times.Count; i++)
        {
            try
            {
                sampler.SamplePositions(times[i], positions);
                writer.WriteFrame(i, times[i], positions);
            }
            catch (ArgumentOutOfRangeException)
            {
                throw new UsageException(string.Create(CultureInfo.InvariantCulture, $"--time {times[i]:R} is outside the take (0 to {sampler.LastFrameTime:R} s at speed {common.Speed:R}); use --end clamp or loop"));
            }
            catch (BvhOverflowException e)
            {
                throw e.At(data.SourceName, i);
            }
        }

        writer.Complete();
        target.Commit();
        return CliApp.Success;
    }

    /// <summary>Positions resampled at <paramref name="fps"/>: the positions command's <c>--fps</c>.</summary>
    /// <remarks><paramref name="count"/> is <see cref="BvhEdit.ResampledFrameCount"/>; samples stream, one at a time.</remarks>
    public static void WriteResampled(BvhData data, CommonOptions common, double fps, int count, int start, int end, Stream output)
    {
        var sampler = new PoseSampler(data, common.Translation) { Interpolation = common.Interpolation };
        var writer = BvhPositionWriter.Create(common.Format, output, data.Skeleton, 1.0 / fps, data.SourceName, common.Precision);
        var positions = new Vector3d[sampler.NodeCount];
        for (int k = start; k < Math.Min(end, count); k++)
        {
            try
            {
                sampler.SamplePositions(FrameTiming.SampleTime(k, fps), positions);
                writer.WriteFrame(k, positions);
            }
            catch (BvhOverflowException e)
            {
                throw e.At(data.SourceName, k);
            }
        }

        writer.Complete();
    }

    /// <summary><c>bvhanimator matrices FILE [options]</c>: every node's world 4x4 matrix per frame.</summary>
    public static int Matrices(string[] args, Stream stdin, Stream stdout, TextWriter stderr)
    {
        var common = new CommonOptions { Format = PositionFormat.Csv };
        var reader = new ArgumentReader(args);
        while (!reader.AtEnd)
        {
            string arg = reader.Next();
            if (arg is "-h" or "--help")
            {
                stdout.Write(Encoding.UTF8.GetBytes(HelpText.Matrices));
                return CliApp.Success;
            }

            common.Take(arg, reader, allowFormat: true);
        }

        string input = common.Input ?? throw new UsageException("matrices needs an input file");
        if (common.Format is not (PositionFormat.Csv or PositionFormat.Json))
        {
            throw new UsageException("matrices writes --format csv or json");
        }

        using BvhReader bvh = CliApp.Open(input, stdin, common.Lenient);
        (int start, int end) = common.Frames.Resolve(bvh.DeclaredFrameCount);
        using var target = OutputTarget.Open(common.Output, stdout, input);
        var writer = new WorldMatrixWriter(target.Stream, bvh.Skeleton, bvh.FrameTime, bvh.SourceName, common.Format == PositionFormat.Json ? MatrixFormat.Json : MatrixFormat.Csv, common.Precision);
        var kinematics = new ForwardKinematics(bvh.Skeleton, common.Translation);
        double[] values = new double[bvh.ChannelCount];
        var world = new Matrix4d[kinematics.NodeCount];
        for (int frame = 0; frame < end && bvh.ReadFrame(values); frame++)
        {
            if (frame >= start)
            {
                try
                {
                    kinematics.ComputeWorldMatrices(values, world);
                    writer.WriteFrame(frame, frame * bvh.FrameTime, world);
                }
                catch (BvhOverflowException e)
                {
                    throw e.At(bvh.SourceName, frame);
                }
            }
        }

        if (bvh.FramesRead >= bvh.DeclaredFrameCount)
        {
            bvh.ReadFrame(values); // past the last frame: checks what follows it, for warnings
        }

        writer.Complete();
        CliApp.WriteWarnings(bvh.Warnings, stderr);
        target.Commit();
        return CliApp.Success;
    }

    /// <summary><c>bvhanimator convert IN -o OUT [edits]</c>: rewrites a BVH file.</summary>
    public static int Convert(string[] args, Stream stdin, Stream stdout, TextWriter stderr)
    {
        var common = new CommonOptions();
        var reader = new ArgumentReader(args);
        double? fps = null;
        double? scale = null;
        EulerOrder? order = null;
        BvhTranslationMode? toTranslation = null;
        Matrix4d? basis = null;
        int decimals = 6;
        while (!reader.AtEnd)
        {
            string arg = reader.Next();
            switch (arg)
            {
                case "-h" or "--help":
                    stdout.Write(Encoding.UTF8.GetBytes(HelpText.Convert));
                    return CliApp.Success;
                case "--fps":
                    fps = OptionRanges.Number(arg, reader.TakeValue(arg), OptionRanges.MinFps, OptionRanges.MaxFps);
                    break;
                case "--scale":
                    scale = OptionRanges.Scale(arg, reader.TakeValue(arg));
                    break;
                case "--rotation-order":
                    string text = reader.TakeValue(arg);
                    order = EulerOrders.TryParse(text, out EulerOrder parsed) ? parsed : throw new UsageException($"--rotation-order takes XYZ, XZY, YXZ, YZX, ZXY or ZYX, not '{text}'");
                    break;
                case "--to-translation":
                    toTranslation = CommonOptions.ParseTranslation(arg, reader.TakeValue(arg));
                    break;
                case "--axes":
                    basis = ParseAxes(reader.TakeValue(arg));
                    break;
                case "--decimals":
                    decimals = reader.TakeInt(arg, 0, OptionRanges.MaxPrecision);
                    break;
                default:
                    common.Take(arg, reader, allowFormat: false);
                    break;
            }
        }

        string input = common.Input ?? throw new UsageException("convert needs an input file");
        if (common.Output is null or "-")
        {
            throw new UsageException("convert needs -o OUT.bvh");
        }

        BvhData data = CliApp.Load(input, stdin, common.Lenient);
        CliApp.WriteWarnings(data.Warnings, stderr);
        data = Edit(data, common, fps, basis, order, scale, toTranslation);

        // The whole input is in memory by now: convert may write over it (input: null).
        using var target = OutputTarget.Open(common.Output, stdout, input: null);
        BvhWriter.Write(data, target.Stream, new BvhWriteOptions { Decimals = decimals });
        target.Commit();
        return CliApp.Success;
    }

    /// <summary>Applies convert's edits in their fixed order (range, rate, axes, rotation order, scale, translation) and checks the result's positions.</summary>
    private static BvhData Edit(BvhData data, CommonOptions common, double? fps, Matrix4d? basis, EulerOrder? order, double? scale, BvhTranslationMode? toTranslation)
    {
        (int start, int end) = common.Frames.Resolve(data.FrameCount);
        BvhTranslationMode mode = common.Translation;
        try
        {
            if (start != 0 || end != data.FrameCount)
            {
                data = BvhEdit.Slice(data, start, end);
            }

            if (fps is double rate)
            {
                long frames = BvhEdit.ResampledFrameCount(data, rate);
                if (frames > BvhEdit.MaxResampledFrames || frames * data.ChannelCount > BvhEdit.MaxResampledValues)
                {
                    throw new UsageException(string.Create(CultureInfo.InvariantCulture, $"--fps {rate:R} would make {(frames == long.MaxValue ? "more" : frames)} frames of {data.ChannelCount} channels; convert makes at most {BvhEdit.MaxResampledFrames} frames and {BvhEdit.MaxResampledValues} values"));
                }

                data = BvhEdit.Resample(data, rate, common.Interpolation);
            }

            if (basis is Matrix4d b)
            {
                data = BvhEdit.ChangeBasis(data, b, mode);
                mode = BvhTranslationMode.Replace;
            }

            if (order is EulerOrder o)
            {
                data = BvhEdit.ChangeRotationOrder(data, o);
            }

            if (scale is double s)
            {
                data = BvhEdit.Scale(data, s);
            }

            if (toTranslation is BvhTranslationMode to && to != mode)
            {
                data = BvhEdit.ConvertTranslation(data, mode, to);
                mode = to;
            }

            ThrowIfPositionsOverflow(data, mode);
        }
        catch (BvhOverflowException e)
        {
            throw e.At(data.SourceName, -1);
        }


        return data;
    }

    /// <summary>Evaluates every frame of an edited take, so that what convert writes has finite times and world positions (a scale can overflow).</summary>
    private static void ThrowIfPositionsOverflow(BvhData data, BvhTranslationMode mode)
    {
        if (data.FrameCount > 0)
        {
            // Frame times grow with the frame: the last one is the largest (the positions output fails there too).
            BvhOverflowException.CheckTime((data.FrameCount - 1) * data.FrameTime, data.FrameCount - 1);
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
                throw e.At(data.SourceName, frame);
            }
        }
    }

    private static Matrix4d ParseAxes(string text) => text.ToUpperInvariant() switch
    {
        "Y-UP-TO-Z-UP" => BvhEdit.YUpToZUp,
        "Z-UP-TO-Y-UP" => BvhEdit.ZUpToYUp,
        "UNITY" or "LEFT-HANDED" => BvhEdit.RightToLeftHanded,
        _ => throw new UsageException($"--axes takes y-up-to-z-up, z-up-to-y-up or unity, not '{text}'"),
    };
}

/// <summary>Options shared by the commands that read one BVH file.</summary>
internal sealed class CommonOptions
{
    public string? Input { get; private set; }

    public string? Output { get; private set; }

    public PositionFormat Format { get; set; } = PositionFormat.Text;

    public FrameRange Frames { get; private set; } = FrameRange.All;

    public BvhTranslationMode Translation { get; set; } = BvhTranslationMode.Replace;

    public InterpolationMode Interpolation { get; set; } = InterpolationMode.Slerp;

    public PlaybackEnd End { get; private set; } = PlaybackEnd.Clamp;

    public double Speed { get; private set; } = 1.0;

    public int Precision { get; set; } = 6;

    public bool Lenient { get; private set; }

    public static PositionFormat ParseFormat(string text) => text.ToUpperInvariant() switch
    {
        "TEXT" => PositionFormat.Text,
        "CSV" => PositionFormat.Csv,
        "JSON" => PositionFormat.Json,
        _ => throw new UsageException($"--format takes text, csv or json, not '{text}'"),
    };

    public static InterpolationMode ParseInterpolation(string text) => text.ToUpperInvariant() switch
    {
        "SLERP" => InterpolationMode.Slerp,
        "NEAREST" => InterpolationMode.Nearest,
        _ => throw new UsageException($"--interpolate takes slerp or nearest, not '{text}'"),
    };

    public static BvhTranslationMode ParseTranslation(string option, string text) => text.ToUpperInvariant() switch
    {
        "REPLACE" => BvhTranslationMode.Replace,
        "ADD" => BvhTranslationMode.Add,
        _ => throw new UsageException($"{option} takes replace or add, not '{text}'"),
    };

    private static readonly string[] s_known =
        ["--format", "-f", "--frames", "--translation", "-t", "--interpolate", "--end", "--speed", "--precision", "-p", "--output", "-o", "--lenient", "--time",
         "--fps", "--scale", "--rotation-order", "--to-translation", "--axes", "--decimals", "--help", "-h"];

    /// <summary>Takes one argument (and its value) that every such command understands.</summary>
    public void Take(string arg, ArgumentReader reader, bool allowFormat)
    {
        switch (arg)
        {
            case "-f" or "--format" when allowFormat:
                Format = ParseFormat(reader.TakeValue(arg));
                break;
            case "--frames":
                Frames = FrameRange.Parse(reader.TakeValue(arg));
                break;
            case "-t" or "--translation":
                Translation = ParseTranslation(arg, reader.TakeValue(arg));
                break;
            case "--interpolate":
                Interpolation = ParseInterpolation(reader.TakeValue(arg));
                break;
            case "--end":
                string end = reader.TakeValue(arg);
                End = end.ToUpperInvariant() switch
                {
                    "CLAMP" => PlaybackEnd.Clamp,
                    "LOOP" => PlaybackEnd.Loop,
                    "ERROR" => PlaybackEnd.Error,
                    _ => throw new UsageException($"--end takes clamp, loop or error, not '{end}'"),
                };
                break;
            case "--speed":
                Speed = OptionRanges.Number(arg, reader.TakeValue(arg), OptionRanges.MinSpeed, OptionRanges.MaxSpeed);
                break;
            case "-p" or "--precision":
                Precision = reader.TakeInt(arg, 0, OptionRanges.MaxPrecision);
                break;
            case "-o" or "--output":
                Output = reader.TakeValue(arg);
                break;
            case "--lenient":
                reader.RejectInlineValue(arg);
                Lenient = true;
                break;
            default:
                if (arg != "-" && ArgumentReader.IsOption(arg))
                {
                    throw Suggest.UnknownOption(arg, s_known);
                }

                if (Input is not null)
                {
                    throw new UsageException($"one input file is expected, but '{Input}' and '{arg}' were given");
                }

                Input = arg;
                break;
        }
    }
}
