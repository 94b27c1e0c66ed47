using BvhAnimator.IO;

namespace BvhAnimator.Cli;

/// <summary>
/// Where a command writes: standard output, or a file written through <see cref="SafeFileOutput"/>
/// (a regular file is replaced atomically on <see cref="Commit"/>, a FIFO or device is written in place,
/// a symbolic link's target is replaced), so a failure never leaves a truncated or half-overwritten file.
/// </summary>
internal sealed class OutputTarget : IDisposable
{
    private readonly SafeFileOutput? _file;

    private OutputTarget(Stream stream, SafeFileOutput? file)
    {
        Stream = stream;
        _file = file;
    }

    public Stream Stream { get; }

    /// <summary>Whether what is written goes into the output at once (standard output, a FIFO, a device), not to a temporary file renamed on <see cref="Commit"/>.</summary>
    public bool IsInPlace => _file?.IsInPlace ?? true;

    /// <summary>Refuses binary output (--format <paramref name="format"/>) to standard output when it is a terminal.</summary>
    /// <exception cref="UsageException">The output is standard output (<paramref name="path"/> null or "-") and a terminal.</exception>
    public static void RefuseTerminal(string? path, string format)
    {
        if (path is null or "-" && !Console.IsOutputRedirected)
        {
            throw TerminalRefused("standard output", format);
        }
    }

    /// <summary>Opens <paramref name="path"/> (standard output for null or "-").</summary>
    /// <param name="path">The <c>-o</c> value.</param>
    /// <param name="stdout">Standard output.</param>
    /// <param name="input">
    /// The input being read, which the output may not be (refused as a usage error); null for a command
    /// that reads its whole input before writing (convert) and may therefore write in place.
    /// </param>
    /// <param name="binary">
    /// The --format word of a binary output (npy, npz, glb), which is refused when what was opened is a terminal,
    /// whatever its name (<c>-</c>, <c>/dev/stdout</c>, <c>/dev/tty</c>); null for text.
    /// </param>
    public static OutputTarget Open(string? path, Stream stdout, string? input, string? binary = null)
    {
        if (path is null || path == "-")
        {
            if (binary is not null && stdout is FileStream direct && SafeFileOutput.IsTerminalFile(direct))
            {
                throw TerminalRefused("standard output", binary);
            }

            return new OutputTarget(stdout, null);
        }

        if (path.Length == 0)
        {
            throw new UsageException("-o needs a file name, not an empty string");
        }

        if (input is not null && input != "-" && SafeFileOutput.IsSameFile(input, path))
        {
            throw new UsageException($"the output '{path}' is the input '{input}'; write to another file");
        }

        SafeFileOutput file;
        try
        {
            file = SafeFileOutput.Open(path);
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException)
        {
            throw new CliErrorException($"{path}: error: {e.Message}");
        }

        if (binary is not null && file.IsTerminal)
        {
            file.Dispose();
            throw TerminalRefused($"-o '{path}'", binary);
        }

        return new OutputTarget(file.Stream, file);
    }

    private static UsageException TerminalRefused(string what, string format) =>
        new($"--format {format} is binary and {what} is a terminal: write to a file with -o FILE.{format}, or redirect it");

    public void Commit()
    {
        if (_file is null)
        {
            Stream.Flush();
            return;
        }

        // No fsync: it costs a third of the run on multi-hundred-megabyte outputs. The rename is
        // atomic against any failure of this process; ext4's replace-by-rename heuristic also
        // flushes the data before the rename on a crash of the machine.
        _file.Commit(flushToDisk: false);
    }

    public void Dispose() => _file?.Dispose();
}

/// <summary>A failure to report as one line on stderr with exit code 1 (bad input or an unusable file).</summary>
internal sealed class CliErrorException(string message) : Exception(message);
