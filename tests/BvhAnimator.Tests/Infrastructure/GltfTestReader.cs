using System.Buffers.Binary;
using System.Text.Json;

namespace BvhAnimator.Tests;

/// <summary>
/// A minimal glTF 2.0 reader for the tests, independent of the writer: parses a GLB or a .gltf (data URI or side
/// file), reads float accessors, samples the animation (LINEAR: lerp of translations, slerp of rotations) and
/// evaluates every node's world transform in double precision from the float32 data. One animation is read: the first,
/// or the one asked for.
/// </summary>
internal sealed class GltfTestReader
{
    private readonly byte[] _buffer;
    private readonly int[] _parents;
    private readonly List<(int Node, string Path, float[] Times, float[] Values)> _channels = [];

    private GltfTestReader(JsonElement root, byte[] buffer, int animationIndex)
    {
        Root = root;
        _buffer = buffer;
        JsonElement nodes = root.GetProperty("nodes");
        NodeCount = nodes.GetArrayLength();
        _parents = new int[NodeCount];
        Array.Fill(_parents, -1);
        Names = new string[NodeCount];
        Translations = new Vector3d[NodeCount];
        Rotations = new Quaterniond[NodeCount];
        for (int i = 0; i < NodeCount; i++)
        {
            JsonElement node = nodes[i];
            Names[i] = node.TryGetProperty("name", out JsonElement name) ? name.GetString()! : "";
            Translations[i] = node.TryGetProperty("translation", out JsonElement t) ? new Vector3d(t[0].GetDouble(), t[1].GetDouble(), t[2].GetDouble()) : Vector3d.Zero;
            Rotations[i] = node.TryGetProperty("rotation", out JsonElement r) ? new Quaterniond(r[0].GetDouble(), r[1].GetDouble(), r[2].GetDouble(), r[3].GetDouble()) : Quaterniond.Identity;
            if (node.TryGetProperty("children", out JsonElement children))
            {
                foreach (JsonElement c in children.EnumerateArray())
                {
                    Assert.Equal(-1, _parents[c.GetInt32()]);
                    _parents[c.GetInt32()] = i;
                }
            }
        }

        if (root.TryGetProperty("animations", out JsonElement animations))
        {
            AnimationNames = [.. animations.EnumerateArray().Select(a => a.GetProperty("name").GetString()!)];
            JsonElement animation = animations[animationIndex];
            JsonElement samplers = animation.GetProperty("samplers");
            foreach (JsonElement channel in animation.GetProperty("channels").EnumerateArray())
            {
                JsonElement sampler = samplers[channel.GetProperty("sampler").GetInt32()];
                Assert.Equal("LINEAR", sampler.GetProperty("interpolation").GetString());
                JsonElement target = channel.GetProperty("target");
                _channels.Add((target.GetProperty("node").GetInt32(), target.GetProperty("path").GetString()!,
                    ReadFloats(sampler.GetProperty("input").GetInt32()), ReadFloats(sampler.GetProperty("output").GetInt32())));
            }
        }
    }

    /// <summary>Every animation's name, in order.</summary>
    public string[] AnimationNames { get; } = [];

    /// <summary>The JSON document.</summary>
    public JsonElement Root { get; }

    public int NodeCount { get; }

    public string[] Names { get; }

    /// <summary>Each node's static translation (the rest pose).</summary>
    public Vector3d[] Translations { get; }

    /// <summary>Each node's static rotation.</summary>
    public Quaterniond[] Rotations { get; }

    /// <summary>The node's parent index, or -1.</summary>
    public int ParentOf(int node) => _parents[node];

    /// <summary>The animation's channels: target node, path, key times and values.</summary>
    public IReadOnlyList<(int Node, string Path, float[] Times, float[] Values)> Channels => _channels;

    /// <summary>Reads a .glb or a .gltf file (its buffer from a data URI or a file beside it).</summary>
    public static GltfTestReader Load(string path, int animation = 0) => Parse(File.ReadAllBytes(path), Path.GetDirectoryName(Path.GetFullPath(path))!, animation);

    /// <summary>Parses GLB or JSON glTF bytes; a side buffer's URI is resolved in <paramref name="folder"/>.</summary>
    public static GltfTestReader Parse(byte[] bytes, string? folder = null, int animation = 0)
    {
        if (bytes.Length >= 12 && BinaryPrimitives.ReadUInt32LittleEndian(bytes) == 0x46546C67)
        {
            Assert.Equal(2u, BinaryPrimitives.ReadUInt32LittleEndian(bytes.AsSpan(4)));
            Assert.Equal((uint)bytes.Length, BinaryPrimitives.ReadUInt32LittleEndian(bytes.AsSpan(8)));
            int jsonLength = (int)BinaryPrimitives.ReadUInt32LittleEndian(bytes.AsSpan(12));
            Assert.Equal(0x4E4F534Au, BinaryPrimitives.ReadUInt32LittleEndian(bytes.AsSpan(16)));
            Assert.Equal(0, jsonLength % 4);
            int bin = 20 + jsonLength;
            if (bytes.Length == bin)
            {
                Assert.False(JsonDocument.Parse(bytes.AsMemory(20, jsonLength)).RootElement.TryGetProperty("buffers", out _), "a buffer without a BIN chunk");
                return new GltfTestReader(JsonDocument.Parse(bytes.AsMemory(20, jsonLength)).RootElement, [], animation);
            }

            int binLength = (int)BinaryPrimitives.ReadUInt32LittleEndian(bytes.AsSpan(bin));
            Assert.Equal(0x004E4942u, BinaryPrimitives.ReadUInt32LittleEndian(bytes.AsSpan(bin + 4)));
            Assert.Equal(bytes.Length, bin + 8 + binLength);
            JsonElement json = JsonDocument.Parse(bytes.AsMemory(20, jsonLength)).RootElement;
            return new GltfTestReader(json, bytes.AsSpan(bin + 8, binLength).ToArray(), animation);
        }

        JsonElement root = JsonDocument.Parse(bytes).RootElement;
        if (!root.TryGetProperty("buffers", out _))
        {
            return new GltfTestReader(root, [], animation);
        }

        string uri = root.GetProperty("buffers")[0].GetProperty("uri").GetString()!;
        const string prefix = "data:application/octet-stream;base64,";
        byte[] buffer = uri.StartsWith(prefix, StringComparison.Ordinal)
            ? Convert.FromBase64String(uri[prefix.Length..])
            : File.ReadAllBytes(Path.Combine(folder ?? throw new InvalidOperationException("a side buffer needs a folder"), Uri.UnescapeDataString(uri)));
        Assert.Equal(root.GetProperty("buffers")[0].GetProperty("byteLength").GetInt64(), buffer.Length);
        return new GltfTestReader(root, buffer, animation);
    }

