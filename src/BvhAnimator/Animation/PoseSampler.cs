namespace BvhAnimator;

/// <summary>Evaluates a skeleton at any time, between frames too, at any playback speed.</summary>
/// <remarks>
/// <para>
/// Playback time <c>t</c> (seconds) maps to take time <c>t * Speed</c> and to the fractional frame
/// <c>u = t * Speed / FrameTime</c>; frame <c>k</c> sits at <c>k * FrameTime</c>. A time within 1e-9
/// frames of a frame gives exactly that frame. With <see cref="InterpolationMode.Slerp"/> each joint's
/// local transform <c>M = T * R</c> is interpolated, <c>T</c> linearly and <c>R</c> by SLERP of unit
/// quaternions, and world transforms are composed as usual, <c>M' = parent M' * M</c>.
/// </para>
/// <para>An instance keeps scratch buffers: use one per thread.</para>
/// </remarks>
public sealed class PoseSampler
{
    private const double SnapFrames = 1e-9;

    private readonly BvhData _data;
    private readonly ForwardKinematics _kinematics;
    private readonly Matrix4d[] _world;
    private readonly int[] _parents;

    /// <summary>Prepares sampling of <paramref name="data"/>.</summary>
    /// <param name="data">The take; it needs at least one frame.</param>
    /// <param name="translationMode">How position channels combine with OFFSETs.</param>
    /// <exception cref="ArgumentException">The take has no frames.</exception>
    public PoseSampler(BvhData data, BvhTranslationMode translationMode = BvhTranslationMode.Replace)
    {
        ArgumentNullException.ThrowIfNull(data);
        if (data.FrameCount == 0)
        {
            throw new ArgumentException("A take without frames cannot be sampled.", nameof(data));
        }

        _data = data;
        _kinematics = new ForwardKinematics(data.Skeleton, translationMode);
        _world = new Matrix4d[_kinematics.NodeCount];
        _parents = data.Skeleton.ParentIndices;
    }

    /// <summary>Between frames: nearest frame or SLERP (the default).</summary>
    public InterpolationMode Interpolation { get; init; } = InterpolationMode.Slerp;

    /// <summary>Outside the take: clamp (the default), loop or error.</summary>
    public PlaybackEnd End { get; init; } = PlaybackEnd.Clamp;

    /// <summary>Playback speed: 2 plays twice as fast, 0.5 at half speed. Must be positive and finite.</summary>
    public double Speed { get; init; } = 1.0;

    /// <summary>The number of nodes, End Sites included: the length of every output buffer.</summary>
    public int NodeCount => _kinematics.NodeCount;

    /// <summary>The playback time of the last frame: <c>(FrameCount - 1) * FrameTime / Speed</c>.</summary>
    public double LastFrameTime => (_data.FrameCount - 1) * _data.FrameTime / Speed;

    /// <summary>The fractional frame that playback time <paramref name="time"/> maps to, after clamping or looping.</summary>
    /// <param name="time">Playback time in seconds.</param>
    /// <returns>A value in <c>[0, FrameCount - 1]</c>, or with looping in <c>[0, FrameCount)</c>.</returns>
    /// <exception cref="ArgumentOutOfRangeException">The time is not finite, or outside the take with <see cref="PlaybackEnd.Error"/>.</exception>
    public double FrameAt(double time)
    {
        if (!double.IsFinite(time))
        {
            throw new ArgumentOutOfRangeException(nameof(time), time, "The time must be finite.");
        }

        if (!(Speed > 0.0) || !double.IsFinite(Speed))
        {
            throw new InvalidOperationException("The speed must be positive and finite.");
        }

        int last = _data.FrameCount - 1;
        if (End == PlaybackEnd.Loop && _data.FrameTime > 0.0)
        {
            // Wrap in seconds first (the remainder is exact), so that a huge time cannot overflow u.
            double periodSeconds = _data.FrameCount * _data.FrameTime / Speed;
            if (double.IsFinite(periodSeconds) && periodSeconds > 0.0)
            {
                time %= periodSeconds;
                time = time < 0.0 ? time + periodSeconds : time;
            }
        }

        double u = _data.FrameTime > 0.0 ? time * Speed / _data.FrameTime : 0.0;
        double nearest = Math.Round(u);
        if (Math.Abs(u - nearest) < SnapFrames)
        {
            u = nearest;
        }

        switch (End)
        {
            case PlaybackEnd.Clamp:
                return Math.Clamp(u, 0.0, last);
            case PlaybackEnd.Loop:
                double period = _data.FrameCount;
                double wrapped = u - (Math.Floor(u / period) * period);
                return wrapped >= period || !double.IsFinite(wrapped) ? 0.0 : wrapped;
            default:
                if (u < 0.0 || u > last)
                {
                    throw new ArgumentOutOfRangeException(nameof(time), time, $"The take runs from 0 to {LastFrameTime} s at this speed.");
                }

                return u;
        }
    }

