using System.Globalization;
using System.Text.Json;
using BvhAnimator.Features;
using BvhAnimator.Numpy;
using BvhAnimator.Rotations;

namespace BvhAnimator.Tests;

/// <summary>
/// Every file's positions rebuild from the rotations archive alone (in NumPy also from the positions and features archives' own
/// skeleton and rotations), in NumPy and in plain code, to the positions archive's <c>positions</c>.
/// </summary>
public sealed class ArchiveRebuildTests
{
    /// <summary>
    /// Per pair of archives (positions, rotations): the two skeletons agree; then, from each archive's <c>offsets</c>,
    /// <c>is_end_site</c>, <c>parents</c>, <c>rotation_nodes</c>, <c>local_translations</c> and <c>local_rotations</c> alone, a joint's
    /// world transform is its parent's times <c>T(t) * R(q)</c> and an End Site's its parent's times <c>T(offset)</c>; the
    /// largest miss, relative to <c>max(1, |p|)</c>, against the positions archive's <c>positions</c>.
    /// </summary>
    private const string RebuildScript = """
        import json, sys
        import numpy as np

        def rotation(q, order):
            if order == "xyzw":
                q = q[..., [3, 0, 1, 2]]
            w, x, y, z = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
            return np.stack([
                np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
                np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
                np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1)], -2)

        def rebuild(z):
            parents, end, offsets, rows = z["parents"], z["is_end_site"], z["offsets"], z["rotation_nodes"]
            rotations = rotation(z["local_rotations"], str(z["quaternion_order"]))  # [F, J, 3, 3]
            translations = z["local_translations"]  # [F, J, 3]
            frames, n = translations.shape[0], len(parents)
            row = {int(node): k for k, node in enumerate(rows)}
            world_r = np.zeros((frames, n, 3, 3))
            world_t = np.zeros((frames, n, 3))
            for i in range(n):
                if end[i]:
                    r, t = np.broadcast_to(np.eye(3), (frames, 3, 3)), np.broadcast_to(offsets[i], (frames, 3))
                else:
                    r, t = rotations[:, row[i]], translations[:, row[i]]
                p = parents[i]
                if p < 0:
                    world_r[:, i], world_t[:, i] = r, t
                else:
                    world_r[:, i] = world_r[:, p] @ r
                    world_t[:, i] = world_t[:, p] + np.einsum("fij,fj->fi", world_r[:, p], t)
            return world_t

        out = {}
        for name, positions_path, rotations_path, features_path in zip(sys.argv[1::4], sys.argv[2::4], sys.argv[3::4], sys.argv[4::4]):
            with np.load(positions_path) as pz, np.load(rotations_path) as rz, np.load(features_path) as fz:
                keys = ["names", "parents", "offsets", "is_end_site", "rotation_nodes", "rotation_orders", "frame_time", "times", "local_translations"]
                same = all(np.array_equal(pz[k], rz[k]) and np.array_equal(pz[k], fz[k]) for k in keys)
                positions = pz["positions"]
                scale = np.maximum(1.0, np.linalg.norm(positions, axis=-1))
                miss = {k: float((np.linalg.norm(rebuild(z) - positions, axis=-1) / scale).max()) for k, z in (("rotations", rz), ("positions", pz), ("features", fz))}
                out[name] = {"same_skeleton": bool(same), "miss": miss, "shape": list(positions.shape), "rotations": str(rz["representation"])}
        print(json.dumps(out))
        """;

    public static TheoryData<string> Files => ConcatenateTests.Files;

    [Theory]
    [MemberData(nameof(Files))]
    public void RotationsArchive_EveryFile_PositionsRebuildInPlainCodeToThePositionsArchives(string path)
    {
        BvhData data = BvhParser.ParseFile(path);
        using var positions = new MemoryStream();
        using var rotations = new MemoryStream();
        FrameWriter.Write(FrameSource.FromData(data), positions, new NumpyWriteOptions { Archive = true });
        FrameWriter.Write(FrameSource.FromData(data), rotations, new RotationWriteOptions { Format = RotationFormat.Npz, Representation = RotationRepresentation.Quaternion });
        double[] stored = NpyReader.ReadArchive(positions.ToArray())["positions"].Doubles();
        NumpyChecks.Rebuild(NpyReader.ReadArchive(rotations.ToArray()), QuaternionOrder.Wxyz, Path.GetFileName(path) + " rotations archive", stored);
    }

    [NumpyFact]
    public void EveryArchive_EveryFile_PositionsRebuildInNumpyFromItsSkeletonAndLocalPoses()
    {
        string[] files = [.. ((IEnumerable<object[]>)ConcatenateTests.Files).Select(row => (string)row[0])];
        string folder = Directory.CreateTempSubdirectory("bvhanimator-rebuild-").FullName;
        try
        {
            var arguments = new List<string>();
            var positions = new Dictionary<string, double[]>();
            for (int i = 0; i < files.Length; i++)
            {
                BvhData data = BvhParser.ParseFile(files[i]);
                string name = $"{i}:{Path.GetFileName(files[i])}"; // a file of data/bvh may be in ../shared too
                string positionsArchive = Path.Combine(folder, $"{i}-positions.npz");
                string rotationsArchive = Path.Combine(folder, $"{i}-rotations.npz");
                string featuresArchive = Path.Combine(folder, $"{i}-features.npz");
                FrameWriter.WriteFile(FrameSource.FromData(data), positionsArchive, new NumpyWriteOptions { Archive = true });
                FrameWriter.WriteFile(FrameSource.FromData(data), rotationsArchive, new RotationWriteOptions { Format = RotationFormat.Npz, Representation = RotationRepresentation.Quaternion });
                FrameWriter.WriteFile(FrameSource.FromData(data), featuresArchive, new FeaturesWriteOptions());
                arguments.AddRange([name, positionsArchive, rotationsArchive, featuresArchive]);
            }

            using var report = JsonDocument.Parse(Numpy.Run(RebuildScript, [.. arguments]));
            Assert.Equal(files.Select((f, i) => $"{i}:{Path.GetFileName(f)}"), report.RootElement.EnumerateObject().Select(p => p.Name));
            foreach (JsonProperty file in report.RootElement.EnumerateObject())
            {
                Assert.True(file.Value.GetProperty("same_skeleton").GetBoolean(), $"{file.Name}: the archives' skeletons differ: {file.Value}");
                Assert.Equal(3, file.Value.GetProperty("miss").EnumerateObject().Count());
                Assert.Equal("quaternion", file.Value.GetProperty("rotations").GetString());
                foreach (JsonProperty miss in file.Value.GetProperty("miss").EnumerateObject())
                {
                    double relative = miss.Value.GetDouble();
                    Assert.True(relative <= 1e-9, string.Create(CultureInfo.InvariantCulture, $"{file.Name}: positions rebuilt in NumPy from the {miss.Name} archive miss by {relative:R} (relative)"));
                }
            }
        }
        finally
        {
            Directory.Delete(folder, recursive: true);
        }
    }
}
