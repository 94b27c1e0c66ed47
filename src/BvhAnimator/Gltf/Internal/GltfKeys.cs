namespace BvhAnimator.Internal;

/// <summary>
/// One animation's glTF keys, taken one frame at a time and given back output by output (each output's keys over
/// all frames, contiguous, as the buffer lays them out), in bounded memory whatever the length of the take.
/// </summary>
/// <remarks>
/// <para>
/// Frames are gathered in blocks of <see cref="FramesPerBlock"/>; within a block each output's keys are contiguous, so an
/// output over the whole take is its segment of every block in turn. Full blocks go to the writer's
/// <see cref="GltfKeyStore"/> (memory first, then a temporary file); <see cref="Seal"/> stores the last, partial one
/// trimmed to its frames, so that an animation that is over holds no block of its own.
/// </para>
/// <para>
/// A joint's local rotation and translation depend only on its own channels (and, for a translation, its OFFSET in the
/// animation's own skeleton). Rotations are made sign-continuous: a key whose dot product with the joint's previous key
/// is negative is negated (the same rotation), so that LINEAR (slerp) interpolation takes the short way. Each key is
/// checked as it comes: a translation beyond float32, or a frame whose float32 time is not after the previous one's, is
/// refused before anything is written.
/// </para>
/// </remarks>
internal sealed class GltfKeys
{
    private const int BlockBytes = 1 << 20;

    private readonly ForwardKinematics _kinematics;
    private readonly BvhSkeleton _skeleton;
    private readonly string _sourceName;
    private readonly double _frameTime;
    private readonly GltfTarget[] _outputs;
    private readonly int[] _start;
    private readonly Quaterniond[] _previous;
    private readonly long _fixedBytes;
    private readonly GltfKeyStore _store;
    private readonly List<Block> _blocks = [];
    private float[] _current;
    private int _inCurrent;

    /// <param name="skeleton">The animation's skeleton: the writer's layout, its own OFFSETs.</param>
    /// <param name="mode">How position channels combine with OFFSETs.</param>
    /// <param name="frameTime">Seconds per frame.</param>
    /// <param name="sourceName">The take's name, for messages.</param>
    /// <param name="fixedBytes">The buffer's bytes before this animation's (the meshes, the animations before it).</param>
    /// <param name="store">Where full blocks are kept.</param>
    public GltfKeys(BvhSkeleton skeleton, BvhTranslationMode mode, double frameTime, string sourceName, long fixedBytes, GltfKeyStore store)
    {
        _store = store;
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
        if (IsSealed)
        {
            throw new InvalidOperationException("The animation is over.");
        }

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

    /// <summary>Whether <see cref="Seal"/> has been called: the animation takes no more frames.</summary>
    public bool IsSealed { get; private set; }

    /// <summary>Ends the animation: its last, partial block goes to the store trimmed to its frames.</summary>
    public void Seal()
    {
        if (IsSealed)
        {
            return;
        }

        IsSealed = true;
        if (_inCurrent > 0)
        {
            float[] tail = new float[FloatsPerFrame * _inCurrent];
            for (int k = 0; k < _outputs.Length; k++)
            {
                int width = _outputs[k].Width;
                _current.AsSpan(_start[k] * FramesPerBlock, _inCurrent * width).CopyTo(tail.AsSpan(_start[k] * _inCurrent));
            }

            Keep(tail, _inCurrent, _inCurrent);
        }

        _current = [];
        _inCurrent = 0;
    }

    /// <summary>Writes each output's keys over all frames, output after output, to <paramref name="body"/>.</summary>
    public void WriteTo(GltfBody body)
    {
        float[] read = _blocks.Any(b => b.Keys is null) ? new float[FramesPerBlock * _outputs.Max(o => o.Width)] : [];
        for (int k = 0; k < _outputs.Length; k++)
        {
            int width = _outputs[k].Width;
            foreach (Block block in _blocks)
            {
                int at = _start[k] * block.Capacity;
                int count = block.Frames * width;
                if (block.Keys is float[] keys)
                {
                    body.Floats(keys.AsSpan(at, count));
                    continue;
                }

                Span<float> spilled = read.AsSpan(0, count);
                _store.Read(block.Offset + (4L * at), spilled);
                body.Floats(spilled);
            }

            if (_inCurrent > 0)
            {
                body.Floats(_current.AsSpan(_start[k] * FramesPerBlock, _inCurrent * width));
            }
        }
    }

    private void Store()
    {
        Keep(_current, FramesPerBlock, FramesPerBlock);
        _inCurrent = 0;
    }

    /// <summary>Hands a block to the store; one kept in memory is the store's now, so a new current block is made.</summary>
    private void Keep(float[] keys, int capacity, int frames)
    {
        float[]? kept = _store.Keep(keys, capacity * FloatsPerFrame, out long offset);
        _blocks.Add(new Block(kept, offset, capacity, frames));
        if (kept is not null && !IsSealed)
        {
            _current = new float[_current.Length];
        }
    }

    /// <summary>A stored block: its floats in memory, or at a byte offset of the store's file; each output's segment is <c>Capacity * width</c> floats long, the first <c>Frames</c> keys of it used.</summary>
    private readonly record struct Block(float[]? Keys, long Offset, int Capacity, int Frames);
}
