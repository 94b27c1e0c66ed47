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
    public RootMotionSample Measure(ReadOnlySpan<double> frame)
    {
        Matrix4d local = _kinematics.ComputeLocalMatrix(frame, _root);
        Vector3d position = local.Translation;
        double heading;
        double first;
        double second;
        if (Up == UpAxis.Y)
        {
            // Forward = R * (0, 0, 1): the third column. Ry(θ) takes +Z to (sin θ, 0, cos θ).
            (first, second) = (position.X, position.Z);
            heading = Angle(local.M13, local.M33);
        }
        else
        {
            // Forward = R * (0, 1, 0): the second column. Rz(θ) takes +Y to (-sin θ, cos θ, 0).
            (first, second) = (position.X, position.Y);
            heading = Angle(-local.M12, local.M22);
        }

        if (_previous is double before)
        {
            heading += 360.0 * Math.Round((before - heading) / 360.0, MidpointRounding.ToEven);
        }

        _previous = heading;
        return new RootMotionSample(first, second, heading);
    }

    private static double Angle(double sine, double cosine) =>
        sine == 0.0 && cosine == 0.0 ? 0.0 : double.RadiansToDegrees(Math.Atan2(sine, cosine)) + 0.0;
}
