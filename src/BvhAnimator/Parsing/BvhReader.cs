using System.Text;
using BvhAnimator.Internal;

namespace BvhAnimator;

/// <summary>
/// Reads a BVH file forward, in the spirit of <c>Utf8JsonReader</c>: the HIERARCHY and MOTION header
/// when it is opened, then one frame at a time, in constant memory whatever the file's length.
/// </summary>
/// <remarks>
/// <para>
/// Use it to stream files too long to hold (<see cref="BvhParser"/> uses it to build a whole
/// <see cref="BvhData"/>). Frame values are in channel order (<see cref="BvhJoint.ChannelOffset"/>),
/// positions in the file's unit and angles in degrees. Frames are numbered from 0.
/// </para>
/// <para>
/// Errors throw <see cref="BvhFormatException"/> with the source name, line and column; in lenient
/// mode damaged motion data becomes <see cref="Warnings"/> instead. Each frame must sit on one line.
/// The hierarchy is walked with an explicit stack, so its depth cannot overflow the call stack.
/// An instance is not thread-safe.
/// </para>
/// </remarks>
public sealed class BvhReader : IDisposable
{
    private const int MaxChannelsPerJoint = 6;

    private readonly BvhTokenizer _tokens;
    private readonly BvhParseOptions _options;
    private readonly List<BvhWarning> _warnings = [];
    private readonly List<(int Line, int Column)> _nodePositions = [];
    private double[] _previous = [];
    private int _framesRead;
    private int _framesLine;
    private int _warningsDropped;
    private bool _finished;
    private bool _disposed;

    private BvhReader(Stream stream, string sourceName, bool leaveOpen, BvhParseOptions? options)
    {
        _tokens = new BvhTokenizer(stream, sourceName, leaveOpen);
        _options = options ?? BvhParseOptions.Default;
    }

    /// <summary>The file name or other name of the source, used in messages.</summary>
    public string SourceName => _tokens.SourceName;

    /// <summary>The hierarchy, read when the reader was opened.</summary>
    public BvhSkeleton Skeleton { get; private set; } = null!;

    /// <summary>The number of values in each frame.</summary>
    public int ChannelCount => Skeleton.ChannelCount;

    /// <summary>The most frames a file without channels may declare: its frames hold nothing, so nothing else bounds them.</summary>
    public const int MaxFramesWithoutChannels = 100_000;

    /// <summary>The frame count that <c>Frames:</c> declares; the file may hold fewer (an error, or in lenient mode a warning).</summary>
    public int DeclaredFrameCount { get; private set; }

    /// <summary>Seconds per frame, from <c>Frame Time:</c>.</summary>
    public double FrameTime { get; private set; }

    /// <summary>The warnings so far, with a last one counting those beyond <see cref="BvhParseOptions.MaxWarnings"/>.</summary>
    public IReadOnlyList<BvhWarning> Warnings =>
        _warningsDropped == 0
            ? _warnings
            : [.. _warnings, new BvhWarning(SourceName, _tokens.Line, 1, $"{_warningsDropped} more warning{(_warningsDropped == 1 ? "" : "s")} not listed")];

    /// <summary>The number of frames read so far.</summary>
    public int FramesRead => _framesRead;

    /// <summary>Opens a file and reads its header.</summary>
    /// <param name="path">The file's path; it is also the source name in messages.</param>
    /// <param name="options">Parsing options; <see cref="BvhParseOptions.Default"/> when null.</param>
    /// <returns>A reader positioned at the first frame.</returns>
    /// <exception cref="BvhFormatException">The header is not valid BVH.</exception>
    /// <exception cref="IOException">The file cannot be read.</exception>
    /// <exception cref="UnauthorizedAccessException">The file may not be read.</exception>
    public static BvhReader Open(string path, BvhParseOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(path);
        var stream = new FileStream(path, FileMode.Open, FileAccess.Read, FileShare.Read, bufferSize: 1, FileOptions.SequentialScan);
        return Create(stream, path, options, leaveOpen: false);
    }

