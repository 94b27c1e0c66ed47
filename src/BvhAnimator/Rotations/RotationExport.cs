namespace BvhAnimator.Rotations;

/// <summary>Writes every joint's rotations for a whole take, or streams them from a <see cref="BvhReader"/>, through a <see cref="RotationWriter"/> (a <see cref="FrameSource"/> into a <see cref="RotationFrameSink"/> through <see cref="FramePipeline.Run"/>).</summary>
/// <remarks>
/// What is written (space, representation, orders, format, decimals) is <see cref="RotationWriteOptions"/>'s; the layout is
/// <see cref="RotationWriter"/>'s. Rotations do not depend on position channels, so there is no translation mode. Frames are
/// 0-based, at <c>frame * FrameTime</c> seconds.
/// </remarks>
public static class RotationExport
{
    /// <summary>Writes the rotations of frames <c>[start, end)</c> read from <paramref name="reader"/>, in constant memory.</summary>
    /// <param name="reader">A reader positioned at its first frame.</param>
    /// <param name="writer">The writer, made for <paramref name="reader"/>'s skeleton; <see cref="RotationWriter.Complete"/> is called at the end.</param>
    /// <param name="start">The first frame written, 0-based.</param>
    /// <param name="end">One past the last frame written; frames past the file's end are not an error.</param>
    /// <returns>The number of frames written.</returns>
    /// <exception cref="ArgumentException"><paramref name="writer"/> writes another skeleton.</exception>
    /// <exception cref="BvhFormatException">The motion data is malformed.</exception>
    public static int Write(BvhReader reader, RotationWriter writer, int start = 0, int end = int.MaxValue)
    {
        ArgumentNullException.ThrowIfNull(reader);
        ArgumentNullException.ThrowIfNull(writer);
        ArgumentOutOfRangeException.ThrowIfNegative(start);
        if (!ReferenceEquals(reader.Skeleton, writer.Skeleton))
        {
            throw new ArgumentException("The writer writes another skeleton.", nameof(writer));
        }

        using var source = FrameSource.FromReader(reader, start, end);
        return FramePipeline.Run(source, new RotationFrameSink(writer), threads: 1);
    }

    /// <summary>Writes every frame's rotations to a stream (any format, <see cref="RotationFormat.Npz"/> included), then flushes it; it is not closed.</summary>
    /// <param name="data">The take.</param>
    /// <param name="destination">A writable stream, written from its current position.</param>
    /// <param name="options">What to write; text, local quaternions <c>wxyz</c>, 6 decimals when null.</param>
    /// <param name="nodes">The joints written, of <paramref name="data"/>'s skeleton; every joint when null. End Sites are left out.</param>
    /// <exception cref="ArgumentNullException"><paramref name="data"/> or <paramref name="destination"/> is null.</exception>
    /// <exception cref="ArgumentException"><paramref name="nodes"/> is of another skeleton, or holds only End Sites.</exception>
    /// <exception cref="BvhOverflowException">A time is not finite.</exception>
    public static void Write(BvhData data, Stream destination, RotationWriteOptions? options = null, NodeSelection? nodes = null)
    {
        ArgumentNullException.ThrowIfNull(data);
        FrameWriter.Write(FrameSource.FromData(data), destination, stream => new RotationFrameSink(stream, options, nodes), threads: 1);
    }

    /// <summary>Writes every frame's rotations to a text writer, then flushes it; it is not closed.</summary>
    /// <param name="data">The take.</param>
    /// <param name="destination">The writer; it receives the very text <see cref="WriteToString"/> returns.</param>
    /// <param name="options">What to write; text, local quaternions <c>wxyz</c>, 6 decimals when null. Not <see cref="RotationFormat.Npz"/>, which is binary.</param>
    /// <param name="nodes">The joints written; every joint when null.</param>
    /// <exception cref="ArgumentNullException"><paramref name="data"/> or <paramref name="destination"/> is null.</exception>
    /// <exception cref="ArgumentException">The format is <see cref="RotationFormat.Npz"/>, or <paramref name="nodes"/> is of another skeleton, or holds only End Sites.</exception>
    /// <exception cref="BvhOverflowException">A time is not finite.</exception>
    public static void Write(BvhData data, TextWriter destination, RotationWriteOptions? options = null, NodeSelection? nodes = null)
    {
        ArgumentNullException.ThrowIfNull(data);
        FrameWriter.Write(FrameSource.FromData(data), destination, IsText(options), stream => new RotationFrameSink(stream, options, nodes), threads: 1);
    }

    /// <summary>Writes every frame's rotations to a file, atomically, as <see cref="BvhWriter.WriteFile"/> does.</summary>
    /// <param name="data">The take.</param>
    /// <param name="path">The file's path; an existing file is replaced only once the whole output is written. Its folder must exist.</param>
    /// <param name="options">What to write; text, local quaternions <c>wxyz</c>, 6 decimals when null.</param>
    /// <param name="nodes">The joints written; every joint when null.</param>
    /// <exception cref="ArgumentNullException"><paramref name="data"/> or <paramref name="path"/> is null.</exception>
    /// <exception cref="ArgumentException">The path is empty, or <paramref name="nodes"/> is of another skeleton or holds only End Sites.</exception>
    /// <exception cref="BvhOverflowException">A time is not finite; an existing file is left as it was.</exception>
    /// <exception cref="IOException">The file cannot be written or replaced.</exception>
    public static void WriteFile(BvhData data, string path, RotationWriteOptions? options = null, NodeSelection? nodes = null)
    {
        ArgumentNullException.ThrowIfNull(data);
        FrameWriter.WriteFile(FrameSource.FromData(data), path, stream => new RotationFrameSink(stream, options, nodes), threads: 1);
    }

    /// <summary>Writes every frame's rotations into a string.</summary>
    /// <param name="data">The take.</param>
    /// <param name="options">What to write; text, local quaternions <c>wxyz</c>, 6 decimals when null. Not <see cref="RotationFormat.Npz"/>, which is binary.</param>
    /// <param name="nodes">The joints written; every joint when null.</param>
    /// <returns>The whole output.</returns>
    /// <exception cref="ArgumentNullException"><paramref name="data"/> is null.</exception>
    /// <exception cref="ArgumentException">The format is <see cref="RotationFormat.Npz"/>, or <paramref name="nodes"/> is of another skeleton, or holds only End Sites.</exception>
    /// <exception cref="BvhOverflowException">A time is not finite.</exception>
    public static string WriteToString(BvhData data, RotationWriteOptions? options = null, NodeSelection? nodes = null)
    {
        ArgumentNullException.ThrowIfNull(data);
        return FrameWriter.WriteToString(FrameSource.FromData(data), IsText(options), stream => new RotationFrameSink(stream, options, nodes), threads: 1);
    }

    private static bool IsText(RotationWriteOptions? options) => options?.IsText ?? true;
}
