using System.Diagnostics;
using System.Globalization;
using System.Text.Json;
using BvhAnimator.Cli;
using Xunit.Abstractions;

namespace BvhAnimator.Tests;

/// <summary>
/// Fuzzes the command line: random argument vectors made of the real commands and options, with valid
/// and hostile values, over small hostile files. Every run must end with exit code 0, 1 or 2, let no
/// exception escape, print no stack trace or exception name, and write a bounded output.
/// </summary>
/// <remarks>
/// Deterministic (fixed seed). 2,000 runs by default (<c>.ci/run</c> sets 20,000); <c>BVHANIMATOR_CLI_FUZZ_ITERATIONS</c> and
/// <c>BVHANIMATOR_CLI_FUZZ_SEED</c> change them. Runs go through <see cref="CliApp.Run"/> in-process
/// (as <see cref="CliRunner"/> does) with a standard output capped at 4 MiB (some 16 times the largest legitimate output here), so an endless write ends in a
/// "runaway output" failure. What the cap cannot stop in-process (an endless write into an <c>-o</c> file,
/// a 16 GB resampling buffer, a loop that writes nothing) is not generated here: files that declare
/// 2,147,483,647 frames and huge <c>--fps</c> values only go to standard output, and
/// <see cref="Run_UnboundedCombinations_EndWithBoundedOutput"/> runs those combinations as separate
/// processes under memory, file-size and time limits.
/// </remarks>
public sealed class CliFuzzTests(ITestOutputHelper output) : IDisposable
{
    private const long StdoutCap = 4L << 20;
    private const int StderrCap = 1 << 20;
    private const int ShownFailures = 20;

    /// <summary>Ten times what a run that rejects its input takes as a process on a loaded machine.</summary>
    private const int RunawayProcessSeconds = 10;

    /// <summary>Far above the slowest legitimate run (milliseconds); only an endless one takes this long.</summary>
    private static readonly TimeSpan s_runaway = TimeSpan.FromSeconds(30);

    private readonly CliFuzzInputs _files = new();

    public void Dispose() => _files.Dispose();

    [Fact]
    public void Run_RandomArgumentVectors_ExitCleanlyWithBoundedOutput()
    {
        int iterations = EnvInt("BVHANIMATOR_CLI_FUZZ_ITERATIONS", 2_000);
        int seed = EnvInt("BVHANIMATOR_CLI_FUZZ_SEED", 20261216);
        var generator = new CliFuzzArguments(_files, new Random(seed));
        var failures = new Dictionary<string, FuzzFailure>(StringComparer.Ordinal);
        var tally = new FuzzTally();
        string[] before = Directory.GetFiles(Environment.CurrentDirectory);
        Dictionary<string, (long, DateTime)> inputs = Snapshot();
        var clock = Stopwatch.StartNew();
        int runs = 0;
        while (runs < iterations)
        {
            string[] args = generator.Next(out byte[] stdin);
            string? converted = ConvertTarget(args);
            var run = Stopwatch.StartNew();
            (int code, string? failure, string stderr) = RunOnce(args, stdin);
            tally.Add(code, run.Elapsed.TotalSeconds, Show(args), code == (int)ExitCode.BadUsage ? Normalize(FirstLine(stderr)) : null);
            tally.AddOutputs(args, code);
            failure ??= LeftBehind() ?? (code == (int)ExitCode.Success ? Unreadable(converted, args) : null) ?? Unformatted(code, stderr) ?? InputChanged(inputs, args);
            if (failure is not null)
            {
                Record(failures, failure, args, stderr, runs);
            }

            runs++;
            if (failure?.StartsWith("still running", StringComparison.Ordinal) == true)
            {
                break; // the run cannot be stopped: what follows would share the machine with it
            }
        }

        string[] strays = [.. Directory.GetFiles(Environment.CurrentDirectory).Except(before, StringComparer.Ordinal)];
        Array.ForEach(strays, File.Delete);
        Assert.True(strays.Length == 0, $"the fuzz wrote outside its temp folder: {string.Join(", ", strays)}");
        output.WriteLine(string.Create(CultureInfo.InvariantCulture, $"{runs} runs (seed {seed}) in {clock.Elapsed.TotalSeconds:F1} s; {tally}"));
        output.WriteLine(string.Create(CultureInfo.InvariantCulture, $"{failures.Values.Sum(f => f.Count)} failed runs in {failures.Count} classes"));
        foreach (FuzzFailure f in failures.Values)
        {
            output.WriteLine(f.ToString());
        }

        Assert.True(
            failures.Count == 0,
            $"{failures.Count} classes of failing runs (seed {seed}; $FUZZ is the fuzz's temp folder, removed afterwards; "
            + "to replay a run, set BVHANIMATOR_CLI_FUZZ_SEED and BVHANIMATOR_CLI_FUZZ_ITERATIONS to its number + 1):\n\n"
            + string.Join("\n\n", failures.Values.Take(ShownFailures)));
    }