    /// <summary>Reads the header from a stream of UTF-8 (or ASCII) text.</summary>
    /// <param name="stream">The stream, read forward only.</param>
    /// <param name="sourceName">The name used in messages.</param>
    /// <param name="options">Parsing options; <see cref="BvhParseOptions.Default"/> when null.</param>
    /// <param name="leaveOpen">Whether disposing the reader leaves the stream open.</param>
    /// <returns>A reader positioned at the first frame.</returns>
    /// <exception cref="BvhFormatException">The header is not valid BVH.</exception>
    public static BvhReader Create(Stream stream, string sourceName = "<stream>", BvhParseOptions? options = null, bool leaveOpen = false)
    {
        ArgumentNullException.ThrowIfNull(stream);
        ArgumentNullException.ThrowIfNull(sourceName);
        var reader = new BvhReader(stream, sourceName, leaveOpen, options);
        try
        {
            reader.ReadHeader();
            return reader;
        }
        catch
        {
            reader.Dispose();
            throw;
        }
    }

    private void ReadHeader()
    {
        ExpectKeyword("HIERARCHY", "the file to start with HIERARCHY");
        var roots = new List<BvhJoint>();
        while (true)
        {
            int c = _tokens.SkipWhitespace();
            if (c < 0)
            {
                _tokens.Fail(_tokens.Position(), roots.Count == 0 ? "expected ROOT, found the end of the file" : "expected ROOT or MOTION, found the end of the file");
            }

            ReadOnlySpan<byte> token = _tokens.ReadToken();
            if (Is(token, "ROOT"))
            {
                roots.Add(ReadJointTree());
            }
            else if (Is(token, "MOTION") && roots.Count > 0)
            {
                break;
            }
            else
            {
                _tokens.Fail(_tokens.TokenPosition(), $"expected {(roots.Count == 0 ? "ROOT" : "ROOT or MOTION")}, found {BvhTokenizer.Describe(token)}{Utf16Hint()}");
            }
        }

        Skeleton = new BvhSkeleton(roots);
        WarnAboutRenamedNodes();
        ReadMotionHeader();
    }

    /// <summary>Warns about each node whose output name is not its name, because an earlier node has that name.</summary>
    private void WarnAboutRenamedNodes()
    {
        // Nodes start in HIERARCHY order, so the i-th position recorded is that of Joints[i].
        foreach (BvhJoint joint in Skeleton.Joints)
        {
            if (!ReferenceEquals(joint.UniqueName, joint.Name))
            {
                int firstLine = _nodePositions[Skeleton.FindJoint(joint.Name)!.Index].Line;
                Warn(
                    _nodePositions[joint.Index],
                    $"the {(joint.IsEndSite ? "End Site" : "joint")} name '{joint.Name}' is used again (first on line {firstLine}); FindJoint returns the first, outputs call this one '{joint.UniqueName}'");
            }
        }
    }

