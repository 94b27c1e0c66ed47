using System.Runtime.Versioning;
using System.Text;
using BvhAnimator.IO;

namespace BvhAnimator.Tests;

/// <summary>
/// Output never destroys what it does not own: devices and FIFOs are written in place, links are followed,
/// an input is never overwritten, a file the user could not write is refused, and no temporary file outlives
/// a failure, a full disk, a file-size limit or a signal.
/// </summary>
[UnsupportedOSPlatform("windows")]
public sealed class OutputSafetyTests : IDisposable
{
    private static readonly string s_kneel = TestPaths.DataFile("opencollar_kneel.bvh");
    private static readonly string s_perfume = TestPaths.DataFile("perfume_A_test.bvh");
    private readonly string _dir = Directory.CreateTempSubdirectory("bvhanimator-output-").FullName;

    public void Dispose()
    {
        foreach (string folder in Directory.EnumerateDirectories(_dir, "*", SearchOption.AllDirectories))
        {
            File.SetUnixFileMode(folder, (UnixFileMode)0b111_111_111);
        }

        File.SetUnixFileMode(_dir, (UnixFileMode)0b111_000_000);

        Directory.Delete(_dir, recursive: true);
    }

    [Fact]
    public void Run_EmptyInputPath_IsAUsageError()
    {
        CliResult result = CliRunner.Run("");
        Assert.Equal(2, result.ExitCode);
        Assert.StartsWith("bvhanimator: error: an input file name cannot be an empty string\n", result.Stderr, StringComparison.Ordinal);
    }

    [Theory]
    [InlineData("positions")]
    [InlineData("convert")]
    public void Run_EmptyOutputPath_IsAUsageError(string command)
    {
        CliResult result = CliRunner.Run(command, s_kneel, "-o", "");
        Assert.Equal(2, result.ExitCode);
        Assert.StartsWith("bvhanimator: error: -o needs a file name, not an empty string\n", result.Stderr, StringComparison.Ordinal);
    }

    [Fact]
    public void Convert_EmptyOutputPathWithASideBuffer_IsAUsageErrorNotACrash()
    {
        // Found by the CLI fuzz (run 109,114 of a million): the .bin's name was derived from "" before -o was checked.
        CliResult result = CliRunner.Run("convert", "-o", Path.Combine(_dir, "x.bvh"), s_kneel, "--output", "", "-f", "gltf", "--bin");
        Assert.Equal(2, result.ExitCode);
        Assert.StartsWith("bvhanimator: error: -o needs a file name, not an empty string\n", result.Stderr, StringComparison.Ordinal);
    }

    [BashTheory]
    [InlineData("positions", "same")]
    [InlineData("positions", "hardlink")]
    [InlineData("positions", "symlink")]
    [InlineData("render", "same")]
    [InlineData("render", "hardlink")]
    [InlineData("matrices", "symlink")]
    [InlineData("sample", "hardlink")]
    public void Run_OutputIsTheInput_IsRefusedWithExitTwoAndLeavesTheInput(string command, string how)
    {
        string input = Copy(s_kneel, "take.bvh");
        string output = Path.Combine(_dir, "out.bvh");
        switch (how)
        {
            case "same":
                output = input;
                break;
            case "hardlink":
                Assert.Equal(0, CliProcess.Bash($"ln '{input}' '{output}'").ExitCode);
                break;
            default:
                File.CreateSymbolicLink(output, input);
                break;
        }

        string[] extra = command switch
        {
            "render" => ["--format", "svg"],
            "sample" => ["--time", "0.5"],
            _ => [],
        };
        CliResult result = CliRunner.Run([command, input, "-o", output, .. extra]);

        Assert.Equal(2, result.ExitCode);
        Assert.StartsWith($"bvhanimator: error: the output '{output}' is the input '{input}'; write to another file\n", result.Stderr, StringComparison.Ordinal);
        Assert.Equal(File.ReadAllBytes(s_kneel), File.ReadAllBytes(input));
    }

    [Fact]
    public void Convert_OutputIsTheInput_RewritesItInPlace()
    {
        string input = Copy(s_kneel, "take.bvh");
        string expected = BvhWriter.WriteToString(BvhParser.ParseFile(s_kneel, BvhParseOptions.Default));

        CliResult result = CliRunner.Run("convert", input, "-o", input);

        Assert.True(result.ExitCode == 0, result.Stderr);
        Assert.Equal(expected, File.ReadAllText(input));
        Assert.Equal([input], Directory.GetFileSystemEntries(_dir));
    }