    [BashFact]
    public void Run_UnboundedCombinations_EndWithBoundedOutput()
    {
        string huge = Path.Combine(_files.HugeFolder, "zero-channels-huge-frames.bvh");
        string small = _files.SmallFile;
        string Out(string name) => Path.Combine(_files.OutFolder, name);
        string[][] combinations =
        [
            ["render", huge, "-o", Out("huge.svg")],
            ["render", huge, "-o", Out("huge.html")],
            ["positions", huge, "-f", "csv", "-o", Out("huge.csv")],
            ["matrices", huge, "-o", Out("huge-matrices.csv")],
            ["positions", _files.InFolder, _files.HugeFolder, "-o", _files.OutFolder],
            ["convert", huge, "--fps", "30", "-o", Out("huge-30.bvh")],
            ["convert", huge, "--scale", "2", "--axes", "unity", "--rotation-order", "XYZ", "-o", Out("huge-edit.bvh")],
            ["convert", small, "--fps", "1e308", "-o", Out("fps-1e308.bvh")],
            ["convert", small, "--fps", "1e9", "-o", Out("fps-1e9.bvh")],
            ["convert", _files.HugeDuration, "--fps", "30", "-o", Out("long-30.bvh")],
            ["positions", small, "--fps", "1e9", "-o", Out("fps-1e9.txt")],
        ];
        var failures = new List<string>();
        var clock = Stopwatch.StartNew();
        foreach (string[] args in combinations)
        {
            if (RunAsProcess(args) is string failure)
            {
                failures.Add(failure);
            }

            LeftBehind();
        }

        output.WriteLine(string.Create(CultureInfo.InvariantCulture, $"{combinations.Length} processes in {clock.Elapsed.TotalSeconds:F1} s; {failures.Count} failed"));
        failures.ForEach(output.WriteLine);
        Assert.True(failures.Count == 0, string.Join("\n\n", failures));
    }

    /// <summary>One in-process run; the failure, if any, in words.</summary>
    private static (int Code, string? Failure, string Stderr) RunOnce(string[] args, byte[] stdinBytes)
    {
        using var stdin = new MemoryStream(stdinBytes);
        using var stdout = new CappedStream(StdoutCap);
        using var stderr = new CappedWriter(StderrCap);
        Task<int> task = Task.Run(() => (int)CliApp.Run(args, stdin, stdout, stderr));
        try
        {
            if (!task.Wait(s_runaway))
            {
                return (-1, $"still running after {s_runaway.TotalSeconds:F0} s (a runaway run; the fuzz stopped here)", "");
            }
        }
        catch (AggregateException e) when (e.InnerException is not null)
        {
            Exception inner = e.InnerException;
            string escaped = stdout.Tripped || stderr.Tripped
                ? $"runaway output ({(stdout.Tripped ? "stdout" : "stderr")} past its cap), then {inner.GetType().Name} escaped"
                : $"{inner.GetType().FullName} escaped from {ThrownAt(inner)}: {FirstLine(inner.Message)}";
            return (-1, escaped, stderr.ToString());
        }

        int code = task.Result;
        string text = stderr.ToString();
        string? failure = stdout.Tripped || stderr.Tripped ? $"runaway output: more than the cap on {(stdout.Tripped ? "stdout (4 MiB)" : "stderr (1 Mi chars)")}, exit {code}"
            : code is not ((int)ExitCode.Success or (int)ExitCode.BadInput or (int)ExitCode.BadUsage) ? $"exit code {code}"
            : StackTraceIn(text) is string trace ? trace
            : null;
        return (code, failure, text);
    }

