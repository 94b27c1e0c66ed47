using BvhAnimator.Gltf;

namespace BvhAnimator.Internal;

/// <summary>
/// The layout of the one buffer, computed before anything is written: first the bone meshes and inverse bind
/// matrices (small, held here), then, when takes' OFFSETs differ, the one key time of the constant translations, then per
/// animation its frame times, per <see cref="GltfTarget"/> (each animated joint in HIERARCHY order, its rotation output,
/// <c>VEC4</c> x, y, z, w, then its translation output, <c>VEC3</c>) its keys, contiguous, and its constant translations.
/// </summary>
/// <remarks>
/// A node whose OFFSET differs, in float32, between the writer's skeleton and an animation's (a take of other proportions
/// merged in) and that has no position channels gets a <c>translation</c> channel in every animation, one key of that
/// animation's OFFSET: so each animation poses the nodes as its own take does, whichever animation played before.
/// </remarks>
internal sealed class GltfPlan
{
    public const int Float = 5126;
    public const int UnsignedShort = 5123;
    public const int ArrayBuffer = 34962;

    /// <summary>The largest buffer written: a GLB's lengths are 32-bit.</summary>
    public const long MaxBufferLength = uint.MaxValue - (1L << 24);

    private readonly List<GltfBlock> _blocks = [];
    private long _length;

    /// <param name="skeleton">The writer's skeleton: the nodes.</param>
    /// <param name="clips">The animations begun; those without frames are left out.</param>
    /// <param name="sourceName">The source's name, for the scene's name.</param>
    /// <param name="options">The content.</param>
    public GltfPlan(BvhSkeleton skeleton, IReadOnlyList<GltfClip> clips, string sourceName, GltfWriteOptions options)
    {
        Skeleton = skeleton;
        SourceName = sourceName;
        if (options.BoneMesh)
        {
            AddMeshes(skeleton, options.BoneRadius);
        }

        Targets = [.. TargetsOf(skeleton)];
        GltfClip[] played = Targets.Length == 0 ? [] : [.. clips.Where(c => c.Keys.FrameCount > 0)];
        Constants = [.. skeleton.Joints.Where(j => !j.HasPositionChannels && played.Any(c => !SameInFloat(c.Skeleton.Joints[j.Index].Offset, j.Offset))).Select(j => j.Index)];
        ConstantTime = Constants.Length > 0 ? Add(4, null, Float, 1, "SCALAR", [0.0], [0.0]) : -1;
        foreach (GltfClip clip in played)
        {
            int frames = clip.Keys.FrameCount;
            double last = (float)((frames - 1) * clip.FrameTime);
            int time = Add(4L * frames, null, Float, frames, "SCALAR", [0.0], [last]);
            int[] outputs = new int[Targets.Length];
            for (int k = 0; k < Targets.Length; k++)
            {
                outputs[k] = Add(4L * Targets[k].Width * frames, null, Float, frames, Targets[k].IsRotation ? "VEC4" : "VEC3", null, null);
            }

            int[] constants = new int[Constants.Length];
            for (int k = 0; k < Constants.Length; k++)
            {
                constants[k] = Add(12, null, Float, 1, "VEC3", null, null);
            }

            Animations.Add(new Animation(clip, time, outputs, constants));
        }
    }

    /// <summary>The hierarchy: node <c>i</c> is joint <c>i</c>.</summary>
    public BvhSkeleton Skeleton { get; }

    /// <summary>The source's name, for the scene's name.</summary>
    public string SourceName { get; }

    /// <summary>What is animated from the frames, in the buffer's order.</summary>
    public GltfTarget[] Targets { get; }

    /// <summary>The nodes whose translation every animation sets to its own take's OFFSET (OFFSETs differ between takes).</summary>
    public int[] Constants { get; }

    /// <summary>The accessor of the constant translations' one key time (0 s), or -1 when there are none.</summary>
    public int ConstantTime { get; }

    /// <summary>The animations written, in the order begun.</summary>
    public List<Animation> Animations { get; } = [];

    /// <summary>Every accessor, by index (each has the buffer view of the same index).</summary>
    public IReadOnlyList<GltfBlock> Blocks => _blocks;

    /// <summary>The skinned meshes, one per root that has a bone.</summary>
    public List<GltfSkinnedMesh> Meshes { get; } = [];

    /// <summary>The buffer's length in bytes, a multiple of 4.</summary>
    public long BufferLength => _length;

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

    private static bool SameInFloat(Vector3d a, Vector3d b) => (float)a.X == (float)b.X && (float)a.Y == (float)b.Y && (float)a.Z == (float)b.Z;

    /// <summary>One animation's accessors.</summary>
    /// <param name="Clip">The take.</param>
    /// <param name="TimeInput">Its frame times.</param>
    /// <param name="TargetOutputs">Per <see cref="Targets"/> entry, the accessor of its keys.</param>
    /// <param name="ConstantOutputs">Per <see cref="Constants"/> entry, the accessor of its one key.</param>
    internal sealed record Animation(GltfClip Clip, int TimeInput, int[] TargetOutputs, int[] ConstantOutputs);
}
