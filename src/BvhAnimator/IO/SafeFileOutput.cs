using System.Text;
using BvhAnimator.Internal;

namespace BvhAnimator.IO;

/// <summary>
/// The one way this library and its command-line program write a file by path, so that output never
/// destroys what it does not own:
/// <list type="bullet">
/// <item>a regular file (new or existing) is written to a hidden temporary file in the same folder that
/// replaces it in one rename on <see cref="Commit"/>, keeping the old file's permission bits (and owner
/// where the process may); an existing file the user could not open for writing is refused;</item>
/// <item>a symbolic link is followed: its final target is replaced and the link stays a link;</item>
/// <item>anything else (a FIFO, a device, a socket) is opened and written in place, never replaced;</item>
/// <item>the temporary file is deleted on every failure and on disposal, and by <see cref="TemporaryOutputFiles.Abandon"/>
/// (which a host calls from its own signal handler).</item>
/// </list>
/// </summary>
public sealed class SafeFileOutput : IDisposable
{
    /// <summary>The longest file name (in UTF-8 bytes) most file systems take (NAME_MAX).</summary>
    internal const int MaxNameBytes = 255;

    private readonly Stream _file;
    private readonly OutputFileStream _stream;
    private readonly string _target;
    private readonly string? _temporary;
    private bool _done;

    private SafeFileOutput(Stream file, string path, string target, string? temporary)
    {
        _file = file;
        _stream = new OutputFileStream(file, path, seekable: temporary is not null && file.CanSeek);
        _target = target;
        _temporary = temporary;
    }

    /// <summary>Where the bytes go until <see cref="Commit"/>: seekable over a temporary file (so an archive can fill its entries in place), forward only when written in place.</summary>
    public Stream Stream => _stream;

    /// <summary>Whether an open file is a terminal (a tty), such as standard output when nothing redirects it; false off Unix.</summary>
    /// <param name="file">An open file.</param>
    /// <returns>True when <c>isatty</c> says so.</returns>
    public static bool IsTerminalFile(FileStream file)
    {
        ArgumentNullException.ThrowIfNull(file);
        return UnixNative.IsTerminal(file.SafeFileHandle);
    }

    /// <summary>Whether the output is written into the file itself (a FIFO, a device, <c>/dev/fd/N</c>) rather than a temporary file renamed over it.</summary>
    public bool IsInPlace => _temporary is null;

    /// <summary>Whether the file opened is a terminal (a device written in place, such as <c>/dev/tty</c>, or <c>/dev/stdout</c> on one).</summary>
    public bool IsTerminal => _file is FileStream file && UnixNative.IsTerminal(file.SafeFileHandle);

    /// <summary>Opens <paramref name="path"/> for writing under the rules above.</summary>
    /// <exception cref="ArgumentException">The path is empty.</exception>
    /// <exception cref="DirectoryNotFoundException">The folder does not exist.</exception>
    /// <exception cref="UnauthorizedAccessException">The file, or for a new file its folder, may not be written.</exception>
    /// <exception cref="IOException">The path is a folder, or the file cannot be created or opened.</exception>
    public static SafeFileOutput Open(string path, int bufferSize = 1 << 16)
    {
        ArgumentException.ThrowIfNullOrEmpty(path);
        string full = Path.GetFullPath(path);
        FileStatus? status = Stat(full);
        if (status is { Exists: true, IsFolder: true } || Directory.Exists(full))
        {
            throw new IOException("the output path is a folder");
        }

        if (status is { Exists: true, IsRegular: false } || (status is null && IsDeviceFallback(full)))
        {
            return OpenInPlace(path, full, FileMode.Open, bufferSize);
        }

        if (OpenFileLink(full) is int descriptor && File.Exists(full))
        {
            // /dev/stdout, /dev/fd/N: a file this process already has open (here a regular one, where the
            // shell's redirection put it). Standard output and error are written at the offset they share
            // with the shell and other commands; another descriptor after what its file holds.
            return descriptor switch
            {
                1 => new SafeFileOutput(Console.OpenStandardOutput(), path, full, null),
                2 => new SafeFileOutput(Console.OpenStandardError(), path, full, null),
                _ => OpenInPlace(path, full, FileMode.Append, bufferSize),
            };
        }

        // A regular file or a new one: through every symbolic link to the file that is replaced.
        string target = ResolveTarget(full);
        if (!string.Equals(target, full, StringComparison.Ordinal))
        {
            status = Stat(target);
        }

        string folder = Path.GetDirectoryName(target) ?? throw new IOException("the output path does not name a file");
        if (!Directory.Exists(folder))
        {
            throw new DirectoryNotFoundException($"the output folder '{folder}' does not exist");
        }

        bool exists = status?.Exists ?? File.Exists(target);
        if (exists)
        {
            CheckWritable(path, target);
            if (status is null && !OperatingSystem.IsWindows())
            {
                // Without statx the mode is still kept; the owner is left as the process's (-1: unchanged).
                status = new FileStatus(true, 0x8000 | (uint)File.GetUnixFileMode(target), uint.MaxValue, uint.MaxValue, 0, 0, 0);
            }
        }

        return CreateTemporary(path, target, folder, exists ? status : null, bufferSize);
    }