    /// <summary>One out-of-process run under limits: 4 GB of address space, 16 MiB per file, 10 s.</summary>
    private string? RunAsProcess(string[] args)
    {
        string quoted = string.Join(' ', args.Select(a => "'" + a.Replace("'", "'\\''", StringComparison.Ordinal) + "'"));
        string err = Path.Combine(_files.Root, "stderr.txt");
        string script = $$"""
            ulimit -v 4000000; ulimit -f 16384
            timeout -s KILL {{RunawayProcessSeconds}} $CLI {{quoted}} < /dev/null 2> '{{err}}' | head -c {{StdoutCap + 1}} | wc -c
            echo "exit ${PIPESTATUS[0]}"
            """;
        (int _, string stdout, string _) = CliProcess.Bash(script);
        string[] lines = stdout.Split('\n', StringSplitOptions.RemoveEmptyEntries | StringSplitOptions.TrimEntries);
        long bytes = long.Parse(lines[0], CultureInfo.InvariantCulture);
        int code = int.Parse(lines[^1]["exit ".Length..], CultureInfo.InvariantCulture);
        string stderr = File.Exists(err) ? File.ReadAllText(err) : "";
        string? failure = code == 137 ? $"still running after {RunawayProcessSeconds} s (killed)"
            : code == 153 ? "runaway output: an output file past 16 MiB (killed by SIGXFSZ)"
            : bytes > StdoutCap ? "runaway output: more than 4 MiB on stdout"
            : code is not ((int)ExitCode.Success or (int)ExitCode.BadInput or (int)ExitCode.BadUsage) ? $"exit code {code}"
            : StackTraceIn(stderr);
        return failure is null ? null : $"{failure}\n  argv: {Show(args)}\n  stderr: {Excerpt(stderr)}";
    }

    /// <summary>The method that threw, so that one defect reached by many argument vectors counts once.</summary>
    private static string ThrownAt(Exception e) =>
        new StackTrace(e).GetFrames().Select(f => f.GetMethod()).FirstOrDefault(m => m?.DeclaringType?.Namespace?.StartsWith("BvhAnimator", StringComparison.Ordinal) == true) is { } method
            ? $"{method.DeclaringType!.FullName}.{method.Name}"
            : "outside BvhAnimator";

    private static string? StackTraceIn(string stderr) =>
        stderr.Split('\n').FirstOrDefault(l => l.StartsWith("   at ", StringComparison.Ordinal)) is string at ? $"a stack trace on stderr ({at.Trim()})"
        : stderr.Contains("Exception", StringComparison.Ordinal) ? "an exception type named on stderr"
        : stderr.Contains("(Parameter '", StringComparison.Ordinal) || stderr.Contains("JsonSerializer", StringComparison.Ordinal) || stderr.Contains("microsoft.com", StringComparison.Ordinal) ? ".NET's own text on stderr"
        : null;

    /// <summary>The file a convert run will write (the last <c>-o</c>), removed first so that only this run can make it.</summary>
    private string? ConvertTarget(string[] args)
    {
        string? target = null;
        for (int i = 1; args.Length > 0 && args[0] == "convert" && i < args.Length; i++)
        {
            target = args[i - 1] is "-o" or "--output" ? args[i] : args[i].StartsWith("--output=", StringComparison.Ordinal) ? args[i]["--output=".Length..] : target;
        }

        if (target is null || !target.StartsWith(_files.OutFolder, StringComparison.Ordinal))
        {
            return null; // standard output, a device, or a path that is no file: nothing to read back
        }

        foreach (string file in (string[])[target, Path.ChangeExtension(target, ".bin")]) // a glTF's side buffer must be this run's too
        {
            if (File.Exists(file))
            {
                File.Delete(file);
            }
        }

        return target;
    }

    /// <summary>What a successful convert wrote must read back: <c>info OUT</c> exits 0; a glTF loads, its <c>.bin</c> too.</summary>
    private static string? Unreadable(string? converted, string[] args)
    {
        if (converted is null || !File.Exists(converted))
        {
            return null;
        }

        if (IsGltf(converted, args))
        {
            try
            {
                GltfTestReader.Load(converted);
                return null;
            }
            catch (Exception e) when (e is IOException or JsonException or InvalidOperationException or KeyNotFoundException or FormatException or ArgumentException)
            {
                return $"convert wrote a glTF that does not load ({e.GetType().Name}: {FirstLine(e.Message)})";
            }
        }

        CliResult info = CliRunner.Run("info", converted);
        return info.ExitCode == (int)ExitCode.Success ? null : $"convert wrote a file that does not read back (info: exit {info.ExitCode})";
    }

