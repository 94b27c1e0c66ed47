using BvhAnimator.IO;
using BvhAnimator.Numpy;

namespace BvhAnimator.Internal;

/// <summary>
/// A temporary file in the system's temporary folder (<c>TMPDIR</c>) that holds data to be copied later,
/// for arrays whose length is known only once they are complete. Nothing outlives it: on Unix the file is
/// unlinked as soon as it is opened (so not even a killed process leaves it behind); elsewhere it is
/// deleted on close and by <see cref="TemporaryOutputFiles.Abandon"/>.
/// </summary>
internal sealed class SpillFile : IDisposable
{
    private const int BufferSize = 1 << 16;

    private readonly FileStream _stream;
    private readonly string _path;
    private readonly bool _registered;

    public SpillFile()
    {
        _path = Path.Combine(Path.GetTempPath(), $".bvhanimator.{Environment.ProcessId}.{Guid.NewGuid():N}.spill");
        bool unix = !OperatingSystem.IsWindows();
        if (!unix)
        {
            _registered = TemporaryFiles.TryAdd(_path) ? true : throw new IOException("the process is ending");
        }

        try
        {
            _stream = new FileStream(_path, FileMode.CreateNew, FileAccess.ReadWrite, FileShare.None, BufferSize, unix ? FileOptions.None : FileOptions.DeleteOnClose);
            if (unix)
            {
                File.Delete(_path);
            }
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException)
        {
            Forget();
            throw new IOException($"cannot create a temporary file in '{Path.GetTempPath()}': {e.Message}", e);
        }
    }

    /// <summary>The bytes written so far.</summary>
    public long Length { get; private set; }

    public void Write(ReadOnlySpan<byte> bytes)
    {
        try
        {
            _stream.Write(bytes);
        }
        catch (Exception e) when (e is IOException or ArgumentOutOfRangeException)
        {
            throw new IOException($"cannot write a temporary file in '{Path.GetTempPath()}': {e.Message}", e);
        }

        Length += bytes.Length;
    }

    /// <summary>Copies every byte written, from the start, to <paramref name="writer"/> as raw elements.</summary>
    public void CopyTo(NpyWriter writer)
    {
        _stream.Flush();
        _stream.Position = 0;
        byte[] chunk = new byte[BufferSize];
        long left = Length;
        while (left > 0)
        {
            int count = (int)Math.Min(chunk.Length, left);
            try
            {
                _stream.ReadExactly(chunk, 0, count);
            }
            catch (EndOfStreamException e)
            {
                throw new IOException($"a temporary file in '{Path.GetTempPath()}' ended early", e);
            }

            writer.WriteRaw(chunk.AsSpan(0, count));
            left -= count;
        }
    }

    /// <summary>Reads <paramref name="destination"/>'s length of bytes written earlier, from <paramref name="offset"/>; written bytes are flushed first.</summary>
    /// <exception cref="IOException">The file fails, or holds fewer bytes there.</exception>
    public void Read(long offset, Span<byte> destination)
    {
        try
        {
            _stream.Flush();
            while (destination.Length > 0)
            {
                int read = RandomAccess.Read(_stream.SafeFileHandle, destination, offset);
                if (read == 0)
                {
                    throw new IOException("it ended early");
                }

                destination = destination[read..];
                offset += read;
            }
        }
        catch (IOException e)
        {
            throw new IOException($"cannot read a temporary file in '{Path.GetTempPath()}': {e.Message}", e);
        }
    }

    public void Dispose()
    {
        _stream.Dispose();
        Forget();
    }

    private void Forget()
    {
        if (_registered)
        {
            TemporaryFiles.Delete(_path);
        }
    }
}
