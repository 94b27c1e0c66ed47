using System.Globalization;
using System.Text;
using System.Text.Json;
using BvhAnimator.Internal;

namespace BvhAnimator.Tests;

/// <summary>rotations --format npz: every value against the CSV and forward kinematics, shapes and dtypes, frames, joints, usage errors, and NumPy reading it.</summary>
public sealed class CliRotationsNpzTests
{
    // Declares 4 frames and holds 2: a lenient run keeps them.
    private static string ShortFile => CliNumpyTests.ShortFile;

    private static readonly string s_kneel = TestPaths.DataFile("opencollar_kneel.bvh");

    public static TheoryData<string, string> FilesAndRepresentations
    {
        get
        {
            var data = new TheoryData<string, string>();
            foreach (string file in Directory.GetFiles(Path.Combine(TestPaths.DataDir, "bvh"), "*.bvh").Select(p => Path.GetFileName(p)).Order(StringComparer.Ordinal))
            {
                foreach (string representation in (string[])["quaternion", "euler", "matrix", "6d", "axis-angle"])
                {
                    data.Add(file, representation);
                }
            }

            return data;
        }
    }

    [Theory]
    [MemberData(nameof(FilesAndRepresentations))]
    public void Rotations_NpzBothSpacesOfRealFiles_EveryEntryMatchesForwardKinematics(string file, string representation)
    {
        string path = TestPaths.DataFile(file);
        CliResult result = CliRunner.Run("rotations", path, "-f", "npz", "--as", representation, "--space", "both");
        Assert.True(result.ExitCode == 0, result.Stderr);
        RotationNpzChecks.Check(BvhParser.ParseFile(path), NpyReader.ReadArchive(result.StdoutBytes), new RotationNpzExpectation(representation, "both"), file);
    }

    [Theory]
    [InlineData("opencollar_kneel.bvh", "quaternion", "local")]
    [InlineData("opencollar_kneel.bvh", "quaternion", "world", "--quaternion-order", "xyzw")]
    [InlineData("pymo_AV_8Walk_Meredith_HVHA_Rep1.bvh", "quaternion", "both", "--frames", "500:")]
    [InlineData("opencollar_kneel.bvh", "euler", "local")]
    [InlineData("opencollar_kneel.bvh", "euler", "world", "--euler-order", "ZYX")]
    [InlineData("threejs_pirouette.bvh", "euler", "both", "--frames", "-100:")]
    [InlineData("opencollar_kneel.bvh", "matrix", "local", "--joints", "*Shin,hip,*Hand*")]
    [InlineData("opencollar_kneel.bvh", "matrix", "world")]
    [InlineData("perfume_A_test.bvh", "matrix", "both", "--frames", "100:400")]
    [InlineData("opencollar_kneel.bvh", "6d", "both", "--joints", "*Shin,hip,*Hand*")]
    [InlineData("pymo_AV_8Walk_Meredith_HVHA_Rep1.bvh", "axis-angle", "both", "--frames", "500:")]
    public void Rotations_Npz_HoldsTheNumbersTheCsvRounds(string file, string representation, string space, params string[] options)
    {
        string path = TestPaths.DataFile(file);
        CliResult npz = CliRunner.Run(["rotations", path, "-f", "npz", "--as", representation, "--space", space, .. options]);
        CliResult csv = CliRunner.Run(["rotations", path, "-f", "csv", "-p", "15", "--as", representation, "--space", space, .. options]);
        Assert.True(npz.ExitCode == 0, npz.Stderr);
        Assert.True(csv.ExitCode == 0, csv.Stderr);
        Dictionary<string, NpyArray> arrays = NpyReader.ReadArchive(npz.StdoutBytes);
        string[] nodeNames = arrays["names"].Strings();
        string[] names = [.. arrays["rotation_nodes"].Int64s().Select(n => nodeNames[n])]; // the rows: joints only
        long[] frames = arrays["frames"].Int64s();
        string[] spaces = space == "both" ? ["local", "world"] : [space];
        Dictionary<string, double[]> values = spaces.ToDictionary(s => s, s => arrays[s + "_rotations"].Doubles());
        string[] header = csv.Stdout.Split('\n')[0].Split(',');
        int first = representation == "euler" ? 5 : 4;
        Assert.Equal(header[first..], arrays["components"].Strings());
        string[][] rows = [.. csv.Stdout.Split('\n', StringSplitOptions.RemoveEmptyEntries).Skip(1).Select(l => l.Split(','))];

        // The CSV lists frame by frame, joint by joint, space by space: one row per (frame, joint, space) of the arrays.
        Assert.Equal(frames.Length * names.Length * spaces.Length, rows.Length);
        int count = header.Length - first;
        Span<byte> digits = stackalloc byte[FixedFormatter.MaxLength];
        for (int r = 0; r < rows.Length; r++)
        {
            string[] row = rows[r];
            int f = r / (names.Length * spaces.Length);
            int k = r / spaces.Length % names.Length;
            Assert.Equal(frames[f].ToString(CultureInfo.InvariantCulture), row[0]);
            Assert.Equal(names[k], row[2]);
            Assert.Equal(spaces[r % spaces.Length], row[3]);
            if (representation == "euler")
            {
                Assert.Equal(arrays["euler_orders"].Strings()[k], row[4]);
            }

            for (int c = 0; c < count; c++)
            {
                double value = values[row[3]][(((f * names.Length) + k) * count) + c];
                string what = $"{file} {row[3]}_rotations[{f}, {k}, {header[first + c]}]";
                Approx.Equal(double.Parse(row[first + c], CultureInfo.InvariantCulture), value, 1e-9, what);
                Assert.True(Encoding.ASCII.GetString(digits[..FixedFormatter.Format(value, 15, digits)]) == row[first + c], $"{what}: {value:R} is not the CSV's {row[first + c]} unrounded");
            }
        }
    }

