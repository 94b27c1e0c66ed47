namespace BvhAnimator.Tests;

/// <summary>
/// What the machine offers the process-level tests. Each property is null when the facility is there,
/// and otherwise the reason that the tests needing it are skipped (xUnit prints it with the skip).
/// </summary>
internal static class ProcessSupport
{
    private static readonly Lazy<string?> s_bash = new(ProbeBash);
    private static readonly Lazy<string?> s_otherUser = new(ProbeOtherUser);

    /// <summary>Why there is no bash to run the CLI through, or null.</summary>
    public static string? WhyNoBash => s_bash.Value;

    /// <summary>
    /// Why the CLI cannot be run as a user without root's rights, or null. As root that needs setpriv,
    /// the unprivileged user 65534 able to run <c>dotnet</c> and to enter the temp folder; as any other
    /// user the tests run as that user and need nothing more.
    /// </summary>
    public static string? WhyNoOtherUser => s_otherUser.Value;

    /// <summary>Why there is no <c>/dev/full</c> (a device that is always full), or null.</summary>
    public static string? WhyNoDevFull =>
        WhyNoBash ?? (File.Exists("/dev/full") ? null : "this machine has no /dev/full");

    /// <summary>The command prefix that runs a program as user 65534 (root only).</summary>
    public const string AsNobody = "setpriv --reuid=65534 --regid=65534 --clear-groups env HOME=/tmp";

    /// <summary>
    /// The shell command that runs the CLI as a user without root's rights: as root, user 65534 running a
    /// copy of the program placed in <paramref name="folder"/> (the checkout may sit where that user
    /// cannot enter); as any other user, the program as it is (<c>$CLI</c>).
    /// </summary>
    [System.Runtime.Versioning.UnsupportedOSPlatform("windows")]
    public static string UnprivilegedCli(string folder)
    {
        if (!CliProcess.IsRoot)
        {
            return "$CLI";
        }

        string app = Path.Combine(folder, "app");
        Directory.CreateDirectory(app);
        foreach (string file in Directory.EnumerateFiles(AppContext.BaseDirectory, "BvhAnimator*"))
        {
            File.Copy(file, Path.Combine(app, Path.GetFileName(file)));
        }

        File.SetUnixFileMode(app, (UnixFileMode)0b111_101_101);
        return $"{AsNobody} dotnet '{Path.Combine(app, "BvhAnimator.Cli.dll")}'";
    }

    private static string? ProbeBash()
    {
        if (OperatingSystem.IsWindows())
        {
            return "the process tests run the CLI through bash, and this is Windows";
        }

        try
        {
            return CliProcess.Bash("exit 0").ExitCode == 0 ? null : "bash does not run here";
        }
        catch (System.ComponentModel.Win32Exception e)
        {
            return $"bash cannot be started ({e.Message})";
        }
    }

    private static string? ProbeOtherUser()
    {
        if (OperatingSystem.IsWindows() || WhyNoBash is not null)
        {
            return WhyNoBash ?? "Windows";
        }

        if (!CliProcess.IsRoot)
        {
            return null;
        }

        if (!CliProcess.HasCommand("setpriv"))
        {
            return "the tests run as root and setpriv (util-linux) is not installed to drop to an unprivileged user";
        }

        string dir = Directory.CreateTempSubdirectory("bvhanimator-probe-").FullName;
        try
        {
            File.SetUnixFileMode(dir, (UnixFileMode)0b111_101_101);
            (int code, _, string stderr) = CliProcess.Bash($"{AsNobody} dotnet --list-runtimes >/dev/null && {AsNobody} test -x '{dir}'");
            return code == 0
                ? null
                : $"user 65534 cannot run dotnet or enter the temp folder {Path.GetTempPath()} ({stderr.Trim()})";
        }
        finally
        {
            Directory.Delete(dir);
        }
    }
}
