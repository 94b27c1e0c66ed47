namespace BvhAnimator.Internal;

/// <summary>
/// The bone mesh of one root's tree in its rest pose (every rotation the identity, every node at its OFFSET):
/// per bone of non-zero length, an octahedron from the parent joint to the child, flat-shaded (3 vertices per
/// face, 8 faces), each vertex weighted 1 to the parent; and the tree's inverse bind matrices.
/// </summary>
/// <remarks>Coordinates are the rest pose's world coordinates (the skinned mesh node has no transform).</remarks>
internal sealed class GltfBoneMesh
{
    /// <summary>Where the octahedron's waist sits along the bone, as a fraction of its length.</summary>
    private const double Waist = 0.15;

    /// <summary>The waist's half-width as a fraction of the bone's length, when no radius is given.</summary>
    private const double DefaultRadiusRatio = 0.08;

    private GltfBoneMesh(float[] positions, float[] normals, ushort[] joints, float[] inverseBindMatrices)
    {
        Positions = positions;
        Normals = normals;
        Joints = joints;
        InverseBindMatrices = inverseBindMatrices;
    }

    /// <summary>x, y, z per vertex.</summary>
    public float[] Positions { get; }

    /// <summary>Unit face normals, x, y, z per vertex.</summary>
    public float[] Normals { get; }

    /// <summary>The joint (index into the skin's joints) per vertex; the other three JOINTS_0 slots are 0 with weight 0.</summary>
    public ushort[] Joints { get; }

    /// <summary>One column-major 4x4 matrix per node of the tree, in HIERARCHY order: the inverse of its rest world transform.</summary>
    public float[] InverseBindMatrices { get; }

    /// <summary>The number of vertices (a multiple of 3, non-indexed triangles).</summary>
    public int VertexCount => Joints.Length;

    /// <summary>Builds the mesh of the tree of nodes <paramref name="first"/> to <paramref name="first"/> + <paramref name="count"/> - 1.</summary>
    /// <returns>The mesh, or null when the tree has no bone of non-zero length.</returns>
    public static GltfBoneMesh? Build(IReadOnlyList<BvhJoint> joints, int first, int count, Vector3d[] rest, double? radius)
    {
        var positions = new List<float>();
        var normals = new List<float>();
        var weightsTo = new List<ushort>();
        for (int i = first + 1; i < first + count; i++)
        {
            int parent = joints[i].Parent!.Index;
            Vector3d from = rest[parent];
            Vector3d to = rest[i];
            double length = (to - from).Length;
            if (!(length > 0.0) || !double.IsFinite(length))
            {
                continue;
            }

            AddOctahedron(positions, normals, from, to, radius ?? (DefaultRadiusRatio * length));
            for (int v = 0; v < 24; v++)
            {
                weightsTo.Add((ushort)(parent - first));
            }
        }

        if (weightsTo.Count == 0)
        {
            return null;
        }

        float[] ibm = new float[16 * count];
        for (int k = 0; k < count; k++)
        {
            Vector3d p = rest[first + k];
            Span<float> m = ibm.AsSpan(16 * k, 16);
            m[0] = 1f;
            m[5] = 1f;
            m[10] = 1f;
            m[15] = 1f;
            m[12] = (float)-p.X;
            m[13] = (float)-p.Y;
            m[14] = (float)-p.Z;
        }

        return new GltfBoneMesh([.. positions], [.. normals], [.. weightsTo], ibm);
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

    private static void AddOctahedron(List<float> positions, List<float> normals, Vector3d from, Vector3d to, double radius)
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
        for (int k = 0; k < 4; k++)
        {
            Vector3d a = ring[k];
            Vector3d b = ring[(k + 1) % 4];
            AddFace(positions, normals, centre, from, b, a);
            AddFace(positions, normals, centre, to, a, b);
        }
    }

    /// <summary>Adds a triangle wound counter-clockwise seen from outside (away from <paramref name="centre"/>) with its flat normal.</summary>
    private static void AddFace(List<float> positions, List<float> normals, Vector3d centre, Vector3d a, Vector3d b, Vector3d c)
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
            positions.Add((float)p.X);
            positions.Add((float)p.Y);
            positions.Add((float)p.Z);
            normals.Add((float)n.X);
            normals.Add((float)n.Y);
            normals.Add((float)n.Z);
        }
    }
}
