using System.Globalization;
using System.Text;
using BvhAnimator.Positions;

namespace BvhAnimator.Tests;

/// <summary>The driver: begin, frames, complete; the file and frame added to an overflow once; a new format as one small sink.</summary>
public sealed class FramePipelineTests
{
    private static string Small => TestBvh.OneBone(TestBvh.PositionsZxy).Frames([1, 2, 3, 0, 0, 0], [4, 5, 6, 0, 90, 0], [7, 8, 9, 0, 0, 0]).ToString();

    [Fact]
    public void Run_SinkOverflowsWithoutPlace_AddsTheFileAndFrame()
    {
        using var source = FrameSource.FromData(BvhParser.ParseText(Small, "walk.bvh"), 1);
        using var sink = new ThrowingSink(atIndex: 2, new BvhOverflowException(null, -1, "Hips", "world position"));

        BvhOverflowException e = Assert.Throws<BvhOverflowException>(() => FramePipeline.Run(source, sink));

        Assert.Equal("walk.bvh: error: frame 2, joint 'Hips': the world position is not finite (it overflows a double)", e.Message);
        Assert.Equal([1], sink.Written);
    }

    [Fact]
    public void Run_OverflowThatKnowsItsPlace_KeepsIt()
    {
        using var source = FrameSource.FromData(BvhParser.ParseText(Small, "walk.bvh"));
        using var sink = new ThrowingSink(atIndex: 0, new BvhOverflowException("other.bvh", 7, null, "time"));

        BvhOverflowException e = Assert.Throws<BvhOverflowException>(() => FramePipeline.Run(source, sink));

        Assert.Equal(("other.bvh", 7), (e.SourceName, e.Frame));
    }

    [Fact]
    public void Run_SourceOverflowsWhileMakingAFrame_NamesThatFrame()
    {
        using var source = new OverflowingSource(BvhParser.ParseText(Small, "walk.bvh"), failAt: 1);
        using var sink = new ThrowingSink(atIndex: -1, null);

        BvhOverflowException e = Assert.Throws<BvhOverflowException>(() => FramePipeline.Run(source, sink));

        Assert.Equal(("walk.bvh", 1), (e.SourceName, e.Frame));
        Assert.Equal([0], sink.Written);
    }

    [Fact]
    public void Run_ScaledIntoOverflow_ForwardKinematicsErrorNamesTheFileAndFrame()
    {
        string text = Small.Replace("7 8 9 0 0 0", "1e300 8 9 0 0 0", StringComparison.Ordinal);
        using FrameSource source = FrameSource.FromData(BvhParser.ParseText(text, "walk.bvh")).Scale(1e10);
        using var sink = new PositionFrameSink(new MemoryStream(), new PositionWriteOptions { Format = PositionFormat.Csv });

        BvhOverflowException e = Assert.Throws<BvhOverflowException>(() => FramePipeline.Run(source, sink));

        Assert.Equal(("walk.bvh", 2), (e.SourceName, e.Frame));
    }

    [Fact]
    public void Run_ReaderToTheEnd_BeginsWithTheCountAndCompletesAfterTheTrailerCheck()
    {
        using var reader = BvhReader.Create(new MemoryStream(Encoding.UTF8.GetBytes(Small + "\nextra\n")), "walk.bvh");
        using var source = FrameSource.FromReader(reader, 1);
        using var sink = new ThrowingSink(atIndex: -1, null) { Reader = reader };

        int written = FramePipeline.Run(source, sink);

        Assert.Equal(2, written);
        Assert.Equal((2, 0.1), (sink.BegunWith, sink.FrameTime));
        Assert.Equal([1, 2], sink.Written);
        Assert.Equal(1, sink.WarningsAtComplete);
    }

