using BvhAnimator.Rendering;

namespace BvhAnimator.Internal;

/// <summary>The SVG renderer's ground grid: lines on the floor plane, projected, degenerate lines left out and coincident ones drawn once.</summary>
internal static class FloorGrid
{
    private const double GridDivisions = 8.0;
    private const double GridMarginSteps = 1.5;
    private const int MaxGridLinesPerAxis = 1000;
    private const double MinGridLinePixels = 0.5;

    /// <summary>
    /// The grid on the plane <c>y = min.Y</c>, spaced a round number of world units (1, 2 or 5 times a power of ten)
    /// and covering the box's x/z extent with a margin, projected through <paramref name="view"/>.
    /// </summary>
    /// <param name="min">The take's box minimum.</param>
    /// <param name="max">The take's box maximum.</param>
    /// <param name="view">The framed camera.</param>
    /// <returns>The lines in pixels; none when the grid would be degenerate or too dense.</returns>
    public static List<Segment> Lines(Vector3d min, Vector3d max, SkeletonView view)
    {
        var lines = new List<Segment>();
        double size = Math.Max(max.X - min.X, max.Z - min.Z);
        if (!(size > 0.0) || !double.IsFinite(size))
        {
            double height = max.Y - min.Y;
            size = height > 0.0 && double.IsFinite(height) ? height : 1.0;
        }

        double step = NiceStep(size / GridDivisions);
        double half = (size / 2.0) + (GridMarginSteps * step);
        Vector3d center = TakeBounds.Center(min, max);
        double centerX = center.X;
        double centerZ = center.Z;
        double firstX = Math.Ceiling((centerX - half) / step);
        double lastX = Math.Floor((centerX + half) / step);
        double firstZ = Math.Ceiling((centerZ - half) / step);
        double lastZ = Math.Floor((centerZ + half) / step);
        if (!double.IsFinite(step) || step <= 0.0
            || !(lastX - firstX < MaxGridLinesPerAxis) || !(lastZ - firstZ < MaxGridLinesPerAxis)
            || !(lastX > firstX) || !(lastZ > firstZ))
        {
            return lines;
        }

        double floor = min.Y;
        double x0 = firstX * step, x1 = lastX * step;
        double z0 = firstZ * step, z1 = lastZ * step;
        var seen = new HashSet<string>(StringComparer.Ordinal);
        for (double i = firstX; i <= lastX; i++)
        {
            AddGridLine(lines, seen, view, new Vector3d(i * step, floor, z0), new Vector3d(i * step, floor, z1));
        }

        for (double k = firstZ; k <= lastZ; k++)
        {
            AddGridLine(lines, seen, view, new Vector3d(x0, floor, k * step), new Vector3d(x1, floor, k * step));
        }

        return lines;
    }

    private static void AddGridLine(List<Segment> lines, HashSet<string> seen, SkeletonView view, Vector3d a, Vector3d b)
    {
        (double ax, double ay) = view.Project(a);
        (double bx, double by) = view.Project(b);
        if (!double.IsFinite(ax) || !double.IsFinite(ay) || !double.IsFinite(bx) || !double.IsFinite(by)
            || Math.Sqrt(((bx - ax) * (bx - ax)) + ((by - ay) * (by - ay))) < MinGridLinePixels)
        {
            return;
        }

        string first = SvgMarkup.Format(ax) + "," + SvgMarkup.Format(ay);
        string second = SvgMarkup.Format(bx) + "," + SvgMarkup.Format(by);
        string key = string.CompareOrdinal(first, second) <= 0 ? first + " " + second : second + " " + first;
        if (seen.Add(key))
        {
            lines.Add(new Segment(ax, ay, bx, by));
        }
    }

    /// <summary>1, 2 or 5 times a power of ten, near <paramref name="raw"/>.</summary>
    private static double NiceStep(double raw)
    {
        double power = Math.Pow(10.0, Math.Floor(Math.Log10(raw)));
        double fraction = raw / power;
        double nice = fraction < 1.5 ? 1.0 : fraction < 3.5 ? 2.0 : fraction < 7.5 ? 5.0 : 10.0;
        return nice * power;
    }

    /// <summary>A projected grid line, in pixels.</summary>
    internal readonly record struct Segment(double X1, double Y1, double X2, double Y2);
}
