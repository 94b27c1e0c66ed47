using System.Globalization;
using System.Runtime.ExceptionServices;
using System.Text;
using System.Text.RegularExpressions;

namespace BvhAnimator.Tests;

/// <summary>What <see cref="BvhWriter"/> writes, and that <see cref="BvhParser"/> reads it back.</summary>
public sealed class BvhWriterTests
{
    /// <summary>Two joints and an End Site; the numbers exercise rounding, "-0", extra OFFSET digits and odd names.</summary>
    private const string SmallInput = """
        HIERARCHY
        ROOT Hips
        {
          OFFSET 0 0.1234567 -0
          CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
          JOINT mixamorig:Left Arm.1
          {
            OFFSET 1.5 -2.25 10
            CHANNELS 3 Xrotation Zrotation Yrotation
            End Site
            {
              OFFSET 0 3.87 0
            }
          }
        }
        MOTION
        Frames: 2
        Frame Time: 0.0333333
        1 2 3 -0.0000001 1.23456789 -1.2345674 90 -180 359.9999999
        0.5 -0.5 1e-7 12345.6789 -98.7654321 0 0 0 2.18715e-15
        """;

    /// <summary><see cref="SmallInput"/> written with four spaces per level (the default indent is a tab).</summary>
    private const string SmallExpected = """
        HIERARCHY
        ROOT Hips
        {
            OFFSET 0.000000 0.1234567 0.000000
            CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
            JOINT mixamorig:Left Arm.1
            {
                OFFSET 1.500000 -2.250000 10.000000
                CHANNELS 3 Xrotation Zrotation Yrotation
                End Site
                {
                    OFFSET 0.000000 3.870000 0.000000
                }
            }
        }
        MOTION
        Frames: 2
        Frame Time: 0.0333333
        1.000000 2.000000 3.000000 0.000000 1.234568 -1.234567 90.000000 -180.000000 360.000000
        0.500000 -0.500000 0.000000 12345.678900 -98.765432 0.000000 0.000000 0.000000 0.000000

        """;

    private static string TwoRoots =>
        TestBvh.Root("A", (0, 0, 0), TestBvh.Positions, TestBvh.EndSite(0, 1, 0))
            .AndRoot("B", (5, 0, 0), "Zrotation Yrotation Xrotation", TestBvh.Joint("B1", (0, 2, 0), "Zrotation", TestBvh.EndSite(0, 1, 0)))
            .FrameTime(0.04)
            .Frames([1, 2, 3, 10, 20, 30, 45], [-1, -2, -3, -10, -20, -30, -45])
            .ToString();

    public static TheoryData<string> RepositoryFiles => [.. BvhFiles(Path.Combine(TestPaths.DataDir, "bvh"))];

    public static TheoryData<string> SharedFiles =>
        TestPaths.HasSharedData ? [.. BvhFiles(Path.Combine(TestPaths.SharedDataDir, "bvh"))] : [];

    [Fact]
    public void WriteToString_SmallSkeleton_WritesExpectedText()
    {
        BvhData data = BvhParser.ParseText(SmallInput);

        string text = BvhWriter.WriteToString(data, new BvhWriteOptions { Indent = "    " });

        Assert.Equal(SmallExpected, text, ignoreLineEndingDifferences: true);
    }

    [Fact]
    public void WriteToString_DefaultOptions_IndentsWithTabsAndEndsLinesWithLf()
    {
        BvhData data = BvhParser.ParseText(SmallInput);
        string expected = string.Join(
            "\n",
            SmallExpected.ReplaceLineEndings("\n").Split('\n').Select(line =>
            {
                int spaces = line.Length - line.TrimStart(' ').Length;
                return new string('\t', spaces / 4) + line[spaces..];
            }));

        string text = BvhWriter.WriteToString(data);

        Assert.Equal(expected, text);
    }

    [Theory]
    [MemberData(nameof(RepositoryFiles))]
    public void WriteToString_RepositoryFile_RoundTripsHierarchyAndValues(string name) =>
        CheckRoundTrip(Path.Combine(TestPaths.DataDir, "bvh", name));

    [SharedDataTheory]
    [MemberData(nameof(SharedFiles))]
    public void WriteToString_SharedFile_RoundTripsHierarchyAndValues(string name) =>
        CheckRoundTrip(Path.Combine(TestPaths.SharedDataDir, "bvh", name));

