namespace BvhAnimator.Internal;

/// <summary>Which node the renderers draw as the head: the one rule the SVG picture and the HTML player share.</summary>
internal static class SkeletonHead
{
    /// <summary>
    /// The first joint (not an End Site) in HIERARCHY order whose name contains <c>head</c> in any case;
    /// when there is none, the End Site highest (largest finite Y) in frame 0; -1 when there is neither
    /// (or the take has no frames).
    /// </summary>
    /// <param name="data">The take.</param>
    /// <param name="kinematics">Forward kinematics over <paramref name="data"/>'s skeleton, in the renderer's translation mode.</param>
    /// <returns>The head's <see cref="BvhJoint.Index"/>, or -1.</returns>
    public static int Find(BvhData data, ForwardKinematics kinematics)
    {
        foreach (BvhJoint joint in data.Skeleton.Joints)
        {
            if (!joint.IsEndSite && joint.Name.Contains("head", StringComparison.OrdinalIgnoreCase))
            {
                return joint.Index;
            }
        }

        if (data.FrameCount == 0)
        {
            return -1;
        }

        var positions = new Vector3d[kinematics.NodeCount];
        TakeBounds.ComputePositions(data, kinematics, 0, positions);
        int best = -1;
        double bestY = double.NegativeInfinity;
        foreach (BvhJoint joint in data.Skeleton.Joints)
        {
            Vector3d p = positions[joint.Index];
            if (joint.IsEndSite && double.IsFinite(p.X) && double.IsFinite(p.Y) && double.IsFinite(p.Z) && p.Y > bestY)
            {
                best = joint.Index;
                bestY = p.Y;
            }
        }

        return best;
    }
}