    /// <summary>Reads the next frame's values into the first <see cref="ChannelCount"/> elements of <paramref name="values"/>.</summary>
    /// <param name="values">At least <see cref="ChannelCount"/> elements.</param>
    /// <returns><see langword="false"/> after the declared frames (or, in lenient mode, when the file ends early); the rest of the file has then been checked for warnings.</returns>
    /// <exception cref="BvhFormatException">The frame is malformed, or the file ends before the declared frames.</exception>
    /// <exception cref="ArgumentException"><paramref name="values"/> is shorter than <see cref="ChannelCount"/>.</exception>
    /// <exception cref="ObjectDisposedException">The reader has been disposed.</exception>
    public bool ReadFrame(Span<double> values)
    {
        ObjectDisposedException.ThrowIf(_disposed, this);
        if (values.Length < ChannelCount)
        {
            throw new ArgumentException($"A frame has {ChannelCount} values; the buffer holds {values.Length}.", nameof(values));
        }

        if (_framesRead >= DeclaredFrameCount || _finished)
        {
            Finish();
            return false;
        }

        int channels = ChannelCount;
        values = values[..channels];
        if (channels == 0)
        {
            _framesRead++;
            return true;
        }

        int c = _tokens.SkipWhitespace();
        if (c < 0)
        {
            Problem(
                _tokens.Position(),
                $"the file ends after {_framesRead} frame{(_framesRead == 1 ? "" : "s")}, but Frames: on line {_framesLine} declares {DeclaredFrameCount}");
            Finish();
            return false;
        }

        if (_options.Lenient && _previous.Length != channels)
        {
            _previous = new double[channels];
        }

        if (_tokens.TryReadNumberLine(values))
        {
            if (_options.Lenient)
            {
                values.CopyTo(_previous);
            }

            _framesRead++;
            return true;
        }

        for (int i = 0; i < channels; i++)
        {
            if (i > 0 && _tokens.AtLineEnd())
            {
                Problem(
                    _tokens.Position(),
                    $"frame {_framesRead} has {i} value{(i == 1 ? "" : "s")}, expected {channels} (one per channel)");
                _previous.AsSpan(i).CopyTo(values[i..]);
                break;
            }

            ReadOnlySpan<byte> token = _tokens.ReadToken();
            if (!BvhNumber.TryParse(token, out double value) || !double.IsFinite(value))
            {
                NotANumber(token, $"value {i + 1} of frame {_framesRead}");
                value = _previous[i];
            }

            values[i] = value;
        }

        if (!_tokens.AtLineEnd())
        {
            ReadOnlySpan<byte> extra = _tokens.ReadToken();
            Problem(
                _tokens.TokenPosition(),
                $"frame {_framesRead} has more than {channels} values (one per channel); found {BvhTokenizer.Describe(extra)}");
            _tokens.SkipLine();
        }
        else
        {
            _tokens.ConsumeLineEnd();
        }

        if (_options.Lenient)
        {
            values.CopyTo(_previous);
        }

        _framesRead++;
        return true;
    }

    /// <summary>Closes the reader and, unless it was created with leaveOpen, its stream.</summary>
    public void Dispose()
    {
        _disposed = true;
        _tokens.Dispose();
    }

    /// <summary>Checks the rest of the file for warnings, once.</summary>
    internal void Finish()
    {
        if (!_finished)
        {
            _finished = true;
            ReadTrailer();
        }
    }

    /// <summary>After the declared frames: warns about anything left in the file.</summary>
    private void ReadTrailer()
    {
        int c = _tokens.SkipWhitespace();
        if (c < 0)
        {
            return;
        }

        (int Line, int Column) first = _tokens.Position();
        int extraLines = 0;
        while (_tokens.SkipWhitespace() >= 0)
        {
            extraLines++;
            _tokens.SkipLine();
        }

        Warn(first, $"{extraLines} more line{(extraLines == 1 ? "" : "s")} after the {DeclaredFrameCount} frame{(DeclaredFrameCount == 1 ? "" : "s")} that Frames: declares; ignored");
    }

