namespace BvhAnimator.Internal;

/// <summary>Frame lines of a file, copied out as bytes with their places in the file, to be parsed later.</summary>
/// <param name="byteCapacity">The bytes of lines held before the first growth. The buffer is not zeroed, so room never written costs no memory.</param>
internal sealed class FrameLines(int byteCapacity = 1 << 16)
{
    private byte[] _bytes = ByteArrays.Create(Math.Max(byteCapacity, 1));
    private int[] _starts = new int[257];
    private (int Line, int Column)[] _positions = new (int, int)[256];

    /// <summary>The number of lines held.</summary>
    public int Count { get; private set; }

    /// <summary>The bytes of every line held together.</summary>
    public int ByteCount => _starts[Count];

    /// <summary>Adds a line (without its line end) that starts at <paramref name="line"/> and <paramref name="column"/>, both 1-based.</summary>
    public void Add(ReadOnlySpan<byte> text, int line, int column)
    {
        int start = _starts[Count];
        if (Count == _positions.Length)
        {
            Array.Resize(ref _positions, _positions.Length * 2);
            Array.Resize(ref _starts, _positions.Length + 1);
        }

        if (start + text.Length > _bytes.Length)
        {
            _bytes = ByteArrays.Grow(_bytes, start, Math.Max(_bytes.Length * 2, start + text.Length));
        }

        text.CopyTo(_bytes.AsSpan(start));
        _positions[Count] = (line, column);
        _starts[++Count] = start + text.Length;
    }

    /// <summary>Line <paramref name="index"/>'s bytes.</summary>
    public ReadOnlySpan<byte> Text(int index) => _bytes.AsSpan(_starts[index], _starts[index + 1] - _starts[index]);

    /// <summary>Where line <paramref name="index"/> starts in its file: 1-based line and column.</summary>
    public (int Line, int Column) Position(int index) => _positions[index];

    /// <summary>Forgets every line, keeping the memory.</summary>
    public void Clear() => Count = 0;
}
