using BvhAnimator.Internal;

namespace BvhAnimator.Rotations;

/// <summary>What a world-matrices export writes (<see cref="FrameWriter"/> or a <see cref="WorldMatrixFrameSink"/>): the format, the decimals and how translations combine.</summary>
/// <remarks>Every property is checked when it is set, so an options object is always valid.</remarks>
public sealed class WorldMatrixWriteOptions : MotionWriteOptions, IFrameOutput
{
    /// <summary>The layout: <see cref="MatrixFormat.Csv"/> (a row per node per frame, the default) or <see cref="MatrixFormat.Json"/>.</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is not a defined format.</exception>
    public MatrixFormat Format { get; init => field = Guard.Defined(value); } = MatrixFormat.Csv;

    /// <summary>True: CSV and JSON are UTF-8 text.</summary>
    public bool IsText => true;

    /// <summary>Creates a <see cref="WorldMatrixFrameSink"/> writing every node to <paramref name="destination"/> with these options.</summary>
    /// <param name="destination">The stream written to; flushed on completion, never closed.</param>
    /// <returns>A new sink.</returns>
    public IFrameSink CreateSink(Stream destination) => new WorldMatrixFrameSink(destination, this);
}