    private BvhJoint ReadJointTree()
    {
        // The ROOT keyword has been read. Each stack entry is an open joint waiting for its '}'.
        var open = new Stack<OpenJoint>();
        open.Push(ReadJointStart("ROOT"));
        BvhJoint? root = null;
        while (open.Count > 0)
        {
            OpenJoint current = open.Peek();
            int c = _tokens.SkipWhitespace();
            if (c < 0)
            {
                _tokens.Fail(_tokens.Position(), $"the file ends inside {current.Describe()} (opened on line {current.Line}); expected '}}'");
            }

            ReadOnlySpan<byte> token = _tokens.ReadToken();
            if (Is(token, "OFFSET"))
            {
                if (current.Offset is not null)
                {
                    _tokens.Fail(_tokens.TokenPosition(), $"{current.Describe()} has a second OFFSET (the first is on line {current.OffsetLine})");
                }

                current.OffsetLine = _tokens.Line;
                current.Offset = ReadOffset();
            }
            else if (Is(token, "CHANNELS"))
            {
                if (current.IsEndSite)
                {
                    _tokens.Fail(_tokens.TokenPosition(), "an End Site has no channels; expected OFFSET or '}'");
                }

                if (current.Joint is not null)
                {
                    _tokens.Fail(_tokens.TokenPosition(), $"the CHANNELS of {current.Describe()} must come before its children");
                }

                if (current.Channels is not null)
                {
                    _tokens.Fail(_tokens.TokenPosition(), $"{current.Describe()} has a second CHANNELS line (the first is on line {current.ChannelsLine})");
                }

                current.ChannelsLine = _tokens.Line;
                current.Channels = ReadChannels();
            }
            else if (Is(token, "JOINT") || Is(token, "End"))
            {
                if (current.IsEndSite)
                {
                    _tokens.Fail(_tokens.TokenPosition(), $"an End Site has no children; expected OFFSET or '}}', found {BvhTokenizer.Describe(token)}");
                }

                if (current.Offset is null)
                {
                    _tokens.Fail(_tokens.TokenPosition(), $"{current.Describe()} needs its OFFSET before its children");
                }

                current.Build();
                open.Push(Is(token, "JOINT") ? ReadJointStart("JOINT") : ReadEndSiteStart(current));
            }
            else if (token.Length == 1 && token[0] == '}')
            {
                if (current.Offset is null)
                {
                    _tokens.Fail(_tokens.TokenPosition(), $"{current.Describe()} has no OFFSET; expected OFFSET before '}}'");
                }

                open.Pop();
                if (current.IsEndSite)
                {
                    open.Peek().Joint!.AddEndSite(current.Offset!.Value);
                }
                else if (open.Count > 0)
                {
                    open.Peek().Joint!.AddChild(current.Build());
                }
                else
                {
                    root = current.Build();
                }
            }
            else if (Is(token, "MOTION") || Is(token, "ROOT"))
            {
                _tokens.Fail(
                    _tokens.TokenPosition(),
                    $"expected '}}' to close {current.Describe()} (opened on line {current.Line}) before {Encoding.ASCII.GetString(token).ToUpperInvariant()}");
            }
            else
            {
                string expected = current.IsEndSite ? "OFFSET or '}'" : "OFFSET, CHANNELS, JOINT, End Site or '}'";
                _tokens.Fail(_tokens.TokenPosition(), $"expected {expected} in {current.Describe()}, found {BvhTokenizer.Describe(token)}");
            }
        }

        return root!;
    }

    private OpenJoint ReadJointStart(string keyword)
    {
        (int Line, int Column) keywordEnd = _tokens.Position();
        ReadOnlySpan<byte> nameBytes = _tokens.ReadRestOfLine();
        bool braceOnNameLine = false;
        if (nameBytes.Length > 0 && nameBytes[^1] == '{')
        {
            braceOnNameLine = true;
            nameBytes = nameBytes[..^1].TrimEnd(" \t"u8);
        }

        if (nameBytes.Length == 0)
        {
            _tokens.Fail(keywordEnd, $"{keyword} needs a name on the same line");
        }

        string name = Encoding.UTF8.GetString(nameBytes);
        if (name.Contains('\uFFFD', StringComparison.Ordinal) || name.Contains('\0', StringComparison.Ordinal))
        {
            _tokens.Fail(_tokens.TokenPosition(), $"the {keyword} name {BvhTokenizer.Describe(nameBytes)} is not valid UTF-8 text");
        }

        if (string.IsNullOrWhiteSpace(name))
        {
            _tokens.Fail(_tokens.TokenPosition(), $"{keyword} needs a name, found only white space");
        }

        string? problem = BvhText.NameProblem(name);
        if (problem is not null)
        {
            _tokens.Fail(_tokens.TokenPosition(), $"the {keyword} name '{name}' {problem}");
        }

        _nodePositions.Add(_tokens.TokenPosition());
        var joint = new OpenJoint(keyword == "ROOT" ? "ROOT" : "JOINT", name, _tokens.Line, isEndSite: false);
        if (!braceOnNameLine)
        {
            ExpectOpenBrace(joint);
        }

        return joint;
    }

