namespace BvhAnimator.Internal;

/// <summary>Collects UTF-8 output: written to a stream in large blocks, or kept in memory when there is no stream.</summary>
/// <param name="output">The stream written to, or null to keep everything in memory.</param>
/// <param name="capacity">The bytes held before the first flush or growth. The buffer is not zeroed, so room never written costs no memory.</param>
internal sealed class Utf8Buffer(Stream? output, int capacity = 1 << 16)
{
    /// <summary>The room <see cref="Free"/> always has.</summary>
    public const int Reserve = 2048;

    private byte[] _bytes = ByteArrays.Create(Math.Max(capacity, 2 * Reserve));
    private int _length;

    /// <summary>Room for at least <see cref="Reserve"/> bytes more.</summary>
    public Span<byte> Free
    {
        get
        {
            if (_bytes.Length - _length < Reserve)
            {
                if (output is null)
                {
                    _bytes = ByteArrays.Grow(_bytes, _length, _bytes.Length * 2);
                }
                else
                {
                    Flush();
                }
            }

            return _bytes.AsSpan(_length);
        }
    }

    /// <summary>The bytes held (in memory mode, everything since the last <see cref="Clear"/>).</summary>
    public ReadOnlySpan<byte> Written => _bytes.AsSpan(0, _length);

    public void Advance(int count) => _length += count;

    public void Append(ReadOnlySpan<byte> bytes)
    {
        // Whatever fits is copied at once; Free makes room (or grows the buffer) only when it is short.
        if (bytes.Length <= _bytes.Length - _length)
        {
            bytes.CopyTo(_bytes.AsSpan(_length));
            _length += bytes.Length;
            return;
        }

        AppendInParts(bytes);
    }

    public void Append(byte b)
    {
        byte[] bytes = _bytes;
        int length = _length;
        if ((uint)length < (uint)bytes.Length)
        {
            bytes[length] = b;
            _length = length + 1;
            return;
        }

        Free[0] = b;
        _length++;
    }

    public void Clear() => _length = 0;

    /// <summary>Drops what was held after the first <paramref name="length"/> bytes (in memory mode, a frame that failed midway).</summary>
    public void Truncate(int length) => _length = Math.Min(_length, length);

    /// <summary>
    /// <see cref="Append(ReadOnlySpan{byte})"/> for spans of the buffer's size or more (formatted blocks): what the buffer holds is
    /// written, then <paramref name="bytes"/> straight to the stream, without a copy through the buffer. Smaller spans, and
    /// memory mode, append.
    /// </summary>
    public void AppendLarge(ReadOnlySpan<byte> bytes)
    {
        if (output is null || bytes.Length < _bytes.Length)
        {
            Append(bytes);
            return;
        }

        Flush();
        output.Write(bytes);
    }

    private void AppendInParts(ReadOnlySpan<byte> bytes)
    {
        while (bytes.Length > 0)
        {
            Span<byte> free = Free;
            int n = Math.Min(free.Length, bytes.Length);
            bytes[..n].CopyTo(free);
            _length += n;
            bytes = bytes[n..];
        }
    }

    public void Flush()
    {
        output?.Write(_bytes, 0, _length);
        _length = 0;
    }
}