    [Theory]
    [MemberData(nameof(RepositoryFiles))]
    public void WriteToString_RepositoryFile_KeepsWorldPositions(string name) =>
        CheckWorldPositions(Path.Combine(TestPaths.DataDir, "bvh", name));

    [SharedDataTheory]
    [MemberData(nameof(SharedFiles))]
    public void WriteToString_SharedFile_KeepsWorldPositions(string name) =>
        CheckWorldPositions(Path.Combine(TestPaths.SharedDataDir, "bvh", name));

    [Fact]
    public void WriteToString_FifteenDecimals_ReproducesValuesTo1e12()
    {
        BvhData data = WithRandomMotion(BvhParser.ParseText(SmallInput), frames: 200, seed: 15);

        BvhData back = BvhParser.ParseText(BvhWriter.WriteToString(data, new BvhWriteOptions { Precision = 15 }));

        AssertSameHierarchy(data, back);
        AssertSameMotion(data, back, _ => 1e-12);
    }

    [Theory]
    [InlineData(0)]
    [InlineData(1)]
    [InlineData(3)]
    [InlineData(6)]
    [InlineData(9)]
    [InlineData(12)]
    public void WriteToString_AnyDecimals_WritesThatManyAndRoundsToHalfAUnit(int decimals)
    {
        BvhData data = WithRandomMotion(BvhParser.ParseText(SmallInput), frames: 50, seed: decimals);

        string text = BvhWriter.WriteToString(data, new BvhWriteOptions { Precision = decimals });

        string[] lines = text.Split('\n');
        int motion = Array.IndexOf(lines, "MOTION");
        foreach (string token in lines[(motion + 3)..^1].SelectMany(line => line.Split(' ')))
        {
            int point = token.IndexOf('.', StringComparison.Ordinal);
            Assert.True(decimals == 0 ? point < 0 : token.Length - point - 1 == decimals, $"'{token}' should have {decimals} decimals");
        }

        double halfUnit = 0.5 * Math.Pow(10, -decimals);
        AssertSameMotion(data, BvhParser.ParseText(text), v => halfUnit + (Math.Abs(v) * 1e-15));
    }

    [Fact]
    public void WriteToString_TwoRoots_WritesBothAndRoundTrips()
    {
        BvhData data = BvhParser.ParseText(TwoRoots);

        string text = BvhWriter.WriteToString(data);
        BvhData back = BvhParser.ParseText(text);

        Assert.Contains("\nROOT A\n", text, StringComparison.Ordinal);
        Assert.Contains("\nROOT B\n", text, StringComparison.Ordinal);
        Assert.Equal(["A", "B"], back.Skeleton.Roots.Select(r => r.Name));
        AssertSameHierarchy(data, back);
        AssertSameMotion(data, back, v => 0.5e-6 + (Math.Abs(v) * 1e-15));
    }

    [Fact]
    public void WriteToString_JointWithoutChannels_WritesChannelsZero()
    {
        string input = TestBvh.Root("Hips", (0, 0, 0), TestBvh.Positions, TestBvh.Joint("Fixed", (0, 1, 0), "", TestBvh.Joint("Tip", (0, 1, 0), "Yrotation")))
            .Frame(1, 2, 3, 4)
            .ToString();
        BvhData data = BvhParser.ParseText(input);

        string text = BvhWriter.WriteToString(data);
        BvhData back = BvhParser.ParseText(text);

        Assert.Contains("\n\t\tCHANNELS 0\n", text, StringComparison.Ordinal);
        AssertSameHierarchy(data, back);
        AssertSameMotion(data, back, _ => 0.0);
    }

    [Fact]
    public void WriteToString_NoChannelsAtAll_WritesNoFrameLinesAndKeepsTheFrameCount()
    {
        var root = new BvhJoint("Still", new Vector3d(1, 2, 3), []);
        root.AddEndSite(new Vector3d(0, 1, 0));
        var data = new BvhData(new BvhSkeleton([root]), frameCount: 3, frameTime: 0.5, motion: []);

        string text = BvhWriter.WriteToString(data);
        BvhData back = BvhParser.ParseText(text);

        Assert.EndsWith("\nFrame Time: 0.5\n", text, StringComparison.Ordinal);
        AssertSameHierarchy(data, back);
        Assert.Equal(3, back.FrameCount);
    }