    /// <summary>Whether convert wrote glTF: --format glb or gltf (the last one given), else the output's extension.</summary>
    private static bool IsGltf(string output, string[] args)
    {
        string? format = null;
        for (int i = 0; i < args.Length; i++)
        {
            format = args[i] is "--format" or "-f" && i + 1 < args.Length ? args[i + 1].ToLowerInvariant()
                : args[i].StartsWith("--format=", StringComparison.Ordinal) ? args[i]["--format=".Length..].ToLowerInvariant()
                : format;
        }

        return format is "glb" or "gltf" || (format is null && Path.GetExtension(output).ToLowerInvariant() is ".glb" or ".gltf");
    }

    /// <summary>A refusal (exit 1 or 2) says why in the documented form: a line with <c>file: error: ...</c> or <c>file(line,col): error: ...</c>.</summary>
    private static string? Unformatted(int code, string stderr) =>
        code is (int)ExitCode.BadInput or (int)ExitCode.BadUsage
        && !stderr.Split('\n').Any(l => System.Text.RegularExpressions.Regex.IsMatch(l, @"^.+?(\([0-9]+,[0-9]+\))?: error: \S"))
            ? $"exit {code} without a 'file: error: ...' line"
            : null;

    /// <summary>The fuzz's inputs, by length and time of last write, to tell whether a run replaced one.</summary>
    private Dictionary<string, (long, DateTime)> Snapshot() =>
        Directory.EnumerateFiles(_files.InFolder).ToDictionary(f => f, f => (new FileInfo(f).Length, File.GetLastWriteTimeUtc(f)), StringComparer.Ordinal);

    /// <summary>An input a run with an output option (--report, -o, --bin) wrote over: the output rule failed.</summary>
    private string? InputChanged(Dictionary<string, (long, DateTime)> inputs, string[] args)
    {
        if (args.Contains("--bin") && File.Exists("/dev/null.bin"))
        {
            File.Delete("/dev/null.bin");
            return "--bin wrote /dev/null.bin beside a device";
        }

        if (!args.Any(a => a.StartsWith("--report", StringComparison.Ordinal) || a.StartsWith("--bin", StringComparison.Ordinal) || a.StartsWith("-o", StringComparison.Ordinal) || a.StartsWith("--output", StringComparison.Ordinal)))
        {
            return null;
        }

        Dictionary<string, (long, DateTime)> now = Snapshot();
        string? changed = inputs.Keys.Concat(now.Keys).Distinct().FirstOrDefault(f => !inputs.TryGetValue(f, out (long, DateTime) a) || !now.TryGetValue(f, out (long, DateTime) b) || a != b);
        if (changed is null)
        {
            return null;
        }

        // Put the inputs back as they were found, so that one failure does not become every later run's.
        _files.Restore();
        foreach (string stray in now.Keys.Except(inputs.Keys))
        {
            File.Delete(stray);
        }

        inputs.Clear();
        foreach ((string file, (long, DateTime) state) in Snapshot())
        {
            inputs[file] = state;
        }

        return $"an input was replaced, created or removed in the input folder ({Path.GetFileName(changed)})";
    }

    /// <summary>A temporary file an interrupted or failed run left in the output folder; removed.</summary>
    private string? LeftBehind()
    {
        string[] temps = [.. Directory.EnumerateFiles(_files.OutFolder, ".*.tmp")];
        foreach (string temp in temps)
        {
            File.Delete(temp);
        }

        return temps.Length == 0 ? null : $"a temporary file left in the output folder ({Path.GetFileName(temps[0])[..Math.Min(20, Path.GetFileName(temps[0]).Length)]}...)";
    }

    private void Record(Dictionary<string, FuzzFailure> failures, string failure, string[] args, string stderr, int index)
    {
        string command = args.Length > 0 && args[0] is "info" or "positions" or "sample" or "matrices" or "convert" or "render" or "help" ? args[0] : "positions";
        string huge = string.Join(',', args.Where(_files.Huge.Contains).Select(Path.GetFileName).Distinct().Order(StringComparer.Ordinal));
        string fps = args.Any(a => a.StartsWith("--fps", StringComparison.Ordinal)) ? "--fps" : "";
        string key = failure.Contains(" escaped from ", StringComparison.Ordinal) ? failure[..failure.IndexOf(':', StringComparison.Ordinal)]
            : failure.StartsWith("runaway", StringComparison.Ordinal) ? $"{command} | {failure} | {huge} | {fps}"
            : $"{command} | {failure} | {Normalize(FirstLine(stderr))}";
        if (failures.TryGetValue(key, out FuzzFailure? known))
        {
            known.Count++;
            return;
        }

        failures[key] = new FuzzFailure(failure, index, Show(args), Excerpt(stderr));
    }

