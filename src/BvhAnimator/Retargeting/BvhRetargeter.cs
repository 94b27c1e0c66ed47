using BvhAnimator.Internal;

namespace BvhAnimator;

/// <summary>
/// Copies motion from one skeleton onto another: the target's hierarchy, OFFSETs and channel layout, the source's motion.
/// </summary>
/// <remarks>
/// <para>
/// Each target joint is matched to a source joint by <see cref="RetargetOptions.Map"/> first, then by exact name, then by name
/// ignoring case; End Sites are not matched. An unmatched target joint keeps its rest pose (no rotation, its OFFSET).
/// </para>
/// <para>
/// A matched joint takes its source joint's world rotation, re-expressed so that its bone (toward its first child in file
/// order) points where the source's bone (toward the source joint's first child) points: the rest poses' difference is
/// removed by the shortest turn between the two rest bones, so the twist about the bone is carried over unchanged. A root's
/// position channels get its source joint's world position times <see cref="RootScale"/>, the ratio of the rest hip heights
/// (the root's distance above the lowest End Site along <see cref="RetargetOptions.Up"/>, every channel zero); another joint
/// with position channels gets its OFFSET plus its source joint's displacement from the source OFFSET, scaled the same.
/// Position channels are read and written as <see cref="BvhTranslationMode.Replace"/>.
/// </para>
/// <para>
/// Onto the same skeleton it is the identity; onto a copy scaled by <c>k</c> (<see cref="BvhEdit.Scale"/>) every world position
/// is <c>k</c> times the source's.
/// </para>
/// </remarks>
public sealed class BvhRetargeter
{
    private readonly int[] _match;

    /// <summary>Matches the skeletons and measures them.</summary>
    /// <param name="source">The skeleton of the motion.</param>
    /// <param name="target">The skeleton the motion is put on; the result's frames are of it.</param>
    /// <param name="options">The joint map and the up axis; the defaults (no map, +Y up) when null.</param>
    /// <exception cref="ArgumentException">A map pair names no joint of its skeleton, or a target joint twice; <see cref="RetargetOptions.Up"/> is not defined.</exception>
    public BvhRetargeter(BvhSkeleton source, BvhSkeleton target, RetargetOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(source);
        ArgumentNullException.ThrowIfNull(target);
        options ??= new RetargetOptions();
        Vector3d up = options.Up switch
        {
            UpAxis.Y => Vector3d.UnitY,
            UpAxis.Z => Vector3d.UnitZ,
            _ => throw new ArgumentException("Unknown up axis.", nameof(options)),
        };
        Source = source;
        Target = target;
        _match = Match(source, target, options.Map);
        Matches = target.Joints.Where(t => _match[t.Index] >= 0).ToDictionary(t => t.UniqueName, t => source.Joints[_match[t.Index]].UniqueName, StringComparer.Ordinal);
        SourceHipHeight = HipHeight(source, up);
        TargetHipHeight = HipHeight(target, up);
        var warnings = new List<string>();
        foreach ((string which, double height) in new[] { ("source", SourceHipHeight), ("target", TargetHipHeight) })
        {
            if (height == 0.0)
            {
                warnings.Add($"the {which} skeleton's rest hip height is zero (its root is not above its lowest End Site along the up axis): the root's translation is not scaled");
            }
        }

        RootScale = SourceHipHeight == 0.0 || TargetHipHeight == 0.0 ? 1.0 : TargetHipHeight / SourceHipHeight;
        Warnings = warnings;
    }

    /// <summary>The skeleton of the motion.</summary>
    public BvhSkeleton Source { get; }

    /// <summary>The skeleton the motion is put on.</summary>
    public BvhSkeleton Target { get; }

    /// <summary>Each matched target joint's <see cref="BvhJoint.UniqueName"/> and the source joint that drives it.</summary>
    public IReadOnlyDictionary<string, string> Matches { get; }

    /// <summary>The source's rest hip height: its first root's distance above its lowest End Site along the up axis, in the rest pose (0 without End Sites).</summary>
    public double SourceHipHeight { get; }

    /// <summary>The target's rest hip height, measured as <see cref="SourceHipHeight"/>.</summary>
    public double TargetHipHeight { get; }

    /// <summary>The factor of the roots' translation: <c>TargetHipHeight / SourceHipHeight</c>, or 1 when either height is zero (see <see cref="Warnings"/>).</summary>
    public double RootScale { get; }

    /// <summary>What was noticed about the skeletons: a zero hip height, which leaves the root's translation unscaled.</summary>
    public IReadOnlyList<string> Warnings { get; }

