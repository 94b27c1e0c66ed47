namespace BvhAnimator.Internal;

/// <summary>
/// The bone mesh of one root's tree in its rest pose (every rotation the identity, every node at its OFFSET):
/// per bone of non-zero length, an octahedron from the parent joint to the child, flat-shaded (3 vertices per
/// face, 8 faces), each vertex weighted 1 to the parent; and the tree's inverse bind matrices.
/// </summary>
/// <remarks>
/// Coordinates are the rest pose's world coordinates (the skinned mesh node has no transform). Nothing is held but
/// the bones' node indices: each bone's 24 vertices are computed again when written (<see cref="Fill"/>), so a
/// skeleton of 60,000 joints (a 70 MB mesh) costs no more memory than its rest positions.
/// </remarks>
internal sealed class GltfBoneMesh
{
    /// <summary>Vertices per bone: 8 triangles.</summary>
    public const int VerticesPerBone = 24;

    /// <summary>Where the octahedron's waist sits along the bone, as a fraction of its length.</summary>
    private const double Waist = 0.15;

    /// <summary>The waist's half-width as a fraction of the bone's length, when no radius is given.</summary>
    private const double DefaultRadiusRatio = 0.08;

    private readonly IReadOnlyList<BvhJoint> _joints;
    private readonly Vector3d[] _rest;
    private readonly int[] _bones;
    private readonly double? _radius;

    private GltfBoneMesh(IReadOnlyList<BvhJoint> joints, Vector3d[] rest, int first, int count, int[] bones, double? radius)
    {
        _joints = joints;
        _rest = rest;
        First = first;
        Count = count;
        _bones = bones;
        _radius = radius;
        Span<float> positions = stackalloc float[3 * VerticesPerBone];
        Span<float> normals = stackalloc float[3 * VerticesPerBone];
        double[] min = [double.MaxValue, double.MaxValue, double.MaxValue];
        double[] max = [double.MinValue, double.MinValue, double.MinValue];
        for (int b = 0; b < bones.Length; b++)
        {
            Fill(b, positions, normals);
            for (int i = 0; i < positions.Length; i++)
            {
                min[i % 3] = Math.Min(min[i % 3], positions[i]);
                max[i % 3] = Math.Max(max[i % 3], positions[i]);
            }
        }

        Min = min;
        Max = max;
    }

    /// <summary>The tree's first node (its root).</summary>
    public int First { get; }

    /// <summary>The tree's number of nodes, the skin's joints.</summary>
    public int Count { get; }

    /// <summary>The number of bones, each <see cref="VerticesPerBone"/> vertices.</summary>
    public int BoneCount => _bones.Length;

    /// <summary>The number of vertices (a multiple of 3, non-indexed triangles).</summary>
    public int VertexCount => VerticesPerBone * _bones.Length;

    /// <summary>The per-axis minimum of the float32 positions.</summary>
    public double[] Min { get; }

    /// <summary>The per-axis maximum of the float32 positions.</summary>
    public double[] Max { get; }

    /// <summary>Builds the mesh of the tree of nodes <paramref name="first"/> to <paramref name="first"/> + <paramref name="count"/> - 1.</summary>
    /// <returns>The mesh, or null when the tree has no bone of non-zero length.</returns>
    public static GltfBoneMesh? Build(IReadOnlyList<BvhJoint> joints, int first, int count, Vector3d[] rest, double? radius)
    {
        var bones = new List<int>();
        for (int i = first + 1; i < first + count; i++)
        {
            double length = (rest[i] - rest[joints[i].Parent!.Index]).Length;
            if (length > 0.0 && double.IsFinite(length))
            {
                bones.Add(i);
            }
        }

        return bones.Count == 0 ? null : new GltfBoneMesh(joints, rest, first, count, [.. bones], radius);
    }

    /// <summary>The skin's joint (index into the skin's joints) that bone <paramref name="bone"/>'s vertices are weighted to: its parent.</summary>
    public ushort JointOf(int bone) => (ushort)(_joints[_bones[bone]].Parent!.Index - First);

    /// <summary>Bone <paramref name="bone"/>'s 24 vertices: x, y, z positions and unit face normals, 72 floats each.</summary>
    public void Fill(int bone, Span<float> positions, Span<float> normals)
    {
        int i = _bones[bone];
        Vector3d from = _rest[_joints[i].Parent!.Index];
        Vector3d to = _rest[i];
        AddOctahedron(positions, normals, from, to, _radius ?? (DefaultRadiusRatio * (to - from).Length));
    }

    /// <summary>Node <paramref name="k"/> of the tree's inverse bind matrix, column-major: the inverse of its rest world transform (a translation).</summary>
    public void InverseBindMatrix(int k, Span<float> m)
    {
        Vector3d p = _rest[First + k];
        m.Clear();
        m[0] = 1f;
        m[5] = 1f;
        m[10] = 1f;
        m[15] = 1f;
        m[12] = (float)-p.X;
        m[13] = (float)-p.Y;
        m[14] = (float)-p.Z;
    }

    /// <summary>The rest-pose world positions of every node: the sums of OFFSETs from its root.</summary>
    public static Vector3d[] RestPositions(IReadOnlyList<BvhJoint> joints)
    {
        var rest = new Vector3d[joints.Count];
        for (int i = 0; i < joints.Count; i++)
        {
            BvhJoint joint = joints[i];
            rest[i] = joint.Parent is null ? joint.Offset : rest[joint.Parent.Index] + joint.Offset;
        }

        return rest;
    }

    private static void AddOctahedron(Span<float> positions, Span<float> normals, Vector3d from, Vector3d to, double radius)
    {
        Vector3d axis = to - from;
        Vector3d d = axis.Normalized();
        Vector3d helper = Math.Abs(d.Y) < 0.9 ? new Vector3d(0.0, 1.0, 0.0) : new Vector3d(1.0, 0.0, 0.0);
        Vector3d u = Vector3d.Cross(d, helper).Normalized();
        var v = Vector3d.Cross(d, u);
        Vector3d waist = from + (axis * Waist);
        Span<Vector3d> ring =
        [
            waist + (u * radius),
            waist + (v * radius),
            waist - (u * radius),
            waist - (v * radius),
        ];
        Vector3d centre = waist;
        int at = 0;
        for (int k = 0; k < 4; k++)
        {
            Vector3d a = ring[k];
            Vector3d b = ring[(k + 1) % 4];
            AddFace(positions, normals, ref at, centre, from, b, a);
            AddFace(positions, normals, ref at, centre, to, a, b);
        }
    }

    /// <summary>Adds a triangle wound counter-clockwise seen from outside (away from <paramref name="centre"/>) with its flat normal, at float <paramref name="at"/>.</summary>
    private static void AddFace(Span<float> positions, Span<float> normals, ref int at, Vector3d centre, Vector3d a, Vector3d b, Vector3d c)
    {
        var n = Vector3d.Cross(b - a, c - a);
        if (Vector3d.Dot(n, ((a + b + c) / 3.0) - centre) < 0.0)
        {
            (b, c) = (c, b);
            n = -n;
        }

        n = n.Normalized();
        foreach (Vector3d p in (ReadOnlySpan<Vector3d>)[a, b, c])
        {
            positions[at] = (float)p.X;
            positions[at + 1] = (float)p.Y;
            positions[at + 2] = (float)p.Z;
            normals[at] = (float)n.X;
            normals[at + 1] = (float)n.Y;
            normals[at + 2] = (float)n.Z;
            at += 3;
        }
    }
}
