namespace BvhAnimator.Internal;

/// <summary>One frame's features, as <see cref="Features.FeaturesFrameSink"/> hands them to its writer: valid only during the call.</summary>
internal sealed class FeatureFrame(int nodes, int feet)
{
    /// <summary>The frame's 0-based number (the source's).</summary>
    public int Index { get; set; }

    /// <summary>The frame's time in seconds.</summary>
    public double Time { get; set; }

    /// <summary>Every node's world position, by <see cref="BvhJoint.Index"/>.</summary>
    public Vector3d[] Positions { get; set; } = [];

    /// <summary>The first root's world position, which the root-relative positions are relative to.</summary>
    public Vector3d Root { get; set; }

    /// <summary>Every node's velocity, file units per second.</summary>
    public Vector3d[] Velocities { get; } = new Vector3d[nodes];

    /// <summary>Every node's acceleration, file units per second squared.</summary>
    public Vector3d[] Accelerations { get; } = new Vector3d[nodes];

    /// <summary>Per foot, 1 in contact, else 0.</summary>
    public byte[] Contacts { get; } = new byte[feet];

    /// <summary>The root's two horizontal coordinates, heading in degrees and planar speed.</summary>
    public double[] Trajectory { get; } = new double[4];
}
