using System.Runtime.CompilerServices;
using BvhAnimator.Rotations;

namespace BvhAnimator.Internal;

/// <summary>
/// What a rotation output holds, apart from how it is formatted: the joints written (End Sites left out), the spaces,
/// and each rotation's components as numbers. Every rotation format (text, CSV, JSON, and binary ones) writes these values.
/// </summary>
internal sealed class RotationLayout
{
    private static readonly string[] s_wxyz = ["qw", "qx", "qy", "qz"];
    private static readonly string[] s_xyzw = ["qx", "qy", "qz", "qw"];
    private static readonly string[] s_euler = ["rx", "ry", "rz"];
    private static readonly string[] s_matrix = ["r11", "r12", "r13", "r21", "r22", "r23", "r31", "r32", "r33"];
    private static readonly string[] s_sixD = ["r00", "r10", "r20", "r01", "r11", "r21"];
    private static readonly string[] s_axisAngle = ["ax", "ay", "az"];

    /// <summary>
    /// Below this an extracted Euler angle (in (-180, 180]) would be printed as -180 at the output's precision, outside the
    /// documented range: such an angle is written as 180, the same rotation. Binary output keeps every value (-180 itself).
    /// </summary>
    private readonly double _printedMinus180;

    public RotationLayout(NodeSelection nodes, RotationWriteOptions options)
    {
        Selection = nodes.Where(j => !j.IsEndSite);
        if (Selection.IndexArray.Length == 0)
        {
            throw new ArgumentException("The selection holds only End Sites, which have no rotation channels; select joints.", nameof(nodes));
        }

        Representation = options.Representation;
        QuaternionOrder = options.QuaternionOrder;
        _printedMinus180 = options.Format == RotationFormat.Npz ? -180.0 : -180.0 + (0.5 * Math.Pow(10.0, -options.Precision));
        Spaces = options.Space switch
        {
            RotationSpace.Local => [RotationSpace.Local],
            RotationSpace.World => [RotationSpace.World],
            _ => [RotationSpace.Local, RotationSpace.World],
        };
        Orders = [.. Selection.IndexArray.Select(i => options.EulerOrder ?? OwnOrder(nodes.Skeleton.Joints[i]))];
        ComponentNames = Representation switch
        {
            RotationRepresentation.Quaternion => QuaternionOrder == QuaternionOrder.Wxyz ? s_wxyz : s_xyzw,
            RotationRepresentation.Euler => s_euler,
            RotationRepresentation.SixD => s_sixD,
            RotationRepresentation.AxisAngle => s_axisAngle,
            _ => s_matrix,
        };
    }

    /// <summary>The joints written: the selection without End Sites, parents among them.</summary>
    public NodeSelection Selection { get; }

    public RotationRepresentation Representation { get; }

    public QuaternionOrder QuaternionOrder { get; }

    /// <summary>The representation's word in the outputs (JSON, npz), as the CLI's <c>--as</c> names it: <c>quaternion</c>, <c>euler</c>, <c>matrix</c>, <c>6d</c> or <c>axis-angle</c>.</summary>
    public string RepresentationName => Representation switch
    {
        RotationRepresentation.SixD => "6d",
        RotationRepresentation.AxisAngle => "axis-angle",
        _ => Representation.ToString().ToLowerInvariant(),
    };

    /// <summary>The spaces written for each joint, in order: local before world.</summary>
    public RotationSpace[] Spaces { get; }

    /// <summary>Each written joint's Euler order (used by <see cref="RotationRepresentation.Euler"/>).</summary>
    public EulerOrder[] Orders { get; }

    /// <summary>The column names of one rotation: <c>qw,qx,qy,qz</c>, <c>rx,ry,rz</c>, <c>r11..r33</c>, <c>r00,r10,r20,r01,r11,r21</c> or <c>ax,ay,az</c>.</summary>
    public string[] ComponentNames { get; }

    /// <summary>The numbers per rotation: 4, 3, 9, 6 or 3.</summary>
    public int ComponentCount => ComponentNames.Length;

    /// <summary>Whether world rotations are written, so must be composed.</summary>
    public bool NeedsWorld => Spaces[^1] == RotationSpace.World;

    /// <summary>A joint's own Euler order: its rotation channels' axes in CHANNELS order, then the missing axes in X, Y, Z order.</summary>
    public static EulerOrder OwnOrder(BvhJoint joint)
    {
        if (joint.RotationOrder is EulerOrder order)
        {
            return order;
        }

        var axes = new List<int>(3);
        foreach (BvhChannel channel in joint.Channels)
        {
            if (channel.IsRotation() && !axes.Contains(channel.Axis()))
            {
                axes.Add(channel.Axis());
            }
        }

        for (int axis = 0; axis < 3; axis++)
        {
            if (!axes.Contains(axis))
            {
                axes.Add(axis);
            }
        }

        return EulerOrders.Parse(string.Concat(axes.Select(a => "XYZ"[a])));
    }

