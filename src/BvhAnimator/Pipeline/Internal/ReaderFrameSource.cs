namespace BvhAnimator.Internal;

/// <summary>Frames <c>[start, end)</c> of a <see cref="BvhReader"/>, with the trailer check after the last declared frame.</summary>
internal sealed class ReaderFrameSource(BvhReader reader, int start, int end, IProgress<int>? progress)
    : FrameSource(reader.Skeleton, reader.FrameTime, reader.SourceName, Count(reader, start, end))
{
    private readonly double[] _values = new double[reader.ChannelCount];
    private bool _ended;

    public BvhReader Reader => reader;

    public int Start => start;

    public int End => end;

    public IProgress<int>? Progress => progress;

    /// <summary>The frames the range holds if the file has every declared frame (the count when the reader is strict).</summary>
    public int ExpectedCount => Math.Max(0, Math.Min(end, reader.DeclaredFrameCount) - Math.Max(start, reader.FramesRead));

    public override ReadOnlySpan<double> Values => Index < 0 || _ended ? default : _values;

    public override bool MoveNext()
    {
        if (_ended)
        {
            return false;
        }

        while (reader.FramesRead < start)
        {
            if (!reader.ReadFrame(_values))
            {
                return Ended();
            }

            Report();
        }

        if (reader.FramesRead >= end || !reader.ReadFrame(_values))
        {
            return Ended();
        }

        Index = reader.FramesRead - 1;
        Report();
        return true;
    }

    /// <summary>The frames are over (read here, or by the parallel pipeline): reports progress and checks what follows the last declared frame.</summary>
    public bool Ended()
    {
        _ended = true;
        progress?.Report(reader.FramesRead);
        if (reader.FramesRead >= reader.DeclaredFrameCount)
        {
            reader.Finish(); // every frame was read: check what follows them for warnings
        }

        return false;
    }

    private static int? Count(BvhReader reader, int start, int end) =>
        reader.HasEveryDeclaredFrame ? Math.Max(0, Math.Min(end, reader.DeclaredFrameCount) - Math.Max(start, reader.FramesRead)) : null;

    private void Report()
    {
        if ((reader.FramesRead & 1023) == 0)
        {
            progress?.Report(reader.FramesRead);
        }
    }
}
