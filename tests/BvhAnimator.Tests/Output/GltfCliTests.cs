using System.Buffers.Binary;
using System.Text.Json;

namespace BvhAnimator.Tests;

/// <summary><c>bvhanimator convert IN -o OUT.glb|OUT.gltf</c>: the container by extension, <c>--bin</c>, the edits, and the refusals.</summary>
public sealed class GltfCliTests : IDisposable
{
    private readonly string _dir = Directory.CreateTempSubdirectory("bvhanimator-gltf-cli-").FullName;

    public void Dispose() => Directory.Delete(_dir, recursive: true);

    [Fact]
    public void Convert_GlbOutput_WritesGlbWithMagicVersionAndLengths()
    {
        string output = Path.Combine(_dir, "kneel.glb");

        CliResult result = CliRunner.Run("convert", TestPaths.DataFile("opencollar_kneel.bvh"), "-o", output);

        Assert.Equal(0, result.ExitCode);
        byte[] bytes = File.ReadAllBytes(output);
        Assert.Equal("glTF"u8.ToArray(), bytes[..4]);
        Assert.Equal(2u, BinaryPrimitives.ReadUInt32LittleEndian(bytes.AsSpan(4)));
        Assert.Equal((uint)bytes.Length, BinaryPrimitives.ReadUInt32LittleEndian(bytes.AsSpan(8)));
        var gltf = GltfTestReader.Parse(bytes);
        Assert.Equal(89, gltf.Channels[0].Times.Length);
        Assert.Empty(Directory.GetFiles(_dir, ".*"));
    }

    [Fact]
    public void Convert_GltfOutput_EmbedsTheBufferAsADataUri()
    {
        string output = Path.Combine(_dir, "kneel.gltf");

        CliResult result = CliRunner.Run("convert", TestPaths.DataFile("opencollar_kneel.bvh"), "-o", output);

        Assert.Equal(0, result.ExitCode);
        using var json = JsonDocument.Parse(File.ReadAllBytes(output));
        Assert.StartsWith("data:application/octet-stream;base64,", json.RootElement.GetProperty("buffers")[0].GetProperty("uri").GetString(), StringComparison.Ordinal);
        Assert.Equal(["kneel.gltf"], Directory.GetFiles(_dir).Select(Path.GetFileName));
    }

    [Fact]
    public void Convert_GltfWithBin_WritesTheBufferBeside()
    {
        string output = Path.Combine(_dir, "kneel.gltf");

        CliResult result = CliRunner.Run("convert", TestPaths.DataFile("opencollar_kneel.bvh"), "-o", output, "--bin");

        Assert.Equal(0, result.ExitCode);
        var gltf = GltfTestReader.Load(output);
        Assert.Equal("kneel.bin", gltf.Root.GetProperty("buffers")[0].GetProperty("uri").GetString());
        Assert.Equal(["kneel.bin", "kneel.gltf"], Directory.GetFiles(_dir).Select(Path.GetFileName).Order(StringComparer.Ordinal));
    }

    [Fact]
    public void Convert_GlbWithEdits_AppliesThemBeforeExport()
    {
        string output = Path.Combine(_dir, "kneel.glb");
        string input = TestPaths.DataFile("opencollar_kneel.bvh");

        CliResult result = CliRunner.Run("convert", input, "-o", output, "--frames", "10:20", "--scale", "0.01", "--axes", "y-up-to-z-up");

        Assert.Equal(0, result.ExitCode);
        BvhData edited = BvhEdit.Scale(BvhEdit.ChangeBasis(BvhEdit.Slice(BvhParser.ParseFile(input), 10, 20), BvhEdit.YUpToZUp, BvhTranslationMode.Replace), 0.01);
        var gltf = GltfTestReader.Load(output);
        Vector3d[] expected = new ForwardKinematics(edited).ComputePositions(3);
        Vector3d[] actual = gltf.WorldPositions((float)(3 * edited.FrameTime));
        for (int i = 0; i < expected.Length; i++)
        {
            Approx.Equal(expected[i], actual[i], 1e-6, $"node {edited.Joints[i].UniqueName}");
        }
    }

