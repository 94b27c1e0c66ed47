using System.Globalization;
using BvhAnimator;
using BvhAnimator.Benchmarks;

using static BvhAnimator.Benchmarks.Report;

if (args.Length == 1 && args[0] == "--empty")
{
    return 0; // the start-up baseline: an empty console app
}

CultureInfo.DefaultThreadCurrentCulture = CultureInfo.CurrentCulture = CultureInfo.InvariantCulture;
if (args.Contains("--help") || args.Contains("-h"))
{
    Console.WriteLine(Options.Usage);
    return 0;
}

try
{
    return new Benchmark(Options.Parse(args)).Run();
}
catch (ArgumentException e)
{
    Console.Error.WriteLine($"usage error: {e.Message}\n{Options.Usage}");
    return 2;
}
catch (Exception e) when (e is IOException or InvalidDataException or InvalidOperationException or BvhFormatException)
{
    Console.Error.WriteLine($"error: {e.Message}");
    return 1;
}

namespace BvhAnimator.Benchmarks
{
    /// <summary>Command-line options.</summary>
    internal sealed class Options
    {
        public const string Usage = """
            usage: dotnet run -c Release --project src/BvhAnimator.Benchmarks -- [options]
              --source PATH     BVH whose MOTION lines are repeated (default data/bvh/threejs_pirouette.bvh)
              --frames LIST     input sizes (default 1000,10000,100000)
              --runs N          runs per measurement, median reported (default 5; 3 for 100,000+ frames)
              --work DIR        inputs and outputs (default a folder under the temp folder)
              --report FILE     also write the Markdown report to FILE
              --cli PATH        BvhAnimator.Cli.dll to use instead of building it
              --native PATH     a built native_reference binary instead of building it with rustc
            """;

        public string Source { get; private set; } = "data/bvh/threejs_pirouette.bvh";

        public int[] Frames { get; private set; } = [1000, 10000, 100000];

        public int? Runs { get; private set; }

        public string Work { get; private set; } = Path.Combine(Path.GetTempPath(), "bvhanimator-bench");

        public string? ReportPath { get; private set; }

        public string? Cli { get; private set; }

        public string? Native { get; private set; }

        public static Options Parse(string[] args)
        {
            Options options = new();
            for (int i = 0; i < args.Length; i++)
            {
                string Value() => i + 1 < args.Length ? args[++i] : throw new ArgumentException($"{args[i]} needs a value");
                switch (args[i])
                {
                    case "--source": options.Source = Value(); break;
                    case "--frames": options.Frames = [.. Value().Split(',').Select(PositiveInt)]; break;
                    case "--runs": options.Runs = PositiveInt(Value()); break;
                    case "--work": options.Work = Value(); break;
                    case "--report": options.ReportPath = Value(); break;
                    case "--cli": options.Cli = Value(); break;
                    case "--native": options.Native = Value(); break;
                    default: throw new ArgumentException($"unknown option '{args[i]}'");
                }
            }

            return options;
        }

        private static int PositiveInt(string text) =>
            int.TryParse(text.Replace("_", ""), NumberStyles.None, CultureInfo.InvariantCulture, out int n) && n > 0
                ? n : throw new ArgumentException($"'{text}' is not a positive integer");
    }

    /// <summary>Runs every measurement and prints the report.</summary>
    internal sealed class Benchmark(Options options)
    {
        private static readonly (string Name, string[] Extra)[] s_cliVariants =
        [
            ("CLI csv long", []),
            ("CLI csv wide", ["--layout", "wide"]),
            ("CLI csv wide --threads 1", ["--layout", "wide", "--threads", "1"]),
        ];

        private readonly List<Row> _rows = [];

        public int Run()
        {
            string root = FindRepositoryRoot();
            string source = File.Exists(options.Source) ? Path.GetFullPath(options.Source) : Path.GetFullPath(Path.Combine(root, options.Source));
            string work = Path.GetFullPath(options.Work);
            Directory.CreateDirectory(work);
            List<(int Frames, string Path, long Bytes)> inputs = MakeInputs(source, work);

            string cli = options.Cli is null ? BuildCli(root) : Path.GetFullPath(options.Cli);
            string? native = NativeReference.Locate(options.Native, root, work, out string nativeReason);
            Progress(native is null ? $"native reference skipped: {nativeReason}" : $"native reference: {native}");
            int nodes = InProcessBenchmarks.NodeCount(inputs[0].Path);
            Progress("warming up the in-process passes");
            InProcessBenchmarks.WarmUp(inputs[0].Path, inputs[0].Frames);

            MeasureThroughput(inputs, work, cli, native, nodes);
            string startup = MeasureStartup(source, work, cli);
            WriteReport(source, work, cli, native, nativeReason, nodes, startup);
            return 0;
        }