    private OpenJoint ReadEndSiteStart(OpenJoint parent)
    {
        (int Line, int Column) at = _tokens.TokenPosition();
        if (_tokens.AtLineEnd())
        {
            _tokens.Fail(_tokens.Position(), "expected 'Site' after 'End'");
        }

        ReadOnlySpan<byte> site = _tokens.ReadToken();
        bool braceJoined = false;
        if (site.Length == 5 && site[4] == '{')
        {
            site = site[..4];
            braceJoined = true;
        }

        if (!Is(site, "Site"))
        {
            _tokens.Fail(_tokens.TokenPosition(), $"expected 'Site' after 'End', found {BvhTokenizer.Describe(site)}");
        }

        _nodePositions.Add(at);
        var endSite = new OpenJoint("End Site", parent.Name + "_End", at.Line, isEndSite: true);
        if (!braceJoined)
        {
            ExpectOpenBrace(endSite);
        }

        return endSite;
    }

    private void ExpectOpenBrace(OpenJoint joint)
    {
        int c = _tokens.SkipWhitespace();
        if (c < 0)
        {
            _tokens.Fail(_tokens.Position(), $"expected '{{' after {joint.Describe()}, found the end of the file");
        }

        ReadOnlySpan<byte> token = _tokens.ReadToken();
        if (token.Length != 1 || token[0] != '{')
        {
            _tokens.Fail(_tokens.TokenPosition(), $"expected '{{' after {joint.Describe()}, found {BvhTokenizer.Describe(token)}");
        }
    }

    private Vector3d ReadOffset()
    {
        Span<double> xyz = stackalloc double[3];
        for (int i = 0; i < 3; i++)
        {
            if (_tokens.AtLineEnd())
            {
                _tokens.Fail(_tokens.Position(), $"OFFSET needs 3 numbers on its line, found {i}");
            }

            ReadOnlySpan<byte> token = _tokens.ReadToken();
            if (!BvhNumber.TryParse(token, out xyz[i]) || !double.IsFinite(xyz[i]))
            {
                NotANumber(token, $"the OFFSET's {"XYZ"[i]}", salvageable: false);
            }
        }

        if (!_tokens.AtLineEnd())
        {
            ReadOnlySpan<byte> extra = _tokens.ReadToken();
            _tokens.Fail(_tokens.TokenPosition(), $"OFFSET takes 3 numbers; found a fourth value {BvhTokenizer.Describe(extra)}");
        }

        return new Vector3d(xyz[0], xyz[1], xyz[2]);
    }

    private BvhChannel[] ReadChannels()
    {
        if (_tokens.AtLineEnd())
        {
            _tokens.Fail(_tokens.Position(), "CHANNELS needs a channel count");
        }

        ReadOnlySpan<byte> countToken = _tokens.ReadToken();
        (int Line, int Column) countAt = _tokens.TokenPosition();
        if (!TryParseCount(countToken, out long count))
        {
            _tokens.Fail(countAt, $"expected the number of channels (0 to {MaxChannelsPerJoint}), found {BvhTokenizer.Describe(countToken)}");
        }

        if (count > MaxChannelsPerJoint)
        {
            _tokens.Fail(countAt, $"a joint has at most {MaxChannelsPerJoint} channels, but CHANNELS declares {Encoding.ASCII.GetString(countToken)}");
        }

        var channels = new List<BvhChannel>(MaxChannelsPerJoint);
        int seen = 0;
        while (!_tokens.AtLineEnd())
        {
            ReadOnlySpan<byte> name = _tokens.ReadToken();
            if (channels.Count == MaxChannelsPerJoint)
            {
                _tokens.Fail(_tokens.TokenPosition(), $"CHANNELS declares {count} channels but lists more; found {BvhTokenizer.Describe(name)}");
            }

            if (!BvhChannelExtensions.TryParse(name, out BvhChannel channel))
            {
                _tokens.Fail(
                    _tokens.TokenPosition(),
                    $"unknown channel {BvhTokenizer.Describe(name)}; expected Xposition, Yposition, Zposition, Xrotation, Yrotation or Zrotation");
            }

            if ((seen & (1 << (int)channel)) != 0)
            {
                _tokens.Fail(_tokens.TokenPosition(), $"the channel {channel.ToBvhName()} is listed twice");
            }

            seen |= 1 << (int)channel;
            channels.Add(channel);
        }

        if (channels.Count != count)
        {
            _tokens.Fail(countAt, $"CHANNELS declares {count} channel{(count == 1 ? "" : "s")} but lists {channels.Count}");
        }

        return [.. channels];
    }

