using System.Buffers.Binary;
using System.Runtime.InteropServices;

namespace BvhAnimator.Internal;

/// <summary>
/// Writes the glTF buffer a <see cref="GltfPlan"/> lays out, front to back, without holding it: the meshes, the
/// frame times, then per animation its times, each target's keys over all frames as <see cref="GltfKeys"/> gives them back, and its constant translations.
/// </summary>
internal sealed class GltfBody
{
    private readonly Stream _output;
    private readonly byte[] _block = new byte[1 << 16];
    private int _used;
    private long _written;

    private GltfBody(Stream output) => _output = output;

    /// <summary>Writes the whole buffer, <see cref="GltfPlan.BufferLength"/> bytes, for the frames each animation's keys hold.</summary>
    public static void Write(Stream output, GltfPlan plan)
    {
        var body = new GltfBody(output);
        foreach (GltfSkinnedMesh mesh in plan.Meshes)
        {
            body.WriteMesh(mesh.Mesh);
        }

        if (plan.ConstantTime >= 0)
        {
            body.Float(0f);
        }

        foreach (GltfPlan.Animation animation in plan.Animations)
        {
            GltfClip clip = animation.Clip;
            for (int f = 0; f < clip.Keys.FrameCount; f++)
            {
                body.Float((float)(f * clip.FrameTime));
            }

            clip.Keys.WriteTo(body);
            foreach (int node in plan.Constants)
            {
                Vector3d offset = clip.Skeleton.Joints[node].Offset;
                body.Float((float)offset.X);
                body.Float((float)offset.Y);
                body.Float((float)offset.Z);
            }
        }

        body.Flush();
        if (body._written != plan.BufferLength)
        {
            throw new InvalidOperationException($"The glTF buffer has {body._written} bytes; its plan says {plan.BufferLength}.");
        }
    }

    /// <summary>The mesh's blocks in the plan's order: positions, normals, joints, weights, inverse bind matrices, each computed as it is written.</summary>
    private void WriteMesh(GltfBoneMesh mesh)
    {
        Span<float> positions = stackalloc float[3 * GltfBoneMesh.VerticesPerBone];
        Span<float> normals = stackalloc float[3 * GltfBoneMesh.VerticesPerBone];
        for (int b = 0; b < mesh.BoneCount; b++)
        {
            mesh.Fill(b, positions, normals);
            Floats(positions);
        }

        for (int b = 0; b < mesh.BoneCount; b++)
        {
            mesh.Fill(b, positions, normals);
            Floats(normals);
        }

        for (int b = 0; b < mesh.BoneCount; b++)
        {
            ushort joint = mesh.JointOf(b);
            for (int v = 0; v < GltfBoneMesh.VerticesPerBone; v++)
            {
                Room(8);
                BinaryPrimitives.WriteUInt16LittleEndian(_block.AsSpan(_used), joint);
                _block.AsSpan(_used + 2, 6).Clear();
                _used += 8;
            }
        }

        for (int v = 0; v < mesh.VertexCount; v++)
        {
            Float(1f);
            Float(0f);
            Float(0f);
            Float(0f);
        }

        Span<float> matrix = stackalloc float[16];
        for (int k = 0; k < mesh.Count; k++)
        {
            mesh.InverseBindMatrix(k, matrix);
            Floats(matrix);
        }
    }

    public void Floats(ReadOnlySpan<float> values)
    {
        if (!BitConverter.IsLittleEndian)
        {
            foreach (float v in values)
            {
                Float(v);
            }

            return;
        }

        ReadOnlySpan<byte> bytes = MemoryMarshal.AsBytes(values);
        while (bytes.Length > 0)
        {
            if (_used == _block.Length)
            {
                Flush();
            }

            int n = Math.Min(bytes.Length, _block.Length - _used);
            bytes[..n].CopyTo(_block.AsSpan(_used));
            _used += n;
            bytes = bytes[n..];
        }
    }

    private void Float(float value)
    {
        Room(4);
        BinaryPrimitives.WriteSingleLittleEndian(_block.AsSpan(_used), value);
        _used += 4;
    }

    private void Room(int bytes)
    {
        if (_used + bytes > _block.Length)
        {
            Flush();
        }
    }

    private void Flush()
    {
        _output.Write(_block, 0, _used);
        _written += _used;
        _used = 0;
    }
}