    [BashFact]
    public void Positions_OutputIsAFifo_WritesIntoItAndLeavesTheFifo()
    {
        string fifo = Path.Combine(_dir, "pipe");
        string copy = Path.Combine(_dir, "copy.csv");
        (int code, string stdout, string stderr) = CliProcess.Bash(
            $"mkfifo '{fifo}' && {{ timeout 60 cat '{fifo}' > '{copy}' & }}; reader=$!; $CLI '{s_kneel}' -f csv -o '{fifo}'; rc=$?; "
            + $"if [ -p '{fifo}' ]; then wait $reader; echo fifo; else kill $reader; fi; echo rc=$rc");

        Assert.True(code == 0, stderr);
        Assert.Equal("fifo\nrc=0\n", stdout);
        Assert.Equal(CliRunner.Run(s_kneel, "-f", "csv").StdoutBytes, File.ReadAllBytes(copy));
    }

    [DeviceNodeFact]
    public void Positions_OutputIsACharacterDevice_WritesIntoItAndLeavesTheDevice()
    {
        // A private node with /dev/null's numbers (1,3): the system's own is never touched.
        string node = Path.Combine(_dir, "null");
        (int code, string stdout, string stderr) = CliProcess.Bash(
            $"mknod '{node}' c 1 3 && $CLI '{s_kneel}' -o '{node}'; echo rc=$?; test -c '{node}' && stat -c %t,%T '{node}'");

        Assert.True(code == 0, stderr);
        Assert.Equal("rc=0\n1,3\n", stdout);
        Assert.Equal([node], Directory.GetFileSystemEntries(_dir));
    }

    [BashFact]
    public void Positions_OutputIsAnOpenFileDescriptor_WritesIntoTheSharedFile()
    {
        // /dev/fd/1 (not /dev/stdout: a failing run must never replace the system's own) names the shell's file.
        string shared = Path.Combine(_dir, "shared.txt");
        (int code, _, string stderr) = CliProcess.Bash($"(echo first; $CLI '{s_kneel}' -f csv --frames 0 -o /dev/fd/1; echo last) > '{shared}'");

        Assert.True(code == 0, stderr);
        string[] lines = File.ReadAllLines(shared);
        Assert.Equal("first", lines[0]);
        Assert.Equal("frame,time,joint,x,y,z", lines[1]);
        Assert.Equal("last", lines[^1]);
        Assert.Equal([shared], Directory.GetFileSystemEntries(_dir));
    }

    [BashFact]
    public void Positions_OutputIsASymlink_ReplacesItsTargetAndKeepsTheLink()
    {
        string target = Path.Combine(_dir, "real.csv");
        File.WriteAllText(target, "old");
        string link = Path.Combine(_dir, "link.csv");
        File.CreateSymbolicLink(link, "real.csv");

        CliResult result = CliRunner.Run(s_kneel, "-f", "csv", "-o", link);

        Assert.True(result.ExitCode == 0, result.Stderr);
        Assert.Equal("real.csv", new FileInfo(link).LinkTarget);
        Assert.Equal(CliRunner.Run(s_kneel, "-f", "csv").StdoutBytes, File.ReadAllBytes(target));
        Assert.Equal(2, Directory.GetFileSystemEntries(_dir).Length);
    }

    [BashFact]
    public void Positions_ExistingFileWithMode0600_KeepsTheMode()
    {
        string output = Path.Combine(_dir, "private.csv");
        File.WriteAllText(output, "old");
        File.SetUnixFileMode(output, UnixFileMode.UserRead | UnixFileMode.UserWrite);

        CliResult result = CliRunner.Run(s_kneel, "-o", output);

        Assert.True(result.ExitCode == 0, result.Stderr);
        Assert.Equal(UnixFileMode.UserRead | UnixFileMode.UserWrite, File.GetUnixFileMode(output));
        Assert.NotEqual("old", File.ReadAllText(output));
    }

    [RootFact]
    public void Positions_ExistingFileOfAnotherUser_KeepsItsOwnerAndGroup()
    {
        string output = Path.Combine(_dir, "theirs.csv");
        File.WriteAllText(output, "old");
        Assert.Equal(0, CliProcess.Bash($"chown 65534:65534 '{output}'").ExitCode);

        CliResult result = CliRunner.Run(s_kneel, "-o", output);

        Assert.True(result.ExitCode == 0, result.Stderr);
        Assert.Equal("65534:65534\n", CliProcess.Bash($"stat -c %u:%g '{output}'").Stdout);
        Assert.NotEqual("old", File.ReadAllText(output));
    }

