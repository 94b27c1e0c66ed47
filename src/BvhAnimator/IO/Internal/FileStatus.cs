namespace BvhAnimator.Internal;

/// <summary>What <c>statx</c> says about a path: its type and permission bits, owner, and identity (device and inode).</summary>
internal readonly record struct FileStatus(bool Exists, uint Mode, uint Uid, uint Gid, ulong Inode, uint DeviceMajor, uint DeviceMinor)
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
}
