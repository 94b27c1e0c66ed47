using BvhAnimator.Internal;

namespace BvhAnimator.Output;

/// <summary>A writer whose frames are formatted independently of each other (so also in parallel).</summary>
public abstract class FrameFormattingWriter : BvhPositionWriter
{
    private readonly Utf8Buffer _buffer;

    private protected FrameFormattingWriter(Stream output, BvhSkeleton skeleton, double frameTime, int precision)
        : base(output, skeleton, frameTime, precision)
    {
        _buffer = new Utf8Buffer(output);
    }

    /// <inheritdoc/>
    public override void WriteFrame(int frame, double time, ReadOnlySpan<Vector3d> positions)
    {
        CheckPositions(positions);
        BvhOverflowException.CheckTime(time, frame);
        FormatFrame(frame, time, positions, _buffer);
    }

    /// <inheritdoc/>
    public override void Complete()
    {
        _buffer.Flush();
        Output.Flush();
    }

    internal override bool CanFormatFramesApart => true;

    internal override void WriteFormatted(ReadOnlySpan<byte> bytes) => _buffer.Append(bytes);

    /// <summary>Writes text before the first frame (a header).</summary>
    private protected void WriteHeader(ReadOnlySpan<byte> bytes) => _buffer.Append(bytes);
}