    [BashFact]
    public void WriteFile_ExistingFileWithMode0640_KeepsTheMode()
    {
        string output = Path.Combine(_dir, "take.bvh");
        File.WriteAllText(output, "old");
        const UnixFileMode mode = UnixFileMode.UserRead | UnixFileMode.UserWrite | UnixFileMode.GroupRead;
        File.SetUnixFileMode(output, mode);

        BvhWriter.WriteFile(BvhParser.ParseFile(s_kneel, BvhParseOptions.Default), output);

        Assert.Equal(mode, File.GetUnixFileMode(output));
        Assert.StartsWith("HIERARCHY", File.ReadAllText(output), StringComparison.Ordinal);
    }

    [UnprivilegedFact]
    public void Positions_ReadOnlyExistingFileAsUnprivilegedUser_IsRefusedAndLeftUnchanged()
    {
        // The folder lets anyone create and rename files; the file itself is read-only (and, as root, root's).
        string input = Copy(s_kneel, "take.bvh");
        string output = Path.Combine(_dir, "out.csv");
        File.WriteAllText(output, "old");
        File.SetUnixFileMode(output, (UnixFileMode)0b100_100_100);
        File.SetUnixFileMode(_dir, (UnixFileMode)0b111_111_111);

        (int code, _, string stderr) = CliProcess.Bash($"{ProcessSupport.UnprivilegedCli(_dir)} '{input}' -f csv -o '{output}'");

        Assert.Equal(1, code);
        Assert.Equal($"{output}: error: cannot write '{output}' (permission denied)", stderr.Trim());
        Assert.Equal("old", File.ReadAllText(output));
        Assert.Equal((UnixFileMode)0b100_100_100, File.GetUnixFileMode(output));
    }

    [BashTheory]
    [InlineData("TERM", 143)]
    [InlineData("INT", 130)]
    [InlineData("HUP", 129)]
    public void Positions_SignalDuringALongRun_LeavesNoTemporaryFile(string signal, int status)
    {
        string input = WriteLongInput(60_000);
        string[] before = Directory.GetFileSystemEntries(_dir);

        (int code, string stdout, string stderr) = CliProcess.Bash(SignalDuringRun(input, "-f csv -o out.csv", signal, "ls -A | grep -c '[.]tmp$'"));

        Assert.True(code == 0, stderr);
        Assert.Equal($"1\nrc={status}\n", stdout);
        Assert.Equal(before, Directory.GetFileSystemEntries(_dir));
    }

    [BashTheory]
    [InlineData("TERM", 143, "-f csv -o out.csv")]
    [InlineData("HUP", 129, "-f npz -o out.npz")]
    [InlineData("INT", 130, "-f csv -o out.csv")]
    public void Positions_SignalDuringALongRun_LeavesNothingInTmpdir(string signal, int status, string output)
    {
        // The runtime of a JIT build makes its diagnostics pipes and socket in TMPDIR (clr-debug-pipe-PID-*,
        // dotnet-diagnostic-PID-*), and removes them only on a normal exit: the program's signal handler does.
        string input = WriteLongInput(60_000);
        string tmp = Path.Combine(_dir, "tmp");
        Directory.CreateDirectory(tmp);

        (int code, string stdout, string stderr) = CliProcess.Bash(
            SignalDuringRun(input, output, signal, "ls -A tmp | grep -c ."),
            new Dictionary<string, string> { ["TMPDIR"] = tmp });

        Assert.True(code == 0, stderr);
        Assert.Matches($"^[0-9]+\nrc={status}\n$", stdout);
        Assert.Empty(Directory.GetFileSystemEntries(tmp));
        Assert.False(File.Exists(Path.Combine(_dir, Path.GetFileName(output.Split(' ')[^1]))));
    }

    /// <summary>
    /// A script that runs the CLI on <paramref name="input"/> through a FIFO that stops halfway and stays open,
    /// so that the run is certainly still going (its temporary file written in part) when
    /// <paramref name="signal"/> comes, however fast it is; it prints <paramref name="probe"/>'s output at that
    /// moment, then <c>rc=</c> and the CLI's exit status. Job control (<c>set -m</c>) keeps SIGINT's default
    /// for the background jobs (bash ignores it otherwise); the feeder is a job of its own, so that
    /// <c>wait</c> waits for the CLI alone and the script ends as soon as the CLI does.
    /// </summary>
    private string SignalDuringRun(string input, string arguments, string signal, string probe) =>
        $"set -m; cd '{_dir}'; mkfifo feed; {{ head -c 400000 '{input}'; exec sleep 60; }} >feed 2>/dev/null & feeder=$!; "
        + $"$CLI - {arguments} <feed & pid=$!; "
        + "for i in $(seq 1200); do ls -A | grep -q '[.]tmp$' && break; sleep 0.05; done; "
        + $"{probe}; kill -{signal} $pid; wait $pid; echo rc=$?; kill $feeder; wait $feeder 2>/dev/null; rm feed; true";

