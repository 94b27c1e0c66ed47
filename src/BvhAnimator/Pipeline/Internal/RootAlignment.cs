namespace BvhAnimator.Internal;

/// <summary>
/// Moves a take's roots as one rigid body on the ground, Y up: a turn about +Y and a horizontal shift (x, z), so that a take
/// starts where another ended, heading included. The heading is the angle about +Y of the first root's local +Z projected on
/// the ground. Position channels follow the <see cref="BvhTranslationMode.Replace"/> convention.
/// </summary>
internal sealed class RootAlignment(BvhSkeleton skeleton)
{
    private readonly ForwardKinematics _kinematics = new(skeleton);

    /// <summary>The first root's world transform in a frame.</summary>
    public Matrix4d Root(ReadOnlySpan<double> frame) => _kinematics.ComputeLocalMatrix(frame, skeleton.Root.Index);

    /// <summary>The heading in radians of a root transform: <c>atan2(f.x, f.z)</c> of its local +Z, <c>f</c>.</summary>
    public static double Heading(in Matrix4d root) => Math.Atan2(root.M13, root.M33);

    /// <summary>The move that takes the root of <paramref name="start"/> to where <paramref name="end"/> is on the ground, facing its way (its height is kept).</summary>
    public Matrix4d Between(ReadOnlySpan<double> end, ReadOnlySpan<double> start)
    {
        Matrix4d to = Root(end);
        Matrix4d from = Root(start);
        double turn = Heading(to) - Heading(from);
        var rotation = Matrix4d.CreateRotationY(turn);
        Vector3d turned = rotation.TransformPoint(from.Translation);
        return Matrix4d.CreateTranslation(to.M14 - turned.X, 0.0, to.M34 - turned.Z) * rotation;
    }

    /// <summary>Writes <paramref name="frame"/> moved by <paramref name="move"/> into <paramref name="target"/>: every root's world transform becomes <c>move * transform</c>.</summary>
    /// <remarks>A root turns only with three rotation channels, or a Yrotation alone; it moves only along the axes it has position channels for.</remarks>
    public void Apply(in Matrix4d move, ReadOnlySpan<double> frame, Span<double> target)
    {
        frame.CopyTo(target);
        foreach (BvhJoint root in skeleton.Roots)
        {
            Matrix4d moved = move * _kinematics.ComputeLocalMatrix(frame, root.Index);
            (double a, double b, double c) = root.RotationOrder is EulerOrder order ? EulerAngles.FromMatrix(moved, order) : default;
            int rotation = 0;
            for (int k = 0; k < root.Channels.Count; k++)
            {
                BvhChannel channel = root.Channels[k];
                int column = root.ChannelOffset + k;
                if (channel.IsPosition())
                {
                    target[column] = channel.Axis() switch { 0 => moved.M14, 1 => moved.M24, _ => moved.M34 };
                }
                else if (root.RotationOrder is not null)
                {
                    target[column] = rotation++ switch { 0 => a, 1 => b, _ => c };
                }
                else if (channel == BvhChannel.YRotation && root.Channels.Count(c => c.IsRotation()) == 1)
                {
                    target[column] += Heading(move) * (180.0 / Math.PI); // a root that turns about Y only
                }
            }
        }
    }
}