    private void ReadMotionHeader()
    {
        // "Frames:" may be glued to its value ("Frames:120") or followed by spaces or a tab.
        int c = _tokens.SkipWhitespace();
        if (c < 0)
        {
            _tokens.Fail(_tokens.Position(), "expected 'Frames:' after MOTION, found the end of the file");
        }

        ReadOnlySpan<byte> token = _tokens.ReadToken();
        (int Line, int Column) at = _tokens.TokenPosition();
        if (!StartsWith(token, "Frames:"))
        {
            _tokens.Fail(at, $"expected 'Frames:' after MOTION, found {BvhTokenizer.Describe(token)}");
        }

        _framesLine = at.Line;
        ReadOnlySpan<byte> value = token["Frames:".Length..];
        if (value.IsEmpty)
        {
            if (_tokens.AtLineEnd())
            {
                _tokens.Fail(_tokens.Position(), "expected the number of frames after 'Frames:'");
            }

            value = _tokens.ReadToken();
            at = _tokens.TokenPosition();
        }

        if (!TryParseCount(value, out long frames))
        {
            _tokens.Fail(at, $"expected the number of frames (a whole number, 0 or more) after 'Frames:', found {BvhTokenizer.Describe(value)}");
        }

        if (frames > int.MaxValue)
        {
            _tokens.Fail(at, $"the frame count {Encoding.ASCII.GetString(value)} is too large (at most {int.MaxValue})");
        }

        if (ChannelCount == 0 && frames > MaxFramesWithoutChannels)
        {
            // Nothing to read per frame, so nothing bounds the count: every frame would be the same pose.
            _tokens.Fail(at, $"the file has no channels, so its {frames} frames would all be the same pose; a file without channels may declare at most {MaxFramesWithoutChannels}");
        }

        DeclaredFrameCount = (int)frames;

        c = _tokens.SkipWhitespace();
        if (c < 0)
        {
            _tokens.Fail(_tokens.Position(), "expected 'Frame Time:' after the frame count, found the end of the file");
        }

        token = _tokens.ReadToken();
        at = _tokens.TokenPosition();
        if (!Is(token, "Frame"))
        {
            _tokens.Fail(at, $"expected 'Frame Time:' after the frame count, found {BvhTokenizer.Describe(token)}");
        }

        if (_tokens.AtLineEnd())
        {
            _tokens.Fail(_tokens.Position(), "expected 'Time:' after 'Frame'");
        }

        token = _tokens.ReadToken();
        at = _tokens.TokenPosition();
        if (!StartsWith(token, "Time:"))
        {
            _tokens.Fail(at, $"expected 'Time:' after 'Frame', found {BvhTokenizer.Describe(token)}");
        }

        value = token["Time:".Length..];
        if (value.IsEmpty)
        {
            if (_tokens.AtLineEnd())
            {
                _tokens.Fail(_tokens.Position(), "expected the frame time in seconds after 'Frame Time:'");
            }

            value = _tokens.ReadToken();
            at = _tokens.TokenPosition();
        }

        if (!BvhNumber.TryParse(value, out double frameTime) || !double.IsFinite(frameTime))
        {
            NotANumber(value, "the frame time", salvageable: false);
        }

        if (frameTime < 0.0)
        {
            _tokens.Fail(at, $"the frame time must not be negative, found {BvhTokenizer.Describe(value)}");
        }

        if (frameTime == 0.0)
        {
            Warn(at, "the frame time is 0; every frame's time will be 0 s");
        }

        FrameTime = frameTime;
        if (!_tokens.AtLineEnd())
        {
            ReadOnlySpan<byte> extra = _tokens.ReadToken();
            _tokens.Fail(_tokens.TokenPosition(), $"expected the end of the line after the frame time, found {BvhTokenizer.Describe(extra)}");
        }

        _tokens.ConsumeLineEnd();
    }

