using System.Diagnostics;

namespace BvhAnimator.Tests;

/// <summary>
/// The Khronos glTF-Validator and three.js, npm packages installed into <c>tests/BvhAnimator.Tests/Node/node_modules</c>
/// (<c>npm ci --prefix tests/BvhAnimator.Tests/Node</c>, as <c>.ci/run</c> does), run with Node.js.
/// </summary>
internal static class GltfTools
{
    /// <summary>The folder holding package.json and the scripts.</summary>
    public static string Folder => Path.Combine(TestPaths.RepoRoot, "tests", "BvhAnimator.Tests", "Node");

    /// <summary>Why the glTF tool tests are skipped, or null when they run.</summary>
    public static string? WhyNoTools =>
        Node.WhyNoNode
        ?? (new[] { "gltf-validator", "three" }.FirstOrDefault(p => !File.Exists(Path.Combine(Folder, "node_modules", p, "package.json"))) is string missing
            ? $"the npm package '{missing}' is not installed; run npm ci --prefix tests/BvhAnimator.Tests/Node"
            : null);

    /// <summary>Runs <c>node SCRIPT ARGS</c> in <see cref="Folder"/> and returns its standard output; throws with stderr on a non-zero exit.</summary>
    public static string Run(string script, params string[] args)
    {
        var start = new ProcessStartInfo(Node.Executable ?? throw new InvalidOperationException(Node.WhyNoNode))
        {
            WorkingDirectory = Folder,
            RedirectStandardOutput = true,
            RedirectStandardError = true,
            UseShellExecute = false,
        };
        start.ArgumentList.Add(Path.Combine(Folder, script));
        foreach (string arg in args)
        {
            start.ArgumentList.Add(arg);
        }

        using Process process = Process.Start(start)!;
        Task<string> stdout = process.StandardOutput.ReadToEndAsync();
        Task<string> stderr = process.StandardError.ReadToEndAsync();
        if (!process.WaitForExit(600_000))
        {
            process.Kill(entireProcessTree: true);
            throw new TimeoutException($"node {script} took more than 10 minutes");
        }

        return process.ExitCode == 0
            ? stdout.Result
            : throw new InvalidOperationException($"node {script} exited with {process.ExitCode}: {stderr.Result}");
    }
}
