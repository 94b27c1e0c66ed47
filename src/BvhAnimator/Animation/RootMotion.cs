namespace BvhAnimator;

/// <summary>
/// The path of a take's first root on the ground, frame by frame: what <see cref="FrameSource.InPlace"/> removes, with the
/// root's heading. One instance follows one sequence of frames in order (the heading is unwrapped from one frame to the next).
/// </summary>
/// <remarks>
/// The root's world position is its local translation (the OFFSET, with position channels as the translation mode says); its
/// forward axis is its local rotation applied to the rest forward axis (+Z when up is Y, +Y when up is Z). The heading is the
/// angle of that axis projected on the ground, about the up axis (right-handed: seen from above, counter-clockwise), in degrees,
/// each frame's value within 180 degrees of the one before.
/// </remarks>
public sealed class RootMotion
{
    private readonly ForwardKinematics _kinematics;
    private readonly int _root;
    private double? _previous;

    /// <summary>Prepares to follow the first root of <paramref name="skeleton"/>.</summary>
    /// <param name="skeleton">The hierarchy of the frames to be measured.</param>
    /// <param name="up">Which axis is up.</param>
    /// <param name="translationMode">How position channels combine with OFFSETs.</param>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="up"/> or <paramref name="translationMode"/> is not defined.</exception>
    public RootMotion(BvhSkeleton skeleton, UpAxis up = UpAxis.Y, BvhTranslationMode translationMode = BvhTranslationMode.Replace)
    {
        ArgumentNullException.ThrowIfNull(skeleton);
        if (!Enum.IsDefined(up))
        {
            throw new ArgumentOutOfRangeException(nameof(up), up, "Unknown up axis.");
        }

        _kinematics = new ForwardKinematics(skeleton, translationMode);
        _root = skeleton.Root.Index;
        Up = up;
    }

    /// <summary>The up axis.</summary>
    public UpAxis Up { get; }

    /// <summary>Measures the next frame.</summary>
    /// <param name="frame">One frame's values (<see cref="BvhSkeleton.ChannelCount"/> of them).</param>
    /// <returns>The root's horizontal world coordinates and its unwrapped heading.</returns>
    /// <exception cref="ArgumentException"><paramref name="frame"/> holds too few values.</exception>
    public RootMotionSample Measure(ReadOnlySpan<double> frame) => Unwrap(Sample(frame));

    /// <summary>One frame's root coordinates and heading as measured (not unwrapped): it depends on that frame only (any thread, any order, one instance per thread).</summary>
    internal RootMotionSample Sample(ReadOnlySpan<double> frame)
    {
        Matrix4d local = _kinematics.ComputeLocalMatrix(frame, _root);
        Vector3d position = local.Translation;
        if (Up == UpAxis.Y)
        {
            // Forward = R * (0, 0, 1): the third column. Ry(θ) takes +Z to (sin θ, 0, cos θ).
            return new RootMotionSample(position.X, position.Z, Angle(local.M13, local.M33));
        }

        // Forward = R * (0, 1, 0): the second column. Rz(θ) takes +Y to (-sin θ, cos θ, 0).
        return new RootMotionSample(position.X, position.Y, Angle(-local.M12, local.M22));
    }

    /// <summary>The next frame's <see cref="Sample"/>, its heading unwrapped within 180 degrees of the frame before: frames in order.</summary>
    internal RootMotionSample Unwrap(RootMotionSample sample)
    {
        double heading = sample.HeadingDegrees;
        if (_previous is double before)
        {
            heading += 360.0 * Math.Round((before - heading) / 360.0, MidpointRounding.ToEven);
        }

        _previous = heading;
        return sample with { HeadingDegrees = heading };
    }

    private static double Angle(double sine, double cosine) =>
        sine == 0.0 && cosine == 0.0 ? 0.0 : double.RadiansToDegrees(Math.Atan2(sine, cosine)) + 0.0;
}
