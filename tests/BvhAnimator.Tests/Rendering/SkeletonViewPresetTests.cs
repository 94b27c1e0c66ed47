using BvhAnimator.Rendering;

namespace BvhAnimator.Tests;

/// <summary>The typed views: presets, the names <c>--view</c> takes, and the one box rule for framing.</summary>
public sealed class SkeletonViewPresetTests
{
    private const double Tolerance = 1e-12;

    [Theory]
    [InlineData(SkeletonViewPreset.Front, 0.0, 0.0)]
    [InlineData(SkeletonViewPreset.Side, 90.0, 0.0)]
    [InlineData(SkeletonViewPreset.Top, 0.0, 90.0)]
    [InlineData(SkeletonViewPreset.ThreeQuarter, 35.0, 20.0)]
    public void FromPreset_GivesTheDocumentedAngles(SkeletonViewPreset preset, double yaw, double pitch)
    {
        var view = SkeletonView.FromPreset(preset);

        Assert.Equal(yaw, view.Yaw);
        Assert.Equal(pitch, view.Pitch);
    }

    [Fact]
    public void FromPreset_Side_LooksFromPlusX()
    {
        var view = SkeletonView.FromPreset(SkeletonViewPreset.Side);

        // RotateY(90): +X goes to -Z, so the image's right is -Z; up stays +Y; the camera looks along -X.
        AssertVector(new Vector3d(0, 0, -1), view.Right);
        AssertVector(new Vector3d(0, 1, 0), view.Up);
        AssertVector(new Vector3d(-1, 0, 0), view.Forward);
    }

    [Fact]
    public void FromPreset_Top_HasMinusZUp()
    {
        var view = SkeletonView.FromPreset(SkeletonViewPreset.Top);

        // RotateX(-90): +Y goes to -Z (up in the image), -Z goes to -Y (looking down).
        AssertVector(new Vector3d(1, 0, 0), view.Right);
        AssertVector(new Vector3d(0, 0, -1), view.Up);
        AssertVector(new Vector3d(0, -1, 0), view.Forward);
    }

    [Fact]
    public void FromPreset_UndefinedValue_Throws()
    {
        Assert.Throws<ArgumentOutOfRangeException>(() => SkeletonView.FromPreset((SkeletonViewPreset)42));
    }

    [Theory]
    [InlineData("front", SkeletonViewPreset.Front)]
    [InlineData("SIDE", SkeletonViewPreset.Side)]
    [InlineData("Top", SkeletonViewPreset.Top)]
    [InlineData("three-quarter", SkeletonViewPreset.ThreeQuarter)]
    [InlineData("THREE-QUARTER", SkeletonViewPreset.ThreeQuarter)]
    public void TryParse_PresetNames_AnyCase(string text, SkeletonViewPreset expected)
    {
        Assert.True(SkeletonView.TryParse(text, out SkeletonView view));

        var preset = SkeletonView.FromPreset(expected);
        Assert.Equal(preset.Yaw, view.Yaw);
        Assert.Equal(preset.Pitch, view.Pitch);
    }

    [Theory]
    [InlineData(null)]
    [InlineData("")]
    [InlineData("back")]
    [InlineData("threequarter")]
    [InlineData(" front")]
    public void TryParse_OtherText_IsFalse_WithTheFrontView(string? text)
    {
        Assert.False(SkeletonView.TryParse(text, out SkeletonView view));

        Assert.Equal(0.0, view.Yaw);
        Assert.Equal(0.0, view.Pitch);
    }

    [Fact]
    public void Options_DefaultView_IsFront()
    {
        Assert.Equal(0.0, new SvgRenderOptions().View.Yaw);
        Assert.Equal(0.0, new HtmlRenderOptions().View.Pitch);
    }

    [Fact]
    public void Fit_NonFiniteCoordinate_CountsOnTheOtherAxes()
    {
        // Per axis over finite coordinates: x in [0, 2], y in [0, 10] (the NaN point still counts in y), z = 0.
        Vector3d[] points = [new(0, 0, 0), new(2, 2, 0), new(double.NaN, 10, 0)];

        SkeletonView view = SkeletonView.FromPreset(SkeletonViewPreset.Front).Fit(points, 100, 100, 0);

        // scale = min(100 / 2, 100 / 10) = 10 pixels per unit, centred on (1, 5, 0).
        Assert.Equal(10.0, view.Scale, Tolerance);
        AssertVector(new Vector3d(1, 5, 0), view.Center);
        (double x, double y) = view.Project(new Vector3d(1, 10, 0));
        Assert.Equal(50.0, x, Tolerance);
        Assert.Equal(0.0, y, Tolerance);
    }

    [Fact]
    public void Fit_AnAxisWithoutFiniteCoordinates_LeavesTheCameraUnframed()
    {
        SkeletonView view = new SkeletonView(10, 20).Fit([new Vector3d(double.NaN, 1, 1), new Vector3d(double.PositiveInfinity, 2, 2)], 64, 32, 4);

        Assert.Equal(1.0, view.Scale);
        AssertVector(Vector3d.Zero, view.Center);
        Assert.Equal(64.0, view.Width);
        Assert.Equal(10.0, view.Yaw);
    }

    [Fact]
    public void FitTake_IsFitOverEveryPosition()
    {
        BvhData data = BvhParser.ParseFile(TestPaths.DataFile("opencollar_kneel.bvh"));
        var kinematics = new ForwardKinematics(data.Skeleton);
        var all = new List<Vector3d>();
        var positions = new Vector3d[kinematics.NodeCount];
        for (int frame = 0; frame < data.FrameCount; frame++)
        {
            kinematics.ComputePositions(data.GetFrame(frame), positions);
            all.AddRange(positions);
        }

        var camera = SkeletonView.FromPreset(SkeletonViewPreset.ThreeQuarter);
        var fromTake = SkeletonView.FitTake(data, camera, 640, 480, 20);
        SkeletonView fromPoints = camera.Fit(all, 640, 480, 20);

        Assert.Equal(fromPoints.Scale, fromTake.Scale);
        Assert.Equal(fromPoints.Center, fromTake.Center);
    }

    private static void AssertVector(Vector3d expected, Vector3d actual)
    {
        Assert.Equal(expected.X, actual.X, Tolerance);
        Assert.Equal(expected.Y, actual.Y, Tolerance);
        Assert.Equal(expected.Z, actual.Z, Tolerance);
    }
}
