using System.Diagnostics;

namespace BvhAnimator.Benchmarks;

/// <summary>Single-threaded in-process measurements through the streaming <see cref="BvhReader"/>.</summary>
internal static class InProcessBenchmarks
{
    private static double s_sink;

    /// <summary>The number of positions per frame (joints and End Sites) of a file.</summary>
    public static int NodeCount(string path)
    {
        using var reader = BvhReader.Open(path);
        return new ForwardKinematics(reader.Skeleton).NodeCount;
    }

    /// <summary>Runs both passes on <paramref name="path"/> for at least a second, then lets background tier-1 compilation finish.</summary>
    public static void WarmUp(string path, int frames)
    {
        var clock = Stopwatch.StartNew();
        for (int i = 0; i < 3 || clock.Elapsed.TotalSeconds < 1; i++)
        {
            Measure(path, kinematics: false, runs: 1, frames);
            Measure(path, kinematics: true, runs: 1, frames);
        }

        Thread.Sleep(300);
    }

    /// <summary>Median seconds of <paramref name="runs"/> passes; <paramref name="kinematics"/> adds world positions per frame.</summary>
    public static double Measure(string path, bool kinematics, int runs, int expectedFrames)
    {
        List<double> seconds = [];
        for (int i = 0; i < runs; i++)
        {
            GC.Collect();
            GC.WaitForPendingFinalizers();
            var clock = Stopwatch.StartNew();
            int frames = kinematics ? ParseWithKinematics(path) : ParseOnly(path);
            seconds.Add(clock.Elapsed.TotalSeconds);
            if (frames != expectedFrames)
            {
                throw new InvalidDataException($"{path}: read {frames} frames, expected {expectedFrames}");
            }
        }

        return Stats.Median(seconds);
    }

    private static int ParseOnly(string path)
    {
        using var reader = BvhReader.Open(path);
        double[] values = new double[reader.ChannelCount];
        while (reader.ReadFrame(values))
        {
        }

        s_sink += values.Length > 0 ? values[0] : 0;
        return reader.FramesRead;
    }

    private static int ParseWithKinematics(string path)
    {
        using var reader = BvhReader.Open(path);
        ForwardKinematics kinematics = new(reader.Skeleton);
        double[] values = new double[reader.ChannelCount];
        var positions = new Vector3d[kinematics.NodeCount];
        double sum = 0;
        while (reader.ReadFrame(values))
        {
            kinematics.ComputePositions(values, positions);
            sum += positions[^1].X;
        }

        s_sink += sum;
        return reader.FramesRead;
    }
}
