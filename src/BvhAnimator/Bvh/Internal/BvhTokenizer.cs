using System.Runtime.CompilerServices;

namespace BvhAnimator.Internal;

/// <summary>
/// Splits UTF-8 BVH text into whitespace-separated tokens and line ends, keeping track of lines and columns.
/// </summary>
/// <remarks>
/// Reads the stream forward in blocks; a token is returned as a span into the block buffer that stays
/// valid until the next call. Memory grows only with the longest token actually read. Lines end at
/// LF, CR LF or a lone CR. Columns count characters (UTF-8 lead bytes), 1-based.
/// </remarks>
internal sealed partial class BvhTokenizer : IDisposable
{
    public const int BlockSize = 1 << 16;

    /// <summary>The longest token, joint name or other rest-of-line text read: 64 KiB (real names are tens of bytes).</summary>
    public const int MaxTokenBytes = 1 << 16;

    /// <summary>The longest line: 16 MiB (a frame line of a thousand-joint skeleton is about 100 KB).</summary>
    public const int MaxLineBytes = 1 << 24;
    private const int EndOfInput = -1;

    private readonly Stream _stream;
    private readonly bool _leaveOpen;
    private byte[] _buffer = ByteArrays.Create(BlockSize);
    private int _pos;
    private int _end;
    private bool _eof;
    private long _bufferStart;
    private long _lineStart;
    private int _lineCharsBeforeBuffer;
    private int _tokenStart;

    public BvhTokenizer(Stream stream, string sourceName, bool leaveOpen)
    {
        _stream = stream;
        _leaveOpen = leaveOpen;
        SourceName = sourceName;
        SkipByteOrderMark();
    }

    /// <summary>A tokenizer over one line cut from a file, reporting positions as in that file.</summary>
    /// <param name="line">The line's bytes from <paramref name="column"/> on, without its line end.</param>
    /// <param name="sourceName">The file's name, used in messages.</param>
    /// <param name="lineNumber">The line's 1-based number in the file.</param>
    /// <param name="column">The 1-based column of the line's first byte in the file.</param>
    private BvhTokenizer(byte[] line, string sourceName, int lineNumber, int column)
    {
        _stream = new MemoryStream(line, writable: false);
        SourceName = sourceName;
        Line = lineNumber;
        _lineCharsBeforeBuffer = column - 1;
    }

    /// <inheritdoc cref="BvhTokenizer(byte[], string, int, int)"/>
    public static BvhTokenizer ForLine(ReadOnlySpan<byte> line, string sourceName, int lineNumber, int column) =>
        new(line.ToArray(), sourceName, lineNumber, column);

    /// <summary>The name of the source, used in messages.</summary>
    public string SourceName { get; }

    /// <summary>The 1-based line of the read position.</summary>
    public int Line { get; private set; } = 1;

    /// <summary>Whether the stream began with a UTF-16 byte order mark (not supported; used for a hint).</summary>
    public bool LooksLikeUtf16 { get; private set; }

    /// <summary>Returns the next byte without consuming it, or -1 at the end of the input.</summary>
    public int Peek()
    {
        if (_pos < _end || Fill(_pos))
        {
            return _buffer[_pos];
        }

        return EndOfInput;
    }

    /// <summary>Skips spaces and tabs, not line ends; returns the next byte or -1.</summary>
    public int SkipSpaces()
    {
        while (true)
        {
            while (_pos < _end)
            {
                byte b = _buffer[_pos];
                if (!IsSpace(b))
                {
                    return b;
                }

                _pos++;
            }

            if (!Fill(_pos))
            {
                return EndOfInput;
            }
        }
    }

    /// <summary>Skips spaces, tabs and line ends; returns the next byte or -1.</summary>
    public int SkipWhitespace()
    {
        while (true)
        {
            int c = SkipSpaces();
            if (c is '\r' or '\n')
            {
                ConsumeLineEnd();
                continue;
            }

            return c;
        }
    }

    /// <summary>Whether, after skipping spaces and tabs, the line ends (or the input does).</summary>
    public bool AtLineEnd()
    {
        int c = SkipSpaces();
        return c is EndOfInput or '\r' or '\n';
    }

    /// <summary>Consumes one line end (LF, CR LF or CR) if the read position is at one.</summary>
    /// <returns><see langword="true"/> when a line end was consumed.</returns>
    public bool ConsumeLineEnd()
    {
        int c = Peek();
        if (c == '\n')
        {
            _pos++;
        }
        else if (c == '\r')
        {
            _pos++;
            if (Peek() == '\n')
            {
                _pos++;
            }
        }
        else
        {
            return false;
        }

        Line++;
        _lineStart = _bufferStart + _pos;
        _lineCharsBeforeBuffer = 0;
        return true;
    }