    [BashFact]
    public void Positions_FileSizeLimit_IsAOneLineErrorAndLeavesNoTemporaryFile()
    {
        string input = Copy(s_kneel, "take.bvh");

        // 64 KB of the 115 KB output. W^X off: the runtime's double-mapped memory is a file the limit would refuse.
        (int code, string stdout, string stderr) = CliProcess.Bash(
            $"cd '{_dir}'; ulimit -f 64; $CLI take.bvh -f csv -o out.csv; echo rc=$?",
            new Dictionary<string, string> { ["DOTNET_EnableWriteXorExecute"] = "0" });

        Assert.True(code == 0, stderr);
        Assert.Equal("rc=1\n", stdout);
        Assert.Equal("bvhanimator: error: cannot write 'out.csv': File too large (the file-size limit, ulimit -f, was reached)", stderr.Trim());
        Assert.Equal([input], Directory.GetFileSystemEntries(_dir));
    }

    [TinyFileSystemFact]
    public void Positions_FullFileSystem_IsAOneLineErrorAndLeavesNoTemporaryFile()
    {
        string input = Copy(s_perfume, "take.bvh");
        string small = Path.Combine(_dir, "small");
        Directory.CreateDirectory(small);

        // 1 MB of room for about 2 MB of CSV; the mount lives only in the private namespace.
        (int code, string stdout, string stderr) = CliProcess.Bash(
            $"unshare -m bash -c \"mount -t tmpfs -o size=1m none '{small}' && $CLI '{input}' -f csv -o '{small}/out.csv'; echo rc=\\$?; ls -A '{small}'\"");

        Assert.True(code == 0, stderr);
        Assert.Equal("rc=1\n", stdout);
        Assert.Equal($"bvhanimator: error: cannot write '{small}/out.csv': No space left on device", stderr.Trim());
    }

    [Fact]
    public void Positions_FileNameOf250Bytes_IsWritten()
    {
        string output = Path.Combine(_dir, new string('é', 123) + ".csv");
        Assert.Equal(250, Encoding.UTF8.GetByteCount(Path.GetFileName(output)));

        CliResult result = CliRunner.Run(s_kneel, "-f", "csv", "-o", output);

        Assert.True(result.ExitCode == 0, result.Stderr);
        Assert.Equal(CliRunner.Run(s_kneel, "-f", "csv").StdoutBytes, File.ReadAllBytes(output));
        Assert.Equal([output], Directory.GetFileSystemEntries(_dir));
    }

    [Theory]
    [InlineData(1)]
    [InlineData(200)]
    [InlineData(255)]
    public void TemporaryName_AnyLength_IsHiddenUniqueAndWithinTheLimit(int length)
    {
        string name = new string('é', length / 2) + (length % 2 == 1 ? "x" : "");
        string first = SafeFileOutput.TemporaryName(name);
        string second = SafeFileOutput.TemporaryName(name);

        Assert.StartsWith(".", first, StringComparison.Ordinal);
        Assert.EndsWith(".tmp", first, StringComparison.Ordinal);
        Assert.NotEqual(first, second);
        Assert.InRange(Encoding.UTF8.GetByteCount(first), 1, SafeFileOutput.MaxNameBytes);
    }

    private string Copy(string source, string name)
    {
        string path = Path.Combine(_dir, name);
        File.Copy(source, path);
        return path;
    }

    /// <summary>The opencollar take with its frames repeated to <paramref name="frames"/> frames: a run of some seconds.</summary>
    private string WriteLongInput(int frames)
    {
        string[] lines = File.ReadAllLines(s_kneel);
        int header = Array.FindIndex(lines, l => l.StartsWith("Frames:", StringComparison.Ordinal));
        string[] motion = [.. lines.Skip(header + 2).Where(l => l.Trim().Length > 0)];
        string path = Path.Combine(_dir, "long.bvh");
        using (var writer = new StreamWriter(path) { NewLine = "\n" })
        {
            foreach (string line in lines.Take(header))
            {
                writer.WriteLine(line);
            }

            writer.WriteLine($"Frames: {frames}");
            writer.WriteLine(lines[header + 1]);
            for (int i = 0; i < frames; i++)
            {
                writer.WriteLine(motion[i % motion.Length]);
            }
        }

        return path;
    }
}