    /// <summary>
    /// Whether <paramref name="a"/> and <paramref name="b"/> are the same existing file: the same device and
    /// inode (so hard links and symbolic links count), or where that cannot be read, the same resolved full path.
    /// </summary>
    /// <param name="a">A path.</param>
    /// <param name="b">Another path.</param>
    /// <returns>True when both name one existing file; false when either is empty.</returns>
    /// <exception cref="ArgumentNullException"><paramref name="a"/> or <paramref name="b"/> is null.</exception>
    public static bool IsSameFile(string a, string b)
    {
        ArgumentNullException.ThrowIfNull(a);
        ArgumentNullException.ThrowIfNull(b);
        if (a.Length == 0 || b.Length == 0)
        {
            return false;
        }

        if (UnixNative.Statx(a, out _) is FileStatus sa && UnixNative.Statx(b, out _) is FileStatus sb)
        {
            return sa.IsSameFileAs(sb);
        }

        StringComparison comparison = OperatingSystem.IsLinux() ? StringComparison.Ordinal : StringComparison.OrdinalIgnoreCase;
        return File.Exists(a) && string.Equals(ResolveTarget(Path.GetFullPath(a)), ResolveTarget(Path.GetFullPath(b)), comparison);
    }

    /// <summary>Makes the output final: flushes it and, for a regular file, renames the temporary file onto the target.</summary>
    /// <param name="flushToDisk">Also ask the system to write the data to the disk before the rename (fsync).</param>
    public void Commit(bool flushToDisk = false)
    {
        _stream.FlushAndClose(flushToDisk);
        if (_temporary is not null)
        {
            bool committed = TemporaryFiles.TryCommit(_temporary, () => File.Move(_temporary, _target, overwrite: true));
            _done = true;
            if (!committed)
            {
                throw new IOException("the process is ending");
            }
        }

        _done = true;
    }

    /// <summary>Without <see cref="Commit"/>: closes the output and deletes the temporary file; the target is untouched.</summary>
    public void Dispose()
    {
        if (_done)
        {
            return;
        }

        _done = true;
        try
        {
            _file.Dispose();
        }
        catch (Exception e) when (e is IOException or ArgumentOutOfRangeException)
        {
            // The final flush failed (a full disk, EFBIG): the temporary file goes anyway.
        }
        finally
        {
            if (_temporary is not null)
            {
                TemporaryFiles.Delete(_temporary);
            }
        }
    }

    /// <summary>The temporary file's name: hidden, unique, and never longer than <see cref="MaxNameBytes"/>.</summary>
    internal static string TemporaryName(string fileName)
    {
        string suffix = $".{Environment.ProcessId}.{Guid.NewGuid():N}.tmp";
        int room = MaxNameBytes - 1 - suffix.Length;
        string visible = fileName;
        while (Encoding.UTF8.GetByteCount(visible) > room)
        {
            // Drop one whole character (a surrogate pair stays whole).
            visible = visible[..^(visible.Length >= 2 && char.IsLowSurrogate(visible[^1]) ? 2 : 1)];
        }

        return "." + visible + suffix;
    }

    /// <summary>The full path with every symbolic link followed to its final target (which need not exist): the file <see cref="Open"/> replaces.</summary>
    /// <param name="full">A full path (<see cref="Path.GetFullPath(string)"/>).</param>
    /// <returns>The final target's full path; <paramref name="full"/> itself when it is not a link, or when the links loop.</returns>
    /// <exception cref="ArgumentNullException"><paramref name="full"/> is null.</exception>
    public static string ResolveTarget(string full)
    {
        ArgumentNullException.ThrowIfNull(full);
        try
        {
            FileSystemInfo? final = new FileInfo(full).ResolveLinkTarget(returnFinalTarget: true);
            return final is null ? full : Path.GetFullPath(final.FullName);
        }
        catch (IOException)
        {
            // A loop of links: opening it reports the error.
            return full;
        }
    }

