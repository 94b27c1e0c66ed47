using System.Buffers.Binary;
using System.Runtime.InteropServices;

namespace BvhAnimator.Internal;

/// <summary>
/// Every animated joint's glTF keys, taken one frame at a time and given back output by output (each output's keys over
/// all frames, contiguous, as the buffer lays them out), in bounded memory whatever the length of the take.
/// </summary>
/// <remarks>
/// <para>
/// Frames are gathered in blocks of <see cref="FramesPerBlock"/>; within a block each output's keys are contiguous, so an
/// output over the whole take is its segment of every block in turn. The first blocks stay in memory (up to
/// <see cref="MemoryLimit"/> bytes, so short takes never touch the disk); later ones go to a <see cref="SpillFile"/>.
/// </para>
/// <para>
/// A joint's local rotation and translation depend only on its own channels. Rotations are made sign-continuous: a key
/// whose dot product with the joint's previous key is negative is negated (the same rotation), so that LINEAR (slerp)
/// interpolation takes the short way. Each key is checked as it comes: a translation beyond float32, or a frame whose
/// float32 time is not after the previous one's, is refused before anything is written.
/// </para>
/// </remarks>
internal sealed class GltfKeys : IDisposable
{
    /// <summary>The bytes of blocks kept in memory before the rest go to a temporary file.</summary>
    public const long MemoryLimit = 8L << 20;

    private const int BlockBytes = 1 << 20;

    private readonly ForwardKinematics _kinematics;
    private readonly BvhSkeleton _skeleton;
    private readonly string _sourceName;
    private readonly double _frameTime;
    private readonly GltfTarget[] _outputs;
    private readonly int[] _start;
    private readonly Quaterniond[] _previous;
    private readonly long _fixedBytes;
    private readonly List<float[]> _memory = [];
    private SpillFile? _spill;
    private int _spilledBlocks;
    private float[] _current;
    private int _inCurrent;

    public GltfKeys(BvhSkeleton skeleton, BvhTranslationMode mode, double frameTime, string sourceName, long fixedBytes)
    {
        _skeleton = skeleton;
        _kinematics = new ForwardKinematics(skeleton, mode);
        _frameTime = frameTime;
        _sourceName = sourceName;
        _fixedBytes = fixedBytes;
        _outputs = [.. GltfPlan.TargetsOf(skeleton)];
        _start = new int[_outputs.Length];
        int floats = 0;
        for (int k = 0; k < _outputs.Length; k++)
        {
            _start[k] = floats;
            floats += _outputs[k].Width;
        }

        FloatsPerFrame = floats;
        FramesPerBlock = Math.Clamp(BlockBytes / Math.Max(4 * floats, 1), 16, 4096);
        _previous = new Quaterniond[skeleton.Joints.Count];
        Array.Fill(_previous, Quaterniond.Identity);
        _current = new float[FramesPerBlock * floats];
    }

    /// <summary>The frames taken so far.</summary>
    public int FrameCount { get; private set; }

    /// <summary>The floats of one frame's keys, all outputs together.</summary>
    public int FloatsPerFrame { get; }

    /// <summary>Frames per block.</summary>
    public int FramesPerBlock { get; }

    /// <summary>The most frames whose keys and times fit the buffer (<see cref="GltfPlan.MaxBufferLength"/>).</summary>
    public int MaxFrames => (int)Math.Min(int.MaxValue, (GltfPlan.MaxBufferLength - _fixedBytes) / (4L + (4L * FloatsPerFrame)));

    /// <summary>The outputs, in the buffer's order.</summary>
    public IReadOnlyList<GltfTarget> Outputs => _outputs;

