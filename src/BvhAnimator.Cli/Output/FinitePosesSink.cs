namespace BvhAnimator.Cli;

/// <summary>
/// convert's promise for a BVH file: what it writes has finite times and world positions (an edit can overflow them), checked
/// on the way to the sink. The frames' times grow with the frame, so when the count is known the last one's is checked before
/// anything is written; the overflow gets its file and frame from the driver.
/// </summary>
/// <param name="inner">The sink the frames go to; it is not disposed here.</param>
/// <param name="mode">The frames' translation convention.</param>
/// <param name="first">The input's number of the first frame (0 once resampled).</param>
internal sealed class FinitePosesSink(IFrameSink inner, BvhTranslationMode mode, int first) : IFrameSink
{
    private ForwardKinematics? _kinematics;
    private Vector3d[] _positions = [];

    public void Begin(BvhSkeleton skeleton, double frameTime, string sourceName, int? frameCount)
    {
        if (frameCount is int count and > 0)
        {
            int last = first + count - 1;
            CheckTime(last * frameTime, last);
        }

        _kinematics = new ForwardKinematics(skeleton, mode);
        _positions = new Vector3d[_kinematics.NodeCount];
        inner.Begin(skeleton, frameTime, sourceName, frameCount);
    }

    public void WriteFrame(int index, double time, ReadOnlySpan<double> values)
    {
        CheckTime(time, index);
        _kinematics!.ComputePositions(values, _positions);
        inner.WriteFrame(index, time, values);
    }

    public void Complete() => inner.Complete();

    /// <summary>A time that is not finite is an overflow of this frame; the driver adds the file.</summary>
    private static void CheckTime(double time, int frame)
    {
        if (!double.IsFinite(time))
        {
            throw new BvhOverflowException(null, frame, null, "time");
        }
    }

    public void Dispose()
    {
    }
}
