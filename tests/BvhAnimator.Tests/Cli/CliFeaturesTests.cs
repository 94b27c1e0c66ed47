using BvhAnimator.Features;

namespace BvhAnimator.Tests;

/// <summary>The features command: folders and batch, npz and CSV outputs, the options, the no-feet warning and usage errors.</summary>
public sealed class CliFeaturesTests : IDisposable
{
    private static readonly string[] s_files = ["opencollar_kneel.bvh", "dme_cmu_rest_1frame.bvh", "threejs_pirouette.bvh"];

    private readonly string _root = Directory.CreateTempSubdirectory("bvhanimator-features-").FullName;

    public void Dispose() => Directory.Delete(_root, recursive: true);

    private string In => Path.Combine(_root, "in");

    private void CopyInputs()
    {
        Directory.CreateDirectory(In);
        foreach (string file in s_files)
        {
            File.Copy(TestPaths.DataFile(file), Path.Combine(In, file));
        }
    }

    [Fact]
    public void Features_Folder_OneArchivePerInput()
    {
        CopyInputs();
        string output = Path.Combine(_root, "out");
        CliResult result = CliRunner.Run("features", In, "-o", output, "-j", "1");
        Assert.True(result.ExitCode == 0, result.Stderr);
        Assert.Equal(s_files.Select(f => Path.ChangeExtension(f, ".npz")).Order(StringComparer.Ordinal), Directory.GetFiles(output).Select(Path.GetFileName).Order(StringComparer.Ordinal));
        foreach (string file in s_files)
        {
            BvhData data = BvhParser.ParseFile(TestPaths.DataFile(file));
            Dictionary<string, NpyArray> npz = NpyReader.ReadArchive(File.ReadAllBytes(Path.Combine(output, Path.ChangeExtension(file, ".npz"))));
            Assert.Equal([data.FrameCount, data.Skeleton.Joints.Count, 3], npz["velocities"].Shape);
            Assert.Equal([data.FrameCount, 2], npz["contacts"].Shape);
        }
    }

    [Fact]
    public void Features_FolderAsCsv_OneCsvPerInputWithARowPerFrameAndNode()
    {
        CopyInputs();
        string output = Path.Combine(_root, "csv");
        CliResult result = CliRunner.Run("features", In, "-o", output, "-f", "csv", "--frames", ":5");
        Assert.True(result.ExitCode == 0, result.Stderr);
        foreach (string file in s_files)
        {
            BvhData data = BvhParser.ParseFile(TestPaths.DataFile(file));
            string[] lines = File.ReadAllLines(Path.Combine(output, Path.ChangeExtension(file, ".csv")));
            Assert.Equal("frame,time,node,x,y,z,rel_x,rel_y,rel_z,vx,vy,vz,ax,ay,az,contact", lines[0]);
            Assert.Equal(Math.Min(5, data.FrameCount) * data.Skeleton.Joints.Count, lines.Length - 1);
        }
    }

    [Fact]
    public void Features_Options_ReachTheSink()
    {
        string input = TestPaths.DataFile("opencollar_kneel.bvh");
        CliResult result = CliRunner.Run("features", input, "--feet", "*Hand_End,hip", "--contact-height", "20", "--contact-speed", "30", "--up", "z", "--frames", "3:40");
        Assert.True(result.ExitCode == 0, result.Stderr);
        Dictionary<string, NpyArray> cli = NpyReader.ReadArchive(result.StdoutBytes);
        BvhData data = BvhParser.ParseFile(input);
        using var stream = new MemoryStream();
        FrameWriter.Write(FrameSource.FromData(data, 3, 40), stream, new FeaturesWriteOptions { FeetPatterns = "*Hand_End,hip", ContactHeight = 20, ContactSpeed = 30, Up = UpAxis.Z });
        Dictionary<string, NpyArray> library = NpyReader.ReadArchive(stream.ToArray());
        Assert.Equal(library["contact_names"].Strings(), cli["contact_names"].Strings());
        Assert.Equal(3, cli["contact_names"].Shape[0]);
        Assert.Equal(library["contacts"].Bytes(), cli["contacts"].Bytes());
        Assert.Equal(library["root_trajectory"].Doubles(), cli["root_trajectory"].Doubles());
        Assert.Equal([37, 3], cli["contacts"].Shape);
        Assert.Contains((byte)1, cli["contacts"].Bytes());
        Assert.Contains((byte)0, cli["contacts"].Bytes());
    }

