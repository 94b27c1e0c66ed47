using System.Globalization;
using System.Text;

namespace BvhAnimator.Tests;

/// <summary>One JOINT (or ROOT) of a <see cref="TestBvh"/> hierarchy, or an End Site (a node without a name).</summary>
internal sealed class TestJoint
{
    internal TestJoint(string? name, (double X, double Y, double Z) offset, string channels, TestJoint[] children)
    {
        Name = name;
        Offset = offset;
        Channels = channels.Split(' ', StringSplitOptions.RemoveEmptyEntries);
        Children = children;
    }

    /// <summary>The joint's name; <see langword="null"/> for an End Site.</summary>
    public string? Name { get; }

    public (double X, double Y, double Z) Offset { get; }

    public string[] Channels { get; }

    public TestJoint[] Children { get; }

    public int ChannelCount => Channels.Length + Children.Sum(c => c.ChannelCount);
}

/// <summary>
/// Builds the BVH text of a test take, so that tests share one way of writing it (and stock skeletons) instead of
/// pasted snippets: a hierarchy of <see cref="Joint"/>s and <see cref="EndSite"/>s under one or more roots, a frame
/// time and frames as rows of doubles. <see cref="ToString"/> writes the text; the layout is fixed
/// (<c>Frames:</c> counts the rows unless <see cref="Declaring"/> says otherwise; numbers in their shortest
/// round-trip invariant form) except for the line ending, the indent and the final newline.
/// </summary>
/// <remarks>
/// Tests about the text itself (parser errors at a line and column, hostile input, golden files quoting their input)
/// keep their pasted text: this builder is for tests that need a take, not a particular byte layout.
/// </remarks>
internal sealed class TestBvh
{
    /// <summary>The three position channels, in the usual order.</summary>
    public const string Positions = "Xposition Yposition Zposition";

    /// <summary>Rotations in Z X Y order (the Biovision default).</summary>
    public const string Zxy = "Zrotation Xrotation Yrotation";

    /// <summary>Rotations in X Y Z order.</summary>
    public const string Xyz = "Xrotation Yrotation Zrotation";

    /// <summary>The usual six root channels: positions, then Z X Y rotations.</summary>
    public const string PositionsZxy = Positions + " " + Zxy;

    private readonly List<TestJoint> _roots = [];
    private readonly List<double[]> _rows = [];
    private double _frameTime = 0.1;
    private int? _declaredFrames;
    private string _lineEnding = "\n";
    private string _indent = "  ";
    private bool _finalNewLine = true;

    private TestBvh()
    {
    }

    /// <summary>The number of values each frame row needs: the channels of every joint.</summary>
    public int ChannelCount => _roots.Sum(r => r.ChannelCount);

    /// <summary>The frame rows added so far.</summary>
    public int RowCount => _rows.Count;

    // ---------------------------------------------------------------- stock skeletons

    /// <summary>
    /// ROOT Hips at the origin with <paramref name="channels"/> (by default the three positions) and an End Site one
    /// unit up (Hips_End at (0, 1, 0)); no frames yet, frame time 0.1.
    /// </summary>
    public static TestBvh OneBone(string channels = Positions) => Root("Hips", (0, 0, 0), channels, EndSite(0, 1, 0));

    /// <summary>
    /// A two-joint arm: ROOT Hips at the origin with <see cref="PositionsZxy"/>, one JOINT (by default Chest, 10 up)
    /// with <see cref="Zxy"/>, and its End Site (by default 5 further up); no frames yet, frame time 0.1.
    /// </summary>
    public static TestBvh Arm(string joint = "Chest", (double X, double Y, double Z)? offset = null, (double X, double Y, double Z)? end = null)
    {
        (double x, double y, double z) = end ?? (0, 5, 0);
        return Root("Hips", (0, 0, 0), PositionsZxy, Joint(joint, offset ?? (0, 10, 0), Zxy, EndSite(x, y, z)));
    }

    /// <summary>
    /// <see cref="Arm"/> with Chest 5 up and its End Site 3 further, and four frames that move the root and turn both
    /// joints (the sampling and NumPy sink tests' take).
    /// </summary>
    public static TestBvh WalkingArm() => Arm("Chest", (0, 5, 0), (0, 3, 0)).Frames(
        [0, 10, 0, 0, 0, 0, 0, 0, 0],
        [1, 10, 0, 90, 0, 0, 0, 45, 0],
        [2, 10, 0, 0, 30, 0, 10, 20, 30],
        [3, 11, 1, 10, 20, 30, 40, 50, 60]);

    /// <summary>
    /// A three-joint arm: ROOT Hips at the origin with <see cref="PositionsZxy"/>, Spine 1 up, LeftHand 1 along +X
    /// (both <see cref="Zxy"/>) and LeftHand's End Site 0.5 further along +X; no frames yet, frame time 0.1.
    /// Nodes: 0 Hips, 1 Spine, 2 LeftHand, 3 LeftHand_End.
    /// </summary>
    public static TestBvh ThreeJointArm() =>
        Root("Hips", (0, 0, 0), PositionsZxy, Joint("Spine", (0, 1, 0), Zxy, Joint("LeftHand", (1, 0, 0), Zxy, EndSite(0.5, 0, 0))));

    // ---------------------------------------------------------------- the hierarchy

