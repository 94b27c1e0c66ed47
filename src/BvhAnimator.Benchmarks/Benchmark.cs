using static BvhAnimator.Benchmarks.Report;

namespace BvhAnimator.Benchmarks;

/// <summary>Runs every measurement and prints the report.</summary>
internal sealed class Benchmark(Options options)
{
    private readonly List<PairedGroup> _groups = [];

    public int Run()
    {
        string root = FindRepositoryRoot();
        string[] sources = [.. options.Sources.Select(s => File.Exists(s) ? Path.GetFullPath(s) : Path.GetFullPath(Path.Combine(root, s)))];
        string source = sources[0];
        string work = Path.GetFullPath(options.Work);
        Directory.CreateDirectory(work);
        InputGenerator generator = new(source);
        List<Input> inputs = [.. options.Frames.Append(Groups.StartupFrames).Distinct().Order().Select(n => MakeInput(generator, work, n))];
        Input folderInput = inputs.FirstOrDefault(i => i.Frames == Groups.FolderFrames) ?? MakeInput(generator, work, Groups.FolderFrames);
        Input outputsInput = inputs.FirstOrDefault(i => i.Frames == Groups.ShapeFrames) ?? MakeInput(generator, work, Groups.ShapeFrames);
        List<(string Shape, Input Input)> shapes = [.. sources.Skip(1).Select(s => (Path.GetFileNameWithoutExtension(s), MakeInput(new InputGenerator(s), work, Groups.ShapeFrames)))];
        string shape = Path.GetFileNameWithoutExtension(source);

        // Inputs and the native binary are shared by runs; the AOT build, the outputs and the folder are this run's.
        DeleteAbandonedScratch(work);
        string scratch = Path.Combine(work, Inv($"run-{Environment.ProcessId}"));
        Directory.CreateDirectory(scratch);
        try
        {
            var programs = Programs.Prepare(options, root, work, scratch);
            ChildRunner.Prepare(); // after the builds, whose lingering build servers must not become ours
            int nodes = InProcessBenchmarks.NodeCount(inputs[0].Path);
            Groups groups = new(programs, new ChildRunner(scratch), scratch, nodes, InProcessBenchmarks.JointCount(inputs[0].Path));
            Progress("warming up the in-process passes");
            InProcessBenchmarks.WarmUp(inputs[0].Path, inputs[0].Frames);
            foreach (Input input in inputs)
            {
                Measure(groups.Process(input, shape), options.RunsFor(input.Frames));
                Measure(groups.InProcess(input), options.RunsFor(input.Frames));
            }

            foreach ((string name, Input input) in shapes)
            {
                Measure(groups.Shape(input, name), options.RunsFor(input.Frames));
            }

            Measure(groups.Outputs(outputsInput, shape), options.RunsFor(outputsInput.Frames));
            Measure(groups.Folder(folderInput), options.RunsFor(Groups.FolderFrames * Groups.FolderFiles));
            AddNotes();
            WriteReport(source, work, programs, nodes);
            return 0;
        }
        finally
        {
            Directory.Delete(scratch, recursive: true);
        }
    }

    /// <summary>Removes the scratch folders of runs that were interrupted (their process is gone).</summary>
    private static void DeleteAbandonedScratch(string work)
    {
        foreach (string folder in Directory.EnumerateDirectories(work, "run-*"))
        {
            if (int.TryParse(Path.GetFileName(folder)["run-".Length..], out int pid) && !IsRunning(pid))
            {
                Directory.Delete(folder, recursive: true);
            }
        }

        static bool IsRunning(int pid)
        {
            try
            {
                using var process = System.Diagnostics.Process.GetProcessById(pid);
                return !process.HasExited;
            }
            catch (ArgumentException)
            {
                return false;
            }
        }
    }

    private void Measure(PairedGroup group, int runs)
    {
        group.Run(runs);
        _groups.Add(group);
    }

    private static Input MakeInput(InputGenerator generator, string work, int frames)
    {
        string path = generator.Make(work, frames, out bool reused);
        Input input = new(frames, path, new FileInfo(path).Length);
        Progress($"input: {path} ({input.Bytes:N0} bytes, {(reused ? "reused" : "written")})");
        return input;
    }

