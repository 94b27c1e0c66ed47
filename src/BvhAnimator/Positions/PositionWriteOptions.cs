using BvhAnimator.Internal;

namespace BvhAnimator.Positions;

/// <summary>What a positions export writes (<see cref="FrameWriter"/> or a <see cref="PositionFrameSink"/>): the format, the decimals and how translations combine.</summary>
/// <remarks>Every property is checked when it is set, so an options object is always valid.</remarks>
public sealed class PositionWriteOptions : MotionWriteOptions, IFrameOutput
{
    /// <summary>The layout: <see cref="PositionFormat.Text"/> by default; <see cref="PositionFormat.Csv"/> (a row per node per frame), <see cref="PositionFormat.WideCsv"/> (a row per frame) or <see cref="PositionFormat.Json"/>.</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is not a defined format.</exception>
    public PositionFormat Format { get; init => field = Guard.Defined(value); } = PositionFormat.Text;

    /// <summary>True: every position format is UTF-8 text.</summary>
    public bool IsText => true;

    /// <summary>Creates a <see cref="PositionFrameSink"/> writing every node to <paramref name="destination"/> with these options.</summary>
    /// <param name="destination">The stream written to; flushed on completion, never closed.</param>
    /// <returns>A new sink.</returns>
    public IFrameSink CreateSink(Stream destination) => new PositionFrameSink(destination, this);
}
