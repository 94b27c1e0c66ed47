using BvhAnimator.Output;

namespace BvhAnimator.Internal;

/// <summary>
/// The layout of the one buffer, computed before anything is written: first the bone meshes and inverse bind
/// matrices (small, held here), then the frame times, then per animated joint in HIERARCHY order its rotation
/// output (<c>VEC4</c>, x, y, z, w) and its translation output (<c>VEC3</c>), each contiguous.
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

    public GltfPlan(BvhData data, GltfWriteOptions options)
    {
        IReadOnlyList<BvhJoint> joints = data.Joints;
        if (options.BoneMesh)
        {
            AddMeshes(data, options.BoneRadius);
        }

        int frames = data.FrameCount;
        RotationOutput = new int[joints.Count];
        TranslationOutput = new int[joints.Count];
        Array.Fill(RotationOutput, -1);
        Array.Fill(TranslationOutput, -1);
        TimeInput = -1;
        if (frames == 0 || !joints.Any(j => j.HasRotationChannels || j.HasPositionChannels))
        {
            return;
        }

        double first = (float)0.0;
        double last = (float)((frames - 1) * data.FrameTime);
        TimeInput = Add(4L * frames, null, Float, frames, "SCALAR", [first], [last]);
        for (int i = 0; i < joints.Count; i++)
        {
            if (joints[i].HasRotationChannels)
            {
                RotationOutput[i] = Add(16L * frames, null, Float, frames, "VEC4", null, null);
            }

            if (joints[i].HasPositionChannels)
            {
                TranslationOutput[i] = Add(12L * frames, null, Float, frames, "VEC3", null, null);
            }
        }
    }

    /// <summary>Every accessor, by index (each has the buffer view of the same index).</summary>
    public IReadOnlyList<GltfBlock> Blocks => _blocks;

    /// <summary>The skinned meshes, one per root that has a bone.</summary>
    public List<GltfSkinnedMesh> Meshes { get; } = [];

    /// <summary>The buffer's length in bytes, a multiple of 4.</summary>
    public long BufferLength => _length;

    /// <summary>The frame times' accessor, or -1 when there is no animation.</summary>
    public int TimeInput { get; }

    /// <summary>Per node, the accessor of its rotation keys, or -1.</summary>
    public int[] RotationOutput { get; }

    /// <summary>Per node, the accessor of its translation keys, or -1.</summary>
    public int[] TranslationOutput { get; }

    /// <summary>Where the streamed part (frame times and keys) starts: the mesh data is before it.</summary>
    public long AnimationStart => TimeInput >= 0 ? _blocks[TimeInput].Offset : _length;

    private void AddMeshes(BvhData data, double? radius)
    {
        IReadOnlyList<BvhJoint> joints = data.Joints;
        Vector3d[] rest = GltfBoneMesh.RestPositions(joints);
        for (int r = 0; r < data.Roots.Count; r++)
        {
            int first = data.Roots[r].Index;
            int end = r + 1 < data.Roots.Count ? data.Roots[r + 1].Index : joints.Count;
            int count = end - first;
            if (count > ushort.MaxValue + 1 || GltfBoneMesh.Build(joints, first, count, rest, radius) is not GltfBoneMesh mesh)
            {
                continue;
            }

            int n = mesh.VertexCount;
            (double[] min, double[] max) = Bounds(mesh.Positions);
            int positions = Add(12L * n, ArrayBuffer, Float, n, "VEC3", min, max);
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

    private static (double[] Min, double[] Max) Bounds(float[] xyz)
    {
        double[] min = [double.MaxValue, double.MaxValue, double.MaxValue];
        double[] max = [double.MinValue, double.MinValue, double.MinValue];
        for (int i = 0; i < xyz.Length; i++)
        {
            min[i % 3] = Math.Min(min[i % 3], xyz[i]);
            max[i % 3] = Math.Max(max[i % 3], xyz[i]);
        }

        return (min, max);
    }
}
