using BvhAnimator.Internal;

namespace BvhAnimator.IO;

/// <summary>What <c>statx</c> says about a path (Linux): its type and permission bits, owner, and identity (device and inode).</summary>
/// <param name="Exists">Whether the path names a file; false when the call failed (see <see cref="Get(string, out int)"/>'s errno).</param>
/// <param name="Mode">The file's type and permission bits (<c>st_mode</c>).</param>
/// <param name="Uid">The owner's user ID.</param>
/// <param name="Gid">The owner's group ID.</param>
/// <param name="Inode">The inode number.</param>
/// <param name="DeviceMajor">The major number of the device holding the file.</param>
/// <param name="DeviceMinor">The minor number of the device holding the file.</param>
public readonly record struct FileStatus(bool Exists, uint Mode, uint Uid, uint Gid, ulong Inode, uint DeviceMajor, uint DeviceMinor)
{
    private const uint TypeMask = 0xF000;

    /// <summary>A regular file (S_IFREG).</summary>
    public bool IsRegular => (Mode & TypeMask) == 0x8000;

    /// <summary>A folder (S_IFDIR).</summary>
    public bool IsFolder => (Mode & TypeMask) == 0x4000;

    /// <summary>A character device (S_IFCHR): a terminal, <c>/dev/null</c>.</summary>
    public bool IsCharacterDevice => (Mode & TypeMask) == 0x2000;

    /// <summary>The permission bits, with set-user-ID, set-group-ID and sticky.</summary>
    public uint Permissions => Mode & 0xFFF;

    /// <summary>Whether both name the same file (the same inode on the same device).</summary>
    public bool IsSameFileAs(FileStatus other) =>
        Exists && other.Exists && Inode == other.Inode && DeviceMajor == other.DeviceMajor && DeviceMinor == other.DeviceMinor;

    /// <summary>The status of <paramref name="path"/>, following symbolic links.</summary>
    /// <param name="path">The path.</param>
    /// <returns>The status (with <see cref="Exists"/> false when the call failed), or null where <c>statx</c> is not available (not Linux, or an old kernel).</returns>
    public static FileStatus? Get(string path) => Get(path, out _);

    /// <summary>The status of <paramref name="path"/>, following symbolic links, and why the call failed.</summary>
    /// <param name="path">The path.</param>
    /// <param name="errno">0, or the system's error number when the call failed (2 ENOENT, 13 EACCES, ...).</param>
    /// <returns>The status (with <see cref="Exists"/> false when the call failed), or null where <c>statx</c> is not available (not Linux, or an old kernel).</returns>
    public static FileStatus? Get(string path, out int errno)
    {
        ArgumentNullException.ThrowIfNull(path);
        return UnixNative.Statx(path, out errno);
    }
}
