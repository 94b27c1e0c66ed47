using System.Globalization;
using System.Text;
using BvhAnimator.Internal;
using BvhAnimator.Positions;

namespace BvhAnimator.Tests;

/// <summary>
/// The text and CSV position writers lay out every number exactly as a plain string-built reference
/// does (the runtime's <c>"F" + precision</c>, no minus sign on a zero), at every precision, for
/// numbers short and long (past the blocks the writers copy at once) and across the writers' buffer
/// boundaries.
/// </summary>
public sealed class PositionWriterLayoutTests
{
    private static string Skeleton =>
        TestBvh.Root("Hips", (0, 0, 0), TestBvh.PositionsZxy, TestBvh.Joint("Left,Arm", (0, 1, 0), TestBvh.Zxy, TestBvh.EndSite(0.5, 0, 0)))
            .FrameTime(0.5)
            .Frame(0, 0, 0, 0, 0, 0, 0, 0, 0)
            .ToString();

    private const int Frames = 1500;

    public static TheoryData<int> Precisions => [.. Enumerable.Range(0, 16)];

    [Theory]
    [MemberData(nameof(Precisions))]
    public void WriteFrame_Text_EqualsReferenceLayout(int precision)
    {
        BvhSkeleton skeleton = Data().Skeleton;
        string[] names = [.. skeleton.Joints.Select(j => j.UniqueName)];
        int nameWidth = names.Max(n => n.Length);
        var expected = new StringBuilder();
        string actual = Write(PositionFormat.Text, precision, (frame, time, positions) =>
        {
            expected.Append(CultureInfo.InvariantCulture, $"Frame {frame} (t = {Fixed(time, Math.Max(precision, 6))} s)\n");
            for (int i = 0; i < positions.Length; i++)
            {
                expected.Append("  ").Append(names[i].PadRight(nameWidth));
                foreach (double value in new[] { positions[i].X, positions[i].Y, positions[i].Z })
                {
                    expected.Append(' ').Append(Fixed(value, precision).PadLeft(precision + 7));
                }

                expected.Append('\n');
            }

            expected.Append('\n');
        });
        Assert.Equal(expected.ToString(), actual);
    }

    [Theory]
    [MemberData(nameof(Precisions))]
    public void WriteFrame_LongCsv_EqualsReferenceLayout(int precision)
    {
        BvhSkeleton skeleton = Data().Skeleton;
        string[] names = [.. skeleton.Joints.Select(j => j.UniqueName.Contains(',', StringComparison.Ordinal) ? $"\"{j.UniqueName}\"" : j.UniqueName)];
        var expected = new StringBuilder("frame,time,joint,x,y,z\n");
        string actual = Write(PositionFormat.Csv, precision, (frame, time, positions) =>
        {
            for (int i = 0; i < positions.Length; i++)
            {
                expected.Append(CultureInfo.InvariantCulture, $"{frame},{Fixed(time, Math.Max(precision, 6))},{names[i]}");
                AppendPoint(expected, positions[i], precision);
                expected.Append('\n');
            }
        });
        Assert.Equal(expected.ToString(), actual);
    }

    [Theory]
    [MemberData(nameof(Precisions))]
    public void WriteFrame_WideCsv_EqualsReferenceLayout(int precision)
    {
        var expected = new StringBuilder();
        string actual = Write(PositionFormat.WideCsv, precision, (frame, time, positions) =>
        {
            expected.Append(CultureInfo.InvariantCulture, $"{frame},{Fixed(time, Math.Max(precision, 6))}");
            foreach (Vector3d p in positions)
            {
                AppendPoint(expected, p, precision);
            }

            expected.Append('\n');
        });
        Assert.Equal(expected.ToString(), actual[(actual.IndexOf('\n', StringComparison.Ordinal) + 1)..]);
    }

    private static BvhData Data() => BvhParser.ParseText(Skeleton, "layout.bvh");

    /// <summary>Writes <see cref="Frames"/> frames of varied values with a writer, telling <paramref name="reference"/> each one.</summary>
    private static string Write(PositionFormat format, int precision, Action<int, double, Vector3d[]> reference)
    {
        BvhData data = Data();
        var random = new Random(precision + 1);
        using var stream = new MemoryStream();
        var writer = BvhPositionWriter.Create(format, stream, data, precision);
        var positions = new Vector3d[data.Skeleton.Joints.Count];
        for (int frame = 0; frame < Frames; frame++)
        {
            for (int i = 0; i < positions.Length; i++)
            {
                positions[i] = new Vector3d(Value(random, frame), Value(random, frame), Value(random, frame));
            }

            double time = frame % 100 == 99 ? 1e12 + (frame * 0.001) : frame * 0.0333;
            writer.WriteFrame(frame, time, positions);
            reference(frame, time, positions);
        }

        writer.Complete();
        return Encoding.UTF8.GetString(stream.ToArray());
    }

    /// <summary>Mostly mocap-like values; some frames have negative zeros, huge values (longer than 32 bytes) and non-finite ones.</summary>
    private static double Value(Random random, int frame)
    {
        double magnitude = (frame % 10) switch
        {
            0 => Math.Pow(10.0, random.Next(-20, 301)),
            1 => random.NextDouble() * 1e-6,
            2 => random.Next(3) switch { 0 => double.NaN, 1 => double.PositiveInfinity, _ => 0.0 },
            3 => random.Next(1_000_000) / 64.0,
            _ => random.NextDouble() * 300.0,
        };
        return random.Next(2) == 0 ? magnitude : -magnitude;
    }

    private static void AppendPoint(StringBuilder text, Vector3d p, int precision) =>
        text.Append(',').Append(Fixed(p.X, precision)).Append(',').Append(Fixed(p.Y, precision)).Append(',').Append(Fixed(p.Z, precision));

    private static string Fixed(double value, int decimals)
    {
        string text = value.ToString("F" + decimals.ToString(CultureInfo.InvariantCulture), CultureInfo.InvariantCulture);
        return text.StartsWith('-') && text.AsSpan(1).IndexOfAnyExcept("0.") < 0 ? text[1..] : text;
    }
}
