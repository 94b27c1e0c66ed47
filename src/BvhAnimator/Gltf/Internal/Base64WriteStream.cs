using System.Buffers.Text;

namespace BvhAnimator.Internal;

/// <summary>A write-only stream that base64-encodes what it is given into another stream, in blocks; <see cref="Complete"/> writes the padded end.</summary>
internal sealed class Base64WriteStream(Stream output) : WriteOnlyStream
{
    private readonly byte[] _pending = new byte[3 * 16384];
    private readonly byte[] _encoded = new byte[4 * 16384];
    private int _count;

    public override void Write(ReadOnlySpan<byte> buffer)
    {
        while (buffer.Length > 0)
        {
            int take = Math.Min(buffer.Length, _pending.Length - _count);
            buffer[..take].CopyTo(_pending.AsSpan(_count));
            _count += take;
            buffer = buffer[take..];
            if (_count == _pending.Length)
            {
                Encode(isFinal: false);
            }
        }
    }

    public override void Write(byte[] buffer, int offset, int count) => Write(buffer.AsSpan(offset, count));

    public override void Flush() => output.Flush();

    /// <summary>Encodes what is left, with '=' padding.</summary>
    public void Complete() => Encode(isFinal: true);

    private void Encode(bool isFinal)
    {
        Base64.EncodeToUtf8(_pending.AsSpan(0, _count), _encoded, out int consumed, out int written, isFinal);
        output.Write(_encoded, 0, written);
        _pending.AsSpan(consumed, _count - consumed).CopyTo(_pending);
        _count -= consumed;
    }
}
