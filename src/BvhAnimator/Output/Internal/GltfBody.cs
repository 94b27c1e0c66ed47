using System.Buffers.Binary;

namespace BvhAnimator.Internal;

/// <summary>
/// Writes the glTF buffer a <see cref="GltfPlan"/> lays out, front to back, without holding it: the meshes, the
/// frame times, then each animated joint's keys over all frames (joint-major, each output contiguous), so memory
/// stays one small block whatever the length of the take.
/// </summary>
/// <remarks>
/// A joint's local rotation and translation depend only on its own channels, so each output is computed on its own,
/// frame after frame. Rotations are made sign-continuous: a key whose dot product with the previous key is negative
/// is negated (the same rotation), so that LINEAR (slerp) interpolation takes the short way.
/// </remarks>
internal sealed class GltfBody
{
    private readonly Stream _output;
    private readonly byte[] _block = new byte[1 << 16];
    private int _used;
    private long _written;

    private GltfBody(Stream output) => _output = output;

    /// <summary>Checks what would not fit float32 or strictly increasing key times, before anything is written.</summary>
    /// <exception cref="ArgumentException">A translation overflows float32, or two frame times round to the same float32.</exception>
    public static void Check(BvhData data, ForwardKinematics kinematics)
    {
        int frames = data.FrameCount;
        for (int f = 1; f < frames; f++)
        {
            if (!((float)(f * data.FrameTime) > (float)((f - 1) * data.FrameTime)))
            {
                throw new ArgumentException(FormattableString.Invariant(
                    $"{data.SourceName}: frames {f - 1} and {f} have the same glTF key time ({(float)(f * data.FrameTime):R} s in float32; the frame time is {data.FrameTime:R} s); glTF needs increasing times"));
            }
        }

        foreach (BvhJoint joint in data.Joints)
        {
            CheckFloat(joint.Offset, data.SourceName, joint, -1);
            for (int f = 0; joint.HasPositionChannels && f < frames; f++)
            {
                CheckFloat(kinematics.LocalTranslation(data.GetFrame(f), joint.Index), data.SourceName, joint, f);
            }
        }
    }

    /// <summary>Writes the whole buffer, <see cref="GltfPlan.BufferLength"/> bytes.</summary>
    public static void Write(Stream output, BvhData data, GltfPlan plan, ForwardKinematics kinematics)
    {
        var body = new GltfBody(output);
        foreach (GltfSkinnedMesh mesh in plan.Meshes)
        {
            body.WriteMesh(mesh.Mesh);
        }

        if (plan.TimeInput >= 0)
        {
            for (int f = 0; f < data.FrameCount; f++)
            {
                body.Float((float)(f * data.FrameTime));
            }

            for (int i = 0; i < data.Joints.Count; i++)
            {
                if (plan.RotationOutput[i] >= 0)
                {
                    body.WriteRotations(data, kinematics, i);
                }

                if (plan.TranslationOutput[i] >= 0)
                {
                    body.WriteTranslations(data, kinematics, i);
                }
            }
        }

        body.Flush();
        if (body._written != plan.BufferLength)
        {
            throw new InvalidOperationException($"The glTF buffer has {body._written} bytes; its plan says {plan.BufferLength}.");
        }
    }

    private void WriteMesh(GltfBoneMesh mesh)
    {
        foreach (float v in mesh.Positions)
        {
            Float(v);
        }

        foreach (float v in mesh.Normals)
        {
            Float(v);
        }

        foreach (ushort joint in mesh.Joints)
        {
            Room(8);
            BinaryPrimitives.WriteUInt16LittleEndian(_block.AsSpan(_used), joint);
            _block.AsSpan(_used + 2, 6).Clear();
            _used += 8;
        }

        for (int v = 0; v < mesh.VertexCount; v++)
        {
            Float(1f);
            Float(0f);
            Float(0f);
            Float(0f);
        }

        foreach (float v in mesh.InverseBindMatrices)
        {
            Float(v);
        }
    }

    private void WriteRotations(BvhData data, ForwardKinematics kinematics, int index)
    {
        QuaternionD previous = QuaternionD.Identity;
        for (int f = 0; f < data.FrameCount; f++)
        {
            QuaternionD q = kinematics.LocalRotation(data.GetFrame(f), index);
            if (QuaternionD.Dot(q, previous) < 0.0)
            {
                q = -q;
            }

            previous = q;
            Float((float)q.X);
            Float((float)q.Y);
            Float((float)q.Z);
            Float((float)q.W);
        }
    }

    private void WriteTranslations(BvhData data, ForwardKinematics kinematics, int index)
    {
        for (int f = 0; f < data.FrameCount; f++)
        {
            Vector3d t = kinematics.LocalTranslation(data.GetFrame(f), index);
            Float((float)t.X);
            Float((float)t.Y);
            Float((float)t.Z);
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

    private static void CheckFloat(Vector3d v, string source, BvhJoint joint, int frame)
    {
        if (!float.IsFinite((float)v.X) || !float.IsFinite((float)v.Y) || !float.IsFinite((float)v.Z))
        {
            string where = frame >= 0 ? FormattableString.Invariant($"frame {frame}, ") : "";
            throw new ArgumentException($"{source}: {where}joint '{BvhText.EscapeControls(joint.UniqueName)}': a translation does not fit glTF's float32 (its magnitude exceeds 3.4e38)");
        }
    }
}
