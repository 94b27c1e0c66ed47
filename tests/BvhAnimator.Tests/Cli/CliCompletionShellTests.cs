using System.Runtime.Versioning;
using System.Text.RegularExpressions;

namespace BvhAnimator.Tests;

/// <summary>
/// The completion scripts in a real interactive bash and zsh (on a pseudo-terminal, through util-linux's
/// <c>script</c>): a word is typed, Tab pressed, then Enter, and a shell function named bvhanimator prints the
/// arguments it received. File names with spaces and glob characters must arrive as one word, unexpanded.
/// </summary>
[UnsupportedOSPlatform("windows")]
public sealed partial class CliCompletionShellTests : IDisposable
{
    /// <summary>What is typed before Tab, and the one argument that must arrive.</summary>
    private static readonly (string Typed, string Expected)[] s_cases =
    [
        ("my", "my file.bvh"),
        ("\\[", "[a] b*.bvh"),
        ("q\\?", "q?.bvh"),
        ("'my f", "my file.bvh"),
        ("su", "sub dir"), // a folder: bash keeps the '/' it adds, zsh removes it on Enter
    ];

    private readonly string _dir = Directory.CreateTempSubdirectory("bvhanimator-complete-").FullName;

    public CliCompletionShellTests()
    {
        // Beside each awkward name, the files its split or expanded words would match.
        foreach (string name in new[] { "my file.bvh", "file.bvh", "[a] b*.bvh", "a", "b1.bvh", "q?.bvh", "qx.bvh" })
        {
            File.WriteAllText(Path.Combine(_dir, name), "");
        }

        Directory.CreateDirectory(Path.Combine(_dir, "sub dir"));
    }

    public void Dispose() => Directory.Delete(_dir, recursive: true);

    [TerminalFact]
    public void Completion_BashTabOnAwkwardFileNames_InsertsEachAsOneUnexpandedWord()
    {
        File.WriteAllBytes(Path.Combine(_dir, "complete.sh"), CliRunner.Run("completion", "bash").StdoutBytes);
        Assert.Equal(s_cases.Select(c => c.Expected), Type("bash --norc --noprofile -i", "source ./complete.sh"));
    }

    [ZshTerminalFact]
    public void Completion_ZshTabOnAwkwardFileNames_InsertsEachAsOneUnexpandedWord()
    {
        File.WriteAllBytes(Path.Combine(_dir, "complete.zsh"), CliRunner.Run("completion", "zsh").StdoutBytes);
        Assert.Equal(s_cases.Select(c => c.Expected), Type("zsh -f -i", "autoload -U compinit && compinit -u && source ./complete.zsh"));
    }

    /// <summary>
    /// Types each case into <paramref name="shell"/> after <paramref name="setup"/>; returns the arguments the function printed.
    /// Each line is typed once the shell has answered the one before (READY, or the case's printed argument), not after a
    /// fixed wait; the typing gives up 25 s in, after the shell's timeout.
    /// </summary>
    private string[] Type(string shell, string setup)
    {
        string wait = "w() { while [ \"$(grep -c \"$1\" tty.out)\" -lt \"$2\" ] && [ $SECONDS -lt 25 ]; do sleep 0.05; done; }; ";
        string keys = string.Concat(s_cases.Select((c, i) => $"printf '%s\\t\\n' {Quote("bvhanimator " + c.Typed)}; w '^\\[' {i + 1}; "));
        string function = "bvhanimator() { printf '[%s]\\n' \"$@\"; }";
        string script = $"cd {Quote(_dir)} && : > tty.out && {wait}{{ sleep 0.5; printf '%s\\n' {Quote(setup)} {Quote(function)} 'echo RE\"\"ADY'; w '^READY' 1; {keys}printf 'exit\\n'; }}"
            + $" | env -i PATH=\"$PATH\" HOME={Quote(_dir)} TERM=dumb timeout -k 5 20 script -qec {Quote(shell)} /dev/null > tty.out; code=$?; cat tty.out; exit $code";
        (int code, string stdout, string stderr) = CliProcess.Bash(script);
        Assert.True(code == 0, $"exit {code}: {stderr}\n{stdout}");
        return [.. stdout.ReplaceLineEndings("\n").Split('\n').Select(l => PrintedArgument().Match(l)).Where(m => m.Success).Select(m => m.Groups[1].Value.TrimEnd('/'))];
    }

    private static string Quote(string text) => "'" + text.Replace("'", "'\\''", StringComparison.Ordinal) + "'";

    [GeneratedRegex(@"^\[(.*)\]$")]
    private static partial Regex PrintedArgument();
}
