namespace BvhAnimator.Cli;

/// <summary>
/// Where a command writes: standard output, or a file written through a temporary file in the same
/// folder that replaces the target only when <see cref="Commit"/> is called, so a failure never leaves
/// a truncated or half-overwritten file.
/// </summary>
internal sealed class OutputTarget : IDisposable
{
    private readonly string? _path;
    private readonly string? _tempPath;
    private readonly FileStream? _file;
    private bool _committed;

    private OutputTarget(Stream stream, string? path, string? tempPath, FileStream? file)
    {
        Stream = stream;
        _path = path;
        _tempPath = tempPath;
        _file = file;
    }

    public Stream Stream { get; }

    public static OutputTarget Open(string? path, Stream stdout)
    {
        if (path is null || path == "-")
        {
            return new OutputTarget(stdout, null, null, null);
        }

        string full = Path.GetFullPath(path);
        string? folder = Path.GetDirectoryName(full);
        if (Directory.Exists(full))
        {
            throw new CliErrorException($"{path}: error: the output path is a folder");
        }

        if (folder is null || !Directory.Exists(folder))
        {
            throw new CliErrorException($"{path}: error: the output folder '{folder}' does not exist");
        }

        string temp = Path.Combine(folder, $".{Path.GetFileName(full)}.{Environment.ProcessId}.{Guid.NewGuid():N}.tmp");
        try
        {
            var file = new FileStream(temp, FileMode.CreateNew, FileAccess.Write, FileShare.None, bufferSize: 1 << 16);
            return new OutputTarget(file, full, temp, file);
        }
        catch (UnauthorizedAccessException)
        {
            throw new CliErrorException($"{path}: error: cannot write to the folder '{folder}' (permission denied)");
        }
        catch (IOException e)
        {
            throw new CliErrorException($"{path}: error: cannot create the output file: {e.Message}");
        }
    }

    public void Commit()
    {
        Stream.Flush();
        if (_file is not null)
        {
            // No fsync: it costs a third of the run on multi-hundred-megabyte outputs. The rename is
            // atomic against any failure of this process; ext4's replace-by-rename heuristic also
            // flushes the data before the rename on a crash of the machine.
            _file.Flush(flushToDisk: false);
            _file.Dispose();
            File.Move(_tempPath!, _path!, overwrite: true);
        }

        _committed = true;
    }

    public void Dispose()
    {
        if (_file is not null && !_committed)
        {
            _file.Dispose();
            try
            {
                File.Delete(_tempPath!);
            }
            catch (IOException)
            {
                // Best effort: the target itself was never touched.
            }
            catch (UnauthorizedAccessException)
            {
                // Same.
            }
        }
    }
}

/// <summary>A failure to report as one line on stderr with exit code 1 (bad input or an unusable file).</summary>
internal sealed class CliErrorException(string message) : Exception(message);
