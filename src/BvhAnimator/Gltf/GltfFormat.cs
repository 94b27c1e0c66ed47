namespace BvhAnimator.Gltf;

/// <summary>The container <see cref="GltfWriter"/> writes: one binary file, or JSON with its buffer embedded or beside it.</summary>
public enum GltfFormat
{
    /// <summary>A binary glTF (<c>.glb</c>): a 12-byte header, the JSON chunk, then the BIN chunk holding the buffer.</summary>
    Binary,

    /// <summary>A JSON glTF (<c>.gltf</c>) whose one buffer is embedded as a base64 <c>data:</c> URI (a third larger than binary).</summary>
    Embedded,

    /// <summary>A JSON glTF (<c>.gltf</c>) whose one buffer is a separate file (<c>NAME.bin</c> beside <c>NAME.gltf</c>), named by a relative URI.</summary>
    SeparateBuffer,
}