    /// <summary>Computes every node's world transform at playback time <paramref name="time"/>.</summary>
    /// <param name="time">Playback time in seconds.</param>
    /// <param name="worldMatrices">Receives <see cref="NodeCount"/> matrices, by <see cref="BvhJoint.Index"/>.</param>
    public void SampleWorldMatrices(double time, Span<Matrix4d> worldMatrices)
    {
        if (worldMatrices.Length < NodeCount)
        {
            throw new ArgumentException($"The buffer holds {worldMatrices.Length} matrices; {NodeCount} are needed.", nameof(worldMatrices));
        }

        double u = FrameAt(time);
        int a = (int)Math.Floor(u);
        double w = u - a;
        int b = a + 1 >= _data.FrameCount ? (End == PlaybackEnd.Loop ? 0 : a) : a + 1;
        if (Interpolation == InterpolationMode.Nearest)
        {
            int frame = w >= 0.5 ? b : a;
            _kinematics.ComputeWorldMatrices(_data.GetFrame(frame), worldMatrices);
            return;
        }

        if (w == 0.0 || a == b)
        {
            _kinematics.ComputeWorldMatrices(_data.GetFrame(a), worldMatrices);
            return;
        }

        ReadOnlySpan<double> first = _data.GetFrame(a);
        ReadOnlySpan<double> second = _data.GetFrame(b);
        for (int i = 0; i < NodeCount; i++)
        {
            Matrix4d local = Interpolate(_kinematics.ComputeLocalMatrix(first, i), _kinematics.ComputeLocalMatrix(second, i), w);
            int parent = _parents[i];
            worldMatrices[i] = parent < 0 ? local : worldMatrices[parent] * local;
        }

        _kinematics.CheckFinite(worldMatrices);
    }

    /// <summary>Computes every node's world position at playback time <paramref name="time"/>.</summary>
    /// <param name="time">Playback time in seconds.</param>
    /// <param name="positions">Receives <see cref="NodeCount"/> positions, by <see cref="BvhJoint.Index"/>.</param>
    public void SamplePositions(double time, Span<Vector3d> positions)
    {
        if (positions.Length < NodeCount)
        {
            throw new ArgumentException($"The buffer holds {positions.Length} positions; {NodeCount} are needed.", nameof(positions));
        }

        SampleWorldMatrices(time, _world);
        for (int i = 0; i < NodeCount; i++)
        {
            positions[i] = _world[i].Translation;
        }
    }

    /// <summary>Interpolates two rigid local transforms: translation linearly, rotation by SLERP.</summary>
    internal static Matrix4d Interpolate(in Matrix4d a, in Matrix4d b, double w)
    {
        var q = QuaternionD.Slerp(QuaternionD.FromMatrix(a), QuaternionD.FromMatrix(b), w);
        var t = Vector3d.Lerp(a.Translation, b.Translation, w);
        Matrix4d r = q.ToMatrix();
        return new Matrix4d(
            r.M11, r.M12, r.M13, t.X,
            r.M21, r.M22, r.M23, t.Y,
            r.M31, r.M32, r.M33, t.Z,
            0.0, 0.0, 0.0, 1.0);
    }
}
