using System.Text.Json;
using BvhAnimator.Numpy;
using BvhAnimator.Rotations;

namespace BvhAnimator.Tests;

/// <summary>The positions command's --format npy and npz: options, ranges, selections, folders, usage errors, and NumPy itself reading the files.</summary>
public sealed class CliNumpyTests
{
    /// <summary>Declares 4 frames and holds 2: a lenient run keeps them.</summary>
    internal static string ShortFile =>
        TestBvh.Root("Hips", (0, 0, 0), TestBvh.PositionsZxy, TestBvh.EndSite(0, 3, 0))
            .FrameTime(0.5)
            .Frames([0, 10, 0, 0, 0, 0], [1, 10, 0, 90, 0, 0])
            .Declaring(4)
            .ToString();

    [Fact]
    public void Positions_NpyWithJointsAndFrames_WritesThoseNodesAndFrames()
    {
        string path = TestPaths.DataFile("pymo_AV_8Walk_Meredith_HVHA_Rep1.bvh");
        CliResult result = CliRunner.Run(path, "-f", "npy", "--joints", "Hips,*Hand*,Head_End", "--frames", "10:20");
        Assert.True(result.ExitCode == 0, result.Stderr);
        BvhData data = BvhParser.ParseFile(path);
        NumpyChecks.Positions(data, NpyReader.Read(result.StdoutBytes), NodeSelection.Parse(data.Skeleton, "Hips,*Hand*,Head_End"), 10, 20, "npy");
    }

    [Theory]
    [InlineData("xyzw", QuaternionOrder.Xyzw)]
    [InlineData("wxyz", QuaternionOrder.Wxyz)]
    public void Positions_NpzWithQuaternionOrder_WritesThatOrder(string word, QuaternionOrder order)
    {
        string path = TestPaths.DataFile("threejs_pirouette.bvh");
        CliResult result = CliRunner.Run(path, "-f", "npz", "--quaternion-order", word, "--joints", "*Shin*,*Foot*,hip", "--frames", "-50:");
        Assert.True(result.ExitCode == 0, result.Stderr);
        BvhData data = BvhParser.ParseFile(path);
        NumpyChecks.Archive(data, NpyReader.ReadArchive(result.StdoutBytes), NodeSelection.Parse(data.Skeleton, "*Shin*,*Foot*,hip"), data.FrameCount - 50, data.FrameCount, order, word);
    }

    [Fact]
    public void Positions_NpyWithFps_EqualsTheLibrary()
    {
        string path = TestPaths.DataFile("opencollar_kneel.bvh");
        CliResult result = CliRunner.Run(path, "-f", "npz", "--fps", "24", "--interpolate", "nearest", "--frames", "3:40");
        Assert.True(result.ExitCode == 0, result.Stderr);
        using var expected = new MemoryStream();
        using (var source = SampledFrameSource.AtRate(new PoseSampler(BvhParser.ParseFile(path)) { Interpolation = InterpolationMode.Nearest }, 24, 3, 40))
        {
            FrameWriter.Write(source, expected, new NumpyWriteOptions { Archive = true });
        }

        Assert.Equal(expected.ToArray(), result.StdoutBytes);
        Assert.Equal([37, 24, 3], NpyReader.ReadArchive(result.StdoutBytes)["positions"].Shape);
    }

    [Theory]
    [InlineData("npy")]
    [InlineData("npz")]
    public void Positions_LenientFileEndingEarly_WritesTheFramesItHas(string format)
    {
        CliResult result = CliRunner.RunWithInput(System.Text.Encoding.UTF8.GetBytes(ShortFile), "-", "-f", format, "--lenient");
        Assert.True(result.ExitCode == 0, result.Stderr);
        Assert.Contains("warning", result.Stderr, StringComparison.Ordinal);
        NpyArray positions = format == "npy" ? NpyReader.Read(result.StdoutBytes) : NpyReader.ReadArchive(result.StdoutBytes)["positions"];
        Assert.Equal([2, 2, 3], positions.Shape);
        // Frame 1: Zrotation 90 turns the End Site's (0, 3, 0) into (-3, 0, 0), from the root at (1, 10, 0).
        Assert.Equal([0.0, 10.0, 0.0, 0.0, 13.0, 0.0, 1.0, 10.0, 0.0, -2.0, 10.0, 0.0], positions.Doubles().Select(v => Math.Round(v, 12)));
    }

