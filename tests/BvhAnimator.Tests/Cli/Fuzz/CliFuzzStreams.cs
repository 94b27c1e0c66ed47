using System.Text;

namespace BvhAnimator.Tests;

/// <summary>
/// Thrown by <see cref="CappedStream"/> and <see cref="CappedWriter"/> when a run writes more than its
/// cap. An <see cref="IOException"/>, so that the CLI unwinds as it does for a full disk (removing its
/// temporary files); the fuzz tells it from a real write failure by <see cref="CappedStream.Tripped"/>,
/// and its message names no broken pipe, so the CLI cannot take it for one and exit 0.
/// </summary>
internal sealed class RunawayOutputException(string message) : IOException(message);

/// <summary>An in-memory standard output that refuses to grow past a cap, so an endless write ends.</summary>
internal sealed class CappedStream(long cap) : Stream
{
    private readonly MemoryStream _inner = new();

    /// <summary>Whether a write went past the cap.</summary>
    public bool Tripped { get; private set; }

    public override bool CanRead => false;

    public override bool CanSeek => false;

    public override bool CanWrite => true;

    public override long Length => _inner.Length;

    public override long Position
    {
        get => _inner.Position;
        set => throw new NotSupportedException();
    }

    public byte[] ToArray() => _inner.ToArray();

    public override void Write(byte[] buffer, int offset, int count) => Write(buffer.AsSpan(offset, count));

    public override void Write(ReadOnlySpan<byte> buffer)
    {
        if (_inner.Length + buffer.Length > cap)
        {
            Tripped = true;
            throw new RunawayOutputException($"fuzz: more than {cap} bytes written to standard output (runaway output)");
        }

        _inner.Write(buffer);
    }

    public override void WriteByte(byte value) => Write([value]);

    public override void Flush()
    {
    }

    public override int Read(byte[] buffer, int offset, int count) => throw new NotSupportedException();

    public override long Seek(long offset, SeekOrigin origin) => throw new NotSupportedException();

    public override void SetLength(long value) => throw new NotSupportedException();

    protected override void Dispose(bool disposing)
    {
        if (disposing)
        {
            _inner.Dispose();
        }

        base.Dispose(disposing);
    }
}

/// <summary>An in-memory standard error that refuses to grow past a cap (a warning per frame of a huge take).</summary>
internal sealed class CappedWriter(int cap) : TextWriter
{
    private readonly StringBuilder _text = new();

    public bool Tripped { get; private set; }

    public override Encoding Encoding => Encoding.UTF8;

    public override void Write(char value) => Append(value.ToString());

    public override void Write(string? value) => Append(value ?? "");

    public override void Write(char[] buffer, int index, int count) => Append(new string(buffer, index, count));

    public override void WriteLine(string? value) => Append((value ?? "") + new string(CoreNewLine));

    public override string ToString() => _text.ToString();

    private void Append(string value)
    {
        if (_text.Length + value.Length > cap)
        {
            Tripped = true;
            throw new RunawayOutputException($"fuzz: more than {cap} characters written to standard error (runaway output)");
        }

        _text.Append(value);
    }
}
