using System.Diagnostics;
using System.Globalization;

namespace BvhAnimator.Cli;

/// <summary>
/// A progress line on standard error, redrawn in place, only when standard error is a terminal and
/// the work has taken more than half a second; never in pipes, files or CI logs.
/// </summary>
internal sealed class ProgressLine : IProgress<int>, IDisposable
{
    private readonly TextWriter _stderr;
    private readonly string _what;
    private readonly Stopwatch _clock = Stopwatch.StartNew();
    private readonly Lock _lock = new();
    private long _lastDrawn = -1;
    private int _total;
    private bool _shown;

    private ProgressLine(TextWriter stderr, string what)
    {
        _stderr = stderr;
        _what = BvhText.ForDisplay(what);
    }

    /// <summary>A progress line when <paramref name="stderr"/> is the console's and a terminal; otherwise null.</summary>
    public static ProgressLine? Create(TextWriter stderr, string what) =>
        ReferenceEquals(stderr, Console.Error) && !Console.IsErrorRedirected && Environment.GetEnvironmentVariable("CI") is null
            ? new ProgressLine(stderr, what)
            : null;

    public void SetTotal(int total) => _total = total;

    public void Report(int value)
    {
        long now = _clock.ElapsedMilliseconds;
        if (now < 500 || now - _lastDrawn < 200)
        {
            return;
        }

        lock (_lock)
        {
            _lastDrawn = now;
            string percent = _total > 0 ? string.Create(CultureInfo.InvariantCulture, $" ({100.0 * value / _total:0}%)") : "";
            _stderr.Write(string.Create(CultureInfo.InvariantCulture, $"\r{_what}: {value:N0}{(_total > 0 ? $" of {_total:N0}" : "")}{percent}   "));
            _shown = true;
        }
    }

    /// <summary>Erases the line, so that messages start on a clean line.</summary>
    public void Clear()
    {
        lock (_lock)
        {
            if (_shown)
            {
                _stderr.Write("\r\u001b[K");
                _shown = false;
            }
        }
    }

    public void Dispose() => Clear();
}