    [Fact]
    public void WriteToString_ChainOf100000Joints_WritesWithoutRecursionAndParsesBack()
    {
        const int depth = 100_000;
        var root = new BvhJoint("J0", Vector3d.Zero, [BvhChannel.XPosition, BvhChannel.YPosition, BvhChannel.ZPosition]);
        BvhJoint last = root;
        for (int i = 1; i < depth; i++)
        {
            last = last.AddChild(new BvhJoint("J" + i.ToString(CultureInfo.InvariantCulture), new Vector3d(0, 1, 0), [BvhChannel.ZRotation]));
        }

        last.AddEndSite(new Vector3d(0, 0.5, 0));
        var skeleton = new BvhSkeleton([root]);
        double[] motion = [.. Enumerable.Range(0, skeleton.ChannelCount).Select(i => (i % 720) * 0.25)];
        var data = new BvhData(skeleton, frameCount: 1, frameTime: 1.0 / 30.0, motion);

        // A small stack: a writer that recursed per level would overflow it.
        BvhData back = RunWithStack(1 << 20, () =>
            BvhParser.ParseText(BvhWriter.WriteToString(data, new BvhWriteOptions { Indent = "" })));

        Assert.Equal(depth + 1, back.Skeleton.Joints.Count);
        Assert.True(back.Skeleton.Joints[^1].IsEndSite);
        Assert.Equal(depth, back.Skeleton.Joints[^1].Depth);
        AssertSameHierarchy(data, back);
        AssertSameMotion(data, back, _ => 0.0);
    }

    [Fact]
    public void WriteFile_MissingFolder_ThrowsAndCreatesNothing()
    {
        string folder = CreateTempFolder();
        try
        {
            string path = Path.Combine(folder, "missing", "out.bvh");

            Assert.Throws<DirectoryNotFoundException>(() => BvhWriter.WriteFile(BvhParser.ParseText(SmallInput), path));

            Assert.Empty(Directory.EnumerateFileSystemEntries(folder));
        }
        finally
        {
            Directory.Delete(folder, recursive: true);
        }
    }

    [Fact]
    public void WriteFile_ExistingFile_ReplacesItWholeAndLeavesNoTemporaryFile()
    {
        string folder = CreateTempFolder();
        try
        {
            string path = Path.Combine(folder, "out.bvh");
            File.WriteAllText(path, new string('x', 100_000));
            BvhData data = BvhParser.ParseText(SmallInput);

            BvhWriter.WriteFile(data, path);

            Assert.Equal(Encoding.UTF8.GetBytes(BvhWriter.WriteToString(data)), File.ReadAllBytes(path));
            Assert.Equal([path], Directory.EnumerateFileSystemEntries(folder));
        }
        finally
        {
            Directory.Delete(folder, recursive: true);
        }
    }

    [Fact]
    public void WriteFile_ExistingFile_IsReplacedByANewFileNotRewrittenInPlace()
    {
        string folder = CreateTempFolder();
        try
        {
            string path = Path.Combine(folder, "out.bvh");
            File.WriteAllText(path, "old");
            using var old = new FileStream(path, FileMode.Open, FileAccess.Read, FileShare.ReadWrite | FileShare.Delete);

            BvhWriter.WriteFile(BvhParser.ParseText(SmallInput), path);

            // Replaced by a rename, the old file lives on behind the open handle; rewritten in place, it would not.
            using var reader = new StreamReader(old);
            Assert.Equal("old", reader.ReadToEnd());
            Assert.StartsWith("HIERARCHY\n", File.ReadAllText(path), StringComparison.Ordinal);
        }
        finally
        {
            Directory.Delete(folder, recursive: true);
        }
    }

