using System.Globalization;
using System.Text;
using BvhAnimator.IO;

namespace BvhAnimator.Cli;

/// <summary>
/// <c>--root-motion FILE.csv</c>: passes frames through unchanged and writes, per frame, what <c>--in-place</c> removes from it
/// (<see cref="RootMotion"/>): <c>frame,time,x,z,heading</c> (<c>x,y</c> when up is Z), heading in degrees, unwrapped. The file is
/// written beside itself and renamed into place by <see cref="Commit"/> once the whole output is written; on failure nothing stays.
/// </summary>
internal sealed class RootMotionTap : FrameSource
{
    private readonly FrameSource _inner;
    private readonly RootMotion _motion;
    private readonly SafeFileOutput? _file;
    private readonly TextWriter _writer;
    private readonly int _precision;
    private bool _committed;

    public RootMotionTap(FrameSource inner, string path, UpAxis up, BvhTranslationMode mode, FileJob job, int precision)
        : base(inner.Skeleton, inner.FrameTime, inner.SourceName, inner.FrameCount)
    {
        _inner = inner;
        _motion = new RootMotion(inner.Skeleton, up, mode);
        _precision = precision;
        Stream stream;
        if (path == "-")
        {
            stream = job.Stdout;
        }
        else
        {
            _file = CliApp.WithFileErrors(path, () => SafeFileOutput.Open(path));
            stream = _file.Stream;
        }

        _writer = new StreamWriter(stream, new UTF8Encoding(encoderShouldEmitUTF8Identifier: false), 1 << 16, leaveOpen: true) { NewLine = "\n" };
        _writer.WriteLine(up == UpAxis.Y ? "frame,time,x,z,heading" : "frame,time,x,y,heading");
    }

    public override ReadOnlySpan<double> Values => _inner.Values;

    public override double Time => _inner.Time;

    public override bool MoveNext()
    {
        if (!_inner.MoveNext())
        {
            return false;
        }

        Index = _inner.Index;
        RootMotionSample sample = _motion.Measure(_inner.Values);
        _writer.Write(Index.ToString(CultureInfo.InvariantCulture));
        foreach (double value in (ReadOnlySpan<double>)[_inner.Time, sample.First, sample.Second, sample.HeadingDegrees])
        {
            _writer.Write(',');
            _writer.Write(Number(value));
        }

        _writer.WriteLine();
        return true;
    }

    /// <summary>Finishes the table: flushed, and the file renamed into place.</summary>
    public void Commit()
    {
        _writer.Flush();
        _file?.Commit();
        _committed = true; // a StreamWriter that leaves its stream open flushes it again on every Dispose

    }

    protected override void Dispose(bool disposing)
    {
        if (disposing)
        {
            if (!_committed)
            {
                _writer.Dispose();
            }

            _file?.Dispose();
            _inner.Dispose();
        }
    }

    /// <summary>A number with the output's digits after the point; a value that rounds to zero has no minus sign.</summary>
    private string Number(double value)
    {
        string text = value.ToString("F" + _precision.ToString(CultureInfo.InvariantCulture), CultureInfo.InvariantCulture);
        return text.StartsWith('-') && text.AsSpan(1).IndexOfAnyExcept("0.") < 0 ? text[1..] : text;
    }
}
