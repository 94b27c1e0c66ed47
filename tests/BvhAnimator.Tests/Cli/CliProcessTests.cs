using System.Runtime.Versioning;

namespace BvhAnimator.Tests;

/// <summary>The CLI as a real process: closed pipes, process cultures and invariant mode, permissions, exit codes.</summary>
/// <remarks>Runs through bash: each test is skipped, with the reason, where there is none (Windows among them).</remarks>
[UnsupportedOSPlatform("windows")]
public sealed class CliProcessTests
{
    private static readonly string s_perfume = TestPaths.DataFile("perfume_A_test.bvh");
    private static readonly string s_kneel = TestPaths.DataFile("opencollar_kneel.bvh");

    [BashFact]
    public void Process_ClosedPipe_EndsQuietlyWithExitZero()
    {
        // 1300 frames of CSV (about 2 MB) into "head -1": the pipe closes long before the end.
        (int code, string stdout, string stderr) = CliProcess.Bash($"$CLI '{s_perfume}' -f csv | head -1; echo \"rc=${{PIPESTATUS[0]}}\" >&2");
        Assert.Equal(0, code);
        Assert.Equal("frame,time,joint,x,y,z\n", stdout);
        Assert.Equal("rc=0", stderr.Trim());
    }

    [DevFullFact]
    public void Process_FullDisk_IsAOneLineErrorWithExitOne()
    {
        (int code, _, string stderr) = CliProcess.Bash($"$CLI '{s_kneel}' -f csv > /dev/full");
        Assert.Equal(1, code);
        Assert.Equal("bvhanimator: error: No space left on device", stderr.Trim());
    }

    [BashFact]
    public void Process_StdoutSharedWithOtherCommands_AppendsInOrder()
    {
        string path = Path.Combine(Path.GetTempPath(), $"bvhanimator-shared-{Guid.NewGuid():N}.txt");
        try
        {
            (int code, _, string stderr) = CliProcess.Bash($"(echo first; $CLI '{s_kneel}' -f csv --frames 0 | head -1; $CLI --version; echo last) > '{path}'");
            Assert.True(code == 0, stderr);
            string[] lines = File.ReadAllLines(path);
            Assert.Equal("first", lines[0]);
            Assert.Equal("frame,time,joint,x,y,z", lines[1]);
            Assert.StartsWith("bvhanimator ", lines[2], StringComparison.Ordinal);
            Assert.Equal("last", lines[3]);
        }
        finally
        {
            File.Delete(path);
        }
    }

    [BashTheory]
    [InlineData("DOTNET_SYSTEM_GLOBALIZATION_INVARIANT", "1", "de_DE.UTF-8")]
    [InlineData("DOTNET_SYSTEM_GLOBALIZATION_INVARIANT", "0", "de_DE.UTF-8")]
    [InlineData("DOTNET_SYSTEM_GLOBALIZATION_INVARIANT", "0", "tr_TR.UTF-8")]
    [InlineData("DOTNET_SYSTEM_GLOBALIZATION_INVARIANT", "0", "fr_FR.UTF-8")]
    public void Process_AnyCultureOrInvariantMode_GivesTheSameBytes(string variable, string value, string locale)
    {
        byte[] expected = CliRunner.RunInCulture("", s_kneel, "-f", "csv").StdoutBytes;
        string path = Path.Combine(Path.GetTempPath(), $"bvhanimator-culture-{Guid.NewGuid():N}.csv");
        try
        {
            var environment = new Dictionary<string, string> { [variable] = value, ["LANG"] = locale, ["LC_ALL"] = locale };
            (int code, _, string stderr) = CliProcess.Bash($"$CLI '{s_kneel}' -f csv -o '{path}'", environment);
            Assert.True(code == 0, stderr);
            Assert.True(expected.AsSpan().SequenceEqual(File.ReadAllBytes(path)), $"output differs under {locale}, {variable}={value}");
        }
        finally
        {
            File.Delete(path);
        }
    }

    [BashFact]
    public void Process_UserErrors_ExitWithCodesAndNoStackTrace()
    {
        (int missing, _, string missingErr) = CliProcess.Bash("$CLI no-such-file.bvh");
        (int usage, _, string usageErr) = CliProcess.Bash("$CLI --frames");
        Assert.Equal(1, missing);
        Assert.Equal("no-such-file.bvh: error: no such file", missingErr.Trim());
        Assert.Equal(2, usage);
        Assert.DoesNotContain("   at ", missingErr + usageErr, StringComparison.Ordinal);
    }

    [UnprivilegedFact]
    public void Process_UnreadableInputAndReadOnlyOutputFolder_AreCleanErrors()
    {
        string dir = Directory.CreateTempSubdirectory("bvhanimator-perm-").FullName;
        try
        {
            // Everything the other user reads is copied here: the checkout may sit where it cannot enter.
            string readable = Path.Combine(dir, "kneel.bvh");
            File.Copy(s_kneel, readable);
            string secret = Path.Combine(dir, "secret.bvh");
            File.Copy(s_kneel, secret);
            File.SetUnixFileMode(secret, UnixFileMode.UserWrite);
            string readOnly = Path.Combine(dir, "read-only");
            Directory.CreateDirectory(readOnly);
            File.SetUnixFileMode(readOnly, UnixFileMode.UserRead | UnixFileMode.UserExecute | UnixFileMode.OtherRead | UnixFileMode.OtherExecute);
            File.SetUnixFileMode(dir, (UnixFileMode)0b111_101_101);

            // Root reads and writes anything, so run as nobody when the tests run as root, from a copy of
            // the program that nobody can read wherever the checkout is.
            string run = ProcessSupport.UnprivilegedCli(dir);

            (int readCode, _, string readErr) = CliProcess.Bash($"{run} '{secret}'");
            Assert.Equal(1, readCode);
            Assert.Equal($"{secret}: error: cannot read the file (permission denied)", readErr.Trim());

            string target = Path.Combine(readOnly, "out.csv");
            (int writeCode, _, string writeErr) = CliProcess.Bash($"{run} '{readable}' -o '{target}'");
            Assert.Equal(1, writeCode);
            Assert.Equal($"{target}: error: cannot write to the folder '{readOnly}' (permission denied)", writeErr.Trim());
            Assert.Empty(Directory.GetFileSystemEntries(readOnly));
        }
        finally
        {
            File.SetUnixFileMode(Path.Combine(dir, "read-only"), (UnixFileMode)0b111_111_111);
            Directory.Delete(dir, recursive: true);
        }
    }
}
