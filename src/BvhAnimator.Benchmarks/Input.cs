namespace BvhAnimator.Benchmarks;

/// <summary>A generated input: its frame count, path and size in bytes.</summary>
internal sealed record Input(int Frames, string Path, long Bytes);
