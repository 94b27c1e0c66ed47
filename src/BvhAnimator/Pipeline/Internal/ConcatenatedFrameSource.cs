namespace BvhAnimator.Internal;

/// <summary>The frames of several sources of one hierarchy, one source after the other, optionally each moved to start where the one before ended.</summary>
internal sealed class ConcatenatedFrameSource : FrameSource
{
    private readonly FrameSource[] _sources;
    private readonly RootAlignment? _alignment;
    private readonly double[] _last;
    private readonly double[] _values;
    private Matrix4d _move = Matrix4d.Identity;
    private int _current;
    private bool _moving;
    private bool _hasLast;
    private bool _done;

    public ConcatenatedFrameSource(FrameSource[] sources, bool alignRoot)
        : base(Checked(sources).Skeleton, sources[0].FrameTime, sources[0].SourceName, Total(sources))
    {
        _sources = sources;
        _alignment = alignRoot ? new RootAlignment(Skeleton) : null;
        _last = alignRoot ? new double[Skeleton.ChannelCount] : [];
        _values = alignRoot ? new double[Skeleton.ChannelCount] : [];
    }

    public override ReadOnlySpan<double> Values =>
        _done || Index < 0 ? default : _moving ? _values : _sources[_current].Values;

    public override bool MoveNext()
    {
        if (_done)
        {
            return false;
        }

        while (!_sources[_current].MoveNext())
        {
            if (_current == _sources.Length - 1)
            {
                _done = true;
                return false;
            }

            _current++;
            if (_alignment is not null && _hasLast)
            {
                // Found at the new take's first frame: the move that puts it where the last frame given ended.
                if (!_sources[_current].MoveNext())
                {
                    continue;
                }

                Index++;
                _move = _alignment.Between(_last, _sources[_current].Values);
                _moving = true;
                return Emit();
            }
        }

        Index++;
        return Emit();
    }

    protected override void Dispose(bool disposing)
    {
        if (disposing)
        {
            foreach (FrameSource source in _sources)
            {
                source.Dispose();
            }
        }
    }

    private bool Emit()
    {
        if (_alignment is null)
        {
            return true;
        }

        ReadOnlySpan<double> frame = _sources[_current].Values;
        if (_moving)
        {
            _alignment.Apply(_move, frame, _values);
            frame = _values;
        }

        frame.CopyTo(_last);
        _hasLast = true;
        return true;
    }

    /// <summary>The first source, once every source is checked: at least one, none started, one hierarchy and one frame time.</summary>
    private static FrameSource Checked(FrameSource[] sources)
    {
        ArgumentNullException.ThrowIfNull(sources);
        if (sources.Length == 0)
        {
            throw new ArgumentException("Concatenation needs at least one source.", nameof(sources));
        }

        FrameSource first = sources[0] ?? throw new ArgumentNullException(nameof(sources), "A source is null.");
        foreach (FrameSource source in sources)
        {
            ArgumentNullException.ThrowIfNull(source, nameof(sources));
            if (source.Index >= 0)
            {
                throw new InvalidOperationException("The source has started: concatenate sources before their first MoveNext.");
            }

            TakeMatch.Check(first.Skeleton, first.SourceName, source.Skeleton, source.SourceName);
            TakeMatch.CheckFrameTime(first.FrameTime, first.SourceName, source.FrameTime, source.SourceName);
        }

        return first;
    }

    private static int? Total(FrameSource[] sources)
    {
        long total = 0;
        foreach (FrameSource source in sources)
        {
            if (source.FrameCount is not int count)
            {
                return null;
            }

            total += count;
        }

        return total <= int.MaxValue ? (int)total : null;
    }
}
