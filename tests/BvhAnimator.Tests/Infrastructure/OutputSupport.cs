namespace BvhAnimator.Tests;

/// <summary>What the output-safety tests need beyond bash: a device node of their own, a tiny file system.</summary>
internal static class OutputSupport
{
    private static readonly Lazy<string?> s_deviceNode = new(() => Probe(
        "mknod node c 1 3 && test -c node && echo x > node",
        "only root can make a device node (mknod), and the tests do not run as root"));

    private static readonly Lazy<string?> s_tinyFileSystem = new(() => Probe(
        "mkdir small && unshare -m sh -c 'mount -t tmpfs -o size=1m none small && touch small/x'",
        "mounting a tmpfs in a private mount namespace (unshare -m) needs root, and the tests do not run as root"));

    /// <summary>Why the tests do not run as root on Unix, or null.</summary>
    public static string? WhyNotRoot => ProcessSupport.WhyNoBash ?? (CliProcess.IsRoot ? null : "only root can give a file another owner, and the tests do not run as root");

    /// <summary>Why no device node can be made and written in a temp folder, or null.</summary>
    public static string? WhyNoDeviceNode => s_deviceNode.Value;

    /// <summary>Why no 1 MB tmpfs can be mounted in a private mount namespace, or null.</summary>
    public static string? WhyNoTinyFileSystem => s_tinyFileSystem.Value;

    private static string? Probe(string script, string notRoot)
    {
        if (ProcessSupport.WhyNoBash is string noBash)
        {
            return noBash;
        }

        if (!CliProcess.IsRoot)
        {
            return notRoot;
        }

        string dir = Directory.CreateTempSubdirectory("bvhanimator-probe-").FullName;
        try
        {
            (int code, _, string stderr) = CliProcess.Bash($"cd '{dir}' && {script}");
            return code == 0 ? null : $"this machine refuses it ({stderr.Trim()})";
        }
        finally
        {
            Directory.Delete(dir, recursive: true);
        }
    }
}
