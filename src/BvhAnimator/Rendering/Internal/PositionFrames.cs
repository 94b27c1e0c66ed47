namespace BvhAnimator.Internal;

/// <summary>
/// The renderers' sink: every <c>stride</c>-th frame's world positions (frames <c>0, stride, 2 * stride, ...</c>) handed to a
/// callback, fed by <see cref="FramePipeline.Run"/>, which names the file and frame of an overflow.
/// </summary>
internal sealed class PositionFrames(ForwardKinematics kinematics, int stride, Action<int, Vector3d[]> visit) : IFrameSink
{
    private readonly Vector3d[] _positions = new Vector3d[kinematics.NodeCount];

    /// <summary>Hands the positions of frames <c>[start, end)</c> of <paramref name="data"/> whose number is a multiple of <paramref name="stride"/> to <paramref name="visit"/>, in order.</summary>
    /// <remarks>The array handed over is reused from frame to frame.</remarks>
    /// <exception cref="BvhOverflowException">A position is not finite (with the file and frame).</exception>
    public static void Visit(BvhData data, ForwardKinematics kinematics, int start, int end, int stride, Action<int, Vector3d[]> visit)
    {
        using var source = FrameSource.FromData(data, start, end);
        using var sink = new PositionFrames(kinematics, stride, visit);
        FramePipeline.Run(source, sink, threads: 1);
    }

    public void Begin(BvhSkeleton skeleton, double frameTime, string sourceName, int? frameCount)
    {
    }

    public void WriteFrame(int index, double time, ReadOnlySpan<double> values)
    {
        if (index % stride == 0)
        {
            kinematics.ComputePositions(values, _positions);
            visit(index, _positions);
        }
    }

    public void Complete()
    {
    }

    public void Dispose()
    {
    }
}
