using BvhAnimator.Gltf;

namespace BvhAnimator.Internal;

/// <summary>
/// The layout of the one buffer, computed before anything is written: first the bone meshes and inverse bind
/// matrices (small, held here), then the frame times, then per <see cref="GltfTarget"/> (each animated joint in
/// HIERARCHY order, its rotation output, <c>VEC4</c> x, y, z, w, then its translation output, <c>VEC3</c>) its keys, contiguous.
/// </summary>
internal sealed class GltfPlan
{
    public const int Float = 5126;
    public const int UnsignedShort = 5123;
    public const int ArrayBuffer = 34962;

    /// <summary>The largest buffer written: a GLB's lengths are 32-bit.</summary>
    public const long MaxBufferLength = uint.MaxValue - (1L << 24);

    private readonly List<GltfBlock> _blocks = [];
    private long _length;

    public GltfPlan(BvhSkeleton skeleton, int frames, double frameTime, string sourceName, GltfWriteOptions options)
    {
        Skeleton = skeleton;
        SourceName = sourceName;
        if (options.BoneMesh)
        {
            AddMeshes(skeleton, options.BoneRadius);
        }

        Targets = [.. TargetsOf(skeleton)];
        TargetOutputs = new int[Targets.Length];
        TimeInput = -1;
        if (frames == 0 || Targets.Length == 0)
        {
            return;
        }

        double first = (float)0.0;
        double last = (float)((frames - 1) * frameTime);
        TimeInput = Add(4L * frames, null, Float, frames, "SCALAR", [first], [last]);
        for (int k = 0; k < Targets.Length; k++)
        {
            TargetOutputs[k] = Add(4L * Targets[k].Width * frames, null, Float, frames, Targets[k].IsRotation ? "VEC4" : "VEC3", null, null);
        }
    }

    /// <summary>The hierarchy: node <c>i</c> is joint <c>i</c>.</summary>
    public BvhSkeleton Skeleton { get; }

    /// <summary>The source's name, for the scene and animation names.</summary>
    public string SourceName { get; }

    /// <summary>What is animated, in the buffer's order.</summary>
    public GltfTarget[] Targets { get; }

    /// <summary>Per target, the accessor of its keys (when <see cref="TimeInput"/> is not -1).</summary>
    public int[] TargetOutputs { get; }

    /// <summary>Every accessor, by index (each has the buffer view of the same index).</summary>
    public IReadOnlyList<GltfBlock> Blocks => _blocks;

    /// <summary>The skinned meshes, one per root that has a bone.</summary>
    public List<GltfSkinnedMesh> Meshes { get; } = [];

    /// <summary>The buffer's length in bytes, a multiple of 4.</summary>
    public long BufferLength => _length;

    /// <summary>The frame times' accessor, or -1 when there is no animation.</summary>
    public int TimeInput { get; }

    /// <summary>What a skeleton animates, in HIERARCHY order: each joint's rotation (when it has rotation channels), then its translation (when it has position channels).</summary>
    public static IEnumerable<GltfTarget> TargetsOf(BvhSkeleton skeleton)
    {
        foreach (BvhJoint joint in skeleton.Joints)
        {
            if (joint.HasRotationChannels)
            {
                yield return new GltfTarget(joint.Index, IsRotation: true);
            }

            if (joint.HasPositionChannels)
            {
                yield return new GltfTarget(joint.Index, IsRotation: false);
            }
        }
    }

    /// <summary>Where the streamed part (frame times and keys) starts: the mesh data is before it.</summary>
    public long AnimationStart => TimeInput >= 0 ? _blocks[TimeInput].Offset : _length;

    private void AddMeshes(BvhSkeleton skeleton, double? radius)
    {
        IReadOnlyList<BvhJoint> joints = skeleton.Joints;
        Vector3d[] rest = GltfBoneMesh.RestPositions(joints);
        for (int r = 0; r < skeleton.Roots.Count; r++)
        {
            int first = skeleton.Roots[r].Index;
            int end = r + 1 < skeleton.Roots.Count ? skeleton.Roots[r + 1].Index : joints.Count;
            int count = end - first;
            if (count > ushort.MaxValue + 1 || GltfBoneMesh.Build(joints, first, count, rest, radius) is not GltfBoneMesh mesh)
            {
                continue;
            }

            int n = mesh.VertexCount;
            int positions = Add(12L * n, ArrayBuffer, Float, n, "VEC3", mesh.Min, mesh.Max);
            int normals = Add(12L * n, ArrayBuffer, Float, n, "VEC3", null, null);
            int jointIndices = Add(8L * n, ArrayBuffer, UnsignedShort, n, "VEC4", null, null);
            int weights = Add(16L * n, ArrayBuffer, Float, n, "VEC4", null, null);
            int ibm = Add(64L * count, null, Float, count, "MAT4", null, null);
            Meshes.Add(new GltfSkinnedMesh(first, count, mesh, positions, normals, jointIndices, weights, ibm));
        }
    }

    private int Add(long length, int? target, int componentType, long count, string type, double[]? min, double[]? max)
    {
        _blocks.Add(new GltfBlock(_length, length, target, componentType, count, type, min, max));
        _length += (length + 3) & ~3L;
        if (_length > MaxBufferLength)
        {
            throw new ArgumentException($"The glTF buffer would exceed {MaxBufferLength} bytes; export fewer frames (--frames) or a lower rate (--fps).");
        }

        return _blocks.Count - 1;
    }
}
