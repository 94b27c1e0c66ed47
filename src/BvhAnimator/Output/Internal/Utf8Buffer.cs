namespace BvhAnimator.Internal;

/// <summary>Collects UTF-8 output: written to a stream in large blocks, or kept in memory when there is no stream.</summary>
internal sealed class Utf8Buffer(Stream? output)
{
    private const int Size = 1 << 16;
    private const int Reserve = 1024;
    private byte[] _bytes = new byte[Size];
    private int _length;

    /// <summary>Room for at least 1 KiB more.</summary>
    public Span<byte> Free
    {
        get
        {
            if (_bytes.Length - _length < Reserve)
            {
                if (output is null)
                {
                    Array.Resize(ref _bytes, _bytes.Length * 2);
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
        while (bytes.Length > 0)
        {
            Span<byte> free = Free;
            int n = Math.Min(free.Length, bytes.Length);
            bytes[..n].CopyTo(free);
            _length += n;
            bytes = bytes[n..];
        }
    }

    public void Append(byte b)
    {
        Free[0] = b;
        _length++;
    }

    public void Clear() => _length = 0;

    public void Flush()
    {
        output?.Write(_bytes, 0, _length);
        _length = 0;
    }
}
