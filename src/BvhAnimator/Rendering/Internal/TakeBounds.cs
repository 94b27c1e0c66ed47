namespace BvhAnimator.Internal;

/// <summary>The axis-aligned bounding box of every node's world position over a take, shared by the camera framing and the renderers.</summary>
internal static class TakeBounds
{
    /// <summary>Every frame up to this many; longer takes are sampled evenly.</summary>
    private const int MaxSampledFrames = 2000;

    /// <summary>The stride that samples at most 2,000 frames: <c>ceil(FrameCount / 2000)</c>.</summary>
    public static int SampleStride(BvhData data) => (int)Math.Max(1L, ((long)data.FrameCount + MaxSampledFrames - 1) / MaxSampledFrames);

    /// <summary>The box over frames <c>0, stride, 2 * stride, ...</c>, per axis over finite coordinates.</summary>
    /// <returns>Min and max; <c>Any</c> is false (and the box empty, min above max) when no coordinate was finite.</returns>
    public static (Vector3d Min, Vector3d Max, bool Any) Measure(BvhData data, ForwardKinematics kinematics, int stride)
    {
        var positions = new Vector3d[kinematics.NodeCount];
        double minX = double.PositiveInfinity, minY = double.PositiveInfinity, minZ = double.PositiveInfinity;
        double maxX = double.NegativeInfinity, maxY = double.NegativeInfinity, maxZ = double.NegativeInfinity;
        for (long frame = 0; frame < data.FrameCount; frame += stride)
        {
            ComputePositions(data, kinematics, (int)frame, positions);
            foreach (Vector3d p in positions)
            {
                if (double.IsFinite(p.X))
                {
                    minX = Math.Min(minX, p.X);
                    maxX = Math.Max(maxX, p.X);
                }

                if (double.IsFinite(p.Y))
                {
                    minY = Math.Min(minY, p.Y);
                    maxY = Math.Max(maxY, p.Y);
                }

                if (double.IsFinite(p.Z))
                {
                    minZ = Math.Min(minZ, p.Z);
                    maxZ = Math.Max(maxZ, p.Z);
                }
            }
        }

        bool any = minX <= maxX && minY <= maxY && minZ <= maxZ;
        if (any && !(double.IsFinite(maxX - minX) && double.IsFinite(maxY - minY) && double.IsFinite(maxZ - minZ)))
        {
            throw new BvhOverflowException(data.SourceName, -1, null, "size of the take's bounding box");
        }

        return (new Vector3d(minX, minY, minZ), new Vector3d(maxX, maxY, maxZ), any);
    }

    /// <summary>A frame's positions, an overflow reported with the file and frame.</summary>
    public static void ComputePositions(BvhData data, ForwardKinematics kinematics, int frame, Span<Vector3d> positions)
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

    /// <summary>The centre of <c>[min, max]</c>, per axis <c>min / 2 + max / 2</c>: finite wherever both ends are.</summary>
    public static Vector3d Center(Vector3d min, Vector3d max) => (min / 2.0) + (max / 2.0);
}