    /// <summary>Takes the next frame's channel values (its number is <see cref="FrameCount"/>).</summary>
    /// <exception cref="ArgumentException">The frame's time or a translation does not fit glTF, or the buffer would grow too long.</exception>
    public void Add(ReadOnlySpan<double> frame)
    {
        int f = FrameCount;
        if (!float.IsFinite((float)(f * _frameTime)))
        {
            throw new ArgumentException(FormattableString.Invariant(
                $"{_sourceName}: frame {f}'s time ({f * _frameTime:R} s) does not fit glTF's float32 (its magnitude exceeds 3.4e38); export fewer frames (--frames)"));
        }

        if (f > 0 && !((float)(f * _frameTime) > (float)((f - 1) * _frameTime)))
        {
            throw new ArgumentException(FormattableString.Invariant(
                $"{_sourceName}: frames {f - 1} and {f} have the same glTF key time ({(float)(f * _frameTime):R} s in float32; the frame time is {_frameTime:R} s); glTF needs increasing times"));
        }

        if (f >= MaxFrames)
        {
            throw new ArgumentException($"{_sourceName}: the glTF buffer would exceed {GltfPlan.MaxBufferLength} bytes at frame {f}; export fewer frames (--frames) or a lower rate (--fps).");
        }

        int j = _inCurrent;
        Span<float> block = _current;
        for (int k = 0; k < _outputs.Length; k++)
        {
            GltfTarget output = _outputs[k];
            Span<float> key = block.Slice((_start[k] * FramesPerBlock) + (j * output.Width), output.Width);
            if (output.IsRotation)
            {
                Quaterniond q = _kinematics.LocalRotation(frame, output.Node);
                if (Quaterniond.Dot(q, _previous[output.Node]) < 0.0)
                {
                    q = -q;
                }

                _previous[output.Node] = q;
                (key[0], key[1], key[2], key[3]) = ((float)q.X, (float)q.Y, (float)q.Z, (float)q.W);
            }
            else
            {
                Vector3d t = _kinematics.LocalTranslation(frame, output.Node);
                (key[0], key[1], key[2]) = ((float)t.X, (float)t.Y, (float)t.Z);
                if (!float.IsFinite(key[0]) || !float.IsFinite(key[1]) || !float.IsFinite(key[2]))
                {
                    throw new ArgumentException(FormattableString.Invariant(
                        $"{_sourceName}: frame {f}, joint '{BvhText.EscapeControls(_skeleton.Joints[output.Node].UniqueName)}': a translation does not fit glTF's float32 (its magnitude exceeds 3.4e38)"));
                }
            }
        }

        FrameCount++;
        if (++_inCurrent == FramesPerBlock)
        {
            Store();
        }
    }

    /// <summary>Writes each output's keys over all frames, output after output, to <paramref name="body"/>.</summary>
    public void WriteTo(GltfBody body)
    {
        int fullBlocks = _memory.Count + _spilledBlocks;
        float[] read = _spilledBlocks > 0 ? new float[FramesPerBlock * _outputs.Max(o => o.Width)] : [];
        for (int k = 0; k < _outputs.Length; k++)
        {
            int width = _outputs[k].Width;
            int segment = FramesPerBlock * width;
            for (int b = 0; b < fullBlocks; b++)
            {
                if (b < _memory.Count)
                {
                    body.Floats(_memory[b].AsSpan(_start[k] * FramesPerBlock, segment));
                    continue;
                }

                long blockStart = (long)(b - _memory.Count) * FramesPerBlock * FloatsPerFrame * 4;
                Span<float> keys = read.AsSpan(0, segment);
                _spill!.Read(blockStart + (4L * _start[k] * FramesPerBlock), MemoryMarshal.AsBytes(keys));
                if (!BitConverter.IsLittleEndian)
                {
                    ReverseEndianness(keys);
                }

                body.Floats(keys);
            }

            body.Floats(_current.AsSpan(_start[k] * FramesPerBlock, _inCurrent * width));
        }
    }

    public void Dispose() => _spill?.Dispose();

    private void Store()
    {
        if ((_memory.Count + 1L) * _current.Length * 4 <= MemoryLimit)
        {
            _memory.Add(_current);
            _current = new float[_current.Length];
        }
        else
        {
            _spill ??= new SpillFile();
            if (!BitConverter.IsLittleEndian)
            {
                ReverseEndianness(_current);
            }

            _spill.Write(MemoryMarshal.AsBytes(_current.AsSpan()));
            _spilledBlocks++;
        }

        _inCurrent = 0;
    }

    private static void ReverseEndianness(Span<float> values)
    {
        Span<int> bits = MemoryMarshal.Cast<float, int>(values);
        BinaryPrimitives.ReverseEndianness(bits, bits);
    }
}