    /// <summary>Writes the <see cref="ComponentCount"/> numbers of rotation <paramref name="q"/> of written joint <paramref name="k"/>.</summary>
    /// <remarks>
    /// Quaternions are written with <c>w &gt;= 0</c> (<c>q</c> and <c>-q</c> are the same rotation); Euler angles by axis
    /// (X, Y, Z), in degrees, extracted in the joint's order; matrices row by row; 6D as the matrix's first two columns;
    /// axis-angle as <see cref="AxisAngle"/>.
    /// </remarks>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public void Fill(Quaterniond q, int k, Span<double> destination)
    {
        // Quaternions, the default, inline where they are written; the other representations take a call.
        if (Representation != RotationRepresentation.Quaternion)
        {
            FillOther(q, k, destination);
            return;
        }

        Quaterniond c = q.W < 0.0 ? -q : q;
        if (QuaternionOrder == QuaternionOrder.Wxyz)
        {
            (destination[3], destination[0], destination[1], destination[2]) = (c.Z, c.W, c.X, c.Y);
        }
        else
        {
            (destination[3], destination[0], destination[1], destination[2]) = (c.W, c.X, c.Y, c.Z);
        }
    }

    /// <summary><see cref="Fill"/> for Euler angles, matrices, 6D and axis-angle.</summary>
    private void FillOther(Quaterniond q, int k, Span<double> destination)
    {
        switch (Representation)
        {
            case RotationRepresentation.Euler:
                EulerOrder order = Orders[k];
                (double first, double second, double third) = EulerAngles.FromQuaternion(q, order);
                destination[order.Axis(0)] = IntoPrintedRange(first);
                destination[order.Axis(1)] = second;
                destination[order.Axis(2)] = IntoPrintedRange(third);
                break;
            case RotationRepresentation.SixD:
                Matrix4d r = q.ToMatrix(); // the matrix of RotationRepresentation.Matrix, taken column by column
                (destination[0], destination[1], destination[2]) = (r[0, 0], r[1, 0], r[2, 0]);
                (destination[3], destination[4], destination[5]) = (r[0, 1], r[1, 1], r[2, 1]);
                break;
            case RotationRepresentation.AxisAngle:
                Vector3d v = AxisAngle(q);
                (destination[0], destination[1], destination[2]) = (v.X, v.Y, v.Z);
                break;
            default:
                Matrix4d m = q.ToMatrix();
                for (int e = 0; e < 9; e++)
                {
                    destination[e] = m[e / 3, e % 3];
                }

                break;
        }
    }

    /// <summary>
    /// Within this of π (in half-angle terms: <c>|w| &lt;= NearPi * |q|</c>, an angle within about <c>2 * NearPi</c> radians of π)
    /// the axis-angle's sign is chosen, not taken from the quaternion: rounding leaves <c>w</c> a few 1e-17 from 0 in composed
    /// rotations that are turns by π (<c>Zrotation -165 Xrotation 15 Yrotation -90</c> gives <c>w = 1.1e-16</c>), and its sign
    /// there is noise.
    /// </summary>
    internal const double NearPi = 1e-15;

    /// <summary>
    /// The rotation vector of <paramref name="q"/> (any length but zero): unit axis times angle in radians, the angle in
    /// [0, π]. The quaternion is made <c>w &gt;= 0</c>; then angle <c>2 * atan2(|v|, w)</c> and axis <c>v / |v|</c>, both
    /// independent of the quaternion's length (below <c>|v| = 1e-100</c> the small-angle limit <c>2 * v / w</c>; the identity
    /// gives zero). Near π (<see cref="NearPi"/>), where an axis and its opposite are about the same rotation, the axis whose
    /// largest component is positive (of components equal in size to 1e-9, the first): the rotation then moves by at most
    /// <c>2 * NearPi</c> radians.
    /// </summary>
    public static Vector3d AxisAngle(Quaterniond q)
    {
        double w = Math.Abs(q.W);
        Vector3d v = q.W < 0.0 ? new Vector3d(-q.X, -q.Y, -q.Z) : new Vector3d(q.X, q.Y, q.Z);
        double s = v.Length;
        if (s == 0.0)
        {
            return Vector3d.Zero;
        }

        if (w <= NearPi * Math.Sqrt((w * w) + (s * s)) && Largest(v) < 0.0)
        {
            v = -v;
        }

        double scale = s < 1e-100 ? 2.0 / w : 2.0 * Math.Atan2(s, w) / s;
        return v * scale;
    }

    /// <summary>The component of largest magnitude; of components equal in magnitude to a relative 1e-9 (rounding), the first.</summary>
    private static double Largest(Vector3d v)
    {
        double floor = Math.Max(Math.Abs(v.X), Math.Max(Math.Abs(v.Y), Math.Abs(v.Z))) * (1.0 - 1e-9);
        return Math.Abs(v.X) >= floor ? v.X : Math.Abs(v.Y) >= floor ? v.Y : v.Z;
    }

    /// <summary>An angle in (-180, 180] that would print as -180 (rounded at the precision written) becomes 180: round first, then
    /// bring the value into the range.</summary>
    private double IntoPrintedRange(double degrees) => degrees < _printedMinus180 ? 180.0 : degrees;

    /// <summary>The word for a space in the outputs: <c>local</c> or <c>world</c>.</summary>
    public static string SpaceName(RotationSpace space) => space == RotationSpace.World ? "world" : "local";
}
