using System.Diagnostics;
using System.Globalization;
using System.Runtime.Versioning;
using System.Security.Cryptography;
using System.Text;
using Xunit.Abstractions;

namespace BvhAnimator.Tests;

/// <summary>
/// Tree draws: random folder trees with links that loop (<c>l -&gt; .</c>, <c>up -&gt; ..</c>), links to
/// folders and files, dangling links, FIFOs and unreadable folders (the CLI runs as user 65534 when the tests
/// run as root), good and broken <c>.bvh</c> files; the CLI runs on them as a child process under a timeout
/// with <c>-r</c>, <c>-o</c> outside the tree, inside it or equal to it, <c>--shard</c> and <c>--report</c>.
/// Each run must end, exit 0, 1 or 2, print no stack trace, write nothing but its outputs and report (never
/// into the input tree except under <c>-o</c>), change no input, leave no temporary file, write at most one
/// output per <c>.bvh</c> entry of the tree, and exit 2 for <c>-o</c> equal to the input folder. A rerun with
/// <c>-o</c> inside the tree must write the same files again.
/// </summary>
/// <remarks>
/// Deterministic: <c>BVHANIMATOR_CLI_TREE_FUZZ_SEED</c> (default 19) and <c>BVHANIMATOR_CLI_TREE_FUZZ_ITERATIONS</c>
/// (draws, default 4; <c>.ci/run</c> sets 12) say which; <c>BVHANIMATOR_CLI_TREE_FUZZ_JOBS</c> runs that many batches at once
/// (default 1); <c>BVHANIMATOR_CLI</c> names a native executable to run instead of <c>dotnet BvhAnimator.Cli.dll</c>
/// (a Native AOT build starts in milliseconds). Each bash process runs a batch of 100 draws' runs.
/// </remarks>
[UnsupportedOSPlatform("windows")]
public sealed class CliTreeFuzzTests(ITestOutputHelper output) : IDisposable
{
    private const int BatchSize = 100;
    private const string Broken = "HIERARCHY\nROOT\n";
    private static readonly string[] s_good = [TestPaths.DataFile("dme_cmu_rest_1frame.bvh"), TestPaths.DataFile("opencollar_foot-top.bvh")];
    private static readonly string[] s_folderNames = ["a", "b", "Deep", "sub dir", "z"];
    private static readonly string[] s_linkNames = ["0link", "l", "m", "up", "zz"];

    private readonly string _dir = Directory.CreateTempSubdirectory("bvhanimator-treefuzz-").FullName;

    public void Dispose()
    {
        CliProcess.Bash($"chmod -R u+rwx '{_dir}'");
        Directory.Delete(_dir, recursive: true);
    }

    [BashFact]
    public void Run_RandomTrees_EndCleanlyAndWriteOnlyTheirOutputs()
    {
        int seed = EnvInt("BVHANIMATOR_CLI_TREE_FUZZ_SEED", 19);
        int draws = EnvInt("BVHANIMATOR_CLI_TREE_FUZZ_ITERATIONS", 4);
        int jobs = Math.Max(1, EnvInt("BVHANIMATOR_CLI_TREE_FUZZ_JOBS", 1));
        File.SetUnixFileMode(_dir, (UnixFileMode)0b111_101_101);
        string cli = Cli();
        var failures = new List<string>();
        int runs = 0;
        var clock = Stopwatch.StartNew();
        int batches = (draws + BatchSize - 1) / BatchSize;
        Parallel.For(0, batches, new ParallelOptions { MaxDegreeOfParallelism = jobs }, b =>
        {
            int first = b * BatchSize;
            Draw[] batch = [.. Enumerable.Range(first, Math.Min(BatchSize, draws - first)).Select(i => Draw.Make(seed, i, Path.Combine(_dir, $"d{i}")))];
            (List<string> found, int count) = RunBatch(batch, cli, Path.Combine(_dir, $"batch{b}.sh"));
            lock (failures)
            {
                failures.AddRange(found);
                runs += count;
            }
        });

        output.WriteLine(string.Create(CultureInfo.InvariantCulture, $"{draws} tree draws, {runs} CLI runs in {clock.Elapsed.TotalSeconds:F1} s (seed {seed}, {jobs} job(s), CLI: {cli})"));
        Assert.True(failures.Count == 0, $"{failures.Count} of {draws} draws failed (to replay one, set BVHANIMATOR_CLI_TREE_FUZZ_SEED={seed} and "
            + $"BVHANIMATOR_CLI_TREE_FUZZ_ITERATIONS to its number + 1):\n\n{string.Join("\n\n", failures.Take(10))}");
    }

