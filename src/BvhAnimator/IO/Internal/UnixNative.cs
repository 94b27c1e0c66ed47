using System.Buffers.Binary;
using System.Runtime.InteropServices;
using BvhAnimator.IO;

namespace BvhAnimator.Internal;

/// <summary>The few libc calls the BCL has no API for: a file's type and identity, and changing a file's owner.</summary>
internal static partial class UnixNative
{
    private const int AtFdCwd = -100;
    private const uint StatxBasicStats = 0x7ff;
    private const int StatxSize = 256;

    /// <summary>
    /// <c>statx</c> of <paramref name="path"/>, following symbolic links (Linux only; its layout is the same on
    /// every architecture). Null when the call is unavailable; <paramref name="errno"/> says why a call failed.
    /// </summary>
    public static FileStatus? Statx(string path, out int errno)
    {
        errno = 0;
        if (!OperatingSystem.IsLinux())
        {
            return null;
        }

        byte[] buffer = new byte[StatxSize];
        int result;
        try
        {
            result = NativeStatx(AtFdCwd, path, 0, StatxBasicStats, buffer);
        }
        catch (Exception e) when (e is EntryPointNotFoundException or DllNotFoundException)
        {
            return null;
        }

        if (result != 0)
        {
            errno = Marshal.GetLastPInvokeError();
            return errno == 38 ? null : new FileStatus(false, 0, 0, 0, 0, 0, 0); // 38 = ENOSYS
        }

        ReadOnlySpan<byte> b = buffer;
        return new FileStatus(
            Exists: true,
            Mode: BitConverter.IsLittleEndian ? BinaryPrimitives.ReadUInt16LittleEndian(b[28..]) : BinaryPrimitives.ReadUInt16BigEndian(b[28..]),
            Uid: ReadUInt32(b[20..]),
            Gid: ReadUInt32(b[24..]),
            Inode: ReadUInt64(b[32..]),
            DeviceMajor: ReadUInt32(b[136..]),
            DeviceMinor: ReadUInt32(b[140..]));
    }

    /// <summary>Gives the open file the owner and group; false when the process may not (EPERM) or cannot.</summary>
    public static bool TryChangeOwner(SafeHandle file, uint uid, uint gid)
    {
        if (OperatingSystem.IsWindows())
        {
            return false;
        }

        try
        {
            return NativeFchown(checked((int)file.DangerousGetHandle()), uid, gid) == 0;
        }
        catch (Exception e) when (e is EntryPointNotFoundException or DllNotFoundException)
        {
            return false;
        }
    }

    /// <summary>Whether the open file is a terminal (<c>isatty</c>); false where that cannot be asked.</summary>
    public static bool IsTerminal(SafeHandle file)
    {
        if (OperatingSystem.IsWindows() || file.IsInvalid)
        {
            return false;
        }

        try
        {
            return NativeIsatty(checked((int)file.DangerousGetHandle())) == 1;
        }
        catch (Exception e) when (e is EntryPointNotFoundException or DllNotFoundException)
        {
            return false;
        }
    }

    private static uint ReadUInt32(ReadOnlySpan<byte> b) =>
        BitConverter.IsLittleEndian ? BinaryPrimitives.ReadUInt32LittleEndian(b) : BinaryPrimitives.ReadUInt32BigEndian(b);

    private static ulong ReadUInt64(ReadOnlySpan<byte> b) =>
        BitConverter.IsLittleEndian ? BinaryPrimitives.ReadUInt64LittleEndian(b) : BinaryPrimitives.ReadUInt64BigEndian(b);

    [LibraryImport("libc", EntryPoint = "statx", SetLastError = true, StringMarshalling = StringMarshalling.Utf8)]
    private static partial int NativeStatx(int dirfd, string path, int flags, uint mask, [Out] byte[] buffer);

    [LibraryImport("libc", EntryPoint = "isatty")]
    private static partial int NativeIsatty(int fd);

    [LibraryImport("libc", EntryPoint = "fchown", SetLastError = true)]
    private static partial int NativeFchown(int fd, uint owner, uint group);
}