    [Fact]
    public void Positions_StrictFileEndingEarly_FailsAndWritesNoFile()
    {
        string folder = Directory.CreateTempSubdirectory("bvhanimator-npy-").FullName;
        try
        {
            string input = Path.Combine(folder, "short.bvh");
            File.WriteAllText(input, ShortFile);
            CliResult result = CliRunner.Run(input, "-f", "npz", "-o", Path.Combine(folder, "short.npz"));
            Assert.Equal(1, result.ExitCode);
            Assert.Contains("declares 4", result.Stderr, StringComparison.Ordinal);
            Assert.Equal(["short.bvh"], Directory.EnumerateFileSystemEntries(folder).Select(Path.GetFileName));
        }
        finally
        {
            Directory.Delete(folder, recursive: true);
        }
    }

    [Fact]
    public void Positions_NpzForAFolder_WritesOneNpzPerInput()
    {
        string folder = Directory.CreateTempSubdirectory("bvhanimator-npz-").FullName;
        try
        {
            string a = TestPaths.DataFile("opencollar_kneel.bvh");
            string b = TestPaths.DataFile("dme_cmu_rest_1frame.bvh");
            CliResult result = CliRunner.Run(a, b, "-f", "npz", "-o", folder);
            Assert.True(result.ExitCode == 0, result.Stderr);
            Assert.Equal(["dme_cmu_rest_1frame.npz", "opencollar_kneel.npz"], Directory.EnumerateFiles(folder).Select(Path.GetFileName).Order(StringComparer.Ordinal));
            BvhData data = BvhParser.ParseFile(b);
            NumpyChecks.Archive(data, NpyReader.ReadArchive(File.ReadAllBytes(Path.Combine(folder, "dme_cmu_rest_1frame.npz"))), NodeSelection.All(data.Skeleton), 0, 1, QuaternionOrder.Wxyz, b);
        }
        finally
        {
            Directory.Delete(folder, recursive: true);
        }
    }

    [Theory]
    [InlineData("--quaternion-order goes with --format npz", "-f", "npy", "--quaternion-order", "wxyz")]
    [InlineData("--quaternion-order goes with --format npz", "--quaternion-order", "wxyz")]
    [InlineData("--precision goes with text, csv and json", "-f", "npz", "-p", "3")]
    [InlineData("--layout wide goes with --format csv", "-f", "npy", "--layout", "wide")]
    public void Positions_NumpyOptionMisused_IsUsageError(string message, params string[] options)
    {
        CliResult result = CliRunner.Run([TestPaths.DataFile("opencollar_kneel.bvh"), .. options]);
        Assert.Equal(2, result.ExitCode);
        Assert.Contains(message, result.Stderr, StringComparison.Ordinal);
        Assert.Empty(result.StdoutBytes);
    }

    [TerminalFact]
    public void Positions_NpyToATerminal_IsUsageError()
    {
        string input = TestPaths.DataFile("opencollar_kneel.bvh");
        (int code, string stdout, _) = CliProcess.Bash($"script -qec \"$CLI '{input}' -f npy\" /dev/null");
        Assert.True(code == 2, $"exit code {code}: {stdout}");
        Assert.Contains("--format npy is binary and standard output is a terminal", stdout, StringComparison.Ordinal);
    }

    [NumpyFact]
    public void Positions_NpyAndNpz_NumpyLoadsWhatWeWrite()
    {
        string folder = Directory.CreateTempSubdirectory("bvhanimator-numpy-").FullName;
        try
        {
            string input = TestPaths.DataFile("perfume_A_test.bvh");
            string npy = Path.Combine(folder, "walk.npy");
            string npz = Path.Combine(folder, "walk.npz");
            Assert.Equal(0, CliRunner.Run(input, "-f", "npy", "-o", npy).ExitCode);
            Assert.Equal(0, CliRunner.Run(input, "-f", "npz", "--quaternion-order", "wxyz", "--frames", "5:", "-o", npz).ExitCode);
            const string script = """
                import io, json, sys, zipfile
                import numpy as np
                def saved(v):
                    f = io.BytesIO()
                    np.save(f, v)
                    return f.getvalue()
                out = {"npy": {}, "npz": {}}
                a = np.load(sys.argv[1])
                out["npy"]["positions"] = {"shape": list(a.shape), "dtype": a.dtype.str, "c": bool(a.flags.c_contiguous), "sum": float(np.sum(a)), "last": [float(v) for v in a[-1, -1]],
                    "np_save": saved(a) == open(sys.argv[1], "rb").read()}
                with np.load(sys.argv[2]) as z, zipfile.ZipFile(sys.argv[2]) as raw:
                    for k in z.files:
                        v = z[k]
                        e = {"shape": list(v.shape), "dtype": v.dtype.str, "np_save": saved(v) == raw.read(k + ".npy")}
                        if v.dtype.kind == "U":
                            e["values"] = [str(s) for s in v.reshape(-1)]
                        else:
                            e["sum"] = float(np.sum(v)); e["first"] = float(v.reshape(-1)[0]); e["last"] = float(v.reshape(-1)[-1])
                        out["npz"][k] = e
                print(json.dumps(out))
                """;
            using var loaded = JsonDocument.Parse(Numpy.Run(script, npy, npz));
            JsonElement positions = loaded.RootElement.GetProperty("npy").GetProperty("positions");
            Assert.True(positions.GetProperty("c").GetBoolean(), "C order");
            CheckLoaded(positions, NpyReader.Read(File.ReadAllBytes(npy)), "npy positions");
            Dictionary<string, NpyArray> ours = NpyReader.ReadArchive(File.ReadAllBytes(npz));
            JsonElement theirs = loaded.RootElement.GetProperty("npz");
            Assert.Equal(ours.Keys, theirs.EnumerateObject().Select(p => p.Name));
            foreach ((string name, NpyArray array) in ours)
            {
                CheckLoaded(theirs.GetProperty(name), array, name);
            }

            Assert.Equal("wxyz", theirs.GetProperty("quaternion_order").GetProperty("values")[0].GetString());
        }
        finally
        {
            Directory.Delete(folder, recursive: true);
        }
    }

