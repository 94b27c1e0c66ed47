using System.Runtime.CompilerServices;

namespace BvhAnimator.Tests;

/// <summary>
/// Tests that need something a machine may lack (the shared data set, bash, another user, a device,
/// Chromium, Node.js). Each is skipped where it is missing, and the reason goes into the display name as well
/// as the skip reason: at its default verbosity <c>dotnet test</c> prints the names of skipped tests,
/// not their reasons.
/// </summary>
internal static class ConditionalFacts
{
    public static void SkipIf(FactAttribute fact, string? reason, string? member)
    {
        if (reason is not null)
        {
            fact.Skip = reason;
            fact.DisplayName = $"{member} (skipped: {reason})";
        }
    }

    public static string? WhyNoSharedData => TestPaths.HasSharedData
        ? null
        : $"the shared data set is absent ({TestPaths.SharedDataDir}); set BVHANIMATOR_SHARED_DATA to run this";

    /// <summary>Why there is no util-linux <c>script</c> (to give the CLI a terminal), or null.</summary>
    public static string? WhyNoScript =>
        (Environment.GetEnvironmentVariable("PATH") ?? "").Split(Path.PathSeparator, StringSplitOptions.RemoveEmptyEntries).Any(d => File.Exists(Path.Combine(d, "script")))
            ? null
            : "no 'script' (util-linux) on PATH to give the program a terminal";

    /// <summary>Why there is no zsh on PATH (for the completion test), or null.</summary>
    public static string? WhyNoZsh =>
        (Environment.GetEnvironmentVariable("PATH") ?? "").Split(Path.PathSeparator, StringSplitOptions.RemoveEmptyEntries).Any(d => File.Exists(Path.Combine(d, "zsh")))
            ? null
            : "no zsh on PATH (apt-get install zsh) to complete file names in";

    public static string? WhyNoChromium => Chromium.Executable is null ? Chromium.SkipReason : null;
}

/// <summary>A fact that needs Node.js (<c>node --check</c>); skipped, with the reason, when there is none.</summary>
public sealed class NodeFactAttribute : FactAttribute
{
    public NodeFactAttribute([CallerMemberName] string? member = null) =>
        ConditionalFacts.SkipIf(this, Node.WhyNoNode, member);
}

/// <summary>A fact that needs <c>../shared/data</c>; skipped, with the reason, when it is absent.</summary>
public sealed class SharedDataFactAttribute : FactAttribute
{
    public SharedDataFactAttribute([CallerMemberName] string? member = null) =>
        ConditionalFacts.SkipIf(this, ConditionalFacts.WhyNoSharedData, member);
}

/// <summary>A theory that needs <c>../shared/data</c>; skipped, with the reason, when it is absent.</summary>
public sealed class SharedDataTheoryAttribute : TheoryAttribute
{
    public SharedDataTheoryAttribute([CallerMemberName] string? member = null) =>
        ConditionalFacts.SkipIf(this, ConditionalFacts.WhyNoSharedData, member);
}

/// <summary>A fact that needs a Chromium browser; skipped, with the reason, when there is none.</summary>
public sealed class ChromiumFactAttribute : FactAttribute
{
    public ChromiumFactAttribute([CallerMemberName] string? member = null) =>
        ConditionalFacts.SkipIf(this, ConditionalFacts.WhyNoChromium, member);
}

/// <summary>A theory that needs a Chromium browser; skipped, with the reason, when there is none.</summary>
public sealed class ChromiumTheoryAttribute : TheoryAttribute
{
    public ChromiumTheoryAttribute([CallerMemberName] string? member = null) =>
        ConditionalFacts.SkipIf(this, ConditionalFacts.WhyNoChromium, member);
}

/// <summary>A fact that runs the CLI through bash; skipped, with the reason, where there is none.</summary>
public sealed class BashFactAttribute : FactAttribute
{
    public BashFactAttribute([CallerMemberName] string? member = null) =>
        ConditionalFacts.SkipIf(this, ProcessSupport.WhyNoBash, member);
}

/// <summary>A theory that runs the CLI through bash; skipped, with the reason, where there is none.</summary>
public sealed class BashTheoryAttribute : TheoryAttribute
{
    public BashTheoryAttribute([CallerMemberName] string? member = null) =>
        ConditionalFacts.SkipIf(this, ProcessSupport.WhyNoBash, member);
}