    /// <summary>An accessor of floats (or unsigned shorts, widened), all its components in order.</summary>
    public float[] ReadFloats(int accessorIndex)
    {
        JsonElement accessor = Root.GetProperty("accessors")[accessorIndex];
        JsonElement view = Root.GetProperty("bufferViews")[accessor.GetProperty("bufferView").GetInt32()];
        int components = accessor.GetProperty("type").GetString() switch
        {
            "SCALAR" => 1,
            "VEC3" => 3,
            "VEC4" => 4,
            "MAT4" => 16,
            _ => throw new InvalidOperationException("unexpected accessor type"),
        };
        int count = accessor.GetProperty("count").GetInt32() * components;
        int offset = view.GetProperty("byteOffset").GetInt32() + (accessor.TryGetProperty("byteOffset", out JsonElement o) ? o.GetInt32() : 0);
        float[] values = new float[count];
        bool isFloat = accessor.GetProperty("componentType").GetInt32() == 5126;
        for (int i = 0; i < count; i++)
        {
            values[i] = isFloat
                ? BinaryPrimitives.ReadSingleLittleEndian(_buffer.AsSpan(offset + (4 * i)))
                : BinaryPrimitives.ReadUInt16LittleEndian(_buffer.AsSpan(offset + (2 * i)));
        }

        Assert.True(isFloat ? 4 * count <= view.GetProperty("byteLength").GetInt32() : 2 * count <= view.GetProperty("byteLength").GetInt32());
        return values;
    }

    /// <summary>Every node's world matrix at <paramref name="time"/> seconds (clamped to the keys), in double precision.</summary>
    public Matrix4d[] WorldMatrices(double time) => Evaluate(times => Interval(times, time));

    /// <summary>Every node's world position a fraction of the way between two keys: <c>frame</c> 2.25 is a quarter of the way from key 2 to key 3.</summary>
    public Vector3d[] WorldPositionsBetweenKeys(double frame) =>
        [.. Evaluate(times => ((int)Math.Min(Math.Floor(frame), times.Length - 1), frame >= times.Length - 1 ? 0.0 : frame - Math.Floor(frame))).Select(m => m.TransformPoint(Vector3d.Zero))];

    private Matrix4d[] Evaluate(Func<float[], (int Key, double U)> at)
    {
        var translations = (Vector3d[])Translations.Clone();
        var rotations = (Quaterniond[])Rotations.Clone();
        foreach ((int node, string path, float[] times, float[] values) in _channels)
        {
            (int k, double u) = at(times);
            if (path == "translation")
            {
                translations[node] = Vector3d.Lerp(Vec3(values, k), Vec3(values, Math.Min(k + 1, times.Length - 1)), u);
            }
            else if (path == "rotation")
            {
                rotations[node] = Quaterniond.Slerp(Quat(values, k), Quat(values, Math.Min(k + 1, times.Length - 1)), u);
            }
        }

        var world = new Matrix4d[NodeCount];
        for (int i = 0; i < NodeCount; i++)
        {
            Assert.True(_parents[i] < i, "a parent comes before its children");
            Matrix4d local = Matrix4d.CreateTranslation(translations[i]) * Matrix4d.CreateFromQuaternion(rotations[i]);
            world[i] = _parents[i] < 0 ? local : world[_parents[i]] * local;
        }

        return world;
    }

    /// <summary>Every node's world position at <paramref name="time"/> seconds.</summary>
    public Vector3d[] WorldPositions(double time) => [.. WorldMatrices(time).Select(m => m.TransformPoint(Vector3d.Zero))];

    private static (int Key, double U) Interval(float[] times, double time)
    {
        if (time <= times[0])
        {
            return (0, 0.0);
        }

        if (time >= times[^1])
        {
            return (times.Length - 1, 0.0);
        }

        int k = Array.BinarySearch(times, (float)time);
        if (k >= 0 && times[k] == time)
        {
            return (k, 0.0);
        }

        k = k >= 0 ? k : ~k;
        while (k > 0 && times[k] > time)
        {
            k--;
        }

        return (k, (time - times[k]) / (times[k + 1] - times[k]));
    }

    private static Vector3d Vec3(float[] v, int k) => new(v[3 * k], v[(3 * k) + 1], v[(3 * k) + 2]);

    private static Quaterniond Quat(float[] v, int k) => new(v[4 * k], v[(4 * k) + 1], v[(4 * k) + 2], v[(4 * k) + 3]);
}