    [Fact]
    public void WriteFile_RenameFails_ThrowsAndDeletesTheTemporaryFile()
    {
        string folder = CreateTempFolder();
        try
        {
            // The whole file is written, then the rename onto a non-empty folder fails.
            string path = Path.Combine(folder, "out.bvh");
            Directory.CreateDirectory(path);
            File.WriteAllText(Path.Combine(path, "keep.txt"), "kept");

            Exception error = Assert.ThrowsAny<Exception>(() => BvhWriter.WriteFile(BvhParser.ParseText(SmallInput), path));

            Assert.True(error is IOException or UnauthorizedAccessException, error.ToString());
            Assert.Equal([path], Directory.EnumerateFileSystemEntries(folder));
            Assert.Equal("kept", File.ReadAllText(Path.Combine(path, "keep.txt")));
        }
        finally
        {
            Directory.Delete(folder, recursive: true);
        }
    }

    [Fact]
    public void WriteFile_BadName_LeavesTheExistingFileAsItWas()
    {
        string folder = CreateTempFolder();
        try
        {
            string path = Path.Combine(folder, "out.bvh");
            File.WriteAllText(path, "old");

            Assert.Throws<ArgumentException>(() => BvhWriter.WriteFile(WithChildNamed("Arm{"), path));

            Assert.Equal("old", File.ReadAllText(path));
            Assert.Equal([path], Directory.EnumerateFileSystemEntries(folder));
        }
        finally
        {
            Directory.Delete(folder, recursive: true);
        }
    }

    [Fact]
    public void Write_BufferedStream_FlushesWithoutBomAndLeavesTheStreamOpen()
    {
        BvhData data = BvhParser.ParseText(SmallInput);
        using var inner = new MemoryStream();
        using var buffered = new BufferedStream(inner, 1 << 20);
        buffered.Write("xyz"u8);

        BvhWriter.Write(data, buffered);

        Assert.True(buffered.CanWrite);
        Assert.Equal([.. "xyz"u8, .. Encoding.UTF8.GetBytes(BvhWriter.WriteToString(data))], inner.ToArray());
        Assert.Equal((byte)'H', inner.ToArray()[3]);
    }

    [Theory]
    [InlineData("\r\n")]
    [InlineData("\r")]
    public void WriteToString_OtherNewLine_EndsEveryLineWithItAndParsesBack(string newLine)
    {
        BvhData data = BvhParser.ParseText(SmallInput);

        string text = BvhWriter.WriteToString(data, new BvhWriteOptions { NewLine = newLine });

        Assert.Equal(SmallExpected.Count(c => c == '\n'), text.Split(newLine).Length - 1);
        Assert.DoesNotContain('\n', text.Replace(newLine, "", StringComparison.Ordinal));
        Assert.DoesNotContain('\r', text.Replace(newLine, "", StringComparison.Ordinal));
        AssertSameHierarchy(data, BvhParser.ParseText(text));
    }

    [Theory]
    [InlineData("de-DE")]
    [InlineData("sv-SE")]
    public void WriteToString_OtherCurrentCulture_WritesTheSameText(string culture)
    {
        // Decimal points, minus signs, the round-trip frame time, extra OFFSET digits and the slow formatting path.
        var root = new BvhJoint("Hips", new Vector3d(0.1 + 0.2, -1.5, 1e-9), [BvhChannel.XPosition, BvhChannel.ZRotation]);
        root.AddEndSite(new Vector3d(-0.25, 12345.5, 0));
        var data = new BvhData(new BvhSkeleton([root]), 2, 1.0 / 120.0, [-1.5, 1e17, 0.25, -123456.789]);
        string invariant;
        CultureInfo saved = CultureInfo.CurrentCulture;
        try
        {
            CultureInfo.CurrentCulture = CultureInfo.InvariantCulture;
            invariant = BvhWriter.WriteToString(data);
            CultureInfo.CurrentCulture = CultureInfo.GetCultureInfo(culture);

            string text = BvhWriter.WriteToString(data);

            Assert.Equal(invariant, text);
        }
        finally
        {
            CultureInfo.CurrentCulture = saved;
        }

        Assert.Contains("Frame Time: 0.008333333333333333\n", invariant, StringComparison.Ordinal);
        Assert.Contains("OFFSET 0.30000000000000004 -1.500000 0.000000001\n", invariant, StringComparison.Ordinal);
    }

