using BvhAnimator.Numpy;

namespace BvhAnimator.Tests;

/// <summary>The NumPy outputs through the public shape (<see cref="FrameWriter"/> with a <see cref="NumpyWriteOptions"/>), for the tests: <c>.npy</c> or <c>.npz</c>, of a reader, a take or a source.</summary>
internal static class NumpyWrites
{
    public static int Npy(BvhReader reader, Stream destination, NumpyWriteOptions? options = null) => Write(FrameSource.FromReader(reader), destination, options, archive: false);

    public static int Npy(BvhData data, Stream destination, NumpyWriteOptions? options = null) => Write(FrameSource.FromData(data), destination, options, archive: false);

    public static int Npz(BvhReader reader, Stream destination, NumpyWriteOptions? options = null) => Write(FrameSource.FromReader(reader), destination, options, archive: true);

    public static int Npz(BvhData data, Stream destination, NumpyWriteOptions? options = null) => Write(FrameSource.FromData(data), destination, options, archive: true);

    /// <summary>Writes <paramref name="source"/> (disposed after) with <paramref name="options"/> made an array or an archive.</summary>
    public static int Write(FrameSource source, Stream destination, NumpyWriteOptions? options, bool archive)
    {
        using (source)
        {
            options ??= new NumpyWriteOptions();
            var output = new NumpyWriteOptions
            {
                Archive = archive,
                Nodes = options.Nodes,
                TranslationMode = options.TranslationMode,
                QuaternionOrder = options.QuaternionOrder,
                Compression = options.Compression,
            };
            return FrameWriter.Write(source, destination, output);
        }
    }
}