    private void ExpectKeyword(string keyword, string what)
    {
        int c = _tokens.SkipWhitespace();
        if (c < 0)
        {
            _tokens.Fail(_tokens.Position(), $"expected {what}, found {(_tokens.Line == 1 ? "an empty file" : "only blank lines")}");
        }

        ReadOnlySpan<byte> token = _tokens.ReadToken();
        if (!Is(token, keyword))
        {
            _tokens.Fail(_tokens.TokenPosition(), $"expected {what}, found {BvhTokenizer.Describe(token)}{Utf16Hint()}");
        }
    }

    /// <summary>A value that is not a finite number: an error, or in lenient mode (motion data only) a warning.</summary>
    private void NotANumber(ReadOnlySpan<byte> token, string what, bool salvageable = true)
    {
        (int Line, int Column) at = _tokens.TokenPosition();
        string hint = token.IndexOf((byte)',') >= 0
            ? " (BVH numbers use '.' for decimals and no thousands separators)"
            : BvhNumber.TryParse(token, out _) ? " (numbers must be finite)" : "";
        string reason = $"expected a number for {what}, found {BvhTokenizer.Describe(token)}{hint}";
        if (salvageable)
        {
            Problem(at, reason + (_options.Lenient ? "; the previous frame's value is used" : ""));
        }
        else
        {
            _tokens.Fail(at, reason);
        }
    }

    /// <summary>Damage in the motion data: an error, or in lenient mode a warning.</summary>
    private void Problem((int Line, int Column) at, string reason)
    {
        if (!_options.Lenient)
        {
            _tokens.Fail(at, reason);
        }

        Warn(at, reason);
    }

    private void Warn((int Line, int Column) at, string message)
    {
        if (_warnings.Count < _options.MaxWarnings)
        {
            _warnings.Add(new BvhWarning(SourceName, at.Line, at.Column, BvhText.EscapeControls(message)));
        }
        else
        {
            _warningsDropped++;
        }
    }

    private string Utf16Hint() =>
        _tokens.LooksLikeUtf16 ? " (the file looks UTF-16 encoded; save it as UTF-8 or ASCII)" : "";

    private static bool TryParseCount(ReadOnlySpan<byte> token, out long value)
    {
        value = 0;
        if (token.IsEmpty || token.Length > 18)
        {
            if (token.Length > 18 && token.IndexOfAnyExceptInRange((byte)'0', (byte)'9') < 0)
            {
                value = long.MaxValue;
                return true;
            }

            return false;
        }

        foreach (byte b in token)
        {
            if ((uint)(b - '0') > 9)
            {
                return false;
            }

            value = (value * 10) + (b - '0');
        }

        return true;
    }

    private static bool Is(ReadOnlySpan<byte> token, string keyword) => EqualsAsciiIgnoreCase(token, keyword);

    private static bool StartsWith(ReadOnlySpan<byte> token, string prefix) =>
        token.Length >= prefix.Length && EqualsAsciiIgnoreCase(token[..prefix.Length], prefix);

    /// <summary>ASCII-only case folding: culture-proof (no Turkish dotted I), and no allocation.</summary>
    private static bool EqualsAsciiIgnoreCase(ReadOnlySpan<byte> token, string keyword) =>
        Ascii.EqualsIgnoreCase(token, keyword);

    /// <summary>A joint whose '{' has been read and whose '}' has not.</summary>
    private sealed class OpenJoint(string kind, string name, int line, bool isEndSite)
    {
        public string Kind { get; } = kind;

        public string Name { get; } = name;

        public int Line { get; } = line;

        public bool IsEndSite { get; } = isEndSite;

        public Vector3d? Offset { get; set; }

        public int OffsetLine { get; set; }

        public BvhChannel[]? Channels { get; set; }

        public int ChannelsLine { get; set; }

        public BvhJoint? Joint { get; private set; }

        public BvhJoint Build() => Joint ??= new BvhJoint(Name, Offset ?? Vector3d.Zero, Channels ?? []);

        public string Describe() => IsEndSite ? $"the End Site of '{Name[..^4]}'" : $"{Kind} '{Name}'";
    }
}
