using BvhAnimator.Internal;

namespace BvhAnimator;

/// <summary>Evaluates a skeleton at any time, between frames too, at any playback speed.</summary>
/// <remarks>
/// <para>
/// Playback time <c>t</c> (seconds) maps to take time <c>t * Speed</c> and to the fractional frame
/// <c>u = t * Speed / FrameTime</c>; frame <c>k</c> (0-based) sits at <c>k * FrameTime</c>. A time within 1e-9
/// frames of a frame gives exactly that frame. With <see cref="InterpolationMode.Slerp"/> each joint's
/// local transform <c>M = T * R</c> is interpolated, <c>T</c> linearly and <c>R</c> by SLERP of unit
/// quaternions, and world transforms are composed as usual, <c>M' = parent M' * M</c>.
/// </para>
/// <para>
/// Every output is by <see cref="BvhJoint.Index"/> (HIERARCHY order, End Sites included), matrices in
/// <see cref="Matrix4d"/>'s column-vector convention. The span overloads allocate nothing; the others return new arrays.
/// The rotations and translations are those of <see cref="ForwardKinematics"/> at a frame and interpolated between frames.
/// </para>
/// <para>An instance keeps scratch buffers: use one per thread.</para>
/// </remarks>
public sealed partial class PoseSampler
{
    private readonly BvhData _data;
    private readonly ForwardKinematics _kinematics;
    private readonly int[] _parents;
    private readonly Quaterniond[] _rotations;
    private readonly Quaterniond[] _nextRotations;
    private readonly Vector3d[] _translations;
    private readonly Vector3d[] _nextTranslations;
    private readonly Matrix4d[] _world;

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
        int count = _kinematics.NodeCount;
        _parents = data.Skeleton.ParentIndices;
        _rotations = new Quaterniond[count];
        _nextRotations = new Quaterniond[count];
        _translations = new Vector3d[count];
        _nextTranslations = new Vector3d[count];
        _world = new Matrix4d[count];
    }

    /// <summary>Between frames: nearest frame or SLERP (the default).</summary>
    public InterpolationMode Interpolation { get; init; } = InterpolationMode.Slerp;

    /// <summary>Outside the take: clamp (the default), loop or error.</summary>
    public PlaybackEnd End { get; init; } = PlaybackEnd.Clamp;

    /// <summary>Playback speed: 2 plays twice as fast, 0.5 at half speed. Must be positive and finite.</summary>
    public double Speed { get; init; } = 1.0;

    /// <summary>The number of nodes, End Sites included: the length of every output buffer.</summary>
    public int NodeCount => _kinematics.NodeCount;

    /// <summary>The take sampled.</summary>
    internal BvhData Data => _data;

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

        return FrameTiming.FrameAt(time, _data.FrameTime, _data.FrameCount, Speed, End);
    }

    /// <summary>Computes every node's world transform at playback time <paramref name="time"/>.</summary>
    /// <param name="time">Playback time in seconds.</param>
    /// <param name="worldMatrices">Receives <see cref="NodeCount"/> matrices, by <see cref="BvhJoint.Index"/>.</param>
    public void SampleWorldMatrices(double time, Span<Matrix4d> worldMatrices)
    {
        _kinematics.CheckBuffer(worldMatrices.Length, nameof(worldMatrices));
        if (TryAtFrame(time, out int frame))
        {
            _kinematics.ComputeWorldMatrices(_data.GetFrame(frame), worldMatrices);
            return;
        }

        for (int i = 0; i < NodeCount; i++)
        {
            Matrix4d r = _rotations[i].ToMatrix();
            Vector3d t = _translations[i];
            var local = new Matrix4d(
                r.M11, r.M12, r.M13, t.X,
                r.M21, r.M22, r.M23, t.Y,
                r.M31, r.M32, r.M33, t.Z,
                0.0, 0.0, 0.0, 1.0);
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
        _kinematics.CheckBuffer(positions.Length, nameof(positions));
        SampleWorldMatrices(time, _world);
        for (int i = 0; i < NodeCount; i++)
        {
            positions[i] = _world[i].Translation;
        }
    }

    /// <summary>Computes every node's local rotation, the <c>R</c> of <c>M = T * R</c>, at playback time <paramref name="time"/>.</summary>
    /// <param name="time">Playback time in seconds.</param>
    /// <param name="rotations">Receives <see cref="NodeCount"/> unit quaternions, by <see cref="BvhJoint.Index"/>:
    /// at a frame those of <see cref="ForwardKinematics.ComputeLocalRotations(ReadOnlySpan{double}, Span{Quaterniond})"/>,
    /// between frames their SLERP (or the nearest frame's).</param>
    public void SampleLocalRotations(double time, Span<Quaterniond> rotations)
    {
        _kinematics.CheckBuffer(rotations.Length, nameof(rotations));
        SampleLocal(time);
        _rotations.CopyTo(rotations);
    }

    /// <summary>Computes every node's world rotation at playback time <paramref name="time"/>: <c>parent world * local</c> of <see cref="SampleLocalRotations(double, Span{Quaterniond})"/>.</summary>
    /// <param name="time">Playback time in seconds.</param>
    /// <param name="rotations">Receives <see cref="NodeCount"/> unit quaternions, by <see cref="BvhJoint.Index"/>; the rotation of <see cref="SampleWorldMatrices(double, Span{Matrix4d})"/> to rounding.</param>
    public void SampleWorldRotations(double time, Span<Quaterniond> rotations)
    {
        SampleLocalRotations(time, rotations);
        _kinematics.ComposeWorldRotations(rotations);
    }

    /// <summary>Computes every node's local translation, the <c>T</c> of <c>M = T * R</c>, at playback time <paramref name="time"/>.</summary>
    /// <param name="time">Playback time in seconds.</param>
    /// <param name="translations">Receives <see cref="NodeCount"/> vectors, by <see cref="BvhJoint.Index"/>, in the file's length unit:
    /// at a frame those of <see cref="ForwardKinematics.ComputeLocalTranslations(ReadOnlySpan{double}, Span{Vector3d})"/>,
    /// between frames interpolated linearly (or the nearest frame's).</param>
    public void SampleLocalTranslations(double time, Span<Vector3d> translations)
    {
        _kinematics.CheckBuffer(translations.Length, nameof(translations));
        SampleLocal(time);
        _translations.CopyTo(translations);
    }

    /// <summary>
    /// The channel values at playback time <paramref name="time"/>: those of the frame the time falls on (or of the nearest frame),
    /// else interpolated between the same two frames as the pose, as <see cref="BvhResampler"/> interpolates them.
    /// </summary>
    internal void SampleChannels(double time, Span<double> values)
    {
        (int First, int Second, double Weight) bracket = FrameTiming.Bracket(FrameAt(time), _data.FrameCount, End == PlaybackEnd.Loop);
        if (Interpolation == InterpolationMode.Nearest || bracket.Weight == 0.0 || bracket.First == bracket.Second)
        {
            int frame = Interpolation == InterpolationMode.Nearest ? FrameTiming.Nearest(bracket) : bracket.First;
            _data.GetFrame(frame).CopyTo(values);
            return;
        }

        BvhResampler.Interpolate(_data.Skeleton, _data.GetFrame(bracket.First), _data.GetFrame(bracket.Second), bracket.Weight, values);
    }

    /// <summary>
    /// When <paramref name="time"/> falls on a frame (or the nearest frame is wanted), that frame; otherwise
    /// false, with the interpolated local pose in the scratch buffers.
    /// </summary>
    private bool TryAtFrame(double time, out int frame)
    {
        (int First, int Second, double Weight) bracket = FrameTiming.Bracket(FrameAt(time), _data.FrameCount, End == PlaybackEnd.Loop);
        frame = Interpolation == InterpolationMode.Nearest ? FrameTiming.Nearest(bracket) : bracket.First;
        if (Interpolation == InterpolationMode.Nearest || bracket.Weight == 0.0 || bracket.First == bracket.Second)
        {
            return true;
        }

        ReadOnlySpan<double> first = _data.GetFrame(bracket.First);
        ReadOnlySpan<double> second = _data.GetFrame(bracket.Second);
        _kinematics.ComputeLocalRotations(first, _rotations);
        _kinematics.ComputeLocalTranslations(first, _translations);
        _kinematics.ComputeLocalRotations(second, _nextRotations);
        _kinematics.ComputeLocalTranslations(second, _nextTranslations);
        double w = bracket.Weight;
        for (int i = 0; i < NodeCount; i++)
        {
            _rotations[i] = Quaterniond.Slerp(_rotations[i], _nextRotations[i], w);
            _translations[i] = Vector3d.Lerp(_translations[i], _nextTranslations[i], w);
        }

        return false;
    }

    /// <summary>The local pose at <paramref name="time"/> into the scratch buffers.</summary>
    private void SampleLocal(double time)
    {
        if (TryAtFrame(time, out int frame))
        {
            ReadOnlySpan<double> values = _data.GetFrame(frame);
            _kinematics.ComputeLocalRotations(values, _rotations);
            _kinematics.ComputeLocalTranslations(values, _translations);
        }
    }
}
