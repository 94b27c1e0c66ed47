using BvhAnimator.Internal;

namespace BvhAnimator.Rotations;

/// <summary>What a rotations export writes (<see cref="FrameWriter"/> or a <see cref="RotationFrameSink"/>): the format, the space, the representation, the digits and the joints.</summary>
/// <remarks>
/// Every property is checked when it is set, so an options object is always valid. Rotations do not depend on how
/// position channels combine with OFFSETs (<see cref="BvhTranslationMode"/>), so there is no translation mode here.
/// </remarks>
public sealed class RotationWriteOptions : IFrameOutput
{
    /// <summary>The layout: <see cref="RotationFormat.Text"/> by default, <see cref="RotationFormat.Csv"/>, <see cref="RotationFormat.Json"/> or <see cref="RotationFormat.Npz"/> (binary).</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is not a defined format.</exception>
    public RotationFormat Format { get; init => field = Guard.Defined(value); } = RotationFormat.Text;

    /// <summary>Local rotations (the default), world rotations, or both.</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is not a defined space.</exception>
    public RotationSpace Space { get; init => field = Guard.Defined(value); } = RotationSpace.Local;

    /// <summary>Quaternions (the default), Euler angles in degrees, 3x3 matrices, 6D (the matrix's first two columns) or axis-angle (radians).</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is not a defined representation.</exception>
    public RotationRepresentation Representation { get; init => field = Guard.Defined(value); } = RotationRepresentation.Quaternion;

    /// <summary>The order of a quaternion's written components: <see cref="QuaternionOrder.Wxyz"/> by default.</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is not a defined order.</exception>
    public QuaternionOrder QuaternionOrder { get; init => field = Guard.Defined(value); } = QuaternionOrder.Wxyz;

    /// <summary>The order of Euler angles for every joint; null (the default) for each joint's own order.</summary>
    /// <remarks>
    /// A joint's own order is its rotation channels' axes in CHANNELS order (<see cref="BvhJoint.RotationOrder"/>); a joint with
    /// fewer than three rotation channels gets its listed axes followed by the missing ones in X, Y, Z order
    /// (<c>Zrotation Xrotation</c> gives <see cref="EulerOrder.ZXY"/>, none gives <see cref="EulerOrder.XYZ"/>), so the
    /// angles extracted are the channel values (within the ranges of <see cref="EulerAngles.FromMatrix(in Matrix4d, EulerOrder)"/>).
    /// </remarks>
    /// <exception cref="ArgumentOutOfRangeException">The value is not a defined order.</exception>
    public EulerOrder? EulerOrder { get; init => field = value is BvhAnimator.EulerOrder order ? Guard.Defined(order) : null; }

    /// <summary>Decimals per number written (quaternion components, degrees, matrix elements, radians), 0 to <see cref="MotionWriteOptions.MaxPrecision"/>; 6 by default. Times, in seconds, get at least 6. <see cref="RotationFormat.Npz"/> writes float64s unrounded, so ignores it.</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is negative or above <see cref="MotionWriteOptions.MaxPrecision"/>.</exception>
    public int Precision { get; init => field = Guard.Precision(value); } = 6;

    /// <summary>The joints written, of the skeleton the sink begins with, in HIERARCHY order; every joint when null (the default). End Sites, which have no rotation, are left out of any selection's rotations; the <see cref="RotationFormat.Npz"/> archive's skeleton (<c>names</c>, <c>parents</c>, <c>offsets</c>, <c>is_end_site</c>) keeps them: every node when null.</summary>
    /// <remarks>Checked when the sink begins: a selection of another skeleton, or of End Sites only, is an <see cref="ArgumentException"/> there.</remarks>
    public NodeSelection? Nodes { get; init; }

    /// <summary>Whether the format is text: every format but <see cref="RotationFormat.Npz"/>.</summary>
    public bool IsText => Format != RotationFormat.Npz;

    /// <summary>Creates a <see cref="RotationFrameSink"/> writing every joint to <paramref name="destination"/> with these options.</summary>
    /// <param name="destination">The stream written to; flushed on completion, never closed.</param>
    /// <returns>A new sink.</returns>
    public IFrameSink CreateSink(Stream destination) => new RotationFrameSink(destination, this);
}