/// <summary>A fact that runs the CLI as a user without root's rights; skipped, with the reason, where it cannot.</summary>
public sealed class UnprivilegedFactAttribute : FactAttribute
{
    public UnprivilegedFactAttribute([CallerMemberName] string? member = null) =>
        ConditionalFacts.SkipIf(this, ProcessSupport.WhyNoOtherUser, member);
}

/// <summary>A fact that writes to <c>/dev/full</c>; skipped, with the reason, where there is none.</summary>
public sealed class DevFullFactAttribute : FactAttribute
{
    public DevFullFactAttribute([CallerMemberName] string? member = null) =>
        ConditionalFacts.SkipIf(this, ProcessSupport.WhyNoDevFull, member);
}

/// <summary>A fact that makes a device node (root's <c>mknod</c>) in a temp folder; skipped, with the reason, where it cannot.</summary>
public sealed class DeviceNodeFactAttribute : FactAttribute
{
    public DeviceNodeFactAttribute([CallerMemberName] string? member = null) =>
        ConditionalFacts.SkipIf(this, OutputSupport.WhyNoDeviceNode, member);
}

/// <summary>A fact that mounts a tiny tmpfs in a private mount namespace (root's <c>unshare -m</c>); skipped, with the reason, where it cannot.</summary>
public sealed class TinyFileSystemFactAttribute : FactAttribute
{
    public TinyFileSystemFactAttribute([CallerMemberName] string? member = null) =>
        ConditionalFacts.SkipIf(this, OutputSupport.WhyNoTinyFileSystem, member);
}

/// <summary>A fact that needs root (to give a file another owner); skipped, with the reason, otherwise.</summary>
public sealed class RootFactAttribute : FactAttribute
{
    public RootFactAttribute([CallerMemberName] string? member = null) =>
        ConditionalFacts.SkipIf(this, OutputSupport.WhyNotRoot, member);
}

/// <summary>A fact that runs the glTF-Validator and three.js under Node; skipped, with the reason, when node or the npm packages are missing.</summary>
public sealed class GltfToolsFactAttribute : FactAttribute
{
    public GltfToolsFactAttribute([CallerMemberName] string? member = null) =>
        ConditionalFacts.SkipIf(this, GltfTools.WhyNoTools, member);
}

/// <summary>A fact that runs the glTF tools on the shared data set; skipped, with the reason, when the tools or the data are missing.</summary>
public sealed class GltfToolsSharedDataFactAttribute : FactAttribute
{
    public GltfToolsSharedDataFactAttribute([CallerMemberName] string? member = null) =>
        ConditionalFacts.SkipIf(this, GltfTools.WhyNoTools ?? ConditionalFacts.WhyNoSharedData, member);
}

/// <summary>A fact that needs Python 3 with NumPy; skipped, with the reason, when there is none.</summary>
public sealed class NumpyFactAttribute : FactAttribute
{
    public NumpyFactAttribute([CallerMemberName] string? member = null) =>
        ConditionalFacts.SkipIf(this, Numpy.WhyNoNumpy, member);
}

/// <summary>A fact that runs the CLI on a pseudo-terminal with util-linux's <c>script</c> through bash; skipped, with the reason, where either is missing.</summary>
public sealed class TerminalFactAttribute : FactAttribute
{
    public TerminalFactAttribute([CallerMemberName] string? member = null) =>
        ConditionalFacts.SkipIf(this, ProcessSupport.WhyNoBash ?? ConditionalFacts.WhyNoScript, member);
}

/// <summary>A fact that types into an interactive zsh on a pseudo-terminal (util-linux's <c>script</c>); skipped, with the reason, where bash, script or zsh is missing.</summary>
public sealed class ZshTerminalFactAttribute : FactAttribute
{
    public ZshTerminalFactAttribute([CallerMemberName] string? member = null) =>
        ConditionalFacts.SkipIf(this, ProcessSupport.WhyNoBash ?? ConditionalFacts.WhyNoScript ?? ConditionalFacts.WhyNoZsh, member);
}

/// <summary>A fact about the C library's fused <c>sincos</c>; skipped, with the reason, where the library does not use it (not glibc on x64, or it disagreed with <see cref="Math.Sin"/>).</summary>
public sealed class FusedSinCosFactAttribute : FactAttribute
{
    public FusedSinCosFactAttribute([CallerMemberName] string? member = null) =>
        ConditionalFacts.SkipIf(this, BvhAnimator.Internal.FusedSinCos.IsAvailable ? null : "no glibc sincos on x64 here (or it disagreed with Math.Sin and Math.Cos, so it is not used)", member);
}
