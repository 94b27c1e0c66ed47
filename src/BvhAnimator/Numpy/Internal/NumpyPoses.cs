using BvhAnimator.Numpy;

namespace BvhAnimator.Internal;

/// <summary>
/// The poses <see cref="NumpyExport"/> writes, one frame at a time: a streaming reader's frames, a loaded
/// take's frames, or a loaded take resampled. Each <see cref="Next"/> evaluates the next frame of <c>[start, end)</c>.
/// </summary>
internal abstract class NumpyPoses
{
    private NumpyPoses(BvhSkeleton skeleton, string sourceName, double frameTime, int start, int expected, bool certain)
    {
        Skeleton = skeleton;
        SourceName = sourceName;
        FrameTime = frameTime;
        Start = start;
        Frame = start - 1;
        ExpectedCount = expected;
        CountIsCertain = certain;
    }

    public BvhSkeleton Skeleton { get; }

    public string SourceName { get; }

    /// <summary>Seconds per frame written.</summary>
    public double FrameTime { get; }

    /// <summary>The first frame written.</summary>
    public int Start { get; }

    /// <summary>The frame number of the pose <see cref="Next"/> last evaluated.</summary>
    public int Frame { get; protected set; }

    /// <summary>The frames that will be written if the input holds them all.</summary>
    public int ExpectedCount { get; }

    /// <summary>
    /// Whether <see cref="ExpectedCount"/> is sure. A strict reader fails on a file that ends early, so its count is
    /// sure; a lenient one keeps the frames it has (<see cref="BvhReader.HasEveryDeclaredFrame"/>).
    /// </summary>
    public bool CountIsCertain { get; }

    public static NumpyPoses FromReader(BvhReader reader, BvhTranslationMode mode, int start, int end, IProgress<int>? progress)
    {
        int expected = Math.Max(0, Math.Min(end, reader.DeclaredFrameCount) - start);
        return new ReaderPoses(reader, new ForwardKinematics(reader.Skeleton, mode), start, end, expected, progress);
    }

    public static NumpyPoses FromData(BvhData data, BvhTranslationMode mode, int start, int end) =>
        new DataPoses(data, new ForwardKinematics(data.Skeleton, mode), start, Math.Min(end, data.FrameCount));

    public static NumpyPoses Resampled(BvhData data, BvhTranslationMode mode, double fps, InterpolationMode interpolation, int start, int end)
    {
        long count = BvhEdit.ResampledFrameCount(data, fps);
        if (count > int.MaxValue)
        {
            throw new ArgumentOutOfRangeException(nameof(fps), fps, $"Resampling would make more than {int.MaxValue} frames.");
        }

        var sampler = new PoseSampler(data, mode) { Interpolation = interpolation };
        return new SampledPoses(data, sampler, fps, start, (int)Math.Min(end, count));
    }

    /// <summary>Evaluates the next frame into <paramref name="positions"/> (and local <paramref name="rotations"/>, when not empty); false after the last.</summary>
    /// <exception cref="BvhOverflowException">A position is not finite (the file and frame filled in).</exception>
    public bool Next(Span<Vector3d> positions, Span<QuaternionD> rotations)
    {
        try
        {
            return Evaluate(positions, rotations);
        }
        catch (BvhOverflowException e)
        {
            throw e.At(SourceName, Frame);
        }
    }

    /// <summary>Called once every frame was evaluated.</summary>
    public virtual void Finish()
    {
    }

    protected abstract bool Evaluate(Span<Vector3d> positions, Span<QuaternionD> rotations);

    private sealed class ReaderPoses(BvhReader reader, ForwardKinematics kinematics, int start, int end, int expected, IProgress<int>? progress)
        : NumpyPoses(reader.Skeleton, reader.SourceName, reader.FrameTime, start, expected, certain: reader.HasEveryDeclaredFrame)
    {
        private readonly double[] _values = new double[reader.ChannelCount];

        protected override bool Evaluate(Span<Vector3d> positions, Span<QuaternionD> rotations)
        {
            while (reader.FramesRead < Start)
            {
                if (!reader.ReadFrame(_values))
                {
                    return false;
                }
            }

            if (reader.FramesRead >= end || !reader.ReadFrame(_values))
            {
                return false;
            }

            Frame = reader.FramesRead - 1;
            if ((Frame & 1023) == 1023)
            {
                progress?.Report(reader.FramesRead);
            }

            BvhOverflowException.CheckTime(Frame * FrameTime, Frame);
            kinematics.ComputePositions(_values, positions);
            if (!rotations.IsEmpty)
            {
                kinematics.ComputeLocalRotations(_values, rotations);
            }

            return true;
        }

        public override void Finish()
        {
            progress?.Report(reader.FramesRead);
            if (reader.FramesRead >= reader.DeclaredFrameCount)
            {
                reader.Finish(); // every frame was read: check what follows them for warnings
            }
        }
    }

    private sealed class DataPoses(BvhData data, ForwardKinematics kinematics, int start, int end)
        : NumpyPoses(data.Skeleton, data.SourceName, data.FrameTime, start, Math.Max(0, end - start), certain: true)
    {
        protected override bool Evaluate(Span<Vector3d> positions, Span<QuaternionD> rotations)
        {
            if (Frame + 1 >= end)
            {
                return false;
            }

            Frame++;
            BvhOverflowException.CheckTime(Frame * FrameTime, Frame);
            kinematics.ComputePositions(data.GetFrame(Frame), positions);
            if (!rotations.IsEmpty)
            {
                kinematics.ComputeLocalRotations(data.GetFrame(Frame), rotations);
            }

            return true;
        }
    }

    private sealed class SampledPoses(BvhData data, PoseSampler sampler, double fps, int start, int end)
        : NumpyPoses(data.Skeleton, data.SourceName, 1.0 / fps, start, Math.Max(0, end - start), certain: true)
    {
        protected override bool Evaluate(Span<Vector3d> positions, Span<QuaternionD> rotations)
        {
            if (Frame + 1 >= end)
            {
                return false;
            }

            Frame++;
            double time = FrameTiming.SampleTime(Frame, fps);
            sampler.SamplePositions(time, positions);
            if (!rotations.IsEmpty)
            {
                sampler.SampleLocalRotations(time, rotations);
            }

            return true;
        }
    }
}
