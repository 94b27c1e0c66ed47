using System.Text.Json;

namespace BvhAnimator.Internal;

/// <summary>Writes the glTF JSON document for a <see cref="GltfPlan"/> with <see cref="Utf8JsonWriter"/> (no reflection).</summary>
internal static class GltfJson
{
    /// <summary>The length in bytes of the document <see cref="Write"/> writes for a GLB (no URI), found by writing it to nowhere.</summary>
    public static long Length(GltfPlan plan)
    {
        var counter = new CountingStream();
        Write(counter, plan, uri: null);
        return counter.Count;
    }

    /// <summary>
    /// Writes the document as UTF-8 to <paramref name="output"/>, through a small buffer flushed as it fills (a skeleton of
    /// 60,000 joints makes some 30 MB of JSON, never held). <paramref name="uri"/> is the buffer's URI (null for a GLB's
    /// BIN chunk); or <paramref name="embed"/> writes the URI's characters itself, straight to the stream, between the
    /// quotes (a data URI of the whole buffer, base64).
    /// </summary>
    /// <remarks>
    /// glTF forbids empty arrays and a buffer of 0 bytes: a plan without blocks (no bone mesh, no animation) has no
    /// <c>accessors</c>, <c>bufferViews</c> nor <c>buffers</c>, and then no URI is written.
    /// </remarks>
    public static void Write(Stream output, GltfPlan plan, string? uri, Action<Stream>? embed = null)
    {
        using var json = new Utf8JsonWriter(output, new JsonWriterOptions { Indented = false, SkipValidation = false });
        json.WriteStartObject();
        json.WriteStartObject("asset");
        json.WriteString("version", "2.0");
        json.WriteString("generator", "BvhAnimator");
        json.WriteEndObject();
        json.WriteNumber("scene", 0);
        WriteScene(json, plan);
        WriteNodes(json, plan);
        WriteMeshes(json, plan);
        WriteAnimations(json, plan);
        WriteAccessors(json, plan);
        if (plan.BufferLength > 0)
        {
            json.WriteStartArray("buffers");
            json.WriteStartObject();
            json.WriteNumber("byteLength", plan.BufferLength);
            if (embed is not null)
            {
                json.WritePropertyName("uri");
                json.WriteRawValue("\"", skipInputValidation: true); // the opening quote; the characters go straight to the stream
                json.Flush();
                embed(output);
                output.WriteByte((byte)'"');
            }
            else if (uri is not null)
            {
                json.WriteString("uri", uri);
            }

            json.WriteEndObject();
            json.WriteEndArray();
        }

        json.WriteEndObject();
        json.Flush();
    }

    /// <summary>Hands what the writer holds to its stream once it passes 64 KiB, so that memory does not grow with the document.</summary>
    private static void Drain(Utf8JsonWriter json)
    {
        if (json.BytesPending > (1 << 16))
        {
            json.Flush();
        }
    }

    private static void WriteScene(Utf8JsonWriter json, GltfPlan plan)
    {
        json.WriteStartArray("scenes");
        json.WriteStartObject();
        json.WriteString("name", SourceStem(plan.SourceName));
        json.WriteStartArray("nodes");
        foreach (BvhJoint root in plan.Skeleton.Roots)
        {
            json.WriteNumberValue(root.Index);
            Drain(json);
        }

        for (int m = 0; m < plan.Meshes.Count; m++)
        {
            json.WriteNumberValue(plan.Skeleton.Joints.Count + m);
        }

        json.WriteEndArray();
        json.WriteEndObject();
        json.WriteEndArray();
    }

    /// <summary>One node per joint and End Site (index = <see cref="BvhJoint.Index"/>), its rest translation the OFFSET; then one node per skinned mesh.</summary>
    private static void WriteNodes(Utf8JsonWriter json, GltfPlan plan)
    {
        json.WriteStartArray("nodes");
        foreach (BvhJoint joint in plan.Skeleton.Joints)
        {
            json.WriteStartObject();
            json.WriteString("name", joint.UniqueName);
            if (joint.Offset != Vector3d.Zero)
            {
                WriteNumbers(json, "translation", [joint.Offset.X, joint.Offset.Y, joint.Offset.Z]);
            }

            if (joint.Children.Count > 0)
            {
                json.WriteStartArray("children");
                foreach (BvhJoint child in joint.Children)
                {
                    json.WriteNumberValue(child.Index);
                    Drain(json);
                }

                json.WriteEndArray();
            }

            json.WriteEndObject();
            Drain(json);
        }

        for (int m = 0; m < plan.Meshes.Count; m++)
        {
            json.WriteStartObject();
            json.WriteString("name", plan.Skeleton.Joints[plan.Meshes[m].First].UniqueName + " bones");
            json.WriteNumber("mesh", m);
            json.WriteNumber("skin", m);
            json.WriteEndObject();
        }

        json.WriteEndArray();
    }