    /// <summary>The start-up sentence under the 1,000-frame table and the folder speed-up under the folder's.</summary>
    private void AddNotes()
    {
        PairedGroup startup = _groups.First(g => g.Frames == Groups.StartupFrames && g.Variants.Any(v => v.Key == "empty"));
        string Milliseconds(string key, string label) =>
            startup.Find(key) is Variant v ? Inv($"{label} {Stats.Median(v.Wall) * 1000:F0} ms") : Inv($"{label} n/a");
        startup.Notes.Add(Inv($"Start-up ({Groups.StartupFrames:N0} frames, csv wide -p 5, 2 threads, median wall): ")
            + string.Join(", ", Milliseconds("native", "native"), Milliseconds("aot-wide2", "CLI (AOT)"), Milliseconds("jit-wide2", "CLI (JIT)"), Milliseconds("empty", "empty console app (dotnet)"))
            + (startup.Find("jit-wide2") is Variant jit && startup.Find("empty") is Variant empty
                ? Inv($"; the JIT CLI takes {(Stats.Median(jit.Wall) - Stats.Median(empty.Wall)) * 1000:F0} ms more than the empty app.") : "."));

        PairedGroup folder = _groups.Last(g => g.Kind == GroupKind.Folder);
        foreach (Variant variant in folder.Variants.Where(v => v.Baseline is not null))
        {
            string speedup = folder.Ratio(variant, cpu: false) is double r ? Inv($"{1 / r:F2}x") : "n/a";
            folder.Notes.Add(Inv($"{variant.Name}: {speedup} the speed of -j 1 (median of the per-round ratios), on {Environment.ProcessorCount} cores."));
        }
    }

    private void WriteReport(string source, string work, Programs programs, int nodes)
    {
        string report = Render(_groups,
        [
            Machine(),
            Inv($"Source: {source} ({nodes} positions per frame); inputs in {work}"),
            Inv($"Other input shapes ({Groups.ShapeFrames:N0} frames each): {(options.Sources.Length > 1 ? string.Join(", ", options.Sources.Skip(1)) : "none")}"),
            options.Runs is int r ? Inv($"Rounds: {r} per measurement") : "Rounds: 5 per measurement (3 for 100,000 frames and more)",
            Inv($"CLI (JIT): dotnet {programs.Cli}"),
            Inv($"CLI (AOT): {programs.AotNote}"),
            Inv($"Native reference: {programs.NativeNote}"),
            Inv($"Load average at the end: {LoadAverage()}"),
            Inv($"Date: {DateTime.UtcNow:yyyy-MM-dd HH:mm} UTC"),
        ],
        Methods(programs));
        report += Targets.Render(_groups);
        Console.Write(report);
        if (options.ReportPath is not null)
        {
            File.WriteAllText(options.ReportPath, report);
            Progress($"report written to {Path.GetFullPath(options.ReportPath)}");
        }
    }

    private static List<string> Methods(Programs programs)
    {
        List<string> methods =
        [
            "Paired rounds: each round runs every row of a table once, in table order, so that load from elsewhere hits all rows alike; each row first gets one untimed run (warm-up, and the peak memory). Wall s and CPU s: the median over the rounds, with the smallest and the largest. Ratios (wall / native, CPU / native, or / -j 1): the median of the per-round ratios.",
            "Wall s: from spawning the child until it is reaped (runtime start-up included); CPU/wall: the median CPU over the median wall, the cores kept busy.",
            ChildRunner.CpuMethod,
            ChildRunner.PeakMethod,
            "In-process rows: BvhReader.ReadFrame into one reused buffer (+ ForwardKinematics.ComputePositions into one reused array), after a warm-up and a full collection; CPU s: getrusage(RUSAGE_SELF) of the benchmark over the pass (all its threads: GC and background compilation too); compared with the native `parse` and `fk` whole processes.",
            "MB = 10^6 bytes, MiB = 2^20 bytes. In MB/s: input bytes / median wall; M joint-frames/s: positions per frame x frames / median wall; Out MB: bytes written.",
            "Native reference: `csv FILE --stream --fmt fixed5 --out OUT` writes one row per frame, so the wide rows are like for like; the long rows write one row per joint and frame (more bytes) and are compared with the same native run.",
        ];
        string input = "INPUT";
        foreach ((string prefix, string name, string file, _) in Groups.CliBuilds(programs))
        {
            string program = prefix == "jit" ? "dotnet BvhAnimator.Cli.dll" : Path.GetFileName(file);
            IEnumerable<string> lines = Groups.CliRows.Select(r => $"`{program} {input} {string.Join(' ', r.Options)} -o OUT`")
                .Concat(Groups.FolderRows.Select(r => $"`{program} FOLDER {string.Join(' ', r.Options)} -o OUTDIR`"));
            methods.Add(Inv($"{name} commands: {string.Join(", ", lines)}."));
        }

        return methods;
    }

    private static string LoadAverage()
    {
        try
        {
            return string.Join(' ', File.ReadAllText("/proc/loadavg").Split(' ').Take(3)) + Inv($" ({Environment.ProcessorCount} cores)");
        }
        catch (IOException)
        {
            return "n/a";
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
}
