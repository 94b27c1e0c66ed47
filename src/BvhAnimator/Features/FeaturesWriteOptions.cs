using System.IO.Compression;
using BvhAnimator.Internal;
using BvhAnimator.Rotations;

namespace BvhAnimator.Features;

/// <summary>
/// What a features export writes (<see cref="FrameWriter"/> or a <see cref="FeaturesFrameSink"/>): the format, the feet and their
/// contact thresholds, the up axis, how translations combine, the quaternion order, the digits of the CSV and the archive's
/// compression. The arrays and columns are <see cref="FeaturesFrameSink"/>'s.
/// </summary>
/// <remarks>
/// Every property is checked when it is set, so an options object is always valid; the feet are resolved against the skeleton
/// when the sink begins. <c>FrameWriter.WriteFile(FrameSource.FromReader(reader), "take.npz", new FeaturesWriteOptions())</c>
/// writes a file's features in bounded memory.
/// </remarks>
public sealed class FeaturesWriteOptions : IFrameOutput
{
    /// <summary>The default contact height: this fraction of the rest height (the rest pose's extent along the up axis), 0.05.</summary>
    public const double DefaultContactHeightFraction = 0.05;

    /// <summary>The default contact speed: this fraction of the rest height per second, 0.25 (about 0.45 m/s for a 1.8 m skeleton).</summary>
    public const double DefaultContactSpeedFraction = 0.25;

    /// <summary>The layout: <see cref="FeaturesFormat.Npz"/> (binary) by default, or <see cref="FeaturesFormat.Csv"/>.</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is not a defined format.</exception>
    public FeaturesFormat Format { get; init => field = Guard.Defined(value); } = FeaturesFormat.Npz;

    /// <summary>The nodes whose contacts are written (joints or End Sites of the skeleton the sink begins with); null (the default) for <see cref="FeetPatterns"/>, or, without it, the default feet (<see cref="FeaturesFrameSink.DefaultFeet"/>).</summary>
    /// <remarks>Checked when the sink begins: a selection of another skeleton is an <see cref="ArgumentException"/> there, and so is giving both this and <see cref="FeetPatterns"/>.</remarks>
    public NodeSelection? Feet { get; init; }

    /// <summary>The feet as comma-separated name patterns, matched as <see cref="NodeSelection.Parse"/> matches them (End Sites named <c>Parent_End</c>, such as <c>LeftToe_End</c>) when the sink begins; null (the default) for <see cref="Feet"/> or the default feet.</summary>
    /// <remarks>A pattern that matches no node is a <see cref="KeyNotFoundException"/> when the sink begins.</remarks>
    public string? FeetPatterns { get; init; }

    /// <summary>A foot is in contact only while its height (its world coordinate along <see cref="Up"/>, from 0) is below this, in file units; null (the default) for <see cref="DefaultContactHeightFraction"/> of the rest height.</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is negative or not finite.</exception>
    public double? ContactHeight { get; init => field = Threshold(value); }

    /// <summary>A foot is in contact only while its speed (the length of its 3D velocity) is below this, in file units per second; null (the default) for <see cref="DefaultContactSpeedFraction"/> of the rest height per second.</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is negative or not finite.</exception>
    public double? ContactSpeed { get; init => field = Threshold(value); }

    /// <summary>Which world axis is up: heights and the rest height are measured along it, and <c>root_trajectory</c>'s coordinates and heading are on the ground across it; <see cref="UpAxis.Y"/> by default.</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is not a defined axis.</exception>
    public UpAxis Up { get; init => field = Guard.Defined(value); } = UpAxis.Y;

    /// <summary>How position channels combine with OFFSETs; <see cref="BvhTranslationMode.Replace"/> by default.</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is not a defined mode.</exception>
    public BvhTranslationMode TranslationMode { get; init => field = Guard.Defined(value); } = BvhTranslationMode.Replace;

    /// <summary>The component order of the archive's <c>local_rotations</c>; <see cref="QuaternionOrder.Wxyz"/> (scalar first) by default, as every writer.</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is not a defined order.</exception>
    public QuaternionOrder QuaternionOrder { get; init => field = Guard.Defined(value); } = QuaternionOrder.Wxyz;

    /// <summary>Decimals per number of the CSV, 0 to <see cref="MotionWriteOptions.MaxPrecision"/>; 6 by default (times get at least 6). The archive writes float64s unrounded, so ignores it.</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is negative or above <see cref="MotionWriteOptions.MaxPrecision"/>.</exception>
    public int Precision { get; init => field = Guard.Precision(value); } = 6;

    /// <summary>How the archive's entries are compressed: <see cref="CompressionLevel.NoCompression"/> (stored, as <c>np.savez</c>) by default.</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is not a defined level.</exception>
    public CompressionLevel Compression { get; init => field = Guard.Defined(value); } = CompressionLevel.NoCompression;

    /// <summary>Whether the output is text: <see cref="FeaturesFormat.Csv"/> is, <see cref="FeaturesFormat.Npz"/> is not.</summary>
    public bool IsText => Format == FeaturesFormat.Csv;

    /// <summary>Creates a <see cref="FeaturesFrameSink"/> writing to <paramref name="destination"/> with these options.</summary>
    /// <param name="destination">The stream written to, forward only; flushed on completion, never closed.</param>
    /// <returns>A new sink.</returns>
    public IFrameSink CreateSink(Stream destination) => new FeaturesFrameSink(destination, this);

    private static double? Threshold(double? value, [System.Runtime.CompilerServices.CallerArgumentExpression(nameof(value))] string? name = null) =>
        value is not double v ? null
        : double.IsFinite(v) && v >= 0.0 ? v
        : throw new ArgumentOutOfRangeException(name, v, "A contact threshold is a finite number, 0 or more.");
}
