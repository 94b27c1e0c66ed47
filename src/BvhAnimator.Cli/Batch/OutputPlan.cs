using BvhAnimator.Gltf;
using BvhAnimator.IO;

namespace BvhAnimator.Cli;

/// <summary>
/// The one output rule, checked before any work: every file a run writes (each input's output, a glTF's
/// <c>.bin</c>, the <c>--report</c>) is none of the run's inputs and none of its other outputs, judged by
/// device and inode (a file that does not exist yet by its folder's and its name), so hard and symbolic
/// links count. Character devices (<c>/dev/null</c>, a terminal) may take several outputs: nothing is lost there.
/// </summary>
internal static class OutputPlan
{
    /// <summary>Refuses an empty <c>--report</c>, before anything else is looked at.</summary>
    public static void CheckReportName(ParsedArgs args)
    {
        if (args.Text("--report") is "")
        {
            throw new UsageException("--report needs a file name, not an empty string");
        }
    }

    /// <summary>Checks the run's outputs against its inputs and each other.</summary>
    /// <param name="args">The command line (its <c>--report</c>, <c>--hierarchy</c>, <c>--bin</c>).</param>
    /// <param name="inputs">The files the run reads (standard input as "-").</param>
    /// <param name="outputs">Each input's output path; null or "-" for standard output.</param>
    /// <param name="folder">The <c>-o</c> folder of a run with several inputs, else null.</param>
    /// <param name="ownInputs">In a folder run, each output's own input (parallel to <paramref name="outputs"/>).</param>
    /// <exception cref="UsageException">An output would replace an input or another output, or --bin has no file to go beside.</exception>
    public static void Check(ParsedArgs args, IReadOnlyList<string> inputs, IReadOnlyList<string?> outputs, string? folder, IReadOnlyList<string>? ownInputs = null)
    {
        if (outputs.Contains(""))
        {
            throw new UsageException("-o needs a file name, not an empty string"); // as OutputTarget.Open says, but before any output is derived from it
        }

        CheckRootMotion(args, inputs, outputs, folder);
        string? report = args.Text("--report");
        string? binary = BinaryFormat(args);
        bool toStdout = false;
        foreach (string? output in outputs)
        {
            toStdout |= output is null or "-";
            if (output is not (null or "-") && (binary ?? (GltfOutput.FormatOf(args, output) == GltfFormat.Binary ? "glb" : null)) is string format)
            {
                RefuseTerminal(output, format);
            }
        }

        bool separateBuffers = outputs.Any(o => o is not (null or "-") && GltfOutput.FormatOf(args, o) == GltfFormat.SeparateBuffer);
        if (report is null && !separateBuffers && folder is null)
        {
            return; // nothing more to check: one output is checked against its input when it is opened
        }

        var taken = new Dictionary<string, string>(StringComparer.Ordinal);
        foreach (string input in inputs.Append(args.Text("--hierarchy") ?? "-").Where(i => i != "-"))
        {
            Claim(taken, input, $"the input '{input}'");
        }

        if (folder is not null)
        {
            // A folder run's outputs mirror its inputs' tree: with -o above an input folder, one file's
            // output can land on another input (convert -r in/sub -o in writes in/sub/sub/a.bvh's to in/sub/a.bvh).
            // convert to BVH reads its whole input first and may rewrite it in place, as with one input.
            for (int i = 0; i < outputs.Count; i++)
            {
                if (outputs[i] is string output && Identity(output) is string key && taken.TryGetValue(key, out string? input)
                    && !(ownInputs is not null && Same(output, ownInputs[i]) && args.Command == OptionTable.Convert && GltfOutput.FormatOf(args, output) is null))
                {
                    throw new UsageException($"the output '{output}' would replace {input}: choose an -o folder outside the inputs' folders");
                }
            }

            Claim(taken, folder, $"the -o folder '{folder}'");
        }

        string? reportKey = report is null or "-" ? null : Identity(report);
        if (reportKey is not null && outputs.FirstOrDefault(o => o is not (null or "-") && Identity(o) == reportKey) is string same)
        {
            throw new UsageException($"--report '{report}' is the output '{same}' of this run; write the report to another file");
        }

        List<string> bins = [.. outputs.OfType<string>().Where(o => o != "-" && GltfOutput.FormatOf(args, o) == GltfFormat.SeparateBuffer).Select(o => CheckBin(o, report, taken))];
        if (report is null)
        {
            return;
        }

        if (report == "-")
        {
            if (toStdout || outputs.OfType<string>().Any(o => o != "-" && Same(o, "/dev/stdout")))
            {
                throw new UsageException("--report - writes to standard output, where the output goes too: give --report FILE.json, or -o FILE");
            }

            return;
        }

        if (Directory.Exists(report))
        {
            throw new UsageException($"--report '{report}' is a folder; give a file name: --report FILE.json");
        }

        if (reportKey is not null && taken.TryGetValue(reportKey, out string? what))
        {
            throw new UsageException($"--report '{report}' is {what}; write the report to another file");
        }

        if (toStdout && Same(report, "/dev/stdout"))
        {
            throw new UsageException($"--report '{report}' is standard output, where the output goes too: give --report FILE.json, or -o FILE");
        }

        if (bins.FirstOrDefault(b => Same(report, b)) is string bin)
        {
            throw new UsageException($"--report '{report}' is the glTF buffer '{bin}' of this run; write the report to another file");
        }
    }

