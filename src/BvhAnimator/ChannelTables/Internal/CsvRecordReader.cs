namespace BvhAnimator.Internal;

/// <summary>One field of a CSV record: where its unquoted text sits in the record's buffer, and where it starts in the file.</summary>
internal readonly record struct CsvField(int Start, int Length, int Line, int Column);

/// <summary>
/// Reads RFC 4180 CSV records one at a time, with the 1-based line and column of each field: fields
/// separated by commas, optionally quoted (<c>"a, ""b"""</c>), records ending with LF, CR LF or CR (a
/// quoted field may hold them). A UTF-8 byte order mark at the start is skipped. Fields are capped at
/// 64 KiB and records at 16 Mi characters, and fields past <c>maxFields</c> are counted but neither kept nor
/// their text stored, so memory stays bounded by what the caller can use whatever the input (a line of
/// 16 million commas is 16 million fields).
/// </summary>
internal sealed class CsvRecordReader
{
    public const int MaxFieldLength = 64 * 1024;
    public const int MaxRecordLength = 16 * 1024 * 1024;

    private readonly TextReader _reader;
    private readonly string _source;
    private readonly char[] _buffer = new char[1 << 16];
    private readonly List<CsvField> _fields = [];
    private char[] _text = new char[1024];
    private int _textLength;
    private readonly int _maxFields;
    private int _count;
    private int _recordLength;
    private int _fieldLength;
    private int _position;
    private int _end;
    private bool _started;
    private int _line = 1;
    private int _column = 1;
    private bool _afterCr;

    /// <param name="reader">The text.</param>
    /// <param name="source">The name used in messages.</param>
    /// <param name="maxFields">How many fields of a record are kept (<see cref="Field"/> and <see cref="Text"/>); later ones are only counted.</param>
    public CsvRecordReader(TextReader reader, string source, int maxFields = int.MaxValue)
    {
        _reader = reader;
        _source = source;
        _maxFields = Math.Max(maxFields, 1);
    }

    /// <summary>The number of fields of the record read last, kept or not.</summary>
    public int Count => _count;

    /// <summary>The record's first line.</summary>
    public int Line => _fields.Count > 0 ? _fields[0].Line : _line;

    /// <summary>Where the record read last ends: the line and column of its line break (or of the end of the file).</summary>
    public (int Line, int Column) End { get; private set; }

    /// <summary>Whether the record read last is an empty line.</summary>
    public bool IsBlank { get; private set; }

    /// <summary>A field of the record read last (one of the first <c>maxFields</c>).</summary>
    public CsvField Field(int index) => _fields[index];

    /// <summary>The unquoted text of a field of the record read last.</summary>
    public ReadOnlySpan<char> Text(int index) => _text.AsSpan(_fields[index].Start, _fields[index].Length);

    /// <summary>Reads the next record.</summary>
    /// <returns><see langword="false"/> at the end of the input.</returns>
    /// <exception cref="BvhFormatException">A quote is misplaced or not closed, a field or record is too long, or the bytes are not UTF-8.</exception>
    public bool ReadRecord()
    {
        _fields.Clear();
        _textLength = 0;
        _count = 0;
        _recordLength = 0;
        if (Peek() < 0)
        {
            return false;
        }

        bool quoted = false;
        while (true)
        {
            int line = _line;
            int column = _column;
            int start = _textLength;
            _fieldLength = 0;
            quoted = Peek() == '"';
            if (quoted)
            {
                ReadQuoted(line, column);
            }
            else
            {
                ReadUnquoted();
            }

            if (_count++ < _maxFields)
            {
                _fields.Add(new CsvField(start, _textLength - start, line, column));
            }

            if (_recordLength + _count > MaxRecordLength)
            {
                // Commas count too: a line of empty fields is as long as its commas.
                BvhFormatException.Throw(_source, Line, 1, $"expected a line of at most 16 Mi characters ({MaxRecordLength}), found a longer one");
            }

            int next = Peek();
            if (next == ',')
            {
                Read();
                continue;
            }

            if (next >= 0 && next != '\r' && next != '\n')
            {
                BvhFormatException.Throw(_source, _line, _column, $"expected ',' or the end of the line after a quoted field, found '{(char)next}'");
            }

            End = (_line, _column);
            ReadLineEnd();
            IsBlank = _count == 1 && _fields[0].Length == 0 && !quoted;
            return true;
        }
    }

    private void ReadQuoted(int line, int column)
    {
        Read();
        while (true)
        {
            int c = Read();
            if (c < 0)
            {
                BvhFormatException.Throw(_source, line, column, "the quoted field is not closed: the file ends inside it");
            }

            if (c == '"')
            {
                if (Peek() != '"')
                {
                    return;
                }

                Read();
            }

            Append((char)c, line, column);
        }
    }

    private void ReadUnquoted()
    {
        int line = _line;
        int column = _column;
        while (Peek() is int c and >= 0 and not (',' or '\r' or '\n'))
        {
            if (c == '"')
            {
                BvhFormatException.Throw(_source, _line, _column, "a quote inside an unquoted field; quote the whole field (\"...\") and double the quotes in it");
            }

            Append((char)Read(), line, column);
        }
    }

    private void ReadLineEnd()
    {
        if (Read() == '\r' && Peek() == '\n')
        {
            Read();
        }
    }

    private void Append(char c, int line, int column)
    {
        if (_fieldLength >= MaxFieldLength)
        {
            BvhFormatException.Throw(_source, line, column, $"expected a field of at most 64 KiB ({MaxFieldLength} characters), found a longer one");
        }

        if (_recordLength >= MaxRecordLength)
        {
            BvhFormatException.Throw(_source, Line, 1, $"expected a line of at most 16 Mi characters ({MaxRecordLength}), found a longer one");
        }

        _fieldLength++;
        _recordLength++;
        if (_count >= _maxFields)
        {
            return; // a field past those kept: counted, its text not stored
        }

        if (_textLength == _text.Length)
        {
            Array.Resize(ref _text, _text.Length * 2);
        }

        _text[_textLength++] = c;
    }

    private int Peek()
    {
        if (_position == _end && !Fill())
        {
            return -1;
        }

        return _buffer[_position];
    }

    /// <summary>Reads one character and moves the line and column past it (a CR LF pair ends one line).</summary>
    private int Read()
    {
        int c = Peek();
        if (c < 0)
        {
            return c;
        }

        // A CR ends its line at once and the LF of a CR LF pair counts for nothing, so that nothing is read ahead here:
        // the line and column are always those of the next character, even when reading it fails (bytes that are not UTF-8).
        _position++;
        if (c == '\r' || (c == '\n' && !_afterCr))
        {
            _line++;
            _column = 1;
        }
        else if (c != '\n')
        {
            _column++;
        }

        _afterCr = c == '\r';
        return c;
    }

    private bool Fill()
    {
        try
        {
            _end = _reader.Read(_buffer, 0, _buffer.Length);
        }
        catch (System.Text.DecoderFallbackException)
        {
            BvhFormatException.Throw(_source, _line, _column, "expected UTF-8 text, found bytes that are not UTF-8 (save the table as UTF-8)");
        }

        _position = 0;
        if (!_started && _end > 0)
        {
            _started = true;
            if (_buffer[0] == '\uFEFF')
            {
                _position = 1;
                return _end > 1 || Fill();
            }
        }

        return _end > 0;
    }
}
