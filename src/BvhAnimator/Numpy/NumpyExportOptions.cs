using System.IO.Compression;
using BvhAnimator.Internal;
using BvhAnimator.Rotations;

namespace BvhAnimator.Numpy;

/// <summary>What <see cref="NumpyExport"/> writes: which nodes, how translations combine, the quaternion order, resampling.</summary>
/// <remarks>Every property is checked when it is set, so an options object is always valid.</remarks>
public sealed class NumpyExportOptions
{
    /// <summary>How position channels combine with OFFSETs; <see cref="BvhTranslationMode.Replace"/> by default.</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is not a defined mode.</exception>
    public BvhTranslationMode TranslationMode { get; init => field = Guard.Defined(value); } = BvhTranslationMode.Replace;

    /// <summary>The nodes written (of the take's skeleton), in HIERARCHY order; every node, End Sites included, when null.</summary>
    public NodeSelection? Nodes { get; init; }

    /// <summary>The component order of each quaternion row of <c>local_rotations</c>; <see cref="QuaternionOrder.Wxyz"/> (scalar first) by default, as every writer.</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is not a defined order.</exception>
    public QuaternionOrder QuaternionOrder { get; init => field = Guard.Defined(value); } = QuaternionOrder.Wxyz;

    /// <summary>
    /// Resample to this many frames per second (sample <c>k</c> at <c>k / Fps</c> seconds, as <see cref="PoseSampler"/> gives it);
    /// null (the default) writes the file's frames. Only the overloads that take a <see cref="BvhData"/> resample.
    /// </summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is not a finite number above 0.</exception>
    public double? Fps { get; init => field = value is null || (double.IsFinite(value.Value) && value.Value > 0) ? value : throw new ArgumentOutOfRangeException(nameof(Fps), value, "Frames per second are a finite number above 0."); }

    /// <summary>Poses between frames with <see cref="Fps"/>: <see cref="InterpolationMode.Slerp"/> by default.</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is not a defined mode.</exception>
    public InterpolationMode Interpolation { get; init => field = Guard.Defined(value); } = InterpolationMode.Slerp;

    /// <summary>How the entries of an archive are compressed: <see cref="CompressionLevel.NoCompression"/> (stored, as <c>np.savez</c>) by default.</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is not a defined level.</exception>
    public CompressionLevel Compression { get; init => field = Guard.Defined(value); } = CompressionLevel.NoCompression;
}
