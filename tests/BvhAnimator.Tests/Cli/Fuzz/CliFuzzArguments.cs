using BvhAnimator.Cli;

namespace BvhAnimator.Tests;

/// <summary>
/// Random argument vectors for the command-line fuzz, from the CLI's option table (every command and
/// every option it takes) with valid and hostile values.
/// </summary>
internal sealed class CliFuzzArguments
{
    private static readonly string[] s_numbers =
    [
        "0", "-0", "1", "-1", "0.5", "30", "24", "1000", "1e308", "-1e308", "1e309", "NaN", "nan", "Infinity", "-Infinity", "\u221e",
        "2147483647", "2147483648", "-2147483648", "-2147483649", "1e-310", "4.9e-324", "1,5", "0x10", " 1", "1 ", "1e", "+5",
        "\u0663", "99999999999999999999999", "", "-", "--", "\"\"",
    ];

    private static readonly string[] s_ints = [.. s_numbers, "15", "16", "63", "64", "8192", "8193", "1024", "1025", "3", "6"];

    private static readonly string[] s_ranges =
    [
        "0", "1", "2", "-1", "-2", "5:2", "0:0", "0:", ":0", ":", "1:", ":-1", "-10:", "0:1", "1:2", "2147483647", "-2147483648",
        "2147483648", "0:2147483647", "-2147483648:2147483647", "-2147483648:", "a:b", "1:2:3", "", "-", "--", "1.5", "1e3", "0:1e308", " 0:1",
    ];

    private static readonly string[] s_times =
    [
        "0", "0.5", "0.02", "1,2,3", "-1", "1e308", "-1e308", "NaN", "", ",", "1e-310", "0,,1", "Infinity", "0, 0.01 ,0.02", "2147483648", "-0",
    ];

    private static readonly Dictionary<string, string[]> s_valid = new(StringComparer.Ordinal)
    {
        ["int"] = ["0", "1", "2", "3", "6", "15", "-1", "64", "100"],
        ["number"] = ["0.5", "1", "2", "30", "-1", "45", "-30", "1e-3", "90", "0"],
        ["fps"] = ["30", "24", "60", "0.5", "120"],
        ["range"] = ["0", "1", "-1", "0:1", "1:", "-1:", ":2", "0:0", "0:2"],
        ["time"] = ["0", "0.5", "0.02", "1,2", "0.01,0.03"],
        ["shard"] = ["1/1", "1/2", "2/2", "1/3", "3/3"],
        ["joints"] = ["*", "Hips", "hips,*_End", "?ips", "*Hand*,Hips", "Hips,Hips", "*~2"],
    };

    private static readonly string[] s_joints = ["", ",", "Nope", "**", "Hips,,Spine", "*,", " ", "Hips_End", "\u001b[2J", "[A-Z]*"];

    /// <summary>--fps values whose frame count no output cap bounds once the output is a file or a buffer.</summary>
    private static readonly HashSet<string> s_hugeFps = ["1e308", "2147483647", "2147483648", "99999999999999999999999", "1000"];

