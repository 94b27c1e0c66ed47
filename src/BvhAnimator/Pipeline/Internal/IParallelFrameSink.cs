namespace BvhAnimator.Internal;

/// <summary>A sink whose frames can be formatted apart, in any order and on several threads, for the block pipeline of <see cref="FramePipeline"/>.</summary>
internal interface IParallelFrameSink
{
    /// <summary>Whether frames format apart (else the pipeline writes them one by one through <see cref="IFrameSink.WriteFrame"/>).</summary>
    bool CanFormatFramesApart { get; }

    /// <summary>An estimate of one frame's formatted bytes, to size the blocks.</summary>
    long FormattedFrameBytes { get; }

    /// <summary>A formatter for one worker's block: its own buffers, so that blocks format in parallel.</summary>
    IFrameFormatter CreateFormatter();

    /// <summary>Writes bytes a formatter made, in frame order.</summary>
    void WriteFormatted(ReadOnlySpan<byte> bytes);
}
