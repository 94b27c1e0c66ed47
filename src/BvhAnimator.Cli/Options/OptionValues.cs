using System.Globalization;
using BvhAnimator.Positions;
using BvhAnimator.Rendering;

namespace BvhAnimator.Cli;

/// <summary>The library's values for the table's words (choices are already checked against the table).</summary>
internal static class OptionValues
{
    public static PositionFormat Format(ParsedArgs args) => args.Choice("--format") switch
    {
        "csv" when args.Command == OptionTable.Positions && args.Choice("--layout") == "wide" => PositionFormat.WideCsv,
        "csv" => PositionFormat.Csv,
        "json" => PositionFormat.Json,
        _ => PositionFormat.Text,
    };

    /// <summary>The nodes --joints selects of <paramref name="skeleton"/>, or null (every node) without it.</summary>
    /// <exception cref="UsageException">A pattern matches no node (the message suggests close names) or is empty.</exception>
    public static NodeSelection? Nodes(ParsedArgs args, BvhSkeleton skeleton)
    {
        if (args.Text("--joints") is not string list)
        {
            return null;
        }

        if (list.Split(',').Any(name => name.Trim().Length == 0))
        {
            throw new UsageException($"--joints {BvhText.Quote(list)} has an empty name");
        }

        try
        {
            return NodeSelection.Parse(skeleton, list);
        }
        catch (KeyNotFoundException e)
        {
            throw new UsageException($"--joints: {e.Message}");
        }
    }

    public static BvhTranslationMode Translation(string? word) => word == "add" ? BvhTranslationMode.Add : BvhTranslationMode.Replace;

    public static BvhTranslationMode Translation(ParsedArgs args) => Translation(args.Choice("--translation"));

    public static UpAxis Up(ParsedArgs args) => args.Choice("--up") == "z" ? UpAxis.Z : UpAxis.Y;

    public static InterpolationMode Interpolation(ParsedArgs args) => args.Choice("--interpolate") == "nearest" ? InterpolationMode.Nearest : InterpolationMode.Slerp;

    /// <summary>The frames --fps <paramref name="fps"/> makes of <paramref name="input"/> (<paramref name="frames"/>, as <see cref="BvhEdit.ResampledFrameCount(int, double, double)"/> counts them), when one source can count them.</summary>
    /// <exception cref="UsageException">More than <see cref="int.MaxValue"/>.</exception>
    public static int ResampledFrames(double fps, long frames, string input) => frames <= int.MaxValue
        ? (int)frames
        : throw new UsageException(string.Create(CultureInfo.InvariantCulture, $"--fps {fps:R} would make {(frames == long.MaxValue ? "more" : frames)} frames of '{input}', more than {int.MaxValue}"));

    public static PlaybackEnd End(ParsedArgs args) => args.Choice("--end") switch
    {
        "loop" => PlaybackEnd.Loop,
        "error" => PlaybackEnd.Error,
        _ => PlaybackEnd.Clamp,
    };

    /// <summary>The camera preset of --view (the table restricts the word to the presets).</summary>
    public static SkeletonView View(ParsedArgs args) =>
        SkeletonView.TryParse(args.Choice("--view") ?? "front", out SkeletonView view) ? view : throw new UsageException($"--view takes front, side, top or three-quarter, not {BvhText.Quote(args.Choice("--view"))}");

    public static EulerOrder? Order(ParsedArgs args) =>
        args.Text("--rotation-order") is string text && EulerOrders.TryParse(text, out EulerOrder order) ? order : null;

    public static Matrix4d? Axes(ParsedArgs args) => args.Text("--axes") switch
    {
        "y-up-to-z-up" => BvhEdit.YUpToZUp,
        "z-up-to-y-up" => BvhEdit.ZUpToYUp,
        "unity" => BvhEdit.RightToLeftHanded,
        _ => null,
    };

    /// <summary>The mirror's normal of --mirror-axis (x by default).</summary>
    public static MirrorAxis MirrorAxis(ParsedArgs args) => args.Choice("--mirror-axis") switch
    {
        "y" => BvhAnimator.MirrorAxis.Y,
        "z" => BvhAnimator.MirrorAxis.Z,
        _ => BvhAnimator.MirrorAxis.X,
    };

    /// <summary>The name pairs of --mirror-pairs <c>A=B,C=D</c> (each name trimmed), empty without it.</summary>
    /// <exception cref="UsageException">An item is not two non-empty names joined by one '='.</exception>
    public static List<(string First, string Second)> MirrorOverrides(ParsedArgs args)
    {
        if (args.Text("--mirror-pairs") is not string list)
        {
            return [];
        }

        var pairs = new List<(string First, string Second)>();
        foreach (string item in list.Split(','))
        {
            string[] names = item.Split('=');
            if (names.Length != 2 || names[0].Trim().Length == 0 || names[1].Trim().Length == 0)
            {
                throw new UsageException($"--mirror-pairs takes A=B,... (two joint names per pair), not {BvhText.Quote(item)}");
            }

            pairs.Add((names[0].Trim(), names[1].Trim()));
        }

        return pairs;
    }

    /// <summary>The mirror partners of <paramref name="skeleton"/>: its names' pairs, then --mirror-pairs.</summary>
    /// <exception cref="UsageException">--mirror-pairs names joints the skeleton does not have (all named), or a joint twice.</exception>
    public static MirrorPairs Mirror(ParsedArgs args, BvhSkeleton skeleton)
    {
        try
        {
            return MirrorPairs.Find(skeleton, MirrorOverrides(args));
        }
        catch (Exception e) when (e is KeyNotFoundException or ArgumentException)
        {
            throw new UsageException($"--mirror-pairs: {e.Message}");
        }
    }

    /// <summary>The extension of a position-like output in a folder.</summary>
    public static string Extension(string? format) => format switch
    {
        "json" => ".json",
        "npy" => ".npy",
        "npz" => ".npz",
        "text" => ".txt",
        _ => ".csv",
    };
}