    /// <summary>The command that runs the CLI: as user 65534 from a copy it may read when the tests run as root (so that mode 000 means something).</summary>
    private string Cli()
    {
        string? native = Environment.GetEnvironmentVariable("BVHANIMATOR_CLI");
        if (string.IsNullOrEmpty(native))
        {
            return ProcessSupport.WhyNoOtherUser is null ? ProcessSupport.UnprivilegedCli(_dir) : "$CLI";
        }

        if (ProcessSupport.WhyNoOtherUser is not null || !CliProcess.IsRoot)
        {
            return $"'{native}'";
        }

        string app = Directory.CreateDirectory(Path.Combine(_dir, "native")).FullName;
        string copy = Path.Combine(app, Path.GetFileName(native));
        File.Copy(native, copy);
        File.SetUnixFileMode(app, (UnixFileMode)0b111_101_101);
        File.SetUnixFileMode(copy, (UnixFileMode)0b111_101_101);
        return $"setpriv --reuid=65534 --regid=65534 --clear-groups '{copy}'"; // no env: the batch script sets HOME
    }

    private static (List<string> Failures, int Runs) RunBatch(Draw[] batch, string cli, string scriptPath)
    {
        var script = new StringBuilder("set -u\nexport HOME=/tmp\n");
        var before = new Dictionary<string, string>[batch.Length];
        for (int i = 0; i < batch.Length; i++)
        {
            Draw d = batch[i];
            d.Build();
            before[i] = Snapshot(d.Root);
            foreach (string fifo in d.Fifos)
            {
                before[i][Path.GetRelativePath(d.Root, fifo)] = "fifo";
            }

            script.Append(d.Script(cli));
        }

        File.WriteAllText(scriptPath, script.ToString());
        (int code, _, string stderr) = CliProcess.Bash($"bash '{scriptPath}'");
        var failures = new List<string>();
        if (code != 0)
        {
            failures.Add($"the batch script failed (exit {code}): {stderr}");
        }

        int runs = 0;
        for (int i = 0; i < batch.Length; i++)
        {
            runs += batch[i].Runs;
            if (batch[i].Check(before[i]) is string failure)
            {
                failures.Add(failure);
            }

            Directory.Delete(batch[i].Root, recursive: true); // the script gave the unreadable folders their rights back
        }

        return (failures, runs);
    }

    /// <summary>Every entry below <paramref name="root"/>, links not followed: a folder, a link (its target), a FIFO, or a file (its length and hash).</summary>
    private static Dictionary<string, string> Snapshot(string root)
    {
        var entries = new Dictionary<string, string>(StringComparer.Ordinal);
        var pending = new Stack<string>([root]);
        while (pending.TryPop(out string? folder))
        {
            foreach (string path in Directory.EnumerateFileSystemEntries(folder, "*", new EnumerationOptions { AttributesToSkip = 0, IgnoreInaccessible = true }))
            {
                var info = new FileInfo(path);
                string relative = Path.GetRelativePath(root, path);
                if (info.LinkTarget is string target)
                {
                    entries[relative] = "link " + target;
                }
                else if (Directory.Exists(path))
                {
                    entries[relative] = "folder";
                    pending.Push(path);
                }
                else if (info.Length == 0 && !File.Exists(path))
                {
                    entries[relative] = "other";
                }
                else
                {
                    entries[relative] = IsFifo(path) ? "fifo" : $"file {info.Length} {Convert.ToHexString(SHA256.HashData(File.ReadAllBytes(path)))}";
                }
            }
        }

        return entries;
    }

    private static bool IsFifo(string path) =>
        BvhAnimator.Internal.UnixNative.Statx(path, out _) is { Exists: true } s && (s.Mode & 0xF000) == 0x1000;

    private static int EnvInt(string name, int fallback) =>
        int.TryParse(Environment.GetEnvironmentVariable(name), NumberStyles.None, CultureInfo.InvariantCulture, out int value) ? value : fallback;

    /// <summary>One draw: a tree under <see cref="Root"/>/in, and one or two runs of the CLI on it.</summary>
    private sealed class Draw
    {
        private readonly Random _random;
        private readonly List<(string Path, string Target)> _links = [];
        private readonly List<(string Path, byte[]? Content)> _files = [];
        private readonly List<string> _folders = [];

        private Draw(int seed, int index, string root)
        {
            Index = index;
            Root = root;
            _random = new Random(unchecked((seed * 1_000_003) + index));
        }

        public int Index { get; }

        public string Root { get; }

        public List<string> Fifos { get; } = [];

        public List<string> Unreadable { get; } = [];

        public int Runs => Rerun ? 2 : 1;

        private string In => Path.Combine(Root, "in");

        /// <summary>-o, relative to <see cref="Root"/>.</summary>
        private string OutputArg { get; set; } = "out";

        private string? ReportArg { get; set; }

        private string[] Arguments { get; set; } = [];

        private bool Rerun { get; set; }

        private bool OutputIsInput => OutputArg is "in" or "in/";