    [Theory]
    [InlineData("10:20", 10, 20)]
    [InlineData("-5:", 84, 89)]
    [InlineData("40", 40, 41)]
    public void Rotations_NpzWithFrames_FramesEntryCountsFromTheRangesStart(string range, int start, int end)
    {
        CliResult result = CliRunner.Run("rotations", s_kneel, "-f", "npz", "--as", "euler", "--frames", range);
        Assert.True(result.ExitCode == 0, result.Stderr);
        Dictionary<string, NpyArray> npz = NpyReader.ReadArchive(result.StdoutBytes);
        Assert.Equal(Enumerable.Range(start, end - start).Select(f => (long)f), npz["frames"].Int64s()); // the kneel has 89 frames
        RotationNpzChecks.Check(BvhParser.ParseFile(s_kneel), npz, new RotationNpzExpectation("euler", "local") { Start = start, End = end }, range);
    }

    [Fact]
    public void Rotations_NpzWithJoints_SkeletonKeepsTheSelectedEndSitesAndRowsAreTheJointsOfJson()
    {
        const string joints = "rFoot,*Shin,chest,hip,*Hand,lHand_End";
        CliResult result = CliRunner.Run("rotations", s_kneel, "-f", "npz", "--joints", joints, "--space", "world");
        Assert.True(result.ExitCode == 0, result.Stderr);
        Dictionary<string, NpyArray> npz = NpyReader.ReadArchive(result.StdoutBytes);

        // HIERARCHY order, the selected End Site kept in the skeleton; chest's nearest written ancestor is hip (abdomen is
        // not written), the hands' is chest (the collars, shoulders and forearms are not), rFoot's is rShin.
        Assert.Equal(["hip", "chest", "lHand", "lHand_End", "rHand", "lShin", "rShin", "rFoot"], npz["names"].Strings());
        Assert.Equal([-1, 0, 1, 2, 1, 0, 0, 6], npz["parents"].Int64s());
        Assert.Equal([0, 0, 0, 1, 0, 0, 0, 0], npz["is_end_site"].Bytes());
        Assert.Equal([0, 1, 2, 4, 5, 6, 7], npz["rotation_nodes"].Int64s());
        Assert.Equal([89, 7, 4], npz["world_rotations"].Shape); // 89 frames, 7 joints, quaternions

        // The rows are the JSON's joints, with its parents (among joints) read through rotation_nodes.
        using var json = JsonDocument.Parse(CliRunner.Run("rotations", s_kneel, "-f", "json", "--joints", joints).StdoutBytes);
        string[] names = npz["names"].Strings();
        long[] rows = npz["rotation_nodes"].Int64s();
        long[] parents = npz["parents"].Int64s();
        Assert.Equal(json.RootElement.GetProperty("joints").EnumerateArray().Select(p => p.GetString()), rows.Select(n => names[n]));
        Assert.Equal(json.RootElement.GetProperty("parents").EnumerateArray().Select(p => p.GetInt64()), rows.Select(n => parents[n] < 0 ? -1L : Array.IndexOf(rows, parents[n])));
        RotationNpzChecks.Check(BvhParser.ParseFile(s_kneel), npz, new RotationNpzExpectation("quaternion", "world") { Joints = joints }, joints);
    }