    [Fact]
    public void TsvSink_WrittenAgainstThePublicApi_GivesTheCsvPositions()
    {
        string path = TestPaths.DataFile("opencollar_foot-top.bvh");
        BvhData data = BvhParser.ParseFile(path);
        string tsv = FrameWriter.WriteToString(FrameSource.FromData(data), new TsvOutput());

        string csv = FrameWriter.WriteToString(FrameSource.FromData(data), new PositionWriteOptions { Format = PositionFormat.Csv });
        string[] expected = csv.Split('\n', StringSplitOptions.RemoveEmptyEntries)[1..];
        string[] actual = tsv.Split('\n', StringSplitOptions.RemoveEmptyEntries)[1..];
        Assert.Equal(expected.Length, actual.Length);
        for (int i = 0; i < expected.Length; i++)
        {
            string[] e = expected[i].Split(',');
            string[] a = actual[i].Split('\t');
            Assert.Equal(e[..3], a[..3]);
            for (int k = 3; k < 6; k++)
            {
                Assert.Equal(double.Parse(e[k], CultureInfo.InvariantCulture), double.Parse(a[k], CultureInfo.InvariantCulture), 1e-6);
            }
        }

        // The one class gets every destination of FrameWriter: a file too, byte for byte the string.
        string file = Path.Combine(Path.GetTempPath(), $"bvhanimator-tsv-{Guid.NewGuid():N}.tsv");
        try
        {
            FrameWriter.WriteFile(FrameSource.FromData(data), file, new TsvOutput());
            Assert.Equal(tsv, File.ReadAllText(file));
        }
        finally
        {
            File.Delete(file);
        }
    }

    /// <summary>A new output format: its settings (none) as an <see cref="IFrameOutput"/>, and its sink.</summary>
    private sealed class TsvOutput : IFrameOutput
    {
        public bool IsText => true;

        public IFrameSink CreateSink(Stream destination) => new TsvPositionSink(destination);
    }

    /// <summary>A new output format in one class: world positions as tab-separated values.</summary>
    private sealed class TsvPositionSink(Stream destination) : IFrameSink
    {
        private readonly StreamWriter _output = new(destination, new UTF8Encoding(false), leaveOpen: true) { NewLine = "\n" };
        private ForwardKinematics? _kinematics;
        private Vector3d[] _positions = [];
        private string[] _names = [];

        public void Begin(BvhSkeleton skeleton, double frameTime, string sourceName, int? frameCount)
        {
            _kinematics = new ForwardKinematics(skeleton);
            _positions = new Vector3d[_kinematics.NodeCount];
            _names = [.. skeleton.Joints.Select(j => j.UniqueName)];
            _output.WriteLine("frame\ttime\tjoint\tx\ty\tz");
        }

        public void WriteFrame(int index, double time, ReadOnlySpan<double> values)
        {
            _kinematics!.ComputePositions(values, _positions);
            for (int i = 0; i < _names.Length; i++)
            {
                Vector3d p = _positions[i];
                _output.WriteLine(string.Create(CultureInfo.InvariantCulture, $"{index}\t{time:F6}\t{_names[i]}\t{p.X:F6}\t{p.Y:F6}\t{p.Z:F6}"));
            }
        }

        public void Complete() => _output.Flush();

        public void Dispose() => _output.Dispose();
    }

    /// <summary>Records what it is given; throws <paramref name="error"/> at frame <paramref name="atIndex"/>.</summary>
    private sealed class ThrowingSink(int atIndex, BvhOverflowException? error) : IFrameSink
    {
        public List<int> Written { get; } = [];

        public int? BegunWith { get; private set; }

        public double FrameTime { get; private set; }

        public int WarningsAtComplete { get; private set; } = -1;

        public BvhReader? Reader { get; init; }

        public void Begin(BvhSkeleton skeleton, double frameTime, string sourceName, int? frameCount) => (BegunWith, FrameTime) = (frameCount, frameTime);

        public void WriteFrame(int index, double time, ReadOnlySpan<double> values)
        {
            if (index == atIndex && error is not null)
            {
                throw error;
            }

            Written.Add(index);
        }

        public void Complete() => WarningsAtComplete = Reader?.Warnings.Count ?? -1;

        public void Dispose()
        {
        }
    }

    /// <summary>A take's frames, failing while it makes frame <paramref name="failAt"/> as an edit that overflows would.</summary>
    private sealed class OverflowingSource(BvhData data, int failAt) : FrameSource(data.Skeleton, data.FrameTime, data.SourceName, data.FrameCount)
    {
        public override ReadOnlySpan<double> Values => data.GetFrame(Index);

        public override bool MoveNext()
        {
            if (Index + 1 >= data.FrameCount)
            {
                return false;
            }

            Index++;
            return Index == failAt ? throw new BvhOverflowException(null, -1, "Hips", "edited value") : true;
        }
    }
}
