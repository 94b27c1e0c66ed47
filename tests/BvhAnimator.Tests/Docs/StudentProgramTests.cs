using System.Globalization;

namespace BvhAnimator.Tests;

/// <summary>
/// The program a student of the course writes first: parse a path, find the head whatever its
/// capitalisation, print its world position at frame 10 and its parent's world matrix. It must work
/// as written, with one <c>using</c>, and agree with the reference outputs.
/// </summary>
public sealed class StudentProgramTests
{
    /// <summary>The student's program, as they would write it.</summary>
    private static (BvhJoint Head, Vector3d Position, Matrix4d ParentWorld) PrintHead(string path, TextWriter output)
    {
        BvhData data = BvhParser.ParseFile(path);
        BvhJoint head = data.Skeleton.FindJoint("head", StringComparison.OrdinalIgnoreCase)
            ?? throw new InvalidOperationException("no head");
        var kinematics = new ForwardKinematics(data.Skeleton);
        Vector3d position = kinematics.ComputePositions(data.GetFrame(10))[head.Index];
        Matrix4d parentWorld = kinematics.ComputeWorldMatrices(data.GetFrame(10))[head.Parent!.Index];

        output.WriteLine(string.Create(CultureInfo.InvariantCulture, $"{head.Name} at frame 10: {position:F4}"));
        output.WriteLine($"{head.Parent.Name}'s world matrix:");
        output.WriteLine(parentWorld.ToString());
        return (head, position, parentWorld);
    }

    [Theory]
    [InlineData("perfume_A_test", "Head", "Neck")] // the file says "Head"
    [InlineData("threejs_pirouette", "head", "neck")]
    [InlineData("opencollar_kneel", "head", "neck")]
    public void StudentProgram_FindsTheHeadAnyCase_PrintsWhatTheReferenceSays(string file, string name, string parent)
    {
        using var output = new StringWriter(CultureInfo.InvariantCulture);
        (BvhJoint head, Vector3d position, Matrix4d parentWorld) = PrintHead(TestPaths.DataFile(file + ".bvh"), output);

        Assert.Equal(name, head.Name);
        Assert.Equal(parent, head.Parent!.Name);
        Approx.Equal(Reference(file, 10, name), position, GoldenCsv.Tolerance, $"{file} {name} at frame 10");
        // The parent's matrix places the parent where the reference says, and carries the head's
        // OFFSET (it has rotation channels only) to the head: M'(head) * 0 = M'(parent) * OFFSET.
        Approx.Equal(Reference(file, 10, parent), parentWorld.TransformPoint(Vector3d.Zero), GoldenCsv.Tolerance, $"{file} {parent} at frame 10");
        Approx.Equal(position, parentWorld.TransformPoint(head.Offset), 1e-9, $"{file} {parent} matrix times the head's OFFSET");
        string text = output.ToString();
        Assert.StartsWith($"{name} at frame 10: (", text, StringComparison.Ordinal);
        Assert.Contains($"{parent}'s world matrix:", text, StringComparison.Ordinal);
    }

    /// <summary>The reference world position of <paramref name="joint"/> at <paramref name="frame"/> (data/expected).</summary>
    private static Vector3d Reference(string file, int frame, string joint)
    {
        using TextReader reader = GoldenCsv.OpenExpected(Path.Combine(TestPaths.DataDir, "expected"), file);
        string prefix = string.Create(CultureInfo.InvariantCulture, $"{frame},{joint},");
        for (string? line = reader.ReadLine(); line is not null; line = reader.ReadLine())
        {
            if (line.StartsWith(prefix, StringComparison.Ordinal))
            {
                double[] xyz = [.. line[prefix.Length..].TrimEnd('\r').Split(',').Select(v => double.Parse(v, CultureInfo.InvariantCulture))];
                return new Vector3d(xyz[0], xyz[1], xyz[2]);
            }
        }

        throw new InvalidOperationException($"{file}: no reference row for {joint} at frame {frame}");
    }
}