    [Fact]
    public void Features_NoFeet_WarnsAndWritesNoContacts()
    {
        string input = TestBvh.ThreeJointArm().Frames([0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]).WriteTo(Path.Combine(_root, "arm.bvh"));
        string output = Path.Combine(_root, "arm.npz");
        CliResult result = CliRunner.Run("features", input, "-o", output);
        Assert.True(result.ExitCode == 0, result.Stderr);
        Assert.StartsWith($"{input}: warning: no feet found", result.Stderr, StringComparison.Ordinal);
        Assert.Equal([2, 0], NpyReader.ReadArchive(File.ReadAllBytes(output))["contacts"].Shape);
        CliResult quiet = CliRunner.Run("features", input, "-o", output, "-q");
        Assert.Equal(0, quiet.ExitCode);
        Assert.Equal("", quiet.Stderr);
    }

    [Theory]
    [InlineData("--feet", "Tail", "--feet: no joint 'Tail'")]
    [InlineData("--contact-height", "-1", "--contact-height takes a number from 0 to")]
    [InlineData("--precision", "3", "--precision goes with text, csv and json: --format npz")]
    [InlineData("--quaternion-order", "xyzw", "--quaternion-order goes with --format npz: the features CSV has no rotations")]
    public void Features_BadOptions_UsageError(string option, string value, string named)
    {
        string[] format = option == "--quaternion-order" ? ["-f", "csv"] : [];
        CliResult result = CliRunner.Run(["features", TestPaths.DataFile("opencollar_kneel.bvh"), option, value, .. format]);
        Assert.Equal(2, result.ExitCode);
        Assert.Contains(named, result.Stderr, StringComparison.Ordinal);
        Assert.Empty(result.StdoutBytes);
    }

    [NumpyFact]
    public void Features_Npz_NumpyLoadsEveryEntryWithItsDtype()
    {
        string output = Path.Combine(_root, "kneel.npz");
        Assert.Equal(0, CliRunner.Run("features", TestPaths.DataFile("opencollar_kneel.bvh"), "-o", output).ExitCode);
        const string script = """
            import sys
            import numpy as np
            z = np.load(sys.argv[1])
            print(" ".join(f"{k}:{z[k].dtype.str}:{'x'.join(map(str, z[k].shape))}" for k in sorted(z.files)))
            """;
        string[] entries = Numpy.Run(script, output).Trim().Split(' ');
        BvhData data = BvhParser.ParseFile(TestPaths.DataFile("opencollar_kneel.bvh"));
        int f = data.FrameCount;
        int n = data.Skeleton.Joints.Count;
        int j = data.Skeleton.Joints.Count(x => !x.IsEndSite);
        Assert.Contains($"positions:<f8:{f}x{n}x3", entries);
        Assert.Contains($"root_relative_positions:<f8:{f}x{n}x3", entries);
        Assert.Contains($"velocities:<f8:{f}x{n}x3", entries);
        Assert.Contains($"accelerations:<f8:{f}x{n}x3", entries);
        Assert.Contains($"contacts:|u1:{f}x2", entries);
        Assert.Contains("contact_names:<U9:2", entries);
        Assert.Contains($"root_trajectory:<f8:{f}x4", entries);
        Assert.Contains($"local_rotations:<f8:{f}x{j}x4", entries);
        Assert.Contains($"edges:<i8:{n - 1}x2", entries);
        Assert.Contains(entries, e => e.StartsWith("mirror_pairs:<i8:", StringComparison.Ordinal));
        Assert.Contains($"is_end_site:|u1:{n}", entries);
    }
}
