namespace BvhAnimator.Rotations;

/// <summary>Which rotations <see cref="RotationFrameSink"/> writes: each joint's own, its world orientation, or both.</summary>
public enum RotationSpace
{
    /// <summary>The local rotation, the <c>R</c> of the joint's <c>M = T * R</c>, relative to its parent (what the rotation channels say).</summary>
    Local,

    /// <summary>The world rotation, the rotation block of <c>M' = parent M' * M</c>: <c>parent world * local</c>.</summary>
    World,

    /// <summary>Both: for each joint the local row, then the world row.</summary>
    Both,
}
