using System.Globalization;
using System.Text.Json;
using BvhAnimator.Gltf;
using Xunit.Abstractions;

namespace BvhAnimator.Tests;

/// <summary>
/// What we write, checked by other people's code: the Khronos glTF-Validator must report no error and no warning,
/// and three.js's GLTFLoader and AnimationMixer must put every node where our forward kinematics does.
/// </summary>
public sealed class GltfToolTests(ITestOutputHelper output)
{
    [GltfToolsFact]
    public void Validator_RepositoryFiles_NoErrorsOrWarnings() => Validate(Path.Combine(TestPaths.DataDir, "bvh"));

    [GltfToolsSharedDataFact]
    public void Validator_SharedFiles_NoErrorsOrWarnings() => Validate(Path.Combine(TestPaths.SharedDataDir, "bvh"));

    [GltfToolsFact]
    public void Validator_DegenerateTakesWithAndWithoutMesh_NoErrorsOrWarnings()
    {
        BvhData[] takes = [.. GltfExportTests.DegenerateTakes.Select((text, i) => BvhParser.ParseText(text, $"degenerate{i}.bvh"))];
        Validate(takes, true, false);
    }

    [GltfToolsFact]
    public void ThreeJs_RepositoryFiles_WorldPositionsMatchForwardKinematics()
    {
        foreach (string name in GltfExportTests.Files(Path.Combine(TestPaths.DataDir, "bvh")))
        {
            CheckThree(BvhParser.ParseFile(Path.Combine(TestPaths.DataDir, "bvh", name)), BvhTranslationMode.Replace);
        }
    }

    [GltfToolsSharedDataFact]
    public void ThreeJs_SharedFiles_WorldPositionsMatchForwardKinematics()
    {
        foreach (string name in GltfExportTests.Files(Path.Combine(TestPaths.SharedDataDir, "bvh")))
        {
            BvhData data = BvhParser.ParseFile(Path.Combine(TestPaths.SharedDataDir, "bvh", name));
            CheckThree(data, BvhTranslationMode.Replace);
            CheckThree(data, BvhTranslationMode.Add);
        }
    }

    [GltfToolsFact]
    public void ThreeJs_EveryRotationOrderTwoRoots_WorldPositionsMatchForwardKinematics()
    {
        BvhData data = BvhParser.ParseText(GltfExportTests.EveryOrder, "orders.bvh");
        CheckThree(data, BvhTranslationMode.Replace);
        CheckThree(data, BvhTranslationMode.Add);
    }

    /// <summary>
    /// Several takes in one file: the repository's two OpenCollar takes (one hierarchy, OFFSETs rounded apart), a copy
    /// of one at twice the size (other OFFSETs) and a repeat; validated as .glb, .gltf and .gltf + .bin, then every clip
    /// played in three.js on its own.
    /// </summary>
    [GltfToolsFact]
    public void Merged_RepositoryTakes_ValidAndThreeJsPlaysEveryClip()
    {
        BvhData kneel = BvhParser.ParseFile(TestPaths.DataFile("opencollar_kneel.bvh"));
        BvhData foot = BvhParser.ParseFile(TestPaths.DataFile("opencollar_foot-top.bvh"));
        BvhData[] takes = [kneel, foot, BvhEdit.Scale(kneel, 2), BvhEdit.Slice(foot, 0, foot.FrameCount / 2)];
        string work = Directory.CreateTempSubdirectory("gltf-merged-").FullName;
        try
        {
            string glb = Path.Combine(work, "takes.glb");
            GltfWriter.WriteFile(takes.Select(t => FrameSource.FromData(t)), glb);
            GltfWriter.WriteFile(takes.Select(t => FrameSource.FromData(t)), Path.Combine(work, "takes.gltf"), new GltfWriteOptions { Format = GltfFormat.Embedded });
            GltfWriter.WriteFile(takes.Select(t => FrameSource.FromData(t)), Path.Combine(work, "takes-bin.gltf"), new GltfWriteOptions { Format = GltfFormat.SeparateBuffer });
            CheckReports([glb, Path.Combine(work, "takes.gltf"), Path.Combine(work, "takes-bin.gltf")]);
            for (int clip = 0; clip < takes.Length; clip++)
            {
                JsonElement clips = CheckThree(glb, takes[clip], BvhTranslationMode.Replace, clip);
                Assert.Equal(["opencollar_kneel", "opencollar_foot-top", "opencollar_kneel~2", "opencollar_foot-top~2"], clips.EnumerateArray().Select(c => c.GetProperty("name").GetString()));
            }
        }
        finally
        {
            Directory.Delete(work, recursive: true);
        }
    }

    /// <summary>Exports every file of a folder as .glb, .gltf (embedded) and .gltf + .bin, and validates them all in one run.</summary>
    private void Validate(string folder) =>
        Validate([.. GltfExportTests.Files(folder).Select(name => BvhParser.ParseFile(Path.Combine(folder, name)))], true);