    [BashFact]
    public void Archives_ToFilesWithAnUnusableTemporaryFolder_AreWrittenInPlace()
    {
        // Written to a file, every archive fills its entries in place: no row waits in TMPDIR. Through a pipe the same
        // archives still need it (each entry must be written whole, one after another), and say so.
        string folder = Directory.CreateTempSubdirectory("bvhanimator-inplace-").FullName;
        try
        {
            File.Copy(TestPaths.DataFile("perfume_A_test.bvh"), Path.Combine(folder, "take.bvh"));
            string[] commands = ["take.bvh -f npz", "rotations take.bvh --format npz --space both", "features take.bvh"];
            string script = string.Join(" && ", commands.Select((command, i) => $"$CLI {command} -o - > piped{i}.npz && TMPDIR=missing/ $CLI {command} -o file{i}.npz"));
            (int code, _, string stderr) = CliProcess.Bash($"cd '{folder}' && {script}");
            Assert.True(code == 0, stderr);
            for (int i = 0; i < commands.Length; i++)
            {
                Dictionary<string, NpyArray> inPlace = NpyReader.ReadArchive(File.ReadAllBytes(Path.Combine(folder, $"file{i}.npz")));
                Dictionary<string, NpyArray> piped = NpyReader.ReadArchive(File.ReadAllBytes(Path.Combine(folder, $"piped{i}.npz")));
                Assert.Equal(piped.Keys, inPlace.Keys);
                Assert.All(piped, pair => Assert.Equal(pair.Value.Data, inPlace[pair.Key].Data));
            }

            (code, _, stderr) = CliProcess.Bash($"cd '{folder}' && TMPDIR=missing/ $CLI {commands[0]} -o - | cat > /dev/null; exit ${{PIPESTATUS[0]}}");
            Assert.Equal(1, code);
            Assert.Contains("cannot create a temporary file in", stderr, StringComparison.Ordinal);
        }
        finally
        {
            Directory.Delete(folder, recursive: true);
        }
    }

    /// <summary>NumPy's view of an array (shape, dtype, a sum and end values, or the strings) against our reader's; np.save must give our very bytes.</summary>
    private static void CheckLoaded(JsonElement theirs, NpyArray ours, string what)
    {
        Assert.True(theirs.GetProperty("np_save").GetBoolean(), $"{what}: np.save of what np.load read gives other bytes than ours");
        Assert.Equal(ours.Shape, theirs.GetProperty("shape").EnumerateArray().Select(e => e.GetInt64()));
        Assert.Equal(ours.Descr, theirs.GetProperty("dtype").GetString());
        if (ours.Descr.StartsWith("<U", StringComparison.Ordinal))
        {
            Assert.Equal(ours.Strings(), theirs.GetProperty("values").EnumerateArray().Select(e => e.GetString()));
            return;
        }

        double[] values = ours.Descr switch
        {
            "<f8" => ours.Doubles(),
            "|u1" => [.. ours.Bytes().Select(v => (double)v)],
            _ => [.. ours.Int64s().Select(v => (double)v)],
        };
        double sum = values.Sum();
        Approx.Equal(sum, theirs.GetProperty("sum").GetDouble(), 1e-9 * Math.Max(1.0, values.Sum(Math.Abs)), what + " sum");
        if (theirs.TryGetProperty("first", out JsonElement first))
        {
            Approx.Equal(values[0], first.GetDouble(), 0.0, what + "[0]");
            Approx.Equal(values[^1], theirs.GetProperty("last").GetDouble(), 0.0, what + "[-1]");
        }
        else
        {
            double[] last = [.. theirs.GetProperty("last").EnumerateArray().Select(e => e.GetDouble())];
            Assert.Equal(values[^3..], last);
        }
    }
}
