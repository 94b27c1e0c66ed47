using System.Buffers.Binary;
using System.Globalization;
using System.Text;
using System.Text.Json;
using BvhAnimator.Gltf;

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
        Vector3d[] expected = new ForwardKinematics(edited.Skeleton).ComputePositions(edited.GetFrame(3));
        Vector3d[] actual = gltf.WorldPositions((float)(3 * edited.FrameTime));
        for (int i = 0; i < expected.Length; i++)
        {
            Approx.Equal(expected[i], actual[i], 1e-6, $"node {edited.Skeleton.Joints[i].UniqueName}");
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
        File.WriteAllText(input, GltfExportTests.EveryOrderTake().FrameTime(0).ToString());

        CliResult result = CliRunner.Run("convert", input, "-o", Path.Combine(_dir, "zero.glb"));

        Assert.Equal(1, result.ExitCode);
        Assert.Contains("glTF needs increasing times", result.Stderr, StringComparison.Ordinal);
        Assert.Equal(["zero.bvh"], Directory.GetFiles(_dir).Select(Path.GetFileName));
    }

    [Theory]
    [InlineData("--axes", "unity", "right-handed")]
    [InlineData("--bin", null, "beside it")]
    [InlineData("--precision", "3", "for BVH output")]
    [InlineData("-p", "3", "for BVH output")]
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

    [Fact]
    public void Convert_SeparateBufferWithNothingToBuffer_WritesTheGltfAndNoBin()
    {
        string input = Path.Combine(_dir, "empty.bvh");
        TestBvh.OneBone(TestBvh.Zxy).WriteTo(input);
        string output = Path.Combine(_dir, "empty.gltf");

        CliResult result = CliRunner.Run("convert", input, "-o", output, "--bin", "--no-mesh");

        Assert.True(result.ExitCode == 0, result.Stderr);
        Assert.Equal(["empty.bvh", "empty.gltf"], Directory.GetFiles(_dir).Select(Path.GetFileName).Order(StringComparer.Ordinal));
        Assert.False(GltfTestReader.Load(output).Root.TryGetProperty("buffers", out _));
    }

    [Fact]
    public void Convert_StreamedWithEveryFrameEdit_IsTheWholeTakesExport()
    {
        string input = TestPaths.DataFile("threejs_pirouette.bvh");
        string output = Path.Combine(_dir, "pirouette.glb");

        CliResult result = CliRunner.Run("convert", input, "-o", output, "--frames", "7:500", "--axes", "z-up-to-y-up", "--rotation-order", "ZYX", "--scale", "0.01", "--to-translation", "add");

        Assert.Equal(0, result.ExitCode);
        BvhData edited = BvhEdit.Slice(BvhParser.ParseFile(input), 7, 500);
        edited = BvhEdit.ConvertTranslation(BvhEdit.Scale(BvhEdit.ChangeRotationOrder(BvhEdit.ChangeBasis(edited, BvhEdit.ZUpToYUp), EulerOrder.ZYX), 0.01), BvhTranslationMode.Replace, BvhTranslationMode.Add);
        using var expected = new MemoryStream();
        GltfWriter.Write(edited, expected, new GltfWriteOptions { TranslationMode = BvhTranslationMode.Add });
        Assert.Equal(expected.ToArray(), File.ReadAllBytes(output));
    }

    [Theory]
    [InlineData("24", "slerp")]
    [InlineData("240", "nearest")]
    public void Convert_StreamedWithFps_IsTheResampledTakesExport(string fps, string interpolation)
    {
        string input = TestPaths.DataFile("threejs_pirouette.bvh");
        string output = Path.Combine(_dir, "pirouette.glb");

        CliResult result = CliRunner.Run("convert", input, "-o", output, "--frames", "7:500", "--fps", fps, "--interpolate", interpolation, "--scale", "0.01");

        Assert.Equal(0, result.ExitCode);
        InterpolationMode mode = interpolation == "nearest" ? InterpolationMode.Nearest : InterpolationMode.Slerp;
        BvhData edited = BvhEdit.Scale(BvhEdit.Resample(BvhEdit.Slice(BvhParser.ParseFile(input), 7, 500), double.Parse(fps, CultureInfo.InvariantCulture), mode), 0.01);
        using var expected = new MemoryStream();
        GltfWriter.Write(edited, expected);
        Assert.Equal(expected.ToArray(), File.ReadAllBytes(output));
    }

    [Fact]
    public void Convert_MoreFramesThanAGltfHolds_FailsBeforeReadingThem()
    {
        string input = Path.Combine(_dir, "wide.bvh");
        WriteWideTake(input, joints: 400, frames: 2000, badFrame: null);

        CliResult result = CliRunner.Run("convert", input, "-o", Path.Combine(_dir, "wide.glb"), "--fps", "100000");

        Assert.Equal(1, result.ExitCode);
        Assert.Matches(@"wide\.bvh: error: 1999001 frames at 100000 fps do not fit one glTF of this skeleton \(at most \d+: its buffer's lengths are 32-bit\)", result.Stderr);
        Assert.Equal(["wide.bvh"], Directory.GetFiles(_dir).Select(Path.GetFileName));
    }

    [Fact]
    public void Convert_LenientWithFps_ResamplesTheFramesTheFileHas()
    {
        string input = Path.Combine(_dir, "short.bvh");
        File.WriteAllText(input, GltfExportTests.EveryOrderTake().Declaring(9).ToString());
        string output = Path.Combine(_dir, "short.glb");

        CliResult result = CliRunner.Run("convert", input, "-o", output, "--lenient", "--fps", "25");

        Assert.Equal(0, result.ExitCode);
        Assert.Contains("the file ends after 4 frames", result.Stderr, StringComparison.Ordinal);
        BvhData salvaged = BvhParser.ParseText(GltfExportTests.EveryOrder, "short.bvh");
        Assert.Equal(BvhEdit.Resample(salvaged, 25.0).FrameCount, GltfTestReader.Load(output).Channels[0].Times.Length);
    }

    [Fact]
    public void Convert_FormatToStandardOutput_WritesThatContainer()
    {
        string input = TestPaths.DataFile("opencollar_kneel.bvh");

        CliResult glb = CliRunner.Run("convert", input, "-o", "-", "--format", "glb");
        CliResult gltf = CliRunner.Run("convert", input, "-o", "-", "--format", "gltf");

        Assert.Equal(0, glb.ExitCode);
        Assert.Equal("glTF"u8.ToArray(), glb.StdoutBytes[..4]);
        Assert.Equal(0, gltf.ExitCode);
        Assert.Equal(GltfTestReader.Parse(glb.StdoutBytes).WorldPositions(1.2f), GltfTestReader.Parse(gltf.StdoutBytes).WorldPositions(1.2f));
    }

    [Fact]
    public void Convert_FolderWithFormat_WritesOneGltfPerFileThatEvaluatesToItsPositions()
    {
        string folder = Path.Combine(TestPaths.DataDir, "bvh");
        string outputs = Path.Combine(_dir, "out");

        CliResult result = CliRunner.Run("convert", folder, "-o", outputs, "--format", "gltf", "--bin", "--frames", ":40");

        Assert.Equal(0, result.ExitCode);
        string[] inputs = Directory.GetFiles(folder, "*.bvh");
        Assert.Equal(2 * inputs.Length, Directory.GetFiles(outputs).Length);
        foreach (string input in inputs)
        {
            BvhData data = BvhParser.ParseFile(input);
            int frame = Math.Min(data.FrameCount, 40) - 1;
            var gltf = GltfTestReader.Load(Path.Combine(outputs, Path.GetFileNameWithoutExtension(input) + ".gltf"));
            Vector3d[] expected = new ForwardKinematics(data.Skeleton).ComputePositions(data.GetFrame(frame));
            Vector3d[] actual = gltf.WorldPositions((float)(frame * data.FrameTime));
            for (int i = 0; i < expected.Length; i++)
            {
                Approx.Equal(expected[i], actual[i], GltfExportTests.Tolerance, $"{Path.GetFileName(input)} frame {frame}, node {data.Skeleton.Joints[i].UniqueName}");
            }
        }
    }

    [Theory]
    [InlineData("a.bvh", "glb", null, "does not match -o")]
    [InlineData("a.glb", "gltf", null, "does not match -o")]
    [InlineData("-", "gltf", "--bin", "not standard output")]
    public void Convert_FormatThatCannotBeWritten_IsAUsageError(string output, string format, string? extra, string message)
    {
        string[] args = ["convert", TestPaths.DataFile("opencollar_kneel.bvh"), "-o", output == "-" ? "-" : Path.Combine(_dir, output), "--format", format, .. extra is null ? Array.Empty<string>() : [extra]];

        CliResult result = CliRunner.Run(args);

        Assert.Equal(2, result.ExitCode);
        Assert.Contains(message, result.Stderr, StringComparison.Ordinal);
        Assert.Empty(Directory.GetFiles(_dir));
        Assert.Empty(result.StdoutBytes);
    }

    [Fact]
    public void Convert_OverflowInALaterPiece_NamesItsFrameAndWritesNothing()
    {
        double[] frame = GltfExportTests.EveryOrderFrames[0];
        double[] bad = [1e305, .. frame[1..]];
        TestBvh take = GltfExportTests.EveryOrderSkeleton();
        for (int f = 0; f < 3000; f++)
        {
            take.Frame(f == 2500 ? bad : frame);
        }

        string input = take.WriteTo(Path.Combine(_dir, "long.bvh"));

        CliResult result = CliRunner.Run("convert", input, "-o", Path.Combine(_dir, "long.glb"), "--frames", "100:", "--scale", "1e6");

        Assert.Equal(1, result.ExitCode);
        Assert.Contains("long.bvh: error: frame 2500, joint 'Hips': ", result.Stderr, StringComparison.Ordinal);
        Assert.Equal(["long.bvh"], Directory.GetFiles(_dir).Select(Path.GetFileName));
    }

    [Fact]
    public void Convert_LongTakeWithAnUnusableTemporaryFolder_FailsClearlyAndWritesNothing()
    {
        string input = Path.Combine(_dir, "wide.bvh");
        WriteWideTake(input, joints: 400, frames: 2000, badFrame: null);
        string missing = Path.Combine(_dir, "no-such-folder");

        (int code, _, string stderr) = CliProcess.Bash($"cd '{_dir}' && $CLI convert wide.bvh -o wide.glb", new Dictionary<string, string> { ["TMPDIR"] = missing + "/" });

        Assert.Equal(1, code);
        Assert.Contains("cannot create a temporary file in", stderr, StringComparison.Ordinal);
        Assert.DoesNotContain("   at ", stderr, StringComparison.Ordinal);
        Assert.Equal(["wide.bvh"], Directory.GetFiles(_dir).Select(Path.GetFileName));
    }

    [Fact]
    public void Convert_LongTakeDamagedAfterTheSpill_FailsAtItsLineAndLeavesNoTemporaryFile()
    {
        string input = Path.Combine(_dir, "wide.bvh");
        int line = WriteWideTake(input, joints: 400, frames: 2000, badFrame: 1900);
        string temporary = Directory.CreateDirectory(Path.Combine(_dir, "tmp")).FullName;

        (int code, _, string stderr) = CliProcess.Bash($"cd '{_dir}' && $CLI convert wide.bvh -o wide.glb", new Dictionary<string, string> { ["TMPDIR"] = temporary + "/" });

        Assert.Equal(1, code);
        Assert.Contains($"wide.bvh({line},", stderr, StringComparison.Ordinal);
        Assert.Empty(Directory.GetFileSystemEntries(temporary));
        Assert.Equal(["wide.bvh"], Directory.GetFiles(_dir).Select(Path.GetFileName));
    }

    [Fact]
    public void Convert_LongTakeThroughTheTemporaryFolder_LeavesItEmptyAndEvaluatesToItsPositions()
    {
        string input = Path.Combine(_dir, "wide.bvh");
        WriteWideTake(input, joints: 400, frames: 2000, badFrame: null);
        string temporary = Directory.CreateDirectory(Path.Combine(_dir, "tmp")).FullName;

        (int code, _, string stderr) = CliProcess.Bash($"cd '{_dir}' && $CLI convert wide.bvh -o wide.glb", new Dictionary<string, string> { ["TMPDIR"] = temporary + "/" });

        Assert.True(code == 0, stderr);
        Assert.Empty(Directory.GetFileSystemEntries(temporary));
        BvhData data = BvhParser.ParseFile(input);
        var gltf = GltfTestReader.Load(Path.Combine(_dir, "wide.glb"));
        Vector3d[] expected = new ForwardKinematics(data.Skeleton).ComputePositions(data.GetFrame(1999));
        Vector3d[] actual = gltf.WorldPositions((float)(1999 * data.FrameTime));
        for (int i = 0; i < expected.Length; i++)
        {
            Approx.Equal(expected[i], actual[i], GltfExportTests.Tolerance, $"node {data.Skeleton.Joints[i].UniqueName}");
        }
    }

    /// <summary>
    /// A root with <paramref name="joints"/> rotating children: about 6.4 KB of glTF keys a frame, so 2,000 frames outgrow
    /// the blocks kept in memory. Frame <paramref name="badFrame"/> holds a word; returns its 1-based line.
    /// </summary>
    private static int WriteWideTake(string path, int joints, int frames, int? badFrame)
    {
        var text = new StringBuilder("HIERARCHY\nROOT Root\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n");
        for (int j = 0; j < joints; j++)
        {
            text.Append(CultureInfo.InvariantCulture, $"  JOINT J{j}\n  {{\n    OFFSET {j % 7} 1 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n    End Site\n    {{\n      OFFSET 0 1 0\n    }}\n  }}\n");
        }

        text.Append(CultureInfo.InvariantCulture, $"}}\nMOTION\nFrames: {frames}\nFrame Time: 0.01\n");
        int header = text.ToString().Count(c => c == '\n');
        string values = string.Join(' ', Enumerable.Range(0, 3 * (joints + 1)).Select(v => (v % 5).ToString(CultureInfo.InvariantCulture)));
        for (int f = 0; f < frames; f++)
        {
            text.Append(f == badFrame ? "oops" + values[1..] : values).Append('\n');
        }

        File.WriteAllText(path, text.ToString());
        return header + (badFrame ?? 0) + 1;
    }
}