    /// <summary>Retargets a whole take of <see cref="Source"/>.</summary>
    /// <param name="data">The take.</param>
    /// <returns>The take on <see cref="Target"/>, with the take's frame count, frame time and name.</returns>
    /// <exception cref="ArgumentException">The take's hierarchy is not <see cref="Source"/>'s (<see cref="BvhEdit.FindDifference"/>).</exception>
    public BvhData Retarget(BvhData data)
    {
        ArgumentNullException.ThrowIfNull(data);
        return Edit(data.Skeleton, data.SourceName).ApplyToTake(data);
    }

    /// <summary>Retargets a source of <see cref="Source"/>'s frames, frame by frame.</summary>
    /// <param name="source">The frames; unstarted.</param>
    /// <returns>A source of the frames on <see cref="Target"/>; it owns <paramref name="source"/>.</returns>
    /// <exception cref="ArgumentException">The source's hierarchy is not <see cref="Source"/>'s.</exception>
    /// <exception cref="InvalidOperationException">The source has started.</exception>
    public FrameSource Retarget(FrameSource source)
    {
        ArgumentNullException.ThrowIfNull(source);
        if (source.Index >= 0)
        {
            throw new InvalidOperationException("The source has started: wrap it before its first MoveNext.");
        }

        return new EditedFrameSource(source, Edit(source.Skeleton, source.SourceName));
    }

    private RetargetEdit Edit(BvhSkeleton skeleton, string name)
    {
        if (!ReferenceEquals(skeleton, Source))
        {
            TakeMatch.Check(Source, "the retargeter's source skeleton", skeleton, name);
        }

        return new RetargetEdit(skeleton, Target, _match, RootScale);
    }

    /// <summary>Per target node, the source joint's index, or -1: the map, then the exact name, then the name in any case.</summary>
    private static int[] Match(BvhSkeleton source, BvhSkeleton target, IReadOnlyList<(string Source, string Target)> map)
    {
        int[] match = new int[target.Joints.Count];
        Array.Fill(match, -1);
        foreach ((string from, string to) in map ?? [])
        {
            ArgumentNullException.ThrowIfNull(from, nameof(map));
            ArgumentNullException.ThrowIfNull(to, nameof(map));
            BvhJoint s = source.TryGetJoint(from, out BvhJoint? a) && !a.IsEndSite ? a : throw new ArgumentException($"The map's source joint '{from}' is not a joint of the source skeleton.", nameof(map));
            BvhJoint t = target.TryGetJoint(to, out BvhJoint? b) && !b.IsEndSite ? b : throw new ArgumentException($"The map's target joint '{to}' is not a joint of the target skeleton.", nameof(map));
            if (match[t.Index] >= 0)
            {
                throw new ArgumentException($"The map pairs the target joint '{to}' twice.", nameof(map));
            }

            match[t.Index] = s.Index;
        }

        foreach (BvhJoint t in target.Joints)
        {
            if (t.IsEndSite || match[t.Index] >= 0)
            {
                continue;
            }

            BvhJoint? s = (source.TryGetJoint(t.UniqueName, out BvhJoint? exact) && !exact.IsEndSite ? exact : null)
                ?? Joint(source.FindJoint(t.UniqueName, StringComparison.OrdinalIgnoreCase))
                ?? Joint(source.FindJoint(t.Name, StringComparison.OrdinalIgnoreCase));
            match[t.Index] = s?.Index ?? -1;
        }

        return match;
    }

    private static BvhJoint? Joint(BvhJoint? node) => node is { IsEndSite: false } ? node : null;

    /// <summary>The first root's height above the lowest End Site of its tree along <paramref name="up"/>, every channel zero.</summary>
    private static double HipHeight(BvhSkeleton skeleton, Vector3d up)
    {
        BvhJoint root = skeleton.Root;
        var heights = new Dictionary<BvhJoint, double> { [root] = 0.0 };
        double lowest = double.PositiveInfinity;
        foreach (BvhJoint node in skeleton.Joints)
        {
            if (node.Parent is null || !heights.TryGetValue(node.Parent, out double above))
            {
                continue;
            }

            double height = above + Vector3d.Dot(node.Offset, up);
            heights[node] = height;
            if (node.IsEndSite)
            {
                lowest = Math.Min(lowest, height);
            }
        }

        double hip = double.IsInfinity(lowest) ? 0.0 : -lowest;
        return Math.Abs(hip) <= 1e-12 * Math.Max(1.0, heights.Values.Max(Math.Abs)) ? 0.0 : hip;
    }
}