    [Theory]
    [InlineData(@"Arm{")]
    [InlineData(@"Arm {")]
    [InlineData(@"Left\nArm")]
    [InlineData(@"Left\rArm")]
    [InlineData(@" Arm")]
    [InlineData(@"Arm\t")]
    [InlineData(@"Arm\u000C")]
    [InlineData(@"Ar\u0000m")]
    [InlineData(@"Arm\uFFFD")]
    [InlineData(@"Arm\uD800")]
    public void Write_NameThatWouldNotParseBack_ThrowsArgumentExceptionAndWritesNothing(string escapedName)
    {
        BvhData data = WithChildNamed(Regex.Unescape(escapedName));
        using var stream = new MemoryStream();

        Assert.Throws<ArgumentException>(() => BvhWriter.Write(data, stream));

        Assert.Equal(0, stream.Length);
    }

    [Theory]
    [InlineData("Arm}")]
    [InlineData("a{b")]
    [InlineData("End")]
    [InlineData("ROOT")]
    [InlineData("Left Arm:1.2 #3")]
    [InlineData("Ünïcødé 関節 🦴")]
    public void WriteToString_UnusualButValidName_RoundTrips(string name)
    {
        BvhData data = WithChildNamed(name);

        BvhData back = BvhParser.ParseText(BvhWriter.WriteToString(data));

        Assert.Equal(name, back.Skeleton.Joints[1].Name);
        AssertSameHierarchy(data, back);
    }

    [Theory]
    [InlineData(double.NaN)]
    [InlineData(double.PositiveInfinity)]
    [InlineData(double.NegativeInfinity)]
    public void Write_NonFiniteValue_ThrowsArgumentExceptionAndWritesNothing(double value)
    {
        BvhData data = WithRandomMotion(BvhParser.ParseText(SmallInput), frames: 3, seed: 1);
        double[] motion = data.Motion.ToArray();
        motion[^2] = value;
        var bad = new BvhData(data.Skeleton, data.FrameCount, data.FrameTime, motion);
        using var stream = new MemoryStream();

        Assert.Throws<ArgumentException>(() => BvhWriter.Write(bad, stream));

        Assert.Equal(0, stream.Length);
    }

    [Fact]
    public void Options_InvalidValues_Throw()
    {
        Assert.Throws<ArgumentOutOfRangeException>(() => new BvhWriteOptions { Precision = -1 });
        Assert.Throws<ArgumentOutOfRangeException>(() => new BvhWriteOptions { Precision = 16 });
        Assert.Throws<ArgumentException>(() => new BvhWriteOptions { Indent = "-" });
        Assert.Throws<ArgumentNullException>(() => new BvhWriteOptions { Indent = null! });
        Assert.Throws<ArgumentException>(() => new BvhWriteOptions { NewLine = "\n\r" });
        Assert.Throws<ArgumentException>(() => new BvhWriteOptions { NewLine = "" });
    }

    private static void CheckRoundTrip(string path)
    {
        BvhData original = BvhParser.ParseFile(path);

        BvhData back = BvhParser.ParseText(BvhWriter.WriteToString(original), path + " (written)");

        AssertSameHierarchy(original, back);
        AssertSameMotion(original, back, v => 0.5e-6 + (Math.Abs(v) * 1e-15));
    }

    private static void CheckWorldPositions(string path)
    {
        BvhData original = BvhParser.ParseFile(path);
        BvhData back = BvhParser.ParseText(BvhWriter.WriteToString(original), path + " (written)");
        var expectedKinematics = new ForwardKinematics(original.Skeleton);
        var actualKinematics = new ForwardKinematics(back.Skeleton);
        var expected = new Vector3d[original.Skeleton.Joints.Count];
        var actual = new Vector3d[back.Skeleton.Joints.Count];
        int step = original.FrameCount < 1000 ? 1 : 10;
        for (int f = 0; f < original.FrameCount; f += step)
        {
            expectedKinematics.ComputePositions(original.GetFrame(f), expected);
            actualKinematics.ComputePositions(back.GetFrame(f), actual);
            for (int j = 0; j < expected.Length; j++)
            {
                if (!expected[j].ApproximatelyEquals(actual[j], 1e-4))
                {
                    Approx.Equal(expected[j], actual[j], 1e-4, $"{Path.GetFileName(path)} frame {f} {original.Skeleton.Joints[j].Name}");
                }
            }
        }
    }

