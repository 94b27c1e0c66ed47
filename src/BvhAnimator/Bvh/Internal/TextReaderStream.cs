using System.Text;

namespace BvhAnimator.Internal;

/// <summary>A read-only stream of the UTF-8 encoding of a <see cref="TextReader"/>'s text.</summary>
internal sealed class TextReaderStream(TextReader reader) : Stream
{
    private readonly Encoder _encoder = new UTF8Encoding(encoderShouldEmitUTF8Identifier: false).GetEncoder();
    private readonly char[] _chars = new char[4096];
    private int _charStart;
    private int _charEnd;
    private bool _done;

    public override bool CanRead => true;

    public override bool CanSeek => false;

    public override bool CanWrite => false;

    public override long Length => throw new NotSupportedException();

    public override long Position
    {
        get => throw new NotSupportedException();
        set => throw new NotSupportedException();
    }

    public override int Read(byte[] buffer, int offset, int count) => Read(buffer.AsSpan(offset, count));

    public override int Read(Span<byte> buffer)
    {
        // Leave room for the longest UTF-8 sequence so that every call can make progress.
        if (buffer.Length < 4)
        {
            throw new ArgumentException("The buffer must hold at least 4 bytes.", nameof(buffer));
        }

        while (true)
        {
            if (_charStart == _charEnd && !_done)
            {
                _charStart = 0;
                _charEnd = reader.Read(_chars, 0, _chars.Length);
                _done = _charEnd == 0;
            }

            _encoder.Convert(_chars.AsSpan(_charStart, _charEnd - _charStart), buffer, flush: _done, out int charsUsed, out int bytesUsed, out _);
            _charStart += charsUsed;
            if (bytesUsed > 0 || _done)
            {
                return bytesUsed;
            }
        }
    }

    public override void Flush()
    {
    }

    public override long Seek(long offset, SeekOrigin origin) => throw new NotSupportedException();

    public override void SetLength(long value) => throw new NotSupportedException();

    public override void Write(byte[] buffer, int offset, int count) => throw new NotSupportedException();
}