    private static void WriteMeshes(Utf8JsonWriter json, GltfPlan plan)
    {
        if (plan.Meshes.Count == 0)
        {
            return;
        }

        json.WriteStartArray("meshes");
        foreach (GltfSkinnedMesh mesh in plan.Meshes)
        {
            json.WriteStartObject();
            json.WriteStartArray("primitives");
            json.WriteStartObject();
            json.WriteStartObject("attributes");
            json.WriteNumber("POSITION", mesh.Positions);
            json.WriteNumber("NORMAL", mesh.Normals);
            json.WriteNumber("JOINTS_0", mesh.Joints);
            json.WriteNumber("WEIGHTS_0", mesh.Weights);
            json.WriteEndObject();
            json.WriteNumber("material", 0);
            json.WriteEndObject();
            json.WriteEndArray();
            json.WriteEndObject();
        }

        json.WriteEndArray();
        json.WriteStartArray("materials");
        json.WriteStartObject();
        json.WriteString("name", "bone");
        json.WriteStartObject("pbrMetallicRoughness");
        WriteNumbers(json, "baseColorFactor", [0.8, 0.74, 0.66, 1.0]);
        json.WriteNumber("metallicFactor", 0.0);
        json.WriteNumber("roughnessFactor", 0.7);
        json.WriteEndObject();
        json.WriteEndObject();
        json.WriteEndArray();
        json.WriteStartArray("skins");
        foreach (GltfSkinnedMesh mesh in plan.Meshes)
        {
            json.WriteStartObject();
            json.WriteNumber("inverseBindMatrices", mesh.InverseBindMatrices);
            json.WriteNumber("skeleton", mesh.First);
            json.WriteStartArray("joints");
            for (int k = 0; k < mesh.Count; k++)
            {
                json.WriteNumberValue(mesh.First + k);
                Drain(json);
            }

            json.WriteEndArray();
            json.WriteEndObject();
        }

        json.WriteEndArray();
    }

    /// <summary>
    /// One animation per take with frames: per animated node a LINEAR rotation sampler and/or translation sampler on its
    /// frame times, then per constant node a translation sampler of one key (the take's OFFSET) at 0 s.
    /// </summary>
    private static void WriteAnimations(Utf8JsonWriter json, GltfPlan plan)
    {
        if (plan.Animations.Count == 0)
        {
            return;
        }

        json.WriteStartArray("animations");
        foreach (GltfPlan.Animation animation in plan.Animations)
        {
            json.WriteStartObject();
            json.WriteString("name", animation.Clip.Name);
            json.WriteStartArray("samplers");
            foreach (int output in animation.TargetOutputs)
            {
                WriteSampler(json, animation.TimeInput, output);
            }

            foreach (int output in animation.ConstantOutputs)
            {
                WriteSampler(json, plan.ConstantTime, output);
            }

            json.WriteEndArray();
            json.WriteStartArray("channels");
            for (int s = 0; s < plan.Targets.Length; s++)
            {
                WriteChannel(json, s, plan.Targets[s].Node, plan.Targets[s].Path);
            }

            for (int c = 0; c < plan.Constants.Length; c++)
            {
                WriteChannel(json, plan.Targets.Length + c, plan.Constants[c], "translation");
            }

            json.WriteEndArray();
            json.WriteEndObject();
        }

        json.WriteEndArray();
    }

    private static void WriteSampler(Utf8JsonWriter json, int input, int output)
    {
        json.WriteStartObject();
        json.WriteNumber("input", input);
        json.WriteString("interpolation", "LINEAR");
        json.WriteNumber("output", output);
        json.WriteEndObject();
        Drain(json);
    }

    private static void WriteChannel(Utf8JsonWriter json, int sampler, int node, string path)
    {
        json.WriteStartObject();
        json.WriteNumber("sampler", sampler);
        json.WriteStartObject("target");
        json.WriteNumber("node", node);
        json.WriteString("path", path);
        json.WriteEndObject();
        json.WriteEndObject();
        Drain(json);
    }

    /// <summary>The accessors, and one buffer view per accessor at the same index.</summary>
    private static void WriteAccessors(Utf8JsonWriter json, GltfPlan plan)
    {
        if (plan.Blocks.Count == 0)
        {
            return;
        }

        json.WriteStartArray("accessors");
        for (int a = 0; a < plan.Blocks.Count; a++)
        {
            GltfBlock block = plan.Blocks[a];
            json.WriteStartObject();
            json.WriteNumber("bufferView", a);
            json.WriteNumber("componentType", block.ComponentType);
            json.WriteNumber("count", block.Count);
            json.WriteString("type", block.Type);
            if (block.Min is not null && block.Max is not null)
            {
                WriteNumbers(json, "min", block.Min);
                WriteNumbers(json, "max", block.Max);
            }

            json.WriteEndObject();
            Drain(json);
        }

        json.WriteEndArray();
        json.WriteStartArray("bufferViews");
        foreach (GltfBlock block in plan.Blocks)
        {
            json.WriteStartObject();
            json.WriteNumber("buffer", 0);
            json.WriteNumber("byteOffset", block.Offset);
            json.WriteNumber("byteLength", block.Length);
            if (block.Target is int target)
            {
                json.WriteNumber("target", target);
            }

            json.WriteEndObject();
            Drain(json);
        }

        json.WriteEndArray();
    }

    private static void WriteNumbers(Utf8JsonWriter json, string name, ReadOnlySpan<double> values)
    {
        json.WriteStartArray(name);
        foreach (double v in values)
        {
            json.WriteNumberValue(v);
        }

        json.WriteEndArray();
    }

    /// <summary>The source's file name without folder and extension ("take" for standard input or an empty name).</summary>
    public static string SourceStem(string sourceName)
    {
        string stem = Path.GetFileNameWithoutExtension(sourceName);
        return stem.Length == 0 || sourceName == "-" ? "take" : stem;
    }
}