    /// <summary>Reads the token at the read position: bytes up to the next space, tab, line end or end of input.</summary>
    /// <returns>The token, empty at whitespace or the end of input; valid until the next call.</returns>
    /// <remarks>A brace is a token by itself, so <c>}}</c> reads as two tokens.</remarks>
    public ReadOnlySpan<byte> ReadToken()
    {
        if (Peek() is '{' or '}')
        {
            _tokenStart = _pos++;
            return new ReadOnlySpan<byte>(_buffer, _tokenStart, 1);
        }

        int start = _pos;
        int i = _pos;
        while (true)
        {
            while (i < _end)
            {
                byte b = _buffer[i];
                if (IsSpace(b) || b == '\r' || b == '\n')
                {
                    _tokenStart = start;
                    _pos = i;
                    return Token(start, i - start);
                }

                i++;
            }

            int kept = i - start;
            if (!Fill(start, MaxTokenBytes))
            {
                _tokenStart = _pos;
                _pos += kept;
                return Token(_tokenStart, kept);
            }

            start = _pos;
            i = start + kept;
        }
    }

    /// <summary>Reads the rest of the line (not its line end), trimmed of spaces and tabs.</summary>
    /// <returns>The text; valid until the next call.</returns>
    public ReadOnlySpan<byte> ReadRestOfLine()
    {
        SkipSpaces();
        int start = _pos;
        int i = _pos;
        while (true)
        {
            while (i < _end && _buffer[i] != '\r' && _buffer[i] != '\n')
            {
                i++;
            }

            if (i < _end)
            {
                break;
            }

            int kept = i - start;
            if (!Fill(start, MaxTokenBytes))
            {
                start = _pos;
                i = start + kept;
                break;
            }

            start = _pos;
            i = start + kept;
        }

        _pos = i;
        _tokenStart = start;
        int length = i - start;
        while (length > 0 && IsSpace(_buffer[start + length - 1]))
        {
            length--;
        }

        return Token(start, length);
    }

    /// <summary>
    /// The fast path for a frame: when the line at the read position is exactly
    /// <paramref name="values"/>.Length finite numbers, stores them and consumes the line and its end.
    /// </summary>
    /// <returns><see langword="false"/> (consuming nothing) when the line needs the careful path.</returns>
    [MethodImpl(MethodImplOptions.AggressiveOptimization)]
    public bool TryReadNumberLine(Span<double> values)
    {
        ReadOnlySpan<byte> line = PeekLine();
        if (BvhNumber.ParseLine(line, values) != values.Length)
        {
            return false;
        }

        SkipPeekedLine(line.Length);
        return true;
    }

    /// <summary>The bytes from the read position to the line end (or the input's end), not consumed.</summary>
    /// <returns>The line; valid until the next call. <see cref="SkipPeekedLine"/> consumes it and its end.</returns>
    public ReadOnlySpan<byte> PeekLine()
    {
        while (true)
        {
            int found = _buffer.AsSpan(_pos, _end - _pos).IndexOfAny((byte)'\n', (byte)'\r');
            if (found >= 0)
            {
                return _buffer.AsSpan(_pos, found);
            }

            if (!Fill(_pos))
            {
                return _buffer.AsSpan(_pos, _end - _pos);
            }
        }
    }

    /// <summary>Consumes the <paramref name="length"/> bytes <see cref="PeekLine"/> returned, and the line end after them.</summary>
    public void SkipPeekedLine(int length)
    {
        _pos += length;
        ConsumeLineEnd();
    }

    /// <summary>Skips everything up to and including the next line end.</summary>
    public void SkipLine()
    {
        while (true)
        {
            while (_pos < _end)
            {
                byte b = _buffer[_pos];
                if (b is (byte)'\r' or (byte)'\n')
                {
                    ConsumeLineEnd();
                    return;
                }

                _pos++;
            }

            if (!Fill(_pos))
            {
                return;
            }
        }
    }

    public void Dispose()
    {
        if (!_leaveOpen)
        {
            _stream.Dispose();
        }
    }

    /// <summary>The token from <paramref name="start"/>, checked against <see cref="MaxTokenBytes"/> whatever the buffer holds.</summary>
    private ReadOnlySpan<byte> Token(int start, int length)
    {
        if (length > MaxTokenBytes)
        {
            FailTooLong(start, length);
        }

        return new ReadOnlySpan<byte>(_buffer, start, length);
    }

    private static bool IsSpace(byte b) => b is (byte)' ' or (byte)'\t' or (byte)'\v' or (byte)'\f';
}
