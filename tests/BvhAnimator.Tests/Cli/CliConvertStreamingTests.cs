namespace BvhAnimator.Tests;

/// <summary>convert to BVH streams: its output begins before its input ends, and a take of unknown length is stated right.</summary>
public sealed class CliConvertStreamingTests : IDisposable
{
    private readonly string _dir = Directory.CreateTempSubdirectory("bvhanimator-convert-stream-").FullName;

    public void Dispose() => Directory.Delete(_dir, recursive: true);

    [BashFact]
    public void Convert_ToBvhOnStandardOutput_WritesFramesBeforeTheInputEnds()
    {
        // The first 1,500 lines are sent, then the rest only once 200 kB of output have come out (or after 20 s):
        // a convert that reads its whole input first writes nothing until then.
        string input = TestPaths.DataFile("perfume_A_test.bvh");
        (int code, string stdout, string stderr) = CliProcess.Bash(
            $"cd '{_dir}' && {{ head -n 1500 '{input}'; for i in $(seq 200); do [ -e early ] && break; sleep 0.1; done; "
            + $"if [ -e early ]; then echo streamed > verdict; else echo buffered > verdict; fi; tail -n +1501 '{input}'; }} "
            + "| $CLI convert - -o - | { head -c 200000 > /dev/null; touch early; cat > out.tail; }; cat verdict");

        Assert.True(code == 0, stderr);
        Assert.Equal("streamed\n", stdout);
    }

    [Fact]
    public void Convert_LenientFileEndingEarlyToBvh_StatesTheFramesItHas()
    {
        string text = File.ReadAllText(TestPaths.DataFile("opencollar_kneel.bvh")).ReplaceLineEndings("\n");
        BvhData whole = BvhParser.ParseText(text, "short.bvh");
        int cut = text.TrimEnd('\n').LastIndexOf('\n');
        string path = Path.Combine(_dir, "short.bvh");
        File.WriteAllText(path, text[..cut] + "\n");
        string output = Path.Combine(_dir, "out.bvh");

        CliResult result = CliRunner.Run("convert", path, "--lenient", "-o", output);

        Assert.True(result.ExitCode == 0, result.Stderr);
        string expected = BvhWriter.WriteToString(BvhEdit.Slice(whole, 0, whole.FrameCount - 1));
        Assert.Equal(expected, File.ReadAllText(output));
        Assert.Contains($"\nFrames: {whole.FrameCount - 1}\n", expected, StringComparison.Ordinal);
    }
}