        private int BvhEntries => _files.Count + _links.Count(l => l.Target.EndsWith(".bvh", StringComparison.Ordinal)) + Fifos.Count;

        public static Draw Make(int seed, int index, string root)
        {
            var d = new Draw(seed, index, root);
            d.Plan();
            return d;
        }

        private void Plan()
        {
            _folders.Add("in");
            int folders = _random.Next(0, 5);
            for (int i = 0; i < folders; i++)
            {
                string parent = _folders[_random.Next(_folders.Count)];
                string name = Path.Combine(parent, s_folderNames[_random.Next(s_folderNames.Length)]);
                if (!_folders.Contains(name))
                {
                    _folders.Add(name);
                }
            }

            int files = _random.Next(0, 6);
            for (int i = 0; i < files; i++)
            {
                string folder = _folders[_random.Next(_folders.Count)];
                string name = Path.Combine(folder, $"take{i}.bvh");
                byte[]? content = _random.Next(4) == 0 ? Encoding.UTF8.GetBytes(Broken) : null;
                _files.Add((name, content));
            }

            int links = _random.Next(0, 4);
            for (int i = 0; i < links; i++)
            {
                string folder = _folders[_random.Next(_folders.Count)];
                string target = _random.Next(5) switch
                {
                    0 => ".",
                    1 => "..",
                    2 => Path.GetRelativePath(folder, _folders[_random.Next(_folders.Count)]),
                    3 when _files.Count > 0 => Path.GetRelativePath(folder, _files[_random.Next(_files.Count)].Path),
                    _ => "nowhere.bvh",
                };
                string name = target.EndsWith(".bvh", StringComparison.Ordinal) ? $"link{i}.bvh" : s_linkNames[_random.Next(s_linkNames.Length)];
                string path = Path.Combine(folder, name);
                if (!_links.Any(l => l.Path == path) && !_folders.Contains(path))
                {
                    _links.Add((path, target));
                }
            }

            if (_random.Next(3) == 0)
            {
                Fifos.Add(Path.Combine(Root, _folders[_random.Next(_folders.Count)], "pipe.bvh"));
            }

            if (_folders.Count > 1 && _random.Next(3) == 0)
            {
                Unreadable.Add(Path.Combine(Root, _folders[1 + _random.Next(_folders.Count - 1)]));
            }

            OutputArg = _random.Next(6) switch
            {
                0 => "in",
                1 or 2 => Path.Combine(_folders[_random.Next(_folders.Count)], "out"),
                _ => "out",
            };
            ReportArg = _random.Next(3) switch
            {
                0 => "report.json",
                1 => Path.Combine(OutputArg, "report.json"),
                _ => null,
            };
            string command = new[] { "positions", "info", "convert" }[_random.Next(3)];
            var args = new List<string> { command, "in", "-o", OutputArg };
            if (_random.Next(4) != 0)
            {
                args.Add("-r");
            }

            if (_random.Next(3) == 0)
            {
                int n = _random.Next(1, 4);
                args.AddRange(["--shard", $"{_random.Next(1, n + 1)}/{n}"]);
            }

            if (ReportArg is not null)
            {
                args.AddRange(["--report", ReportArg]);
            }

            if (_random.Next(4) == 0)
            {
                args.Add("-q");
            }

            Arguments = [.. args];
            Rerun = OutputArg.StartsWith("in/", StringComparison.Ordinal) && _random.Next(2) == 0;
        }

        public void Build()
        {
            foreach (string folder in _folders)
            {
                Directory.CreateDirectory(Path.Combine(Root, folder));
            }

            foreach ((string path, byte[]? content) in _files)
            {
                File.WriteAllBytes(Path.Combine(Root, path), content ?? File.ReadAllBytes(s_good[_random.Next(s_good.Length)]));
            }

            foreach ((string path, string target) in _links)
            {
                File.CreateSymbolicLink(Path.Combine(Root, path), target);
            }

            // The CLI may run as another user: it must reach everything, and write the outputs and the report.
            File.SetUnixFileMode(Root, (UnixFileMode)0b111_111_111);
            foreach (string folder in _folders)
            {
                File.SetUnixFileMode(Path.Combine(Root, folder), (UnixFileMode)0b111_111_111);
            }
        }

