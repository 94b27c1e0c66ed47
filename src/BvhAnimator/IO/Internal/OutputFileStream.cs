namespace BvhAnimator.Internal;

/// <summary>
/// A write-only view of an output file whose write errors are all <see cref="IOException"/>s naming the
/// output as the caller gave it (not a temporary file): the runtime reports EFBIG (a file-size limit,
/// <c>ulimit -f</c>) as an <see cref="ArgumentOutOfRangeException"/>, which callers would take for a bug
/// in their own arguments.
/// </summary>
internal sealed class OutputFileStream(Stream file, string name, bool seekable = false) : WriteOnlyStream
{
    /// <summary>Whether the writer may move within the file: only a temporary file of its own (never a device, a FIFO or a file written in place).</summary>
    public override bool CanSeek => seekable;

    public override long Position
    {
        get => seekable ? file.Position : throw new NotSupportedException();
        set
        {
            if (!seekable)
            {
                throw new NotSupportedException();
            }

            Guard(() => file.Position = value);
        }
    }

    public override long Length => seekable ? file.Length : throw new NotSupportedException();

    public override long Seek(long offset, SeekOrigin origin)
    {
        if (!seekable)
        {
            throw new NotSupportedException();
        }

        long position = 0;
        Guard(() => position = file.Seek(offset, origin));
        return position;
    }

    public override void Flush() => Guard(file.Flush);

    public override void Write(byte[] buffer, int offset, int count)
    {
        ValidateBufferArguments(buffer, offset, count);
        Write(buffer.AsSpan(offset, count));
    }

    public override void Write(ReadOnlySpan<byte> buffer)
    {
        try
        {
            file.Write(buffer);
        }
        catch (Exception e) when (e is IOException or ArgumentOutOfRangeException)
        {
            throw Failure(e);
        }
    }

    public override void WriteByte(byte value) => Write([value]);

    /// <summary>Flushes to the file (and with <paramref name="flushToDisk"/> to the disk) and closes it.</summary>
    internal void FlushAndClose(bool flushToDisk)
    {
        Guard(() =>
        {
            if (file is FileStream disk)
            {
                disk.Flush(flushToDisk);
            }
            else
            {
                file.Flush();
            }
        });
        file.Dispose();
    }

    private void Guard(Action action)
    {
        try
        {
            action();
        }
        catch (Exception e) when (e is IOException or ArgumentOutOfRangeException)
        {
            throw Failure(e);
        }
    }

    /// <summary>"cannot write 'NAME': REASON", keeping the error code (a closed pipe stays recognisable).</summary>
    private IOException Failure(Exception e)
    {
        if (e is ArgumentOutOfRangeException)
        {
            return new IOException($"cannot write '{name}': File too large (the file-size limit, ulimit -f, was reached)", e);
        }

        // The runtime's messages end in " : 'PATH'", the temporary file's path.
        int path = e.Message.IndexOf(" : '", StringComparison.Ordinal);
        string reason = path < 0 ? e.Message : e.Message[..path];
        return new IOException($"cannot write '{name}': {reason}", e.HResult);
    }
}
