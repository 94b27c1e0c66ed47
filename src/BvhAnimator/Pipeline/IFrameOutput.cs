namespace BvhAnimator;

/// <summary>An output format with its settings, ready for any source: it makes the <see cref="IFrameSink"/> that writes frames to a stream.</summary>
/// <remarks>
/// Every writer's options implement it (<c>PositionWriteOptions</c>, <c>RotationWriteOptions</c>, <c>WorldMatrixWriteOptions</c>, ...), so that
/// <see cref="FrameWriter"/> writes any format to any destination (a stream, a text writer, a file, a string) with one implementation of each
/// destination. A new format needs its sink and this one factory; it gets the four destinations for free.
/// </remarks>
public interface IFrameOutput
{
    /// <summary>Whether the output is UTF-8 text, so that <see cref="FrameWriter"/> may write it to a <see cref="TextWriter"/> or a string.</summary>
    bool IsText { get; }

    /// <summary>Creates a sink that writes to <paramref name="destination"/>.</summary>
    /// <param name="destination">A writable stream, written from its current position; the sink flushes it on <see cref="IFrameSink.Complete"/> and never closes it.</param>
    /// <returns>A sink, not begun: its <see cref="IFrameSink.Begin"/> learns the skeleton, frame time and source name. Disposing it releases what it made, not the stream.</returns>
    IFrameSink CreateSink(Stream destination);
}