        /// <summary>The batch script's lines for this draw: make the FIFOs, lock the unreadable folder, run (twice for a rerun), unlock.</summary>
        public string Script(string cli)
        {
            var s = new StringBuilder();
            string q(string text) => "'" + text.Replace("'", "'\\''", StringComparison.Ordinal) + "'";
            s.Append("cd ").Append(q(Root)).Append('\n');
            foreach (string fifo in Fifos)
            {
                s.Append("mkfifo ").Append(q(fifo)).Append('\n');
            }

            foreach (string folder in Unreadable)
            {
                s.Append("chmod 000 ").Append(q(folder)).Append('\n');
            }

            string args = string.Join(' ', Arguments.Select(q));
            for (int run = 1; run <= Runs; run++)
            {
                s.Append(CultureInfo.InvariantCulture, $"timeout -k 2 20 {cli} {args} >stdout{run} 2>stderr{run} </dev/null; echo $? >rc{run}\n");
                if (run == 1)
                {
                    s.Append("find ").Append(q(OutputArg)).Append(" -type f 2>/dev/null | LC_ALL=C sort >outputs1\n");
                }
            }

            foreach (string folder in Unreadable)
            {
                s.Append("chmod 777 ").Append(q(folder)).Append('\n');
            }

            return s.ToString();
        }

        /// <summary>Null when the draw's runs kept every rule; otherwise what broke, with the tree and the command.</summary>
        public string? Check(Dictionary<string, string> before)
        {
            var problems = new List<string>();
            for (int run = 1; run <= Runs; run++)
            {
                string rc = ReadOr(Path.Combine(Root, $"rc{run}")).Trim();
                string stderr = ReadOr(Path.Combine(Root, $"stderr{run}"));
                string stdout = ReadOr(Path.Combine(Root, $"stdout{run}"));
                if (rc is not ("0" or "1" or "2"))
                {
                    problems.Add(rc is "124" or "137" ? $"run {run} did not end within 20 s" : $"run {run} exited {rc}");
                }

                if (OutputIsInput && rc != "2")
                {
                    problems.Add($"run {run}: -o equal to the input folder exited {rc}, not 2");
                }

                if ((stderr + stdout).Contains("   at ", StringComparison.Ordinal) || stderr.Contains("Exception", StringComparison.Ordinal))
                {
                    problems.Add($"run {run} printed a stack trace or .NET text: {Cut(stderr)}");
                }
            }

            Dictionary<string, string> after = Snapshot(Root);
            string outputFolder = Path.TrimEndingDirectorySeparator(OutputArg);
            bool Allowed(string relative) =>
                relative.StartsWith("stdout", StringComparison.Ordinal) || relative.StartsWith("stderr", StringComparison.Ordinal)
                || relative.StartsWith("rc", StringComparison.Ordinal) || relative == "outputs1"
                || (!OutputIsInput && (relative == outputFolder || relative.StartsWith(outputFolder + "/", StringComparison.Ordinal)))
                || (ReportArg is not null && relative == ReportArg);
            foreach ((string path, string what) in after)
            {
                if (!Allowed(path) && (!before.TryGetValue(path, out string? old) || old != what))
                {
                    problems.Add($"wrote '{path}' ({(before.ContainsKey(path) ? "changed" : "new")}), outside -o and the report");
                }

                if (Path.GetFileName(path).StartsWith('.') && path.EndsWith(".tmp", StringComparison.Ordinal))
                {
                    problems.Add($"left the temporary file '{path}'");
                }
            }

            problems.AddRange(before.Keys.Where(p => !after.ContainsKey(p)).Select(p => $"removed '{p}'"));
            string[] written = [.. after.Keys.Where(p => !OutputIsInput && p.StartsWith(outputFolder + "/", StringComparison.Ordinal) && after[p].StartsWith("file", StringComparison.Ordinal)).Order(StringComparer.Ordinal)];
            int outputs = written.Count(p => p != ReportArg);
            if (outputs > BvhEntries)
            {
                problems.Add($"{outputs} outputs from {BvhEntries} .bvh entries (a folder walked more than once?)");
            }

            string firstRun = ReadOr(Path.Combine(Root, "outputs1")).TrimEnd('\n');
            if (Rerun && string.Join('\n', written) != firstRun)
            {
                problems.Add($"the rerun wrote other files than the first run: first [{firstRun.Replace('\n', ' ')}], then [{string.Join(' ', written)}]");
            }

            return problems.Count == 0 ? null : $"draw {Index}: bvhanimator {string.Join(' ', Arguments)}{(Rerun ? " (run twice)" : "")}\n"
                + string.Join('\n', problems.Select(p => "  " + p)) + "\n  tree: " + string.Join(", ", before.Select(e => $"{e.Key} ({e.Value.Split(' ')[0]}{(e.Value.StartsWith("link", StringComparison.Ordinal) ? " -> " + e.Value[5..] : "")})"))
                + (Unreadable.Count > 0 ? $"\n  unreadable: {string.Join(", ", Unreadable.Select(u => Path.GetRelativePath(Root, u)))}" : "")
                + $"\n  stderr: {Cut(ReadOr(Path.Combine(Root, "stderr1")))}";
        }

        private static string ReadOr(string path) => File.Exists(path) ? File.ReadAllText(path) : "";

        private static string Cut(string text) => text.Length <= 600 ? text : text[..600] + "...";
    }
}