        private List<(int Frames, string Path, long Bytes)> MakeInputs(string source, string work)
        {
            InputGenerator generator = new(source);
            List<(int Frames, string Path, long Bytes)> inputs = [];
            foreach (int frames in options.Frames.Distinct().Order())
            {
                string path = generator.Make(work, frames, out bool reused);
                inputs.Add((frames, path, new FileInfo(path).Length));
                Progress($"input: {path} ({inputs[^1].Bytes:N0} bytes, {(reused ? "reused" : "written")})");
            }

            return inputs;
        }

        private void MeasureThroughput(List<(int Frames, string Path, long Bytes)> inputs, string work, string cli, string? native, int nodes)
        {
            foreach ((int frames, string path, long bytes) in inputs)
            {
                int runs = options.Runs ?? (frames >= 100_000 ? 3 : 5);
                double? nativeCsv = null, nativeParse = null, nativeFk = null;
                List<Row> nativeRows = [];
                if (native is not null)
                {
                    string output = Path.Combine(work, "native.csv");
                    nativeCsv = AddProcessRow(nativeRows, "native csv --stream fixed5 (wide)", frames, bytes, nodes, runs, native, NativeReference.CsvArguments(path, output), output, null);
                    nativeParse = AddProcessRow(nativeRows, "native parse", frames, bytes, 0, runs, native, ["parse", path], null, null);
                    nativeFk = AddProcessRow(nativeRows, "native fk", frames, bytes, nodes, runs, native, ["fk", path], null, null);
                }

                double parse = InProcessBenchmarks.Measure(path, kinematics: false, runs, frames);
                Add(new Row("parse (in-process, 1 thread)", frames, bytes, parse) { NativeSeconds = nativeParse });
                double kinematics = InProcessBenchmarks.Measure(path, kinematics: true, runs, frames);
                Add(new Row("parse + FK (in-process, 1 thread)", frames, bytes, kinematics) { Nodes = nodes, NativeSeconds = nativeFk });
                foreach ((string name, string[] extra) in s_cliVariants)
                {
                    string output = Path.Combine(work, "cli.csv");
                    AddProcessRow(_rows, name, frames, bytes, nodes, runs, "dotnet", [cli, path, "--format", "csv", "--precision", "5", .. extra, "-o", output], output, nativeCsv);
                }

                nativeRows.ForEach(Add);
            }
        }

        /// <summary>Start-up: the CLI on a course-sized input (1,000 frames, whatever --frames says) against an empty console app.</summary>
        private string MeasureStartup(string source, string work, string cli)
        {
            const int startFrames = 1000;
            string startInput = new InputGenerator(source).Make(work, startFrames, out _);
            int startRuns = options.Runs ?? 5;
            string startOutput = Path.Combine(work, "startup.csv");
            string[] startArguments = [cli, startInput, "-f", "csv", "-o", startOutput];
            string[] emptyArguments = [Path.Combine(AppContext.BaseDirectory, "BvhAnimator.Benchmarks.dll"), "--empty"];
            ProcessRunner.Run("dotnet", startArguments); // warm-up: disk cache
            ProcessRunner.Run("dotnet", emptyArguments);
            double? cliStart = AddProcessRow(_rows, "start-up: CLI -f csv -o FILE", startFrames, 0, 0, startRuns, "dotnet", startArguments, startOutput, null);
            double? emptyStart = AddProcessRow(_rows, "start-up: empty console app", 0, 0, 0, startRuns, "dotnet", emptyArguments, null, null);
            string startup = cliStart is double c && emptyStart is double e
                ? Inv($"Start-up ({startFrames:N0}-frame file, median of {startRuns}): CLI {c * 1000:F0} ms, empty console app {e * 1000:F0} ms, difference {(c - e) * 1000:F0} ms.")
                : "Start-up: n/a (a run failed).";
            Progress(startup);
            return startup;
        }

