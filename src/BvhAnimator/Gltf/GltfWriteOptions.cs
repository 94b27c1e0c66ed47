namespace BvhAnimator.Gltf;

/// <summary>What a glTF export writes (<see cref="GltfWriter"/>, <see cref="FrameWriter"/> or a <see cref="GltfFrameSink"/>): the container, the translation convention, and the bone mesh.</summary>
/// <remarks>Every property is checked when it is set, so an options object is always valid.</remarks>
public sealed class GltfWriteOptions : IFrameOutput
{
    private readonly double? _boneRadius;

    /// <summary>The container; <see cref="GltfFormat.Binary"/> (<c>.glb</c>) by default.</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is not a defined <see cref="GltfFormat"/>.</exception>
    public GltfFormat Format { get; init => field = Enum.IsDefined(value) ? value : throw new ArgumentOutOfRangeException(nameof(value), value, "Unknown glTF format."); } = GltfFormat.Binary;

    /// <summary>How the take's position channels combine with OFFSETs (<see cref="BvhTranslationMode.Replace"/> by default), as in <see cref="ForwardKinematics"/>.</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is not a defined <see cref="BvhTranslationMode"/>.</exception>
    public BvhTranslationMode TranslationMode { get; init => field = Enum.IsDefined(value) ? value : throw new ArgumentOutOfRangeException(nameof(value), value, "Unknown translation mode."); } = BvhTranslationMode.Replace;

    /// <summary>Whether to add a mesh of bones skinned to the joints, so that viewers show a moving figure; true by default.</summary>
    /// <remarks>
    /// One mesh and one skin per root: a thin octahedron along every bone of non-zero length (joint to child, End Sites
    /// included) in the rest pose, each vertex weighted 1 to the bone's parent joint. A root tree of more than 65,536
    /// nodes gets no mesh (glTF joint indices are 16-bit here).
    /// </remarks>
    public bool BoneMesh { get; init; } = true;

    /// <summary>
    /// The half-width of every bone's octahedron, in the file's length unit; null (the default) for 8% of each bone's length.
    /// </summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is not positive and finite.</exception>
    public double? BoneRadius
    {
        get => _boneRadius;
        init => _boneRadius = value is null || (double.IsFinite(value.Value) && value.Value > 0.0)
            ? value
            : throw new ArgumentOutOfRangeException(nameof(value), value, "The bone radius must be positive and finite.");
    }

    /// <summary>The animation's name; null (the default) for the source file's name without its folder and extension.</summary>
    public string? AnimationName { get; init; }

    /// <summary>Whether the container is text: <see cref="GltfFormat.Embedded"/> (JSON with a base64 buffer); <see cref="GltfFormat.Binary"/> is not.</summary>
    public bool IsText => Format == GltfFormat.Embedded;

    /// <summary>Creates a <see cref="GltfFrameSink"/> writing a binary or embedded-buffer glTF to <paramref name="destination"/> with these options, so that <see cref="FrameWriter"/> writes any source as glTF.</summary>
    /// <param name="destination">The stream written to, once the last frame is in; flushed, never closed.</param>
    /// <returns>A new sink.</returns>
    /// <exception cref="ArgumentException">The format is <see cref="GltfFormat.SeparateBuffer"/>, which needs a second stream (<see cref="GltfWriter.WriteFile(BvhData, string, GltfWriteOptions?)"/> writes it).</exception>
    public IFrameSink CreateSink(Stream destination) => new GltfFrameSink(destination, this);
}