    /// <summary>Exports every take, with and/or without the bone mesh, as .glb, .gltf (embedded) and .gltf + .bin (in add mode), and validates them all in one run.</summary>
    private void Validate(IReadOnlyList<BvhData> takes, params bool[] meshes)
    {
        string work = Directory.CreateTempSubdirectory("gltf-validate-").FullName;
        try
        {
            var files = new List<string>();
            foreach (BvhData data in takes)
            {
                foreach (bool mesh in meshes)
                {
                    string stem = Path.Combine(work, Path.GetFileNameWithoutExtension(data.SourceName) + (mesh ? "" : "-no-mesh"));
                    GltfWriter.WriteFile(data, stem + ".glb", new GltfWriteOptions { BoneMesh = mesh });
                    GltfWriter.WriteFile(data, stem + ".gltf", new GltfWriteOptions { Format = GltfFormat.Embedded, BoneMesh = mesh });
                    GltfWriter.WriteFile(data, stem + "-bin.gltf", new GltfWriteOptions { Format = GltfFormat.SeparateBuffer, TranslationMode = BvhTranslationMode.Add, BoneMesh = mesh });
                    files.AddRange([stem + ".glb", stem + ".gltf", stem + "-bin.gltf"]);
                }
            }

            CheckReports(files);
        }
        finally
        {
            Directory.Delete(work, recursive: true);
        }
    }

    /// <summary>Runs the validator on the files, in one run: no error and no warning in any.</summary>
    private void CheckReports(List<string> files)
    {
        string[] lines = GltfTools.Run("validate.mjs", [.. files]).Split('\n', StringSplitOptions.RemoveEmptyEntries);
        Assert.Equal(files.Count, lines.Length);
        var problems = new List<string>();
        foreach (string line in lines)
        {
            using var report = JsonDocument.Parse(line);
            JsonElement r = report.RootElement;
            string file = Path.GetFileName(r.GetProperty("file").GetString()!);
            output.WriteLine($"{file}: {r.GetProperty("errors")} errors, {r.GetProperty("warnings")} warnings, {r.GetProperty("infos")} infos, {r.GetProperty("hints")} hints");
            foreach (JsonElement m in r.GetProperty("messages").EnumerateArray())
            {
                string text = $"{file}: {m.GetProperty("severity").GetString()} {m.GetProperty("code").GetString()} at {m.GetProperty("pointer")}: {m.GetProperty("message").GetString()}";
                output.WriteLine("  " + text);
                if (m.GetProperty("severity").GetString() is "error" or "warning")
                {
                    problems.Add(text);
                }
            }
        }

        Assert.True(problems.Count == 0, string.Join('\n', problems.Take(20)));
    }

    /// <summary>Writes the take as a GLB and checks it in three.js.</summary>
    private static void CheckThree(BvhData data, BvhTranslationMode mode)
    {
        string work = Directory.CreateTempSubdirectory("gltf-three-").FullName;
        try
        {
            string glb = Path.Combine(work, "take.glb");
            GltfWriter.WriteFile(data, glb, new GltfWriteOptions { TranslationMode = mode });
            CheckThree(glb, data, mode, clip: 0);
        }
        finally
        {
            Directory.Delete(work, recursive: true);
        }
    }

    /// <summary>Loads the GLB in three.js, plays one clip with an AnimationMixer, and compares every joint's world position at 12 frames with the take's forward kinematics; returns the file's clips.</summary>
    private static JsonElement CheckThree(string glb, BvhData data, BvhTranslationMode mode, int clip)
    {
        int[] frames = [.. Enumerable.Range(0, 12).Select(k => (int)((long)k * (data.FrameCount - 1) / 11)).Distinct()];
        string[] times = [.. frames.Select(f => ((double)(float)(f * data.FrameTime)).ToString("R", CultureInfo.InvariantCulture))];

        using var result = JsonDocument.Parse(GltfTools.Run("three-positions.mjs", [glb, "--clip", clip.ToString(CultureInfo.InvariantCulture), .. times]));

        JsonElement samples = result.RootElement.GetProperty("samples");
        Assert.Equal(frames.Length, samples.GetArrayLength());
        var kinematics = new ForwardKinematics(data.Skeleton, mode);
        var expected = new Vector3d[kinematics.NodeCount];
        for (int s = 0; s < frames.Length; s++)
        {
            kinematics.ComputePositions(data.GetFrame(frames[s]), expected);
            JsonElement positions = samples[s].GetProperty("positions");
            for (int i = 0; i < expected.Length; i++)
            {
                JsonElement p = positions[i];
                var actual = new Vector3d(p[0].GetDouble(), p[1].GetDouble(), p[2].GetDouble());
                Approx.Equal(expected[i], actual, GltfExportTests.Tolerance, $"three.js, {Path.GetFileName(data.SourceName)} ({mode}) clip {clip} frame {frames[s]}, node {data.Skeleton.Joints[i].UniqueName}");
            }
        }

        return result.RootElement.GetProperty("clips").Clone();
    }
}