        private void WriteReport(string source, string work, string cli, string? native, string nativeReason, int nodes, string startup)
        {
            string report = Render(_rows,
            [
                Machine(),
                Inv($"Source: {source} ({nodes} positions per frame); inputs in {work}"),
                options.Runs is int r ? Inv($"Runs: median of {r}") : "Runs: median of 5 (3 for 100,000 frames and more)",
                Inv($"CLI: {cli}"),
                native is null ? Inv($"Native reference: skipped ({nativeReason})") : Inv($"Native reference: {native}"),
                Inv($"Date: {DateTime.UtcNow:yyyy-MM-dd HH:mm} UTC"),
            ],
            [
                startup,
                "MB = 10^6 bytes, MiB = 2^20 bytes. In MB/s: input bytes / median s; Out MB/s: output bytes / median s; joint-frames: positions per frame x frames.",
                "parse and parse + FK: in-process, single thread, BvhReader.ReadFrame into one reused buffer (+ ForwardKinematics.ComputePositions into one reused array), after a warm-up. CLI and native rows: whole child process, wall time from start until its exit is observed (runtime start-up included).",
                "Peak MiB: the child's VmHWM from /proc/PID/status, polled every 5 ms, the largest over the runs.",
                "ours/native: CLI rows against native `csv --stream --fmt fixed5`, which writes one row per frame (the wide layout is like-for-like; long writes one row per joint and frame); parse against native `parse` and parse + FK against native `fk` (in-process against whole process).",
            ]);
            Console.Write(report);
            if (options.ReportPath is not null)
            {
                File.WriteAllText(options.ReportPath, report);
                Progress($"report written to {Path.GetFullPath(options.ReportPath)}");
            }
        }

        private static string FindRepositoryRoot()
        {
            foreach (string start in new[] { Directory.GetCurrentDirectory(), AppContext.BaseDirectory })
            {
                for (DirectoryInfo? folder = new(start); folder is not null; folder = folder.Parent)
                {
                    if (File.Exists(Path.Combine(folder.FullName, "BvhAnimator.sln")))
                    {
                        return folder.FullName;
                    }
                }
            }

            throw new InvalidOperationException("BvhAnimator.sln not found above the current folder or the benchmark");
        }

        private static string BuildCli(string root)
        {
            Progress("building src/BvhAnimator.Cli (Release)");
            ProcessResult build = ProcessRunner.Run("dotnet", ["build", "src/BvhAnimator.Cli", "-c", "Release", "-target:Build", "-getProperty:TargetPath"], root);
            string[] lines = build.StandardOutput.Split('\n', StringSplitOptions.RemoveEmptyEntries | StringSplitOptions.TrimEntries);
            if (build.ExitCode != 0 || lines.Length == 0 || !File.Exists(lines[^1]))
            {
                throw new InvalidOperationException($"building the CLI failed (exit {build.ExitCode}); pass --cli PATH or retry:\n{build.StandardOutput}{build.StandardError}");
            }

            return lines[^1];
        }

        /// <summary>Measures a child process and adds its row; the median seconds, or null when it failed.</summary>
        private static double? AddProcessRow(List<Row> rows, string name, int frames, long bytes, int nodes, int runs, string file, string[] arguments, string? output, double? nativeSeconds)
        {
            ProcessResult result = ProcessRunner.RunMedian(runs, file, arguments);
            Row row = new(name, frames, bytes, result.ExitCode == 0 ? result.Seconds : null)
            {
                Nodes = nodes,
                PeakBytes = result.PeakBytes,
                OutputBytes = output is not null && File.Exists(output) ? new FileInfo(output).Length : null,
                NativeSeconds = nativeSeconds,
                Note = result.ExitCode == 0 ? null : Inv($"exit code {result.ExitCode}: {result.FirstErrorLine}"),
            };
            if (output is not null)
            {
                File.Delete(output);
            }

            rows.Add(row);
            Progress(Describe(row));
            return row.Seconds;
        }

        private static string Describe(Row row)
        {
            string what = row.Frames > 0 ? Inv($"{row.Frames:N0} frames, {row.Measurement}") : row.Measurement;
            return row.Seconds is double s
                ? Inv($"{what}: {s:F3} s") + (row.InputBytes > 0 ? Inv($", {row.InputBytes / 1e6 / s:F1} MB/s in") : "")
                    + (row.PeakBytes is long p and > 0 ? Inv($", peak {p / 1048576.0:F1} MiB") : "")
                : Inv($"{what}: n/a ({row.Note})");
        }

        private void Add(Row row)
        {
            _rows.Add(row);
            if (row.PeakBytes is null)
            {
                Progress(Describe(row));
            }
        }
    }
}
