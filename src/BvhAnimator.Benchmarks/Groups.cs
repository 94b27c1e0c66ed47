using static BvhAnimator.Benchmarks.Report;

namespace BvhAnimator.Benchmarks;

/// <summary>Builds the measurement groups: the rows that run side by side, with their command lines; outputs go to the run's scratch folder.</summary>
internal sealed class Groups(Programs programs, ChildRunner runner, string scratch, int nodes, int joints)
{
    /// <summary>The start-up input size, the size of the other shapes and of the outputs' input, and the folder measurement: this many links to an input of this many frames.</summary>
    public const int StartupFrames = 1000, ShapeFrames = 100_000, FolderFrames = 1000, FolderFiles = 1000;

    /// <summary>
    /// The streaming outputs compared with positions csv wide on the same input and threads: key, name, the command before the
    /// input, the options after it, the output's extension, numbers per node (or joint) per frame for a text output judged per
    /// value (0 for a binary one, judged by wall time), and whether that count is per joint (not per node).
    /// </summary>
    public static readonly (string Key, string Name, string[] Head, string[] Options, string Extension, int PerNode, bool PerJoint)[] OutputRows =
    [
        ("csv", "positions csv wide (the yardstick)", [], ["--format", "csv", "--layout", "wide", "-p", "5"], "csv", 3, false),
        ("npz", "positions npz archive", [], ["--format", "npz"], "npz", 0, false),
        ("npy", "positions npy", [], ["--format", "npy"], "npy", 0, false),
        ("glb", "convert to glb", ["convert"], [], "glb", 0, false),
        ("rotations-npz", "rotations npz", ["rotations"], ["--format", "npz"], "npz", 0, false),
        ("features-npz", "features npz", ["features"], [], "npz", 0, false),
        ("matrices-csv", "matrices csv (per value)", ["matrices"], ["--format", "csv", "-p", "5"], "csv", 16, false),
        ("rotations-csv", "rotations csv (per value)", ["rotations"], ["--format", "csv", "-p", "5"], "csv", 4, true),
    ];

    /// <summary>The CLI rows of every input size: key, name, options after the input.</summary>
    public static readonly (string Key, string Name, string[] Options)[] CliRows =
    [
        ("wide2", "csv wide, 2 threads", ["--format", "csv", "--layout", "wide", "-p", "5", "--threads", "2"]),
        ("wide1", "csv wide, 1 thread", ["--format", "csv", "--layout", "wide", "-p", "5", "--threads", "1"]),
        ("long2", "csv long, 2 threads", ["--format", "csv", "-p", "5", "--threads", "2"]),
    ];

    /// <summary>The folder rows: key suffix, name, options after the folder.</summary>
    public static readonly (string Key, string Name, string[] Options)[] FolderRows =
    [
        ("folder1", "folder, -j 1", ["--format", "csv", "--layout", "wide", "-p", "5", "-j", "1"]),
        ("folder", "folder, default threads", ["--format", "csv", "--layout", "wide", "-p", "5"]),
    ];

    /// <summary>The empty console app: the start-up baseline of the JIT CLI.</summary>
    public static string[] EmptyApp => [Path.Combine(AppContext.BaseDirectory, "BvhAnimator.Benchmarks.dll"), "--empty"];

    /// <summary>The builds of the CLI: key prefix, name, program and the arguments before the input.</summary>
    public static IEnumerable<(string Prefix, string Name, string File, string[] Head)> CliBuilds(Programs programs)
    {
        yield return ("jit", "CLI (JIT)", "dotnet", [programs.Cli]);
        if (programs.Aot is string aot)
        {
            yield return ("aot", "CLI (AOT)", aot, []);
        }
    }

    /// <summary>The native reference's csv and the CLI builds' rows on one input (and, at 1,000 frames, the empty app).</summary>
    public PairedGroup Process(Input input, string shape)
    {
        List<Variant> variants = [];
        if (programs.Native is string native)
        {
            string output = Path.Combine(scratch, "out-native.csv");
            variants.Add(Child("native", "native `csv --stream --fmt fixed5` (one row per frame)", new Command(native, NativeReference.CsvArguments(input.Path, output), output), null));
            if (input.Frames == ShapeFrames && OperatingSystem.IsLinux())
            {
                variants.Add(Child(NativePairKey, "native, two at once (what two cores give here)", NativePair(native, input.Path), "native", 2 * nodes));
            }
        }

        foreach ((string prefix, string name, string file, string[] head) in CliBuilds(programs))
        {
            foreach ((string key, string row, string[] options) in CliRows)
            {
                string output = Path.Combine(scratch, $"out-{prefix}-{key}.csv");
                variants.Add(Child($"{prefix}-{key}", $"{name} {row}", new Command(file, [.. head, input.Path, .. options, "-o", output], output), "native"));
            }
        }

        if (input.Frames == StartupFrames)
        {
            variants.Add(Child("empty", "empty console app (dotnet)", new Command("dotnet", EmptyApp, null), null, rowNodes: 0, readsInput: false));
        }

        return new PairedGroup(GroupKind.Process, Inv($"{shape}: {input.Frames:N0} frames, whole process"), input.Frames, input.Bytes, variants) { Shape = shape };
    }