    [Fact]
    public void Convert_OutputIsTheInput_IsRefusedAndWritesNothing()
    {
        string input = Path.Combine(_dir, "take.glb");
        File.Copy(TestPaths.DataFile("opencollar_kneel.bvh"), input);
        byte[] before = File.ReadAllBytes(input);

        CliResult result = CliRunner.Run("convert", input, "-o", input);

        Assert.Equal(2, result.ExitCode);
        Assert.Contains("is the input", result.Stderr, StringComparison.Ordinal);
        Assert.Equal(before, File.ReadAllBytes(input));
        Assert.Single(Directory.GetFiles(_dir));
    }

    [Fact]
    public void Convert_SideBufferIsTheInput_IsRefused()
    {
        string input = Path.Combine(_dir, "take.bin");
        File.Copy(TestPaths.DataFile("opencollar_kneel.bvh"), input);

        CliResult result = CliRunner.Run("convert", input, "-o", Path.Combine(_dir, "take.gltf"), "--bin");

        Assert.Equal(2, result.ExitCode);
        Assert.Contains("is the input", result.Stderr, StringComparison.Ordinal);
        Assert.Single(Directory.GetFiles(_dir));
    }

    [Fact]
    public void Convert_BadInput_FailsWithLineAndColumnAndLeavesNoFile()
    {
        string input = Path.Combine(_dir, "bad.bvh");
        File.WriteAllText(input, "HIERARCHY\nROOT\n");

        CliResult result = CliRunner.Run("convert", input, "-o", Path.Combine(_dir, "bad.glb"));

        Assert.Equal(1, result.ExitCode);
        Assert.Matches(@"bad\.bvh\(2,\d+\): error: ", result.Stderr);
        Assert.DoesNotContain("   at ", result.Stderr, StringComparison.Ordinal);
        Assert.Equal(["bad.bvh"], Directory.GetFiles(_dir).Select(Path.GetFileName));
    }

    [Fact]
    public void Convert_ZeroFrameTime_FailsWithOneLineAndLeavesNoFile()
    {
        string input = Path.Combine(_dir, "zero.bvh");
        File.WriteAllText(input, GltfExportTests.EveryOrder.Replace("Frame Time: 0.1", "Frame Time: 0", StringComparison.Ordinal));

        CliResult result = CliRunner.Run("convert", input, "-o", Path.Combine(_dir, "zero.glb"));

        Assert.Equal(1, result.ExitCode);
        Assert.Contains("glTF needs increasing times", result.Stderr, StringComparison.Ordinal);
        Assert.Equal(["zero.bvh"], Directory.GetFiles(_dir).Select(Path.GetFileName));
    }

    [Theory]
    [InlineData("--axes", "unity", "right-handed")]
    [InlineData("--bin", null, "beside it")]
    [InlineData("--decimals", "3", "for BVH output")]
    public void Convert_GlbWithAnOptionItCannotHonour_IsAUsageError(string option, string? value, string message)
    {
        string[] args = ["convert", TestPaths.DataFile("opencollar_kneel.bvh"), "-o", Path.Combine(_dir, "a.glb"), option, .. value is null ? Array.Empty<string>() : [value]];

        CliResult result = CliRunner.Run(args);

        Assert.Equal(2, result.ExitCode);
        Assert.Contains(message, result.Stderr, StringComparison.Ordinal);
        Assert.Empty(Directory.GetFiles(_dir));
    }

    [Fact]
    public void Convert_BvhWithGltfOption_IsAUsageError()
    {
        CliResult result = CliRunner.Run("convert", TestPaths.DataFile("opencollar_kneel.bvh"), "-o", Path.Combine(_dir, "a.bvh"), "--no-mesh");

        Assert.Equal(2, result.ExitCode);
        Assert.Contains("--no-mesh is for glTF output", result.Stderr, StringComparison.Ordinal);
    }

    [Fact]
    public void Convert_NoMesh_WritesNoSkin()
    {
        string output = Path.Combine(_dir, "kneel.glb");

        CliResult result = CliRunner.Run("convert", TestPaths.DataFile("opencollar_kneel.bvh"), "-o", output, "--no-mesh");

        Assert.Equal(0, result.ExitCode);
        Assert.False(GltfTestReader.Load(output).Root.TryGetProperty("skins", out _));
    }
}
