using System.Buffers;
using System.Text;
using System.Text.Unicode;

namespace BvhAnimator.Internal;

/// <summary>
/// Decodes a stream of UTF-8 strictly, and gives back every character before an invalid byte: the read that reaches
/// the invalid byte returns the characters before it, and only the next read throws. So a reader that counts lines
/// and columns as it consumes characters is exactly at the bad byte when the exception comes (a
/// <see cref="StreamReader"/> throws for its whole buffer, before any of it is seen).
/// </summary>
internal sealed class StrictUtf8Reader : TextReader
{
    private readonly Stream _stream;
    private readonly byte[] _bytes = new byte[1 << 16];
    private int _start;
    private int _end;
    private bool _endOfStream;
    private bool _invalid;
    private int _pending = -1;

    public StrictUtf8Reader(Stream stream) => _stream = stream;

    /// <exception cref="DecoderFallbackException">The next bytes are not UTF-8 (the characters before them have all been returned).</exception>
    public override int Read(char[] buffer, int index, int count) => Read(buffer.AsSpan(index, count));

    /// <exception cref="DecoderFallbackException">The next bytes are not UTF-8 (the characters before them have all been returned).</exception>
    public override int Read(Span<char> buffer)
    {
        if (buffer.Length == 0)
        {
            return 0;
        }

        if (_pending >= 0)
        {
            buffer[0] = (char)_pending;
            _pending = -1;
            return 1;
        }

        // A one-character buffer decodes into two (room for a surrogate pair) and keeps the second for the next read.
        Span<char> two = stackalloc char[2];
        Span<char> into = buffer.Length >= 2 ? buffer : two;
        while (true)
        {
            if (_invalid)
            {
                throw new DecoderFallbackException("The bytes are not UTF-8.", _bytes[_start..Math.Min(_end, _start + 4)], 0);
            }

            if (_end - _start < 4)
            {
                Refill();
            }

            ReadOnlySpan<byte> bytes = _bytes.AsSpan(_start, _end - _start);
            if (bytes.Length == 0)
            {
                return 0;
            }

            OperationStatus status = Utf8.ToUtf16(bytes, into, out int read, out int written, replaceInvalidSequences: false, isFinalBlock: _endOfStream);
            _start += read;
            _invalid = status == OperationStatus.InvalidData;
            if (written == 0)
            {
                continue; // invalid: throw; an incomplete sequence: read more (at the end of the stream it is invalid)
            }

            if (buffer.Length == 1)
            {
                buffer[0] = into[0];
                _pending = written > 1 ? into[1] : -1;
                return 1;
            }

            return written;
        }
    }

    public override int Read()
    {
        Span<char> one = stackalloc char[1];
        return Read(one) == 0 ? -1 : one[0];
    }

    /// <summary>Moves what is left to the front and reads more bytes after it; at the end of the stream sets <see cref="_endOfStream"/>.</summary>
    private void Refill()
    {
        if (_endOfStream)
        {
            return;
        }

        if (_start > 0)
        {
            _bytes.AsSpan(_start, _end - _start).CopyTo(_bytes);
            _end -= _start;
            _start = 0;
        }

        int n = _stream.Read(_bytes, _end, _bytes.Length - _end);
        if (n == 0)
        {
            _endOfStream = true;
        }

        _end += n;
    }
}