    /// <summary>Another input shape: the native reference and the CLI's csv wide on 2 threads and on 1 (the AOT build, else the JIT's).</summary>
    public PairedGroup Shape(Input input, string shape)
    {
        List<Variant> variants = [];
        if (programs.Native is string native)
        {
            string output = Path.Combine(scratch, "out-native.csv");
            variants.Add(Child("native", "native `csv --stream --fmt fixed5` (one row per frame)", new Command(native, NativeReference.CsvArguments(input.Path, output), output), null));
        }

        (string prefix, string name, string file, string[] head) = CliBuilds(programs).Last();
        foreach ((string key, string row, string[] options) in CliRows.Take(2))
        {
            string output = Path.Combine(scratch, $"out-{prefix}-{key}.csv");
            variants.Add(Child($"{prefix}-{key}", $"{name} {row}", new Command(file, [.. head, input.Path, .. options, "-o", output], output), "native"));
        }

        return new PairedGroup(GroupKind.Shape, Inv($"{shape}: {input.Frames:N0} frames, whole process"), input.Frames, input.Bytes, variants) { Shape = shape };
    }

    /// <summary>Every streaming output on one input, on the default threads, each against positions csv wide (the AOT build, else the JIT's).</summary>
    public PairedGroup Outputs(Input input, string shape)
    {
        List<Variant> variants = [];
        (string prefix, string name, string file, string[] head) = CliBuilds(programs).Last();
        foreach ((string key, string row, string[] command, string[] options, string extension, int perNode, bool perJoint) in OutputRows)
        {
            string output = Path.Combine(scratch, $"out-{prefix}-{key}.{extension}");
            string? baseline = key == OutputRows[0].Key ? null : $"{prefix}-{OutputRows[0].Key}";
            variants.Add(Child($"{prefix}-{key}", $"{name} {row}", new Command(file, [.. head, .. command, input.Path, .. options, "-o", output], output), baseline, perNode * (long)(perJoint ? joints : nodes)));
        }

        return new PairedGroup(GroupKind.Outputs, Inv($"{shape}: streaming outputs, {input.Frames:N0} frames, whole process, default threads"), input.Frames, input.Bytes, variants)
        {
            BaselineLabel = "csv wide",
            Shape = shape,
        };
    }

    /// <summary>The in-process passes, each beside the native reference's whole-process run of the same work.</summary>
    public PairedGroup InProcess(Input input)
    {
        List<Variant> variants = [];
        foreach ((string key, string name, bool kinematics, string native) in new[] { ("parse", "parse", false, "parse"), ("fk", "parse + FK", true, "fk") })
        {
            if (programs.Native is string binary)
            {
                variants.Add(Child($"native-{key}", $"native `{native}`", new Command(binary, [native, input.Path], null), null, kinematics ? nodes : 0));
            }

            variants.Add(new Variant(key, $"{name} (in-process, 1 thread)", () => InProcessBenchmarks.Measure(input.Path, kinematics, input.Frames))
            {
                Baseline = $"native-{key}",
                Nodes = kinematics ? nodes : 0,
            });
        }

        return new PairedGroup(GroupKind.InProcess, Inv($"{input.Frames:N0} frames, in-process passes"), input.Frames, input.Bytes, variants);
    }

    /// <summary>A folder of <see cref="FolderFiles"/> hard links to one input (copies where links fail), with one worker and with the default.</summary>
    public PairedGroup Folder(Input input)
    {
        string folder = Path.Combine(scratch, "folder");
        Directory.CreateDirectory(folder);
        for (int i = 1; i <= FolderFiles; i++)
        {
            string link = Path.Combine(folder, Inv($"copy{i}.bvh"));
            if (!OperatingSystem.IsLinux() || LibC.Link(input.Path, link) != 0)
            {
                File.Copy(input.Path, link, overwrite: true);
            }
        }

        List<Variant> variants = [];
        foreach ((string prefix, string name, string file, string[] head) in CliBuilds(programs))
        {
            foreach ((string key, string row, string[] options) in FolderRows)
            {
                string output = Path.Combine(scratch, $"out-{prefix}-{key}");
                string? baseline = key == FolderRows[0].Key ? null : $"{prefix}-{FolderRows[0].Key}";
                variants.Add(Child($"{prefix}-{key}", $"{name} {row}", new Command(file, [.. head, folder, .. options, "-o", output], output), baseline));
            }
        }

        string title = Inv($"folder of {FolderFiles} files of {input.Frames:N0} frames, whole process");
        return new PairedGroup(GroupKind.Folder, title, input.Frames * FolderFiles, input.Bytes * FolderFiles, variants) { BaselineLabel = "-j 1" };
    }

    /// <summary>The key of the row that runs two native references at once.</summary>
    public const string NativePairKey = "native-pair";

    /// <summary>
    /// Two native references on the same input at once, under one shell: its wall time against one's shows how much of a second
    /// core this machine gives right now (2x when the cores are its own), the ceiling of any "2 threads over 1".
    /// </summary>
    private Command NativePair(string native, string input)
    {
        string folder = Path.Combine(scratch, "out-native-pair");
        string[] csv = NativeReference.CsvArguments("\"$2\"", "\"$3/a.csv\"");
        string one = string.Join(' ', csv), other = one.Replace("/a.csv", "/b.csv", StringComparison.Ordinal);
        string script = $"mkdir -p \"$3\" && {{ \"$1\" {one} & a=$!; \"$1\" {other}; b=$?; wait $a && exit $b; }}";
        return new Command("/bin/sh", ["-c", script, "sh", native, input, folder], folder);
    }

    private Variant Child(string key, string name, Command command, string? baseline, long valuesPerFrame = 0) => Child(key, name, command, baseline, nodes, valuesPerFrame: valuesPerFrame);

    private Variant Child(string key, string name, Command command, string? baseline, int rowNodes, bool readsInput = true, long valuesPerFrame = 0) =>
        new(key, name, () => runner.Timed(command))
        {
            ReadsInput = readsInput,
            PeakRun = () => runner.Peak(command),
            Command = command,
            Baseline = baseline,
            Nodes = rowNodes,
            ValuesPerFrame = valuesPerFrame,
        };
}
