using System.Globalization;

namespace BvhAnimator.Cli;

/// <summary><c>bvhanimator sample FILE --time T [--time T2 ...] [options]</c>: positions at any playback time.</summary>
internal static class SampleCommand
{
    public static void Validate(ParsedArgs args)
    {
        if (args.Times.Count == 0)
        {
            throw new UsageException("sample needs --time SECONDS (several: --time 0.5,1,1.5)");
        }
    }

    public static void Run(ParsedArgs args, FileJob job)
    {
        List<double> times = args.Times;
        BvhData data = CliApp.Load(job.Input, job.Stdin, args.Lenient);
        job.Warn(data.Warnings);
        if (data.FrameCount == 0)
        {
            throw new CliErrorException($"{job.Input}: error: the file has no frames to sample");
        }

        NodeSelection? nodes = OptionValues.Nodes(args, data.Skeleton);
        double speed = args.Number("--speed") ?? 1.0;
        var sampler = new PoseSampler(data, OptionValues.Translation(args)) { Interpolation = OptionValues.Interpolation(args), End = OptionValues.End(args), Speed = speed };
        using var target = OutputTarget.Open(job.Output, job.Stdout, job.Input);
        using var source = SampledFrameSource.AtTimes(sampler, times);
        try
        {
            FrameWriter.Write(source, target.Stream, PositionsCommand.TextOptions(args, nodes), threads: 1);
        }
        catch (ArgumentOutOfRangeException) when (source.Index >= 0 && source.Index < times.Count)
        {
            throw new UsageException(string.Create(CultureInfo.InvariantCulture, $"--time {times[source.Index]:R} is outside the take (0 to {sampler.LastFrameTime:R} s at speed {speed:R}); use --end clamp or loop"));
        }

        job.Frames = times.Count;
        target.Commit();
    }
}
