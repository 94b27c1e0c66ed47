using BvhAnimator.Internal;

namespace BvhAnimator.Rendering;

/// <summary>An orthographic camera for drawing a skeleton: which way it looks, and how world points map to image pixels.</summary>
/// <remarks>
/// <para>
/// The camera looks at the take from direction (<see cref="Yaw"/>, <see cref="Pitch"/>) in degrees:
/// yaw 0 and pitch 0 is the front view, looking along -Z with +X to the right and +Y up (BVH's usual
/// Y-up frame); yaw 90 looks from +X (side view); pitch 90 looks straight down (top view), with -Z up
/// in the image. Positive yaw turns the camera counter-clockwise about +Y, positive pitch raises it.
/// </para>
/// <para>
/// Image coordinates are pixels from the top-left corner, x to the right and y down. <see cref="Fit"/>
/// frames a set of points (the whole take's bounding box) with a margin, keeping the aspect ratio.
/// </para>
/// </remarks>
public readonly struct SkeletonView
{
    private readonly Vector3d _right;
    private readonly Vector3d _up;
    private readonly Vector3d _forward;

    /// <summary>A camera looking from (<paramref name="yaw"/>, <paramref name="pitch"/>), not yet framed.</summary>
    /// <param name="yaw">Degrees about +Y; 0 is the front view.</param>
    /// <param name="pitch">Degrees of elevation, -90 to 90; 90 looks straight down.</param>
    public SkeletonView(double yaw, double pitch)
        : this(yaw, pitch, Vector3d.Zero, 1.0, 0.0, 0.0)
    {
    }

    private SkeletonView(double yaw, double pitch, Vector3d center, double scale, double width, double height)
    {
        Yaw = yaw;
        Pitch = Math.Clamp(pitch, -90.0, 90.0);
        Matrix4d orientation = MatrixUtils.RotateY(yaw) * MatrixUtils.RotateX(-Pitch);
        _right = orientation.TransformDirection(Vector3d.UnitX);
        _up = orientation.TransformDirection(Vector3d.UnitY);
        _forward = orientation.TransformDirection(-Vector3d.UnitZ);
        Center = center;
        Scale = scale;
        Width = width;
        Height = height;
    }

    /// <summary>Degrees about +Y.</summary>
    public double Yaw { get; }

    /// <summary>Degrees of elevation.</summary>
    public double Pitch { get; }

    /// <summary>The world point drawn at the image's centre.</summary>
    public Vector3d Center { get; }

    /// <summary>Pixels per world unit.</summary>
    public double Scale { get; }

    /// <summary>The image width in pixels.</summary>
    public double Width { get; }

    /// <summary>The image height in pixels.</summary>
    public double Height { get; }

    /// <summary>The camera's right direction in world coordinates.</summary>
    public Vector3d Right => _right;

    /// <summary>The camera's up direction in world coordinates.</summary>
    public Vector3d Up => _up;

    /// <summary>The direction the camera looks, in world coordinates.</summary>
    public Vector3d Forward => _forward;

    /// <summary>The camera of a named direction, not yet framed.</summary>
    /// <param name="preset">The direction.</param>
    /// <returns>The camera.</returns>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="preset"/> is not a defined value.</exception>
    public static SkeletonView FromPreset(SkeletonViewPreset preset) => Guard.Defined(preset) switch
    {
        SkeletonViewPreset.Side => new SkeletonView(90.0, 0.0),
        SkeletonViewPreset.Top => new SkeletonView(0.0, 90.0),
        SkeletonViewPreset.ThreeQuarter => new SkeletonView(35.0, 20.0),
        _ => new SkeletonView(0.0, 0.0),
    };

    /// <summary>Reads a preset's name, as the command line's <c>--view</c> takes it: <c>front</c>, <c>side</c>, <c>top</c> or <c>three-quarter</c>, any case.</summary>
    /// <param name="text">The name.</param>
    /// <param name="view">The preset's camera (<see cref="FromPreset(SkeletonViewPreset)"/>); the front view when the name is unknown.</param>
    /// <returns>Whether <paramref name="text"/> named a preset; false for null.</returns>
    public static bool TryParse(string? text, out SkeletonView view)
    {
        SkeletonViewPreset? preset = text?.ToUpperInvariant() switch
        {
            "FRONT" => SkeletonViewPreset.Front,
            "SIDE" => SkeletonViewPreset.Side,
            "TOP" => SkeletonViewPreset.Top,
            "THREE-QUARTER" => SkeletonViewPreset.ThreeQuarter,
            _ => null,
        };
        view = FromPreset(preset ?? SkeletonViewPreset.Front);
        return preset is not null;
    }

    /// <summary>Frames <paramref name="points"/> in a <paramref name="width"/> x <paramref name="height"/> image with <paramref name="margin"/> pixels around.</summary>
    /// <remarks>The box is taken per axis over the finite coordinates, as for a take; without a finite coordinate on some axis the camera is left unframed (centre at the origin, 1 pixel per unit).</remarks>
    /// <param name="points">The points to fit, for example every joint of every frame.</param>
    /// <param name="width">The image width in pixels.</param>
    /// <param name="height">The image height in pixels.</param>
    /// <param name="margin">Pixels left free on every side.</param>
    /// <returns>This camera, centred and scaled so every point is inside the image.</returns>
    public SkeletonView Fit(IEnumerable<Vector3d> points, double width, double height, double margin)
    {
        ArgumentNullException.ThrowIfNull(points);
        return FitBounds(TakeBounds.Of(points), width, height, margin);
    }

    /// <summary>This camera framed on a box from <see cref="TakeBounds"/>; unframed when the box is empty.</summary>
    internal SkeletonView FitBounds((Vector3d Min, Vector3d Max, bool Any) bounds, double width, double height, double margin) =>
        bounds.Any
            ? FitBox(bounds.Min, bounds.Max, width, height, margin)
            : new SkeletonView(Yaw, Pitch, Vector3d.Zero, 1.0, width, height);

    /// <summary>Frames the box <c>[min, max]</c>: its centre at the image centre, its projected corners inside the margin.</summary>
    private SkeletonView FitBox(Vector3d min, Vector3d max, double width, double height, double margin)
    {
        Vector3d center = TakeBounds.Center(min, max);
        double halfRight = 0.0, halfUp = 0.0;
        for (int corner = 0; corner < 8; corner++)
        {
            var p = new Vector3d((corner & 1) == 0 ? min.X : max.X, (corner & 2) == 0 ? min.Y : max.Y, (corner & 4) == 0 ? min.Z : max.Z);
            halfRight = Math.Max(halfRight, Math.Abs(Vector3d.Dot(p - center, _right)));
            halfUp = Math.Max(halfUp, Math.Abs(Vector3d.Dot(p - center, _up)));
        }

        double scale = Math.Min(
            (width - (2.0 * margin)) / Math.Max(2.0 * halfRight, 1e-9),
            (height - (2.0 * margin)) / Math.Max(2.0 * halfUp, 1e-9));
        return new SkeletonView(Yaw, Pitch, center, scale, width, height);
    }

    /// <summary>
    /// Frames a whole take: <see cref="Fit"/> over every node's world position in every frame (every
    /// <c>ceil(FrameCount / 2000)</c>-th frame for longer takes), so the camera does not move while it plays.
    /// </summary>
    /// <param name="data">The take.</param>
    /// <param name="view">The camera direction.</param>
    /// <param name="width">The image width in pixels.</param>
    /// <param name="height">The image height in pixels.</param>
    /// <param name="margin">Pixels left free on every side.</param>
    /// <param name="translationMode">How position channels combine with OFFSETs.</param>
    /// <returns>The framed camera.</returns>
    public static SkeletonView FitTake(BvhData data, SkeletonView view, double width, double height, double margin, BvhTranslationMode translationMode = BvhTranslationMode.Replace)
    {
        ArgumentNullException.ThrowIfNull(data);
        var kinematics = new ForwardKinematics(data.Skeleton, translationMode);
        return view.FitBounds(TakeBounds.Measure(data, kinematics, TakeBounds.SampleStride(data)), width, height, margin);
    }

    /// <summary>Projects a world point to image pixels: x to the right, y down, origin top-left.</summary>
    /// <param name="p">The world point.</param>
    /// <returns>The pixel position.</returns>
    public (double X, double Y) Project(Vector3d p)
    {
        Vector3d d = p - Center;
        return ((Width / 2.0) + (Vector3d.Dot(d, _right) * Scale), (Height / 2.0) - (Vector3d.Dot(d, _up) * Scale));
    }

    /// <summary>The depth of a world point along <see cref="Forward"/>: larger is farther.</summary>
    /// <param name="p">The world point.</param>
    /// <returns>The depth in world units.</returns>
    public double Depth(Vector3d p) => Vector3d.Dot(p, _forward);
}
