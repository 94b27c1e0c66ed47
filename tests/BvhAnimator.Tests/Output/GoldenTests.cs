namespace BvhAnimator.Tests;

/// <summary>The CLI's CSV against reference outputs from an independent implementation, every frame, to 1e-4.</summary>
public sealed class GoldenTests
{
    public static TheoryData<string> RepositoryFiles => FilesIn(Path.Combine(TestPaths.DataDir, "bvh"));

    public static TheoryData<string> SharedFiles =>
        TestPaths.HasSharedData ? FilesIn(Path.Combine(TestPaths.SharedDataDir, "bvh")) : [];

    [Theory]
    [MemberData(nameof(RepositoryFiles))]
    public void Csv_RepositoryFile_MatchesReferenceEveryFrame(string name) =>
        CheckFile(Path.Combine(TestPaths.DataDir, "bvh", name + ".bvh"), Path.Combine(TestPaths.DataDir, "expected"), name);

    [SharedDataTheory]
    [MemberData(nameof(SharedFiles))]
    public void Csv_SharedFile_MatchesReferenceEveryFrame(string name) =>
        CheckFile(Path.Combine(TestPaths.SharedDataDir, "bvh", name + ".bvh"), Path.Combine(TestPaths.SharedDataDir, "expected"), name);

    [Fact]
    public void RepositoryData_EveryFileHasAReference()
    {
        string[] names = [.. Names(Path.Combine(TestPaths.DataDir, "bvh"))];
        Assert.NotEmpty(names);
        foreach (string name in names)
        {
            using TextReader reader = GoldenCsv.OpenExpected(Path.Combine(TestPaths.DataDir, "expected"), name);
            Assert.Equal("frame,joint,x,y,z", reader.ReadLine());
        }
    }

    private static void CheckFile(string bvhPath, string expectedDir, string name)
    {
        CliResult result = CliRunner.Run(bvhPath, "--format", "csv");
        Assert.True(result.ExitCode == 0, $"{name}: exit code {result.ExitCode}: {result.Stderr}");
        BvhData data = BvhParser.ParseFile(bvhPath);
        using TextReader expected = GoldenCsv.OpenExpected(expectedDir, name);
        int rows = GoldenCsv.Compare(expected, result.Stdout, name);
        Assert.Equal(data.FrameCount * data.Skeleton.Joints.Count, rows);
    }

    private static TheoryData<string> FilesIn(string dir) => [.. Names(dir)];

    private static IEnumerable<string> Names(string dir) =>
        Directory.EnumerateFiles(dir, "*.bvh").Select(Path.GetFileNameWithoutExtension).Order(StringComparer.Ordinal)!;
}
