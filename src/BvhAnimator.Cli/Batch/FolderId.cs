using BvhAnimator.IO;

namespace BvhAnimator.Cli;

/// <summary>
/// Which real folder a path names: its device and inode (statx, on Linux), or where that cannot be read,
/// its full path with symbolic links resolved (compared ignoring case off Linux).
/// </summary>
internal readonly record struct FolderId(ulong Inode, uint DeviceMajor, uint DeviceMinor, string? RealPath)
{
    public bool Equals(FolderId other) =>
        RealPath is null
            ? other.RealPath is null && Inode == other.Inode && DeviceMajor == other.DeviceMajor && DeviceMinor == other.DeviceMinor
            : string.Equals(RealPath, other.RealPath, OperatingSystem.IsLinux() ? StringComparison.Ordinal : StringComparison.OrdinalIgnoreCase);

    public override int GetHashCode() =>
        RealPath is null ? HashCode.Combine(Inode, DeviceMajor, DeviceMinor) : StringComparer.OrdinalIgnoreCase.GetHashCode(RealPath);

    public static FolderId FromStatus(FileStatus status) => new(status.Inode, status.DeviceMajor, status.DeviceMinor, null);

    /// <summary>The folder at <paramref name="path"/> (links followed), or null when it is none or cannot be read.</summary>
    public static FolderId? Of(string path)
    {
        if (path.Length == 0)
        {
            return null;
        }

        if (FileStatus.Get(path, out _) is FileStatus status)
        {
            return status.IsFolder ? FromStatus(status) : null;
        }

        return Directory.Exists(path) ? new FolderId(0, 0, 0, ResolvedPath(path)) : null;
    }

    /// <summary>The full path of <paramref name="path"/>, the link it is (if any) resolved to its final target.</summary>
    public static string ResolvedPath(string path)
    {
        string full = Path.GetFullPath(path);
        try
        {
            return Path.TrimEndingDirectorySeparator(new DirectoryInfo(full).ResolveLinkTarget(returnFinalTarget: true)?.FullName ?? full);
        }
        catch (IOException)
        {
            return Path.TrimEndingDirectorySeparator(full);
        }
    }
}
