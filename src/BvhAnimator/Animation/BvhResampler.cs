using BvhAnimator.Internal;

namespace BvhAnimator;

/// <summary>
/// Resamples a take whose frames arrive one at a time to another frame rate, holding two frames: the streaming form of
/// <see cref="BvhEdit.Resample"/>, which uses it, so both give the same values.
/// </summary>
/// <remarks>
/// <para>
/// Resampled frame <c>k</c> (0-based) is the pose at <c>k / fps</c> seconds, up to the last input frame's time:
/// <see cref="FrameCount"/> is <c>floor((frameCount - 1) * frameTime * fps + 1e-9) + 1</c>. It lies between input frames
/// <c>i</c> and <c>i + 1</c>; a joint whose three rotation channels form an Euler order is interpolated through quaternions
/// (SLERP, shortest path) and written back in its own order, and every other channel linearly. A time within 1e-9 frames of
/// an input frame gives exactly that frame; <see cref="InterpolationMode.Nearest"/> takes the nearest frame.
/// </para>
/// <para>
/// Call <see cref="Add"/> for input frames 0, 1, 2... and after each one <see cref="TryRead"/> until it returns
/// <see langword="false"/>; once every input frame is added, <see cref="TryRead"/> gives the rest.
/// </para>
/// </remarks>
public sealed class BvhResampler
{
    private readonly BvhSkeleton _skeleton;
    private readonly int _inputCount;
    private readonly double _inputFrameTime;
    private readonly double _fps;
    private readonly InterpolationMode _interpolation;
    private double[] _previous;
    private double[] _latest;

    /// <summary>Creates the resampler for a take of <paramref name="frameCount"/> frames.</summary>
    /// <param name="skeleton">The hierarchy: its channels say how each value is interpolated.</param>
    /// <param name="frameCount">The number of input frames that will be added, 0 or more.</param>
    /// <param name="frameTime">The input's seconds per frame, finite and not negative.</param>
    /// <param name="fps">The new frame rate, positive and finite.</param>
    /// <param name="interpolation">SLERP (rotations) and linear (the rest) per joint, or the nearest frame.</param>
    /// <exception cref="ArgumentNullException"><paramref name="skeleton"/> is null.</exception>
    /// <exception cref="ArgumentOutOfRangeException">A count, time or rate is out of range, or <paramref name="interpolation"/> is not defined.</exception>
    /// <exception cref="BvhOverflowException">The last input frame's time is not finite.</exception>
    public BvhResampler(BvhSkeleton skeleton, int frameCount, double frameTime, double fps, InterpolationMode interpolation = InterpolationMode.Slerp)
    {
        ArgumentNullException.ThrowIfNull(skeleton);
        ArgumentOutOfRangeException.ThrowIfNegative(frameCount);
        Guard.Defined(interpolation);
        if (!double.IsFinite(frameTime) || frameTime < 0.0)
        {
            throw new ArgumentOutOfRangeException(nameof(frameTime), frameTime, "The frame time must be finite and not negative.");
        }

        if (!(fps > 0.0) || !double.IsFinite(fps))
        {
            throw new ArgumentOutOfRangeException(nameof(fps), fps, "The frame rate must be positive and finite.");
        }

        long count = FrameTiming.ResampledFrameCount(frameCount, frameTime, fps);
        FrameCount = count >= 0 ? count : throw new BvhOverflowException(null, frameCount - 1, null, "time");
        _skeleton = skeleton;
        _inputCount = frameCount;
        _inputFrameTime = frameTime;
        _fps = fps;
        _interpolation = interpolation;
        _previous = new double[skeleton.ChannelCount];
        _latest = new double[skeleton.ChannelCount];
    }

    /// <summary>The number of resampled frames (0 for a take without frames; <see cref="long.MaxValue"/> when it would not fit).</summary>
    public long FrameCount { get; }

    /// <summary>The resampled take's seconds per frame, <c>1 / fps</c>.</summary>
    public double FrameTime => 1.0 / _fps;

    /// <summary>The input frames added so far.</summary>
    public int FramesAdded { get; private set; }

    /// <summary>The resampled frames read so far: the number of the next one.</summary>
    public long FramesRead { get; private set; }

