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

    /// <summary>The joints (nodes that are not End Sites) of the file's skeleton.</summary>
    public static int JointCount(string path)
    {
        using var reader = BvhReader.Open(path);
        return reader.Skeleton.Joints.Count(j => !j.IsEndSite);
    }

    /// <summary>Runs both passes on <paramref name="path"/> for at least a second, then lets background tier-1 compilation finish.</summary>
    public static void WarmUp(string path, int frames)
    {
        var clock = Stopwatch.StartNew();
        for (int i = 0; i < 3 || clock.Elapsed.TotalSeconds < 1; i++)
        {
            Measure(path, kinematics: false, frames);
            Measure(path, kinematics: true, frames);
        }

        Thread.Sleep(300);
    }

    /// <summary>
    /// One pass after a full collection: wall seconds, and CPU seconds of this whole process over the pass (all its
    /// threads: the pass, the GC, background compilation); <paramref name="kinematics"/> adds world positions per frame.
    /// </summary>
    public static Sample Measure(string path, bool kinematics, int expectedFrames)
    {
        GC.Collect();
        GC.WaitForPendingFinalizers();
        double cpuBefore = CpuSeconds();
        long start = Stopwatch.GetTimestamp();
        int frames = kinematics ? ParseWithKinematics(path) : ParseOnly(path);
        double wall = Stopwatch.GetElapsedTime(start).TotalSeconds;
        double cpu = CpuSeconds() - cpuBefore;
        if (frames != expectedFrames)
        {
            throw new InvalidDataException($"{path}: read {frames} frames, expected {expectedFrames}");
        }

        return new Sample(wall, cpu, null, 0, "");
    }

    /// <summary>This process's user + system seconds: getrusage on Linux, <see cref="Process.TotalProcessorTime"/> elsewhere.</summary>
    private static double CpuSeconds()
    {
        if (OperatingSystem.IsLinux())
        {
            long[] usage = new long[LibC.RusageLongs];
            if (LibC.GetRusage(0, usage) == 0)
            {
                return usage[0] + (usage[1] / 1e6) + usage[2] + (usage[3] / 1e6);
            }
        }

        using var self = Process.GetCurrentProcess();
        return self.TotalProcessorTime.TotalSeconds;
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
