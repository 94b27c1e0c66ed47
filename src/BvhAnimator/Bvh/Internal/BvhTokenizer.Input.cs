using System.Text;

namespace BvhAnimator.Internal;

/// <content>Refilling the block buffer, the byte order mark, and positions and messages for errors.</content>
internal sealed partial class BvhTokenizer
{
    /// <summary>The 1-based line and column of the read position.</summary>
    public (int Line, int Column) Position() => (Line, ColumnAt(_pos));

    /// <summary>The 1-based line and column of the start of the last token or rest-of-line read.</summary>
    public (int Line, int Column) TokenPosition() => (Line, ColumnAt(_tokenStart));

    /// <summary>Throws the library's format exception at the given place.</summary>
    public void Fail((int Line, int Column) at, string reason) =>
        BvhFormatException.Throw(SourceName, at.Line, at.Column, reason);

    /// <summary>Quotes a token for a message: printable ASCII as is, other bytes escaped, long text cut.</summary>
    public static string Describe(ReadOnlySpan<byte> token) =>
        BvhText.Quote(Encoding.UTF8.GetString(token[..Math.Min(token.Length, (BvhText.MaxQuoted + 1) * 4)]), showReplacement: true);

    private void FailTooLong(int start, int length) =>
        Fail(
            (Line, ColumnAt(start)),
            $"expected a token or name of at most {MaxTokenBytes / 1024} KiB ({MaxTokenBytes} bytes), found {Describe(_buffer.AsSpan(start, length))}");

    private int ColumnAt(int index)
    {
        int lineStartIndex = (int)Math.Max(0, _lineStart - _bufferStart);
        return _lineCharsBeforeBuffer + CountChars(_buffer.AsSpan(lineStartIndex, Math.Max(0, index - lineStartIndex))) + 1;
    }

    private static int CountChars(ReadOnlySpan<byte> utf8)
    {
        int count = 0;
        foreach (byte b in utf8)
        {
            if ((b & 0xC0) != 0x80)
            {
                count++;
            }
        }

        return count;
    }

    /// <summary>Reads more input, keeping bytes from <paramref name="keepFrom"/> on; false at the end of the input.</summary>
    /// <remarks>After the call, whatever it returns, <c>_pos</c> is where <paramref name="keepFrom"/>'s byte now sits.</remarks>
    /// <remarks>Fails when more than <paramref name="maxKept"/> bytes would be kept, or the line grows past <see cref="MaxLineBytes"/>.</remarks>
    private bool Fill(int keepFrom, int maxKept = MaxLineBytes)
    {
        if (_eof)
        {
            _pos = keepFrom;
            return false;
        }

        if (_bufferStart + _end - _lineStart > MaxLineBytes)
        {
            Fail((Line, 1), $"the line is longer than {MaxLineBytes / (1024 * 1024)} MiB ({MaxLineBytes} bytes); no BVH file has one");
        }

        if (_end - keepFrom > maxKept)
        {
            FailTooLong(keepFrom, _end - keepFrom);
        }

        int lineStartIndex = (int)Math.Max(0, _lineStart - _bufferStart);
        if (keepFrom > lineStartIndex)
        {
            _lineCharsBeforeBuffer += CountChars(_buffer.AsSpan(lineStartIndex, keepFrom - lineStartIndex));
        }

        int kept = _end - keepFrom;
        if (kept > 0 && keepFrom > 0)
        {
            Buffer.BlockCopy(_buffer, keepFrom, _buffer, 0, kept);
        }

        _bufferStart += keepFrom;
        _end = kept;
        _pos = 0;
        if (kept > _buffer.Length / 2)
        {
            Array.Resize(ref _buffer, _buffer.Length * 2);
        }

        int read = _stream.Read(_buffer, _end, _buffer.Length - _end);
        if (read <= 0)
        {
            _eof = true;
            return false;
        }

        _end += read;
        return true;
    }

    private void SkipByteOrderMark()
    {
        while (_end < 3 && !_eof)
        {
            int read = _stream.Read(_buffer, _end, _buffer.Length - _end);
            if (read <= 0)
            {
                _eof = true;
            }
            else
            {
                _end += read;
            }
        }

        if (_end >= 3 && _buffer[0] == 0xEF && _buffer[1] == 0xBB && _buffer[2] == 0xBF)
        {
            _pos = 3;
            _lineStart = 3;
        }
        else if (_end >= 2 && ((_buffer[0] == 0xFF && _buffer[1] == 0xFE) || (_buffer[0] == 0xFE && _buffer[1] == 0xFF)))
        {
            LooksLikeUtf16 = true;
        }
    }
}