    /// <summary>
    /// <c>--root-motion FILE.csv</c> is one more output of the run: one input's, never an input, the output, the report or
    /// standard output when the output goes there.
    /// </summary>
    private static void CheckRootMotion(ParsedArgs args, IReadOnlyList<string> inputs, IReadOnlyList<string?> outputs, string? folder)
    {
        if (args.Text("--root-motion") is not string path)
        {
            return;
        }

        if (path.Length == 0)
        {
            throw new UsageException("--root-motion needs a file name, not an empty string");
        }

        if (folder is not null || inputs.Count > 1)
        {
            throw new UsageException("--root-motion writes one table, for one input: give one input file");
        }

        bool toStdout = outputs.Any(o => o is null or "-" || Same(o, "/dev/stdout"));
        if (path == "-" || Same(path, "/dev/stdout"))
        {
            if (toStdout)
            {
                throw new UsageException("--root-motion - writes to standard output, where the output goes too: give --root-motion FILE.csv, or -o FILE");
            }

            return;
        }

        if (Directory.Exists(path))
        {
            throw new UsageException($"--root-motion '{path}' is a folder; give a file name: --root-motion FILE.csv");
        }

        foreach (string input in inputs.Append(args.Text("--hierarchy") ?? "-").Where(i => i != "-"))
        {
            if (Same(path, input))
            {
                throw new UsageException($"--root-motion '{path}' is the input '{input}'; write the root motion to another file");
            }
        }

        if (outputs.FirstOrDefault(o => o is not (null or "-") && Same(path, o)) is string output)
        {
            throw new UsageException($"--root-motion '{path}' is the output '{output}' of this run; write the root motion to another file");
        }

        if (args.Text("--report") is string report && report != "-" && Same(path, report))
        {
            throw new UsageException($"--root-motion '{path}' is the --report file; write the root motion to another file");
        }
    }

    /// <summary>The <c>.bin</c> of <paramref name="gltf"/>, refused when it would be the glTF itself, an input or the report, or when there is no file to go beside.</summary>
    private static string CheckBin(string gltf, string? report, Dictionary<string, string> taken)
    {
        if (!IsRegularFilePath(gltf))
        {
            throw new UsageException($"--bin writes a second file beside the .gltf, and -o '{gltf}' is not a regular file (a device, a FIFO, standard output): use -o OUT.gltf");
        }

        string bin = GltfOutput.BufferPath(gltf);
        if (Same(bin, gltf))
        {
            throw new UsageException($"--bin writes the buffer to '{bin}', which is the glTF file itself: name the output OUT.gltf");
        }

        if (Identity(bin) is string key && taken.TryGetValue(key, out string? what))
        {
            throw new UsageException($"--bin writes the buffer to '{bin}', which is {what}; name the output otherwise");
        }

        if (report is not null && report != "-" && Same(bin, report))
        {
            throw new UsageException($"--bin writes the buffer to '{bin}', which is the --report file; write the report to another file");
        }

        if (!IsRegularFilePath(bin))
        {
            throw new UsageException($"--bin writes the buffer to '{bin}', which is not a regular file (a device, a FIFO): name the output otherwise");
        }

        return bin;
    }

