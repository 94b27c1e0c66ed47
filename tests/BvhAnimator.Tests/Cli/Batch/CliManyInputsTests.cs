namespace BvhAnimator.Tests;

/// <summary>Several inputs with <c>-o NAME.ext</c> that is not a folder: a usage error pointing to what makes one file of them (--merge, concat), never a folder named like a file.</summary>
public sealed class CliManyInputsTests : IDisposable
{
    private readonly string _dir = Directory.CreateTempSubdirectory("bvhanimator-many-").FullName;

    public void Dispose() => Directory.Delete(_dir, recursive: true);

    [Theory]
    [InlineData("convert", "takes.glb")]
    [InlineData("convert", "takes.gltf")]
    [InlineData("convert", "all.bvh")]
    [InlineData("positions", "all.csv")]
    public void Run_SeveralInputsAndAFileName_IsAUsageErrorAndMakesNothing(string command, string name)
    {
        string output = Path.Combine(_dir, name);

        CliResult result = CliRunner.Run(command, TestPaths.DataFile("opencollar_kneel.bvh"), TestPaths.DataFile("threejs_pirouette.bvh"), "-o", output);

        Assert.Equal(2, result.ExitCode);
        Assert.Contains("give -o FOLDER", result.Stderr, StringComparison.Ordinal);
        Assert.Equal(command == "convert", result.Stderr.Contains("bvhanimator concat", StringComparison.Ordinal));
        Assert.Equal(command == "convert", result.Stderr.Contains("-o NAME.glb --merge", StringComparison.Ordinal));
        Assert.False(Directory.Exists(output) || File.Exists(output), $"{name} was made");
    }

    [Fact]
    public void Run_SeveralInputsAndAnExistingFolderNamedLikeAFile_WritesIntoIt()
    {
        string output = Path.Combine(_dir, "out.bvh");
        Directory.CreateDirectory(output);

        CliResult result = CliRunner.Run("convert", TestPaths.DataFile("opencollar_kneel.bvh"), TestPaths.DataFile("threejs_pirouette.bvh"), "-o", output);

        Assert.True(result.ExitCode == 0, result.Stderr);
        Assert.Equal(2, Directory.GetFiles(output).Length);
    }
}
