namespace BvhAnimator.Tests;

/// <summary>Where the repository's test data and the optional shared data set live.</summary>
internal static class TestPaths
{
    private static readonly Lazy<string> s_repoRoot = new(FindRepoRoot);

    /// <summary>The folder holding BvhAnimator.sln.</summary>
    public static string RepoRoot => s_repoRoot.Value;

    /// <summary><c>data/</c> in the repository: BVH files whose licences allow copying, with expected outputs.</summary>
    public static string DataDir => Path.Combine(RepoRoot, "data");

    /// <summary>The shared data set beside the clone (<c>../shared/data</c>), or <c>BVHANIMATOR_SHARED_DATA</c>; may be absent.</summary>
    public static string SharedDataDir =>
        Environment.GetEnvironmentVariable("BVHANIMATOR_SHARED_DATA") is { Length: > 0 } configured
            ? configured
            : Path.GetFullPath(Path.Combine(RepoRoot, "..", "shared", "data"));

    public static bool HasSharedData => Directory.Exists(Path.Combine(SharedDataDir, "bvh"));

    public static string DataFile(string name) => Path.Combine(DataDir, "bvh", name);

    private static string FindRepoRoot()
    {
        for (DirectoryInfo? dir = new(AppContext.BaseDirectory); dir is not null; dir = dir.Parent)
        {
            if (File.Exists(Path.Combine(dir.FullName, "BvhAnimator.sln")))
            {
                return dir.FullName;
            }
        }

        throw new InvalidOperationException("BvhAnimator.sln not found above " + AppContext.BaseDirectory);
    }
}