    private static FileStatus? Stat(string target)
    {
        FileStatus? status = UnixNative.Statx(target, out int errno);
        return status is { Exists: false } && errno is not (2 or 20) ? null : status; // 2 = ENOENT, 20 = ENOTDIR
    }

    /// <summary>Without statx: device nodes are told apart by where they live.</summary>
    private static bool IsDeviceFallback(string full) =>
        !OperatingSystem.IsWindows() && full.StartsWith("/dev/", StringComparison.Ordinal) && !full.StartsWith("/dev/shm/", StringComparison.Ordinal)
        && File.Exists(full);

    /// <summary>
    /// The descriptor that /dev/stdout, /dev/stderr, /dev/fd/N or /proc/self/fd/N names (-1 for another
    /// process's), or null for any other path.
    /// </summary>
    private static int? OpenFileLink(string full)
    {
        if (OperatingSystem.IsWindows())
        {
            return null;
        }

        if (full is "/dev/stdout" or "/dev/stderr")
        {
            return full == "/dev/stdout" ? 1 : 2;
        }

        string? number = full.StartsWith("/dev/fd/", StringComparison.Ordinal) ? full["/dev/fd/".Length..]
            : full.StartsWith("/proc/self/fd/", StringComparison.Ordinal) ? full["/proc/self/fd/".Length..]
            : full.StartsWith("/proc/", StringComparison.Ordinal) && full.Contains("/fd/", StringComparison.Ordinal) ? ""
            : null;
        return number is null ? null
            : int.TryParse(number, System.Globalization.NumberStyles.None, System.Globalization.CultureInfo.InvariantCulture, out int fd) ? fd
            : -1;
    }

    /// <summary>Like the shell's <c>&gt;</c>: a FIFO, a device or an open file's link is opened and written, never replaced.</summary>
    private static SafeFileOutput OpenInPlace(string path, string full, FileMode mode, int bufferSize)
    {
        try
        {
            var file = new FileStream(full, mode, FileAccess.Write, FileShare.ReadWrite, bufferSize);
            return new SafeFileOutput(file, path, full, null);
        }
        catch (UnauthorizedAccessException)
        {
            throw new UnauthorizedAccessException($"cannot write '{path}' (permission denied)");
        }
    }

    /// <summary>The shell's <c>&gt;</c> opens an existing file for writing: whoever could not do that may not replace it.</summary>
    private static void CheckWritable(string path, string target)
    {
        try
        {
            using var probe = new FileStream(target, FileMode.Open, FileAccess.Write, FileShare.ReadWrite | FileShare.Delete, bufferSize: 0);
        }
        catch (UnauthorizedAccessException)
        {
            throw new UnauthorizedAccessException($"cannot write '{path}' (permission denied)");
        }
    }

    private static SafeFileOutput CreateTemporary(string path, string target, string folder, FileStatus? old, int bufferSize)
    {
        string temporary = Path.Combine(folder, TemporaryName(Path.GetFileName(target)));
        var options = new FileStreamOptions { Mode = FileMode.CreateNew, Access = FileAccess.Write, Share = FileShare.None, BufferSize = bufferSize };
        if (old is not null && !OperatingSystem.IsWindows())
        {
            options.UnixCreateMode = UnixFileMode.UserRead | UnixFileMode.UserWrite;
        }

        if (!TemporaryFiles.TryAdd(temporary))
        {
            throw new IOException("the process is ending");
        }

        FileStream? file = null;
        try
        {
            file = new FileStream(temporary, options);
            if (old is FileStatus o && !OperatingSystem.IsWindows())
            {
                // The owner first: changing it clears set-user-ID, which the mode then restores.
                UnixNative.TryChangeOwner(file.SafeFileHandle, o.Uid, o.Gid);
                File.SetUnixFileMode(file.SafeFileHandle, (UnixFileMode)o.Permissions);
            }

            return new SafeFileOutput(file, path, target, temporary);
        }
        catch (UnauthorizedAccessException)
        {
            Fail(file, temporary);
            throw new UnauthorizedAccessException($"cannot write to the folder '{folder}' (permission denied)");
        }
        catch
        {
            Fail(file, temporary);
            throw;
        }
    }

    private static void Fail(FileStream? file, string temporary)
    {
        file?.Dispose();
        TemporaryFiles.Delete(temporary);
    }
}
