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
public sealed partial class BvhReader : IDisposable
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
        : this(new BvhTokenizer(stream, sourceName, leaveOpen), options)
    {
    }

    private BvhReader(BvhTokenizer tokens, BvhParseOptions? options)
    {
        _tokens = tokens;
        _options = options ?? BvhParseOptions.Default;
    }

    /// <summary>The file name or other name of the source, used in messages.</summary>
    public string SourceName => _tokens.SourceName;

    /// <summary>The hierarchy, read when the reader was opened.</summary>
    public BvhSkeleton Skeleton { get; private set; } = null!;

    /// <summary>The number of values in each frame.</summary>
    public int ChannelCount => Skeleton.ChannelCount;

    /// <summary>The most frames a file without channels may declare: its frames hold nothing, so nothing else bounds them.</summary>
    public static int MaxFramesWithoutChannels => 100_000;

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

        if (!StartFrame())
        {
            return false;
        }

        int channels = ChannelCount;
        values = values[..channels];
        if (channels == 0)
        {
            _framesRead++;
            return true;
        }

        if (_options.Lenient && _previous.Length != channels)
        {
            _previous = new double[channels];
        }

        // The fast path reads a whole well-formed line; anything else is read value by value, with messages.
        if (!_tokens.TryReadNumberLine(values))
        {
            ReadFrameValueByValue(values);
        }

        if (_options.Lenient)
        {
            values.CopyTo(_previous);
        }

        _framesRead++;
        return true;
    }

    /// <summary>Reads up to <paramref name="maxFrames"/> next frames into a <see cref="BvhData"/> of this reader's skeleton: a long take in pieces of bounded size.</summary>
    /// <param name="maxFrames">The most frames read, 0 or more; 0 gives an empty take (the skeleton, frame time and source name alone).</param>
    /// <returns>
    /// The frames read, frame 0 of it being frame <c><see cref="FramesRead"/> - FrameCount</c> of the file; fewer than
    /// <paramref name="maxFrames"/> (none at all) only at the end of the frames. Once the last declared frame is read, the
    /// rest of the file has been checked for warnings (<see cref="Warnings"/>). Its own <see cref="BvhData.Warnings"/> are empty.
    /// </returns>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="maxFrames"/> is negative.</exception>
    /// <exception cref="BvhFormatException">A frame is malformed, or the file ends before the declared frames.</exception>
    /// <exception cref="ObjectDisposedException">The reader has been disposed.</exception>
    public BvhData ReadFrames(int maxFrames)
    {
        ArgumentOutOfRangeException.ThrowIfNegative(maxFrames);
        ObjectDisposedException.ThrowIf(_disposed, this);
        int channels = ChannelCount;
        int wanted = Math.Min(maxFrames, Math.Max(0, DeclaredFrameCount - _framesRead));
        double[] motion = new double[(long)wanted * channels];
        int count = 0;
        while (count < wanted && ReadFrame(motion.AsSpan(count * channels, channels)))
        {
            count++;
        }

        if (_framesRead >= DeclaredFrameCount)
        {
            Finish();
        }

        if (count < wanted)
        {
            Array.Resize(ref motion, count * channels);
        }

        return new BvhData(Skeleton, count, FrameTime, motion, SourceName);
    }

    /// <summary>Moves to the next frame's first value, or finds that there is none.</summary>
    /// <returns><see langword="false"/> after the declared frames, or when the input ends early (an error unless lenient).</returns>
    private bool StartFrame()
    {
        if (_framesRead >= DeclaredFrameCount || _finished)
        {
            Finish();
            return false;
        }

        if (ChannelCount > 0 && _tokens.SkipWhitespace() < 0)
        {
            Problem(
                _tokens.Position(),
                $"the file ends after {_framesRead} frame{(_framesRead == 1 ? "" : "s")}, but Frames: on line {_framesLine} declares {DeclaredFrameCount}");
            Finish();
            return false;
        }

        return true;
    }

    /// <summary>Reads a frame line that the fast path refused, reporting each problem (errors, or in lenient mode warnings).</summary>
    private void ReadFrameValueByValue(Span<double> values)
    {
        int channels = values.Length;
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

    private static bool Is(ReadOnlySpan<byte> token, string keyword) => EqualsAsciiIgnoreCase(token, keyword);

    private static bool StartsWith(ReadOnlySpan<byte> token, string prefix) =>
        token.Length >= prefix.Length && EqualsAsciiIgnoreCase(token[..prefix.Length], prefix);

    /// <summary>ASCII-only case folding: culture-proof (no Turkish dotted I), and no allocation.</summary>
    private static bool EqualsAsciiIgnoreCase(ReadOnlySpan<byte> token, string keyword) =>
        Ascii.EqualsIgnoreCase(token, keyword);
}