    [Fact]
    public void Rotations_NpzLenientFileEndingEarly_WritesTheFramesItHas()
    {
        CliResult result = CliRunner.RunWithInput(Encoding.UTF8.GetBytes(ShortFile), "rotations", "-", "-f", "npz", "--lenient");
        Assert.True(result.ExitCode == 0, result.Stderr);
        Assert.Contains("warning", result.Stderr, StringComparison.Ordinal);
        Dictionary<string, NpyArray> npz = NpyReader.ReadArchive(result.StdoutBytes);
        Assert.Equal([0, 1], npz["frames"].Int64s());
        Assert.Equal([2, 1, 4], npz["local_rotations"].Shape);

        // Frame 0: no rotation, (w, x, y, z) = (1, 0, 0, 0). Frame 1: Zrotation 90, (cos 45, 0, 0, sin 45).
        double h = Math.Sqrt(0.5);
        double[] expected = [1.0, 0.0, 0.0, 0.0, h, 0.0, 0.0, h];
        double[] written = npz["local_rotations"].Doubles();
        for (int i = 0; i < expected.Length; i++)
        {
            Approx.Equal(expected[i], written[i], 1e-15, $"local_rotations element {i}");
        }
    }

    [Fact]
    public void Rotations_NpzForAFolder_WritesOneNpzPerInput()
    {
        string folder = Directory.CreateTempSubdirectory("bvhanimator-rotnpz-").FullName;
        try
        {
            string b = TestPaths.DataFile("dme_cmu_rest_1frame.bvh");
            CliResult result = CliRunner.Run("rotations", s_kneel, b, "-f", "npz", "--as", "matrix", "-o", folder);
            Assert.True(result.ExitCode == 0, result.Stderr);
            Assert.Equal(["dme_cmu_rest_1frame.npz", "opencollar_kneel.npz"], Directory.EnumerateFiles(folder).Select(Path.GetFileName).Order(StringComparer.Ordinal));
            RotationNpzChecks.Check(BvhParser.ParseFile(b), NpyReader.ReadArchive(File.ReadAllBytes(Path.Combine(folder, "dme_cmu_rest_1frame.npz"))), new RotationNpzExpectation("matrix", "local"), b);
        }
        finally
        {
            Directory.Delete(folder, recursive: true);
        }
    }

    [Theory]
    [InlineData("--precision goes with text, csv and json: --format npz writes every number as a float64", "-f", "npz", "-p", "3")]
    [InlineData("--precision goes with text, csv and json: --format npz writes every number as a float64", "-f", "npz", "--as", "euler", "--precision", "15")]
    [InlineData("--quaternion-order goes with --as quaternion", "-f", "npz", "--as", "matrix", "--quaternion-order", "xyzw")]
    [InlineData("-f takes text, csv, json or npz, not 'npy'", "-f", "npy")]
    public void Rotations_NpzOptionMisused_IsUsageError(string message, params string[] options)
    {
        CliResult result = CliRunner.Run(["rotations", s_kneel, .. options]);
        Assert.Equal(2, result.ExitCode);
        Assert.Contains(message, result.Stderr, StringComparison.Ordinal);
        Assert.DoesNotContain("   at ", result.Stderr, StringComparison.Ordinal);
        Assert.Empty(result.StdoutBytes);
    }