    /// <summary>
    /// A take whose (first) ROOT is <paramref name="name"/> at <paramref name="offset"/> with <paramref name="channels"/>
    /// (the channel names separated by spaces, e.g. <see cref="PositionsZxy"/>; "" for none) and <paramref name="children"/>.
    /// </summary>
    public static TestBvh Root(string name, (double X, double Y, double Z) offset, string channels, params TestJoint[] children)
    {
        var bvh = new TestBvh();
        return bvh.AndRoot(name, offset, channels, children);
    }

    /// <summary>
    /// A JOINT <paramref name="name"/> at <paramref name="offset"/> with <paramref name="channels"/> (separated by spaces;
    /// "" writes <c>CHANNELS 0</c>) and <paramref name="children"/> (joints and End Sites, written in this order).
    /// </summary>
    public static TestJoint Joint(string name, (double X, double Y, double Z) offset, string channels, params TestJoint[] children) =>
        new(name, offset, channels, children);

    /// <summary>An End Site (the parser names it after its joint, with <c>_End</c>).</summary>
    public static TestJoint EndSite(double x, double y, double z) => new(null, (x, y, z), "", []);

    /// <summary>Adds another ROOT after the ones there are.</summary>
    public TestBvh AndRoot(string name, (double X, double Y, double Z) offset, string channels, params TestJoint[] children)
    {
        _roots.Add(new TestJoint(name, offset, channels, children));
        return this;
    }

    // ---------------------------------------------------------------- the motion

    /// <summary>Sets the <c>Frame Time:</c> (0.1 unless set).</summary>
    public TestBvh FrameTime(double seconds)
    {
        _frameTime = seconds;
        return this;
    }

    /// <summary>Adds one frame: one value per channel, in hierarchy order.</summary>
    /// <exception cref="ArgumentException">The row does not have <see cref="ChannelCount"/> values.</exception>
    public TestBvh Frame(params double[] values)
    {
        if (values.Length != ChannelCount)
        {
            throw new ArgumentException($"a frame of this hierarchy has {ChannelCount} values, not {values.Length}", nameof(values));
        }

        _rows.Add([.. values]);
        return this;
    }

    /// <summary>Adds one frame per row (see <see cref="Frame"/>).</summary>
    public TestBvh Frames(params double[][] rows)
    {
        foreach (double[] row in rows)
        {
            Frame(row);
        }

        return this;
    }

    /// <summary>Makes the <c>Frames:</c> line declare <paramref name="frames"/> whatever the rows (a file that ends early, or goes on).</summary>
    public TestBvh Declaring(int frames)
    {
        _declaredFrames = frames;
        return this;
    }

    // ---------------------------------------------------------------- layout

    /// <summary>Ends every line with <paramref name="lineEnding"/> ("\n" unless set).</summary>
    public TestBvh WithLineEnding(string lineEnding)
    {
        _lineEnding = lineEnding;
        return this;
    }

    /// <summary>Indents each level with <paramref name="indent"/> (two spaces unless set), e.g. "\t".</summary>
    public TestBvh WithIndent(string indent)
    {
        _indent = indent;
        return this;
    }

    /// <summary>Leaves the last line without a line ending.</summary>
    public TestBvh WithoutFinalNewLine()
    {
        _finalNewLine = false;
        return this;
    }

    // ---------------------------------------------------------------- output

    /// <summary>The text up to and including the <c>MOTION</c> line (for tests that write the frame lines themselves).</summary>
    public string HierarchyText()
    {
        var text = new StringBuilder();
        Line(text, 0, "HIERARCHY");
        foreach (TestJoint root in _roots)
        {
            WriteNode(text, root, 0, "ROOT ");
        }

        Line(text, 0, "MOTION");
        return text.ToString();
    }

    /// <summary>The whole BVH text.</summary>
    public override string ToString()
    {
        var text = new StringBuilder(HierarchyText());
        Line(text, 0, "Frames: " + (_declaredFrames ?? _rows.Count).ToString(CultureInfo.InvariantCulture));
        Line(text, 0, "Frame Time: " + Number(_frameTime));
        foreach (double[] row in _rows)
        {
            Line(text, 0, string.Join(' ', row.Select(Number)));
        }

        if (!_finalNewLine)
        {
            text.Length -= _lineEnding.Length;
        }

        return text.ToString();
    }

    /// <summary>The text in UTF-8 (no byte order mark), e.g. for a CLI's standard input.</summary>
    public byte[] ToUtf8() => Encoding.UTF8.GetBytes(ToString());

    /// <summary>Writes the text (UTF-8, no byte order mark) to <paramref name="path"/> and returns the path.</summary>
    public string WriteTo(string path)
    {
        File.WriteAllBytes(path, ToUtf8());
        return path;
    }

    private static string Number(double value) => value.ToString("R", CultureInfo.InvariantCulture);

    private void WriteNode(StringBuilder text, TestJoint node, int depth, string keyword)
    {
        Line(text, depth, node.Name is null ? "End Site" : keyword + node.Name);
        Line(text, depth, "{");
        Line(text, depth + 1, $"OFFSET {Number(node.Offset.X)} {Number(node.Offset.Y)} {Number(node.Offset.Z)}");
        if (node.Name is not null)
        {
            Line(text, depth + 1, string.Join(' ', ["CHANNELS", node.Channels.Length.ToString(CultureInfo.InvariantCulture), .. node.Channels]));
        }

        foreach (TestJoint child in node.Children)
        {
            WriteNode(text, child, depth + 1, "JOINT ");
        }

        Line(text, depth, "}");
    }

    private void Line(StringBuilder text, int depth, string line)
    {
        for (int i = 0; i < depth; i++)
        {
            text.Append(_indent);
        }

        text.Append(line).Append(_lineEnding);
    }
}