    /// <summary>The --format word of a command's binary output (npy, npz), else null (glTF's is told by each output).</summary>
    private static string? BinaryFormat(ParsedArgs args) =>
        args.Command is OptionTable.Positions or OptionTable.Rotations or OptionTable.Features && args.Choice("--format") is "npy" or "npz" ? args.Choice("--format") : null;

    /// <summary>
    /// Binary output to an existing device that is a terminal (<c>/dev/tty</c>, <c>/dev/stdout</c> on one), whatever its name,
    /// is refused before any work: the device is opened and asked (as <see cref="OutputTarget.Open"/> asks again).
    /// </summary>
    private static void RefuseTerminal(string output, string format)
    {
        if (output.Length == 0 || FileStatus.Get(FullPath(output), out _) is not { IsCharacterDevice: true })
        {
            return;
        }

        bool terminal;
        try
        {
            using var device = new FileStream(output, FileMode.Open, FileAccess.Write, FileShare.ReadWrite, bufferSize: 0);
            terminal = SafeFileOutput.IsTerminalFile(device);
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException)
        {
            return; // opening it for the output reports why it cannot be written
        }

        if (terminal)
        {
            throw new UsageException($"--format {format} is binary and -o '{output}' is a terminal: write to a file with -o FILE.{format}, or redirect it");
        }
    }

    /// <summary>Whether <paramref name="path"/> is, or would be created as, a regular file: not a device, FIFO, socket or open descriptor's name.</summary>
    public static bool IsRegularFilePath(string path)
    {
        string full = FullPath(path);
        if (!OperatingSystem.IsWindows() && ((full.StartsWith("/dev/", StringComparison.Ordinal) && !full.StartsWith("/dev/shm/", StringComparison.Ordinal)) || full.StartsWith("/proc/", StringComparison.Ordinal)))
        {
            return false;
        }

        return FileStatus.Get(full, out _) is not { Exists: true } status || status.IsRegular || status.IsFolder;
    }

    private static void Claim(Dictionary<string, string> taken, string path, string what)
    {
        if (Identity(path) is string key)
        {
            taken.TryAdd(key, what);
        }
    }

    /// <summary>Whether two paths name the same file (character devices excepted).</summary>
    private static bool Same(string a, string b) => Identity(a) is string x && Identity(b) is string y && x == y;

    /// <summary>
    /// What a path names, through its symbolic links: "device:inode" for an existing file, the deepest existing
    /// folder's "device:inode" and the rest of the path for a new one, the resolved full path where statx is
    /// unavailable; null for a character device.
    /// </summary>
    private static string? Identity(string path)
    {
        if (path.Length == 0)
        {
            return null; // refused when it is opened
        }

        string full = FullPath(path);
        if (FileStatus.Get(full, out _) is not FileStatus status)
        {
            string resolved = SafeFileOutput.ResolveTarget(full);
            return OperatingSystem.IsLinux() ? resolved : resolved.ToUpperInvariant();
        }

        if (status.Exists)
        {
            return status.IsCharacterDevice ? null : $"{status.DeviceMajor}:{status.DeviceMinor}:{status.Inode}";
        }

        // A new file, or a link to one: its folder's identity and its name.
        string target = SafeFileOutput.ResolveTarget(full);
        string rest = Path.GetFileName(target);
        for (string? folder = Path.GetDirectoryName(target); folder is not null; folder = Path.GetDirectoryName(folder))
        {
            if (FileStatus.Get(folder, out _) is { Exists: true } found)
            {
                return $"{found.DeviceMajor}:{found.DeviceMinor}:{found.Inode}/{rest}";
            }

            rest = Path.GetFileName(folder) + "/" + rest;
        }

        return target;
    }

    private static string FullPath(string path)
    {
        try
        {
            return Path.GetFullPath(path);
        }
        catch (ArgumentException)
        {
            return path;
        }
    }
}
