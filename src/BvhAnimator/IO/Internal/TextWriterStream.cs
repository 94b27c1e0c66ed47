using System.Text;

namespace BvhAnimator.Internal;

/// <summary>A write-only stream that decodes the UTF-8 written to it into a <see cref="TextWriter"/>, through one reused buffer.</summary>
/// <remarks>A character split across two writes is kept by the decoder until its last byte arrives. Flushing flushes the writer; disposing does not close it.</remarks>
internal sealed class TextWriterStream(TextWriter destination) : WriteOnlyStream
{
    private readonly Decoder _decoder = new UTF8Encoding(encoderShouldEmitUTF8Identifier: false, throwOnInvalidBytes: true).GetDecoder();
    private readonly char[] _chars = new char[4096];

    public override void Write(byte[] buffer, int offset, int count)
    {
        ValidateBufferArguments(buffer, offset, count);
        Write(buffer.AsSpan(offset, count));
    }

    public override void Write(ReadOnlySpan<byte> buffer)
    {
        bool completed = false;
        while (!completed)
        {
            _decoder.Convert(buffer, _chars, flush: false, out int bytesUsed, out int charsUsed, out completed);
            destination.Write(_chars, 0, charsUsed);
            buffer = buffer[bytesUsed..];
        }
    }

    public override void WriteByte(byte value) => Write([value]);

    public override void Flush() => destination.Flush();
}
