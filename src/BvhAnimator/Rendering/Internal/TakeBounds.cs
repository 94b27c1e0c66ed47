namespace BvhAnimator.Internal;

/// <summary>The axis-aligned bounding box of every node's world position over a take, shared by the camera framing and the renderers.</summary>
internal static class TakeBounds
{
    /// <summary>Every frame up to this many; longer takes are sampled evenly.</summary>
    private const int MaxSampledFrames = 2000;

    /// <summary>The stride that samples at most 2,000 frames: <c>ceil(FrameCount / 2000)</c>.</summary>
    public static int SampleStride(BvhData data) => (int)Math.Max(1L, ((long)data.FrameCount + MaxSampledFrames - 1) / MaxSampledFrames);

    /// <summary>The box over frames <c>0, stride, 2 * stride, ...</c>, per axis over finite coordinates (see <see cref="Of"/>).</summary>
    /// <returns>Min and max; <c>Any</c> is false (and the box empty, min above max) when some axis had no finite coordinate.</returns>
    /// <exception cref="BvhOverflowException">A position or the box's size overflows.</exception>
    public static (Vector3d Min, Vector3d Max, bool Any) Measure(BvhData data, ForwardKinematics kinematics, int stride)
    {
        var box = new Accumulator();
        PositionFrames.Visit(data, kinematics, 0, data.FrameCount, stride, (_, positions) =>
        {
            foreach (Vector3d p in positions)
            {
                box.Add(p);
            }
        });

        (Vector3d min, Vector3d max, bool any) = box.Result();
        if (any && !(double.IsFinite(max.X - min.X) && double.IsFinite(max.Y - min.Y) && double.IsFinite(max.Z - min.Z)))
        {
            throw new BvhOverflowException(data.SourceName, -1, null, "size of the take's bounding box");
        }

        return (min, max, any);
    }

    /// <summary>
    /// The box of <paramref name="points"/>, the one rule for every box the renderers draw or frame: per axis,
    /// over the coordinates that are finite (a point with one non-finite coordinate still counts on the others).
    /// </summary>
    /// <returns>Min and max; <c>Any</c> is false (and the box empty, min above max) when some axis had no finite coordinate.</returns>
    public static (Vector3d Min, Vector3d Max, bool Any) Of(IEnumerable<Vector3d> points)
    {
        var box = new Accumulator();
        foreach (Vector3d p in points)
        {
            box.Add(p);
        }

        return box.Result();
    }

    /// <summary>A frame's positions, through the pipeline: an overflow is reported with the file and frame.</summary>
    public static void ComputePositions(BvhData data, ForwardKinematics kinematics, int frame, Span<Vector3d> positions)
    {
        Vector3d[] result = [];
        PositionFrames.Visit(data, kinematics, frame, frame + 1, stride: 1, (_, p) => result = p);
        result.CopyTo(positions);
    }

    /// <summary>The centre of <c>[min, max]</c>, per axis <c>min / 2 + max / 2</c>: finite wherever both ends are.</summary>
    public static Vector3d Center(Vector3d min, Vector3d max) => (min / 2.0) + (max / 2.0);

    /// <summary>Grows a box one point at a time, per axis over finite coordinates.</summary>
    private sealed class Accumulator
    {
        private double _minX = double.PositiveInfinity, _minY = double.PositiveInfinity, _minZ = double.PositiveInfinity;
        private double _maxX = double.NegativeInfinity, _maxY = double.NegativeInfinity, _maxZ = double.NegativeInfinity;

        public void Add(Vector3d p)
        {
            Include(p.X, ref _minX, ref _maxX);
            Include(p.Y, ref _minY, ref _maxY);
            Include(p.Z, ref _minZ, ref _maxZ);
        }

        public (Vector3d Min, Vector3d Max, bool Any) Result() =>
            (new Vector3d(_minX, _minY, _minZ), new Vector3d(_maxX, _maxY, _maxZ), _minX <= _maxX && _minY <= _maxY && _minZ <= _maxZ);

        private static void Include(double value, ref double min, ref double max)
        {
            if (double.IsFinite(value))
            {
                min = Math.Min(min, value);
                max = Math.Max(max, value);
            }
        }
    }
}