    /// <summary>Hostile words for the options that take a word, by option name; the table's choices are the valid ones.</summary>
    private static readonly Dictionary<string, string[]> s_words = new(StringComparer.Ordinal)
    {
        ["--format"] = ["text", "csv", "json", "JSON", "Csv", "xml", "svg", "html", "", "-"],
        ["--layout"] = ["long", "wide", "WIDE", "tall", ""],
        ["--translation"] = ["replace", "add", "ADD", "subtract", ""],
        ["--to-translation"] = ["replace", "add", "ADD", "subtract", ""],
        ["--interpolate"] = ["slerp", "nearest", "NEAREST", "cubic", ""],
        ["--end"] = ["clamp", "loop", "error", "LOOP", "wrap", ""],
        ["--axes"] = ["y-up-to-z-up", "z-up-to-y-up", "unity", "left-handed", "x-up", ""],
        ["--rotation-order"] = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "zyx", "XXY", "XY", ""],
        ["--view"] = ["front", "side", "top", "three-quarter", "THREE-QUARTER", "back", ""],
    };

    /// <summary>glTF outputs for convert: names in the output folder, and two that are not regular files.</summary>
    private static readonly string[] s_gltfOutputs = ["x.gltf", "x.glb", "x.bin", "X.GLTF", "noext", "sub.gltf", "-", "/dev/null"];

    private static readonly string[] s_shards = ["0/1", "2/1", "1/0", "1", "a/b", "-1/2", "1/1000001", "", "1/2/3"];

    /// <summary>Every command's options, from the CLI's own option table: name, and the kind of value it takes (null for a switch).</summary>
    private static readonly Dictionary<string, (string Name, string? Kind)[]> s_commands = OptionTable.FileCommands.ToDictionary(
        c => c,
        c => OptionTable.For(c).SelectMany(o => o.Names.Select(n => (n, KindOf(o, c)))).ToArray(),
        StringComparer.Ordinal);

    private static readonly string[] s_commandNames = [.. s_commands.Keys];

    private static readonly (string Name, string? Kind)[] s_allOptions = [.. s_commands.Values.SelectMany(o => o).Distinct()];

    private static readonly string[] s_junk = ["--", "-", "", "-x", "--bogus", "--format=", "--=", "-=", "-ff", "--lenient=yes", "--labels=1", "posiitons", "help", "--version", "\u001b[2J"];

    private readonly CliFuzzInputs _files;
    private readonly Random _random;
    private readonly string[] _outputs;
    private readonly string[] _badPaths;

    public CliFuzzArguments(CliFuzzInputs files, Random random)
    {
        _files = files;
        _random = random;
        string o = files.OutFolder;
        _outputs =
        [
            .. new[] { "x.csv", "x.txt", "x.json", "x.svg", "x.html", "x.htm", "x.bvh", "x.png", "X.SVG", "noext" }.Select(n => Path.Combine(o, n)),
            o, Path.Combine(files.Root, "no-such-folder", "x.csv"), Path.Combine(files.Root, "folder.bvh"), Path.Combine(o, "--"), Path.Combine(o, "\"\""), "-", "",
        ];
        _badPaths =
        [
            Path.Combine(files.Root, "missing.bvh"), Path.Combine(files.Root, "no-such-folder", "x.bvh"), files.InFolder, files.EmptyFolder,
            Path.Combine(files.Root, "folder.bvh"), "-", "", "--", "\"\"", "missing", files.Root + "/",
        ];
    }

    /// <summary>The next argument vector, and what standard input holds for it.</summary>
    public string[] Next(out byte[] stdin)
    {
        stdin = _random.Next(4) == 0 ? [] : CliFuzzInputs.SmallBytes;
        int roll = _random.Next(100);
        if (roll < 3)
        {
            return TopLevel();
        }

        string command = s_commandNames[_random.Next(s_commandNames.Length)];
        var args = new List<string>();
        int inputs = _random.Next(20) switch { 0 => 0, 1 => 2, 2 => 3, 3 => 2, _ => 1 };
        for (int i = 0; i < inputs; i++)
        {
            args.Insert(_random.Next(args.Count + 1), Input());
        }

        int options = _random.Next(5);
        for (int i = 0; i < options; i++)
        {
            AddOption(args, command);
        }

        if (_random.Next(8) != 0)
        {
            AddRequired(args, command);
        }

        if (command == "convert" && _random.Next(3) == 0)
        {
            AddGltfOutput(args);
        }

        if (_random.Next(6) == 0)
        {
            AddReport(args);
        }

        if (_random.Next(25) == 0)
        {
            args.Insert(_random.Next(args.Count + 1), Pick(s_junk));
        }

        if (command != "positions" || _random.Next(2) == 0)
        {
            args.Insert(0, command);
        }

        return Bound(command, args);
    }

    private string[] TopLevel() => _random.Next(6) switch
    {
        0 => [],
        1 => ["--version"],
        2 => [Pick(["-h", "--help", "help"])],
        3 => ["help", Pick([.. s_commandNames, "bogus", "", "--help"])],
        4 => [Pick(s_junk), .. _random.Next(2) == 0 ? [Input()] : Array.Empty<string>()],
        5 when _random.Next(2) == 0 => ["completion", Pick(["bash", "zsh", "pwsh", "fish", "", "-h"])],
        _ => [Pick(["posiitons", "rendr", "inf", "convrt", "sampel", "matrix"]), Input()],
    };

    private string Input()
    {
        int roll = _random.Next(100);
        return roll < 88 ? Pick(_files.Bounded)
            : roll < 90 ? Pick(_files.Huge)
            : Pick(_badPaths);
    }

    /// <summary>What the command cannot run without (sample's times, convert's and render's output), at a random place.</summary>
    private void AddRequired(List<string> args, string command)
    {
        string[] required = command switch
        {
            "sample" => ["--time", Pick(s_valid["time"])],
            "convert" => ["-o", Path.Combine(_files.OutFolder, "x.bvh")],
            "render" => ["-o", Path.Combine(_files.OutFolder, Pick(["x.svg", "x.html"]))],
            _ => [],
        };
        args.InsertRange(_random.Next(args.Count + 1), required);
    }

    /// <summary>
    /// A glTF output for convert (a .gltf, .glb, a name ending in .bin, no extension, a device, standard output),
    /// often with <c>--bin</c> (its side buffer) and <c>--format</c>; the last <c>-o</c> is the one that counts.
    /// </summary>
    private void AddGltfOutput(List<string> args)
    {
        string output = Pick(s_gltfOutputs);
        string path = output is "-" or "/dev/null" ? output : Path.Combine(_files.OutFolder, output);
        args.AddRange(["-o", path]);
        if (_random.Next(3) != 0)
        {
            args.Add("--bin");
        }

        if (_random.Next(3) == 0)
        {
            args.AddRange(["--format", Pick(["gltf", "glb", "bvh"])]);
        }
    }

    /// <summary>
    /// A <c>--report</c> that the output rule must judge: a new file, standard output, one of the run's inputs, the
    /// <c>-o</c> path, a glTF's <c>.bin</c>, a file a folder run writes, the output folder itself, or an empty name.
    /// </summary>
    private void AddReport(List<string> args)
    {
        string? output = null;
        for (int i = 0; i + 1 < args.Count; i++)
        {
            output = args[i] is "-o" or "--output" ? args[i + 1] : output;
        }

        string[] inputs = [.. args.Where(a => _files.Bounded.Contains(a))];
        string report = _random.Next(8) switch
        {
            0 => "-",
            1 => "",
            2 when inputs.Length > 0 => Pick(inputs),
            3 when output is not null => output,
            4 when output is not null && output.Length > 0 => Path.ChangeExtension(output, ".bin"),
            5 when output is not null && inputs.Length > 0 => Path.Combine(output, Path.ChangeExtension(Path.GetFileName(Pick(inputs)), Pick([".txt", ".csv", ".bvh", ".json", ".gltf", ".bin"]))),
            6 => _files.OutFolder,
            _ => Path.Combine(_files.OutFolder, "report.json"),
        };
        args.InsertRange(_random.Next(args.Count + 1), _random.Next(4) == 0 ? [$"--report={report}"] : ["--report", report]);
    }

    private void AddOption(List<string> args, string command)
    {
        (string name, string? kind) = _random.Next(12) == 0 ? Pick(s_allOptions) : Pick(s_commands[command]);
        if (kind is null)
        {
            args.Add(_random.Next(30) == 0 ? name + "=x" : name);
            return;
        }

        string value = _random.Next(12) == 0 ? Pick(s_numbers) : Value(kind);
        int form = _random.Next(20);
        if (form == 0)
        {
            args.Add(name); // the value is missing, or the next argument takes its place
        }
        else if (form < 4 && name.StartsWith("--", StringComparison.Ordinal))
        {
            args.Add($"{name}={value}");
        }
        else
        {
            args.Add(name);
            args.Add(value);
        }
    }

    /// <summary>Most values are valid, so that runs get past parsing; the rest come from the hostile pools.</summary>
    private string Value(string kind) => _random.Next(4) < 3 && s_valid.TryGetValue(kind, out string[]? valid) ? Pick(valid) : kind switch
    {
        "int" => Pick(s_ints),
        "number" or "fps" => Pick(s_numbers),
        "range" => Pick(s_ranges),
        "time" => Pick(s_times),
        "output" => Pick(_outputs),
        "shard" => Pick(s_shards),
        "joints" => Pick(s_joints),
        _ when kind.StartsWith("choice:", StringComparison.Ordinal) => Choice(kind),
        _ => throw new InvalidOperationException(kind),
    };

    /// <summary>A word for <c>choice:COMMAND:OPTION</c>: mostly one of the table's choices for that command.</summary>
    private string Choice(string kind)
    {
        string[] parts = kind.Split(':');
        OptionSpec option = OptionTable.Get(parts[2]);
        return _random.Next(4) < 3 ? Pick(option.ChoicesFor(parts[1])) : Pick(s_words.GetValueOrDefault(option.Name) ?? [.. option.ChoicesFor(parts[1]), "", "bogus"]);
    }

    private static string? KindOf(OptionSpec option, string command) => option.Kind switch
    {
        OptionKind.Flag => null,
        OptionKind.Text when option.Name == "--joints" => "joints",
        OptionKind.Text => "output", // -o, --report, --root-motion: confined to the fuzz's output folder; the files other text options read are made up
        OptionKind.Choice => $"choice:{command}:{option.Name}",
        OptionKind.Int => "int",
        OptionKind.Number => option.Name == "--fps" ? "fps" : "number",
        OptionKind.Scale => "number",
        OptionKind.Times => "time",
        OptionKind.Frames => "range",
        OptionKind.Shard => "shard",
        _ => throw new InvalidOperationException(option.Kind.ToString()),
    };

    /// <summary>
    /// Keeps the run's work bounded by the stdout cap: a run that writes files, resamples in memory,
    /// draws, or skips frames before it writes (render, convert, <c>-o FILE</c>, several inputs, a folder,
    /// <c>--frames</c>) gets a small file in place of a huge-declared one, and a moderate frame rate in
    /// place of a huge one.
    /// </summary>
    private string[] Bound(string command, List<string> args)
    {
        Confine(args);
        if (args.Any(a => a is "-r" or "--recursive"))
        {
            // Below the root are the huge files and the outputs themselves: recursion takes the inputs' folder.
            args = [.. args.Select(a => a == _files.Root + "/" ? _files.InFolder : a)];
        }

        for (int i = 1; i < args.Count; i++)
        {
            // 2^31 frames per second asks for a legitimately endless output (some 10^8 frames here);
            // 1e308 asks for more frames than can be counted, which must be refused.
            args[i] = args[i - 1] == "--fps" && args[i] is "2147483647" or "2147483648" ? "1e308"
                : args[i] is "--fps=2147483647" or "--fps=2147483648" ? "--fps=1e308"
                : args[i];
        }

        bool toFile = command is "render" or "convert"
            || args.Any(a => a.StartsWith("--frames", StringComparison.Ordinal) || a.StartsWith("--shard", StringComparison.Ordinal) || a.StartsWith("--report", StringComparison.Ordinal))
            || args.Any(a => a == _files.InFolder || a == _files.Root + "/")
            || args.Count(a => _files.Bounded.Contains(a) || _files.Huge.Contains(a)) > 1;
        for (int i = 0; i < args.Count && !toFile; i++)
        {
            toFile = (args[i] is "-o" or "--output" && i + 1 < args.Count && args[i + 1] is not "-")
                || (args[i].StartsWith("--output=", StringComparison.Ordinal) && args[i] != "--output=-");
        }

        if (!toFile)
        {
            return [.. args];
        }

        for (int i = 0; i < args.Count; i++)
        {
            bool fpsValue = (i > 0 && args[i - 1] == "--fps" && s_hugeFps.Contains(args[i])) || (args[i].StartsWith("--fps=", StringComparison.Ordinal) && s_hugeFps.Contains(args[i][6..]));
            args[i] = _files.Huge.Contains(args[i]) || (args[i] == _files.HugeDuration && args.Any(a => a.StartsWith("--fps", StringComparison.Ordinal))) ? _files.SmallFile
                : fpsValue ? (args[i].StartsWith("--fps=", StringComparison.Ordinal) ? "--fps=30" : "30")
                : args[i];
        }

        return [.. args];
    }

    /// <summary>The options whose value is a file the run writes: each is confined to the fuzz's output folder.</summary>
    private static readonly string[] s_outputOptions = ["-o", "--output", "--report", "--root-motion"];

    /// <summary>Every value of an option that writes a file (<c>-o</c>, <c>--report</c>, <c>--root-motion</c>), whatever it is (a number, an option name that took its place), becomes a path in the output folder.</summary>
    private void Confine(List<string> args)
    {
        for (int i = 0; i < args.Count; i++)
        {
            if (s_outputOptions.Contains(args[i]) && i + 1 < args.Count)
            {
                args[i + 1] = Inside(args[i + 1]);
                i++;
            }
            else if (s_outputOptions.FirstOrDefault(o => o.StartsWith("--", StringComparison.Ordinal) && args[i].StartsWith(o + "=", StringComparison.Ordinal)) is string option)
            {
                args[i] = option + "=" + Inside(args[i][(option.Length + 1)..]);
            }
        }
    }

    private string Inside(string path) =>
        path is "-" or "" or "/dev/null" || path.StartsWith(_files.Root, StringComparison.Ordinal) ? path : Path.Combine(_files.OutFolder, path.Replace('/', '_'));

    private T Pick<T>(T[] items) => items[_random.Next(items.Length)];
}
