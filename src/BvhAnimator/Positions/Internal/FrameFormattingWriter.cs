using System.Runtime.CompilerServices;

namespace BvhAnimator.Internal;

/// <summary>A writer whose frames are formatted independently of each other (so also in parallel).</summary>
internal abstract class FrameFormattingWriter : BvhPositionWriter
{
    /// <summary>The room <see cref="FormatCsvPoint"/> needs.</summary>
    private protected const int CsvPointLength = 3 * (FixedFormatter.MaxLength + 1);

    private readonly Utf8Buffer _buffer;

    private protected FrameFormattingWriter(Stream output, BvhSkeleton skeleton, double frameTime, int precision, NodeSelection? nodes)
        : base(output, skeleton, frameTime, precision, nodes)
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

    internal override void WriteFormatted(ReadOnlySpan<byte> bytes) => _buffer.AppendLarge(bytes);

    /// <summary>Writes text before the first frame (a header).</summary>
    private protected void WriteHeader(ReadOnlySpan<byte> bytes) => _buffer.Append(bytes);

    /// <summary>Formats <c>,x,y,z</c> with <see cref="BvhPositionWriter.Precision"/> decimals into <paramref name="destination"/> (at least <see cref="CsvPointLength"/> bytes).</summary>
    /// <returns>The number of bytes written.</returns>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private protected int FormatCsvPoint(Vector3d p, Span<byte> destination)
    {
        int n = 0;
        destination[n++] = (byte)',';
        n += FormatCoordinate(p.X, destination[n..]);
        destination[n++] = (byte)',';
        n += FormatCoordinate(p.Y, destination[n..]);
        destination[n++] = (byte)',';
        n += FormatCoordinate(p.Z, destination[n..]);
        return n;
    }
}
