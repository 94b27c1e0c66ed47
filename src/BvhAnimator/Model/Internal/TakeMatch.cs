namespace BvhAnimator.Internal;

/// <summary>Whether two takes' hierarchies match (names, parents, End Sites, channels, in file order), and if not the first difference in words.</summary>
internal static class TakeMatch
{
    /// <summary>The first difference of <paramref name="other"/> from <paramref name="first"/>, worded from <paramref name="other"/>'s side ("here"); null when they match.</summary>
    public static string? Difference(BvhSkeleton first, BvhSkeleton other, string firstName)
    {
        int count = Math.Min(first.Joints.Count, other.Joints.Count);
        for (int i = 0; i < count; i++)
        {
            BvhJoint a = first.Joints[i];
            BvhJoint b = other.Joints[i];
            if (a.IsEndSite != b.IsEndSite || (!a.IsEndSite && a.Name != b.Name))
            {
                return $"node {i + 1} in file order is {Describe(b)} here, {Describe(a)} in {firstName}";
            }

            if (a.Parent?.Index != b.Parent?.Index)
            {
                return $"{Describe(b)} is {ParentWords(b)} here, {ParentWords(a)} in {firstName}";
            }

            if (!a.Channels.SequenceEqual(b.Channels))
            {
                return $"{Describe(b)} has the channels {ChannelWords(b)} here, {ChannelWords(a)} in {firstName}";
            }
        }

        if (first.Joints.Count > count)
        {
            return $"{Describe(first.Joints[count])} of {firstName} is missing here (it has {first.Joints.Count} nodes, this take {other.Joints.Count})";
        }

        return other.Joints.Count > count
            ? $"{Describe(other.Joints[count])} is not in {firstName} (it has {first.Joints.Count} nodes, this take {other.Joints.Count})"
            : null;
    }

    /// <summary>Refuses a take whose hierarchy is not the first's: the message names the take, the first and the first difference.</summary>
    /// <exception cref="ArgumentException">They differ.</exception>
    public static void Check(BvhSkeleton first, string firstName, BvhSkeleton other, string otherName)
    {
        if (Difference(first, other, firstName) is string difference)
        {
            throw new ArgumentException($"{otherName} does not match {firstName}: {difference}.");
        }
    }

    /// <summary>Whether two frame times differ by more than 1e-9 of the larger.</summary>
    public static bool FrameTimesDiffer(double first, double other) => Math.Abs(first - other) > 1e-9 * Math.Max(Math.Abs(first), Math.Abs(other));

    /// <summary>Refuses a take whose frame time differs from the first's by more than 1e-9 relative.</summary>
    /// <exception cref="ArgumentException">They differ.</exception>
    public static void CheckFrameTime(double first, string firstName, double other, string otherName)
    {
        if (FrameTimesDiffer(first, other))
        {
            throw new ArgumentException(string.Create(System.Globalization.CultureInfo.InvariantCulture, $"{otherName} has a frame time of {other:R} s and {firstName} {first:R} s; resample the takes to one rate first."));
        }
    }

    private static string Describe(BvhJoint joint) =>
        joint.IsEndSite ? $"the End Site of '{joint.Parent!.Name}'" : $"the joint '{joint.Name}'";

    private static string ParentWords(BvhJoint joint) => joint.Parent is null ? "a root" : $"a child of '{joint.Parent.Name}'";

    private static string ChannelWords(BvhJoint joint) =>
        joint.Channels.Count == 0 ? "(none)" : string.Join(" ", joint.Channels.Select(c => c.ToBvhName()));
}