    /// <summary>A stderr line with its variable parts (paths, numbers, quoted values) blurred, to group failures.</summary>
    private string Normalize(string line)
    {
        string text = line.Replace(_files.Root, "$FUZZ", StringComparison.Ordinal);
        text = System.Text.RegularExpressions.Regex.Replace(text, @"'[^']*'", "'…'");
        text = System.Text.RegularExpressions.Regex.Replace(text, @"\$FUZZ\S*", "$FUZZ/…");
        return System.Text.RegularExpressions.Regex.Replace(text, @"[0-9]+", "#");
    }

    private string Show(string[] args) =>
        string.Join(' ', args.Select(a => a.Length == 0 ? "''" : a.Any(c => char.IsWhiteSpace(c) || char.IsControl(c) || c == '\'') ? $"'{Escape(a)}'" : a))
            .Replace(_files.Root, "$FUZZ", StringComparison.Ordinal);

    private static string Escape(string text) =>
        string.Concat(text.Select(c => char.IsControl(c) ? $"\\x{(int)c:x2}" : c == '\'' ? "'\\''" : c.ToString()));

    private string Excerpt(string stderr)
    {
        string[] lines = stderr.Replace(_files.Root, "$FUZZ", StringComparison.Ordinal).Split('\n').Take(4).Select(l => Escape(l.TrimEnd('\r'))).ToArray();
        return string.Join("\n          ", lines).TrimEnd();
    }

    private static string FirstLine(string text)
    {
        int end = text.IndexOf('\n', StringComparison.Ordinal);
        return end < 0 ? text : text[..end].TrimEnd('\r');
    }

    private static int EnvInt(string name, int fallback) =>
        int.TryParse(Environment.GetEnvironmentVariable(name), NumberStyles.None, CultureInfo.InvariantCulture, out int value) ? value : fallback;

    /// <summary>Exit codes, the most frequent usage errors and the slowest run, for the summary.</summary>
    private sealed class FuzzTally
    {
        private readonly SortedDictionary<int, int> _exitCodes = [];
        private readonly Dictionary<string, int> _usageErrors = new(StringComparer.Ordinal);
        private readonly SortedDictionary<int, int> _reports = [];
        private readonly SortedDictionary<int, int> _bins = [];
        private double _slowest;
        private string _slowestArgs = "";

        /// <summary>Counts the runs that draw --report or --bin, by exit code, to show the output rule is exercised.</summary>
        public void AddOutputs(string[] args, int code)
        {
            if (args.Any(a => a.StartsWith("--report", StringComparison.Ordinal)))
            {
                _reports[code] = _reports.GetValueOrDefault(code) + 1;
            }

            if (args.Contains("--bin"))
            {
                _bins[code] = _bins.GetValueOrDefault(code) + 1;
            }
        }

        public void Add(int code, double seconds, string args, string? usageError)
        {
            _exitCodes[code] = _exitCodes.GetValueOrDefault(code) + 1;
            if (usageError is not null)
            {
                _usageErrors[usageError] = _usageErrors.GetValueOrDefault(usageError) + 1;
            }

            if (seconds > _slowest)
            {
                (_slowest, _slowestArgs) = (seconds, args);
            }
        }

        public override string ToString() => string.Create(
            CultureInfo.InvariantCulture,
            $"{string.Join(", ", _exitCodes.Select(p => $"exit {p.Key}: {p.Value}"))} (-1: an exception escaped or the run never ended)\n"
            + $"with --report: {string.Join(", ", _reports.Select(p => $"exit {p.Key}: {p.Value}"))}; with --bin: {string.Join(", ", _bins.Select(p => $"exit {p.Key}: {p.Value}"))}\n"
            + $"slowest run {_slowest * 1000:F0} ms: {_slowestArgs}\n"
            + $"most frequent usage errors: {string.Join("; ", _usageErrors.OrderByDescending(p => p.Value).Take(6).Select(p => $"{p.Value}x {p.Key}"))}");
    }

    /// <summary>One class of failure: the first run that showed it, and how many did.</summary>
    private sealed class FuzzFailure(string what, int index, string args, string stderr)
    {
        public int Count { get; set; } = 1;

        public override string ToString() =>
            string.Create(CultureInfo.InvariantCulture, $"{what} ({Count} run{(Count == 1 ? "" : "s")}; first at run {index})\n  argv: {args}\n  stderr: {stderr}");
    }
}
