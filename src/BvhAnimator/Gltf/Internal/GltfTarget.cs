namespace BvhAnimator.Internal;

/// <summary>One animated property: a node's rotation (4 floats a key, x, y, z, w) or translation (3 floats a key).</summary>
/// <param name="Node">The node, by <see cref="BvhJoint.Index"/>.</param>
/// <param name="IsRotation">A rotation; otherwise a translation.</param>
internal readonly record struct GltfTarget(int Node, bool IsRotation)
{
    /// <summary>Floats per key.</summary>
    public int Width => IsRotation ? 4 : 3;

    /// <summary>The glTF animation path: <c>rotation</c> or <c>translation</c>.</summary>
    public string Path => IsRotation ? "rotation" : "translation";
}
