using System.IO.Compression;
using BvhAnimator.Internal;
using BvhAnimator.Rotations;

namespace BvhAnimator.Numpy;

/// <summary>What <see cref="NumpyExport"/> writes: which frames and nodes, how translations combine, the quaternion order, resampling.</summary>
/// <remarks>Every property is checked when it is set, so an options object is always valid.</remarks>
public sealed class NumpyExportOptions
{
    private readonly BvhTranslationMode _translationMode = BvhTranslationMode.Replace;
    private readonly QuaternionOrder _quaternionOrder = QuaternionOrder.Xyzw;
    private readonly InterpolationMode _interpolation = InterpolationMode.Slerp;
    private readonly CompressionLevel _compression = CompressionLevel.NoCompression;
    private readonly int _start;
    private readonly int _end = int.MaxValue;
    private readonly double? _fps;

    /// <summary>How position channels combine with OFFSETs; <see cref="BvhTranslationMode.Replace"/> by default.</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is not a defined mode.</exception>
    public BvhTranslationMode TranslationMode
    {
        get => _translationMode;
        init => _translationMode = Guard.Defined(value);
    }

    /// <summary>The nodes written (of the take's skeleton), in HIERARCHY order; every node, End Sites included, when null.</summary>
    public NodeSelection? Nodes { get; init; }

    /// <summary>The component order of each quaternion row of <c>local_rotations</c>; <see cref="QuaternionOrder.Xyzw"/> by default.</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is not a defined order.</exception>
    public QuaternionOrder QuaternionOrder
    {
        get => _quaternionOrder;
        init => _quaternionOrder = Guard.Defined(value);
    }

    /// <summary>The first frame written, 0-based (of the resampled take with <see cref="Fps"/>); 0 by default.</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is negative.</exception>
    public int Start
    {
        get => _start;
        init => _start = value >= 0 ? value : throw new ArgumentOutOfRangeException(nameof(Start), value, "The first frame is 0 or more.");
    }

    /// <summary>One past the last frame written; frames past the take's end are not an error. <see cref="int.MaxValue"/> (every frame) by default.</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is negative.</exception>
    public int End
    {
        get => _end;
        init => _end = value >= 0 ? value : throw new ArgumentOutOfRangeException(nameof(End), value, "The end frame is 0 or more.");
    }

    /// <summary>
    /// Resample to this many frames per second (sample <c>k</c> at <c>k / Fps</c> seconds, as <see cref="PoseSampler"/> gives it);
    /// null (the default) writes the file's frames. Only the overloads that take a <see cref="BvhData"/> resample.
    /// </summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is not a finite number above 0.</exception>
    public double? Fps
    {
        get => _fps;
        init => _fps = value is null || (double.IsFinite(value.Value) && value.Value > 0) ? value : throw new ArgumentOutOfRangeException(nameof(Fps), value, "Frames per second are a finite number above 0.");
    }

    /// <summary>Poses between frames with <see cref="Fps"/>: <see cref="InterpolationMode.Slerp"/> by default.</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is not a defined mode.</exception>
    public InterpolationMode Interpolation
    {
        get => _interpolation;
        init => _interpolation = Guard.Defined(value);
    }

    /// <summary>How the entries of an archive are compressed: <see cref="CompressionLevel.NoCompression"/> (stored, as <c>np.savez</c>) by default.</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is not a defined level.</exception>
    public CompressionLevel Compression
    {
        get => _compression;
        init => _compression = Guard.Defined(value);
    }
}