    /// <summary>Adds the next input frame.</summary>
    /// <param name="frame">Its <see cref="BvhSkeleton.ChannelCount"/> values.</param>
    /// <exception cref="ArgumentException">The span has another length.</exception>
    /// <exception cref="InvalidOperationException">Every input frame was added, or a resampled frame is ready and has not been read (call <see cref="TryRead"/> first).</exception>
    public void Add(ReadOnlySpan<double> frame)
    {
        if (frame.Length != _latest.Length)
        {
            throw new ArgumentException($"A frame holds {_latest.Length} channel values, not {frame.Length}.", nameof(frame));
        }

        if (FramesAdded == _inputCount)
        {
            throw new InvalidOperationException($"All {_inputCount} input frames were added.");
        }

        if (Next() is { } ready && ready.Second < FramesAdded)
        {
            throw new InvalidOperationException("A resampled frame is ready: read it with TryRead before adding the next input frame.");
        }

        (_previous, _latest) = (_latest, _previous);
        frame.CopyTo(_latest);
        FramesAdded++;
    }

    /// <summary>Writes the next resampled frame, if the input frames added so far determine it.</summary>
    /// <param name="destination">At least <see cref="BvhSkeleton.ChannelCount"/> elements.</param>
    /// <returns><see langword="false"/> when the next frame needs another input frame, or every resampled frame was read.</returns>
    /// <exception cref="ArgumentException"><paramref name="destination"/> is too short.</exception>
    public bool TryRead(Span<double> destination)
    {
        if (destination.Length < _latest.Length)
        {
            throw new ArgumentException($"A frame holds {_latest.Length} channel values; the buffer holds {destination.Length}.", nameof(destination));
        }

        if (Next() is not { } bracket || bracket.Second >= FramesAdded)
        {
            return false;
        }

        Span<double> target = destination[.._latest.Length];
        if (bracket.Weight == 0.0 || bracket.First == bracket.Second || _interpolation == InterpolationMode.Nearest)
        {
            Frame(_interpolation == InterpolationMode.Nearest ? FrameTiming.Nearest(bracket) : bracket.First).CopyTo(target);
        }
        else
        {
            Interpolate(_skeleton, Frame(bracket.First), Frame(bracket.Second), bracket.Weight, target);
        }

        FramesRead++;
        return true;
    }

    /// <summary>The input frames the next resampled frame lies between, or null when all were read.</summary>
    private (int First, int Second, double Weight)? Next()
    {
        if (FramesRead >= FrameCount)
        {
            return null;
        }

        double u = FrameTiming.FrameAt(FrameTiming.SampleTime(FramesRead, _fps), _inputFrameTime, _inputCount, 1.0, PlaybackEnd.Clamp);
        return FrameTiming.Bracket(u, _inputCount, loop: false);
    }

    /// <summary>Input frame <paramref name="index"/>: the latest or the one before (read in order, nothing older is needed).</summary>
    private double[] Frame(int index) => index == FramesAdded - 1 ? _latest : _previous;

    /// <summary>Interpolates one frame's channel values between two frames of <paramref name="skeleton"/>: the rule of the class remarks, shared with <see cref="SampledFrameSource"/>.</summary>
    internal static void Interpolate(BvhSkeleton skeleton, ReadOnlySpan<double> a, ReadOnlySpan<double> b, double w, Span<double> target)
    {
        Span<int> columns = stackalloc int[3];
        foreach (BvhJoint joint in skeleton.Joints)
        {
            int start = joint.ChannelOffset;
            bool slerp = joint.RotationOrder.HasValue;
            for (int k = 0; k < joint.Channels.Count; k++)
            {
                int column = start + k;
                if (joint.Channels[k].IsPosition() || !slerp)
                {
                    target[column] = a[column] + ((b[column] - a[column]) * w);
                }
            }

            if (slerp)
            {
                EulerOrder order = joint.RotationOrder.GetValueOrDefault();
                int n = 0;
                for (int k = 0; k < joint.Channels.Count; k++)
                {
                    if (joint.Channels[k].IsRotation())
                    {
                        columns[n++] = start + k;
                    }
                }

                Quaterniond qa = EulerAngles.ToQuaternion(order, a[columns[0]], a[columns[1]], a[columns[2]]);
                Quaterniond qb = EulerAngles.ToQuaternion(order, b[columns[0]], b[columns[1]], b[columns[2]]);
                (double x, double y, double z) = EulerAngles.FromQuaternion(Quaterniond.Slerp(qa, qb, w), order);
                target[columns[0]] = x;
                target[columns[1]] = y;
                target[columns[2]] = z;
            }
        }
    }
}