    [TerminalFact]
    public void Rotations_NpzToATerminal_IsUsageError()
    {
        (int code, string stdout, _) = CliProcess.Bash($"script -qec \"$CLI rotations '{s_kneel}' -f npz\" /dev/null");
        Assert.True(code == 2, $"exit code {code}: {stdout}");
        Assert.Contains("--format npz is binary and standard output is a terminal: write to a file with -o FILE.npz, or redirect it", stdout, StringComparison.Ordinal);
    }

    [NumpyFact]
    public void Rotations_Npz_NumpyLoadsItAndWorldIsParentWorldTimesLocal()
    {
        string folder = Directory.CreateTempSubdirectory("bvhanimator-rotnpz-numpy-").FullName;
        try
        {
            string npz = Path.Combine(folder, "kneel.npz");
            CliResult result = CliRunner.Run("rotations", s_kneel, "-f", "npz", "--as", "matrix", "--space", "both", "--frames", "5:", "-o", npz);
            Assert.True(result.ExitCode == 0, result.Stderr);
            const string script = """
                import json, sys
                import numpy as np
                with np.load(sys.argv[1]) as z:
                    out = {"arrays": {k: {"shape": list(z[k].shape), "dtype": z[k].dtype.str} for k in z.files}}
                    local, world, parents, rows = z["local_rotations"], z["world_rotations"], z["parents"], z["rotation_nodes"]
                    row = {int(n): k for k, n in enumerate(rows)}
                    composed = world.copy()
                    for k, n in enumerate(rows):
                        p = parents[n]
                        if p >= 0:
                            composed[:, k] = world[:, row[int(p)]] @ local[:, k]
                    out["parent_world_times_local"] = float(np.abs(composed - world).max())
                    out["orthonormal"] = float(np.abs(world @ np.swapaxes(world, -1, -2) - np.eye(3)).max())
                    out["value"] = world[3, 2].tolist()
                    out["first_frame"] = int(z["frames"][0])
                    out["representation"] = str(z["representation"])
                print(json.dumps(out))
                """;
            using var loaded = JsonDocument.Parse(Numpy.Run(script, npz));
            JsonElement root = loaded.RootElement;
            Dictionary<string, NpyArray> ours = NpyReader.ReadArchive(File.ReadAllBytes(npz));
            foreach ((string name, NpyArray array) in ours)
            {
                JsonElement theirs = root.GetProperty("arrays").GetProperty(name);
                Assert.Equal(array.Shape, theirs.GetProperty("shape").EnumerateArray().Select(d => d.GetInt64()));
                Assert.Equal(array.Descr, theirs.GetProperty("dtype").GetString());
            }

            Assert.Equal(ours.Keys, root.GetProperty("arrays").EnumerateObject().Select(p => p.Name));
            Assert.Equal([84, 19, 3, 3], root.GetProperty("arrays").GetProperty("world_rotations").GetProperty("shape").EnumerateArray().Select(d => d.GetInt64()));
            Assert.True(root.GetProperty("parent_world_times_local").GetDouble() < 1e-12, root.GetRawText());
            Assert.True(root.GetProperty("orthonormal").GetDouble() < 1e-12, root.GetRawText());
            Assert.Equal(5, root.GetProperty("first_frame").GetInt32());
            Assert.Equal("matrix", root.GetProperty("representation").GetString());

            // world_rotations[3, 2] is frame 8's chest: the rotation block of ComputeWorldMatrices, row by row.
            BvhData data = BvhParser.ParseFile(s_kneel);
            Assert.Equal("chest", ours["names"].Strings()[ours["rotation_nodes"].Int64s()[2]]);
            Matrix4d chest = new ForwardKinematics(data.Skeleton).ComputeWorldMatrices(data.GetFrame(8))[data.Skeleton["chest"].Index];
            double[][] rows = [.. root.GetProperty("value").EnumerateArray().Select(r => r.EnumerateArray().Select(v => v.GetDouble()).ToArray())];
            for (int e = 0; e < 9; e++)
            {
                Approx.Equal(chest[e / 3, e % 3], rows[e / 3][e % 3], 1e-9, $"np.load(...)['world_rotations'][3, 2][{e / 3}, {e % 3}]");
            }
        }
        finally
        {
            Directory.Delete(folder, recursive: true);
        }
    }
}
