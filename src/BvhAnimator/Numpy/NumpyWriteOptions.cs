using System.IO.Compression;
using BvhAnimator.Internal;
using BvhAnimator.Rotations;

namespace BvhAnimator.Numpy;

/// <summary>
/// What a NumPy export writes (<see cref="FrameWriter"/> or a <see cref="NumpyFrameSink"/>): the positions' <c>.npy</c> or the
/// <c>.npz</c> archive of poses and skeleton (<see cref="Archive"/>), which nodes, how translations combine, the quaternion order
/// and the compression. The arrays are <see cref="NumpyFrameSink"/>'s.
/// </summary>
/// <remarks>
/// <para>
/// Every property is checked when it is set, so an options object is always valid. Which frames are written is the source's:
/// <c>FrameWriter.WriteFile(FrameSource.FromData(take), "take.npz", new NumpyWriteOptions { Archive = true })</c> writes every frame,
/// <see cref="FrameSource.FromReader"/> a range of a file in bounded memory, and <see cref="SampledFrameSource.AtRate"/> resamples
/// (the sinks then write the <see cref="PoseSampler"/>'s poses exactly, under its own translation mode and interpolation).
/// </para>
/// </remarks>
public sealed class NumpyWriteOptions : IFrameOutput
{
    /// <summary>Whether to write the <c>.npz</c> archive (names, parents, offsets, positions, local rotations...) rather than the positions' <c>.npy</c> array; false by default.</summary>
    public bool Archive { get; init; }

    /// <summary>How position channels combine with OFFSETs; <see cref="BvhTranslationMode.Replace"/> by default. A <see cref="SampledFrameSource"/>'s poses follow its sampler's mode.</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is not a defined mode.</exception>
    public BvhTranslationMode TranslationMode { get; init => field = Guard.Defined(value); } = BvhTranslationMode.Replace;

    /// <summary>The nodes written (of the skeleton the sink begins with), in HIERARCHY order; every node, End Sites included, when null.</summary>
    /// <remarks>Checked when the sink begins: a selection made for another skeleton is an <see cref="ArgumentException"/> there.</remarks>
    public NodeSelection? Nodes { get; init; }

    /// <summary>The component order of each quaternion row of <c>local_rotations</c>; <see cref="QuaternionOrder.Wxyz"/> (scalar first) by default, as every writer.</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is not a defined order.</exception>
    public QuaternionOrder QuaternionOrder { get; init => field = Guard.Defined(value); } = QuaternionOrder.Wxyz;

    /// <summary>How the entries of an archive are compressed: <see cref="CompressionLevel.NoCompression"/> (stored, as <c>np.savez</c>) by default.</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is not a defined level.</exception>
    public CompressionLevel Compression { get; init => field = Guard.Defined(value); } = CompressionLevel.NoCompression;

    /// <summary>False: <c>.npy</c> and <c>.npz</c> are binary, so <see cref="FrameWriter"/> writes them to a stream or a file only.</summary>
    public bool IsText => false;

    /// <summary>Creates a <see cref="NumpyFrameSink"/> writing to <paramref name="destination"/> with these options.</summary>
    /// <param name="destination">The stream written to, forward only; flushed on completion, never closed.</param>
    /// <returns>A new sink.</returns>
    public IFrameSink CreateSink(Stream destination) => new NumpyFrameSink(destination, this);
}
