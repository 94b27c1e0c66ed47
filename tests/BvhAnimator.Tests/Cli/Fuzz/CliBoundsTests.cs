using System.Text;
using System.Text.Json;

namespace BvhAnimator.Tests;

/// <summary>
/// Bounds that hold for the size of a skeleton and the length of a line, not only for the number of frames: each run is
/// a child process under a cap (a managed heap limit, a time limit), so a run away fails the test instead of the machine.
/// </summary>
public sealed class CliBoundsTests : IDisposable
{
    private readonly string _dir = Directory.CreateTempSubdirectory("bvhanimator-bounds-").FullName;

    public void Dispose() => Directory.Delete(_dir, recursive: true);

    /// <summary>
    /// A chain of 60,000 joints with 6 channels each (a 92 MB .glb, 30 MB of it JSON): the glTF export's memory does not
    /// grow with the skeleton (it held the bone mesh's vertices twice and the JSON whole: 358 MB of RSS before, 150 MB
    /// after). The managed heap is capped at 128 MiB; the run needs under 64 MiB.
    /// </summary>
    [BashTheory]
    [InlineData("glb")]
    [InlineData("gltf")]
    public void ConvertToGltf_SixtyThousandJointChain_FitsA128MiBHeap(string extension)
    {
        const int joints = 60_000;
        var bvh = new StringBuilder("HIERARCHY\nROOT J0\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n");
        for (int i = 1; i < joints; i++)
        {
            bvh.Append("JOINT J").Append(i).Append("\n{\nOFFSET 0 1 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n");
        }

        bvh.Append("End Site\n{\nOFFSET 0 1 0\n}\n").Insert(bvh.Length, "}\n", joints).Append("MOTION\nFrames: 3\nFrame Time: 0.1\n");
        for (int f = 0; f < 3; f++)
        {
            bvh.AppendJoin(' ', Enumerable.Repeat(f, 6 * joints)).Append('\n');
        }

        File.WriteAllText(Path.Combine(_dir, "chain.bvh"), bvh.ToString());

        (int exitCode, string stdout, string stderr) = CliProcess.Bash(
            $"cd '{_dir}' && DOTNET_GCHeapHardLimit=0x8000000 timeout 60 $CLI convert chain.bvh -o chain.{extension}; echo rc=$?");

        Assert.True(stdout.Trim() == "rc=0", $"{stdout} {stderr}");
        Assert.Equal(0, exitCode);
        Assert.Equal("", stderr);
        byte[] bytes = File.ReadAllBytes(Path.Combine(_dir, $"chain.{extension}"));
        if (extension == "glb")
        {
            Assert.Equal(bytes.Length, BitConverter.ToInt32(bytes, 8));
            bytes = bytes[20..(20 + BitConverter.ToInt32(bytes, 12))];
        }

        using var json = JsonDocument.Parse(bytes);
        Assert.Equal(joints + 2, json.RootElement.GetProperty("nodes").GetArrayLength()); // the joints, the End Site, the bone mesh node
        Assert.Equal(2 * joints, json.RootElement.GetProperty("animations")[0].GetProperty("channels").GetArrayLength());
    }

    /// <summary>
    /// A channel table whose second line holds 16 million commas (just under the 16 Mi-character cap): refused, with the
    /// count of its columns, in bounded memory (it kept every field's position: 523 MB before, 35 MB after), under a
    /// 256 MiB heap.
    /// </summary>
    [BashFact]
    public void ConvertTable_LineOfSixteenMillionFields_RefusedWithinA256MiBHeap()
    {
        const int commas = (16 * 1024 * 1024) - 100;
        TestBvh.OneBone(TestBvh.Zxy).WriteTo(Path.Combine(_dir, "h.bvh"));
        File.WriteAllText(Path.Combine(_dir, "t.csv"), "frame,time,Hips.Zrotation,Hips.Xrotation,Hips.Yrotation\n0,0," + new string(',', commas) + "\n");

        (int exitCode, string stdout, string stderr) = CliProcess.Bash(
            $"cd '{_dir}' && DOTNET_GCHeapHardLimit=0x10000000 timeout 60 $CLI convert t.csv --hierarchy h.bvh -o out.bvh; echo rc=$?");

        Assert.Equal(0, exitCode);
        Assert.Equal("rc=1", stdout.Trim());
        Assert.Equal($"t.csv(2,8): error: this row has {commas + 3} columns; the header has 5 (frame, time and 3 channels) (numbers use '.' for decimals: a decimal comma splits a value in two)", stderr.Trim());
        Assert.False(File.Exists(Path.Combine(_dir, "out.bvh")));
    }

    /// <summary>
    /// 99,999 joint names all 3 edits from the pattern: the "did you mean" search is linear (it kept every name at the best
    /// distance and searched that list for each next name: 98 s before, the parse's 1.5 s after); capped at 10 s.
    /// </summary>
    [BashFact]
    public void Joints_UnmatchedPatternOnHundredThousandNames_AnswersWithin10Seconds()
    {
        const string alphabet = "ABCDEFJKLMNOPQRSTUVWXYZ0123456789jklmnopqrstuvwxyz";
        var bvh = new StringBuilder("HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 3 Xposition Yposition Zposition\n");
        for (int i = 0; i < 99_999; i++)
        {
            string name = $"abcdef{alphabet[i / (47 * 47)]}{alphabet[i / 47 % 47]}{alphabet[i % 47]}";
            bvh.Append("JOINT ").Append(name).Append("\n{\nOFFSET 0 1 0\nEnd Site\n{\nOFFSET 0 1 0\n}\n}\n");
        }

        File.WriteAllText(Path.Combine(_dir, "wide.bvh"), bvh.Append("}\nMOTION\nFrames: 1\nFrame Time: 0.1\n0 0 0\n").ToString());

        (int exitCode, string stdout, string stderr) = CliProcess.Bash(
            $"cd '{_dir}' && timeout 10 $CLI positions wide.bvh --joints abcdefghi -o out.csv; echo rc=$?");

        Assert.Equal(0, exitCode);
        Assert.Equal("rc=2", stdout.Trim());
        Assert.StartsWith("bvhanimator: error: --joints: no joint 'abcdefghi'; did you mean 'abcdefAAA' or 'abcdefAAB' or 'abcdefAAC'?", stderr, StringComparison.Ordinal);
    }
}