    private static void AssertSameHierarchy(BvhData expected, BvhData actual)
    {
        Assert.Equal(expected.Skeleton.Roots.Select(r => r.Index), actual.Skeleton.Roots.Select(r => r.Index));
        Assert.Equal(expected.Skeleton.Joints.Count, actual.Skeleton.Joints.Count);
        Assert.Equal(expected.Skeleton.ChannelCount, actual.Skeleton.ChannelCount);
        for (int i = 0; i < expected.Skeleton.Joints.Count; i++)
        {
            BvhJoint e = expected.Skeleton.Joints[i];
            BvhJoint a = actual.Skeleton.Joints[i];
            string where = $"node {i} '{e.Name}'";
            Assert.True(e.Name == a.Name, $"{where}: name '{a.Name}'");
            Assert.True(e.IsEndSite == a.IsEndSite, $"{where}: IsEndSite {a.IsEndSite}");
            Assert.True((e.Parent?.Index ?? -1) == (a.Parent?.Index ?? -1), $"{where}: parent {a.Parent?.Name}");
            Assert.True(e.Offset == a.Offset, $"{where}: offset {a.Offset.ToString("R", CultureInfo.InvariantCulture)}, expected {e.Offset.ToString("R", CultureInfo.InvariantCulture)}");
            Assert.True(e.Channels.SequenceEqual(a.Channels), $"{where}: channels {string.Join(' ', a.Channels.Select(c => c.ToBvhName()))}");
        }

        Assert.Equal(expected.FrameCount, actual.FrameCount);
        Assert.Equal(expected.FrameTime, actual.FrameTime);
    }

    private static void AssertSameMotion(BvhData expected, BvhData actual, Func<double, double> tolerance)
    {
        ReadOnlySpan<double> e = expected.Motion.Span;
        ReadOnlySpan<double> a = actual.Motion.Span;
        Assert.Equal(e.Length, a.Length);
        int channels = Math.Max(1, expected.Skeleton.ChannelCount);
        for (int i = 0; i < e.Length; i++)
        {
            double limit = tolerance(e[i]);
            if (!(Math.Abs(e[i] - a[i]) <= limit))
            {
                Approx.Equal(e[i], a[i], limit, $"{expected.SourceName} frame {i / channels} value {i % channels}");
            }
        }
    }

    /// <summary>The same skeleton with values of full double precision: positions and angles within +-400.</summary>
    private static BvhData WithRandomMotion(BvhData data, int frames, int seed)
    {
        var random = new Random(seed);
        double[] motion = new double[frames * data.Skeleton.ChannelCount];
        for (int i = 0; i < motion.Length; i++)
        {
            motion[i] = (random.NextDouble() - 0.5) * 800.0;
        }

        return new BvhData(data.Skeleton, frames, data.FrameTime, motion);
    }

    /// <summary>A root, a child called <paramref name="name"/> and an End Site, with one frame.</summary>
    private static BvhData WithChildNamed(string name)
    {
        var root = new BvhJoint("Hips", Vector3d.Zero, [BvhChannel.XPosition, BvhChannel.YPosition, BvhChannel.ZPosition]);
        root.AddChild(new BvhJoint(name, new Vector3d(0, 1, 0), [BvhChannel.ZRotation])).AddEndSite(new Vector3d(0, 1, 0));
        return new BvhData(new BvhSkeleton([root]), 1, 0.04, [1, 2, 3, 4]);
    }

    private static T RunWithStack<T>(int stackSize, Func<T> action)
    {
        T result = default!;
        ExceptionDispatchInfo? error = null;
        var thread = new Thread(
            () =>
            {
                try
                {
                    result = action();
                }
                catch (Exception e)
                {
                    error = ExceptionDispatchInfo.Capture(e);
                }
            },
            stackSize);
        thread.Start();
        thread.Join();
        error?.Throw();
        return result;
    }

    private static string CreateTempFolder() =>
        Directory.CreateDirectory(Path.Combine(Path.GetTempPath(), "BvhWriterTests-" + Guid.NewGuid().ToString("N"))).FullName;

    private static IEnumerable<string> BvhFiles(string dir) =>
        Directory.EnumerateFiles(dir, "*.bvh").Select(Path.GetFileName).Order(StringComparer.Ordinal)!;
}
