namespace BvhAnimator.Internal;

/// <summary>The column names of a channel table, shared by its writer and its reader.</summary>
internal static class ChannelColumns
{
    /// <summary>The first column: the 0-based frame number.</summary>
    public const string Frame = "frame";

    /// <summary>The second column: the frame's time in seconds.</summary>
    public const string Time = "time";

    /// <summary>
    /// One name per channel, in frame order (<see cref="BvhJoint.ChannelOffset"/>, then CHANNELS order):
    /// <c>&lt;UniqueName&gt;.&lt;channel&gt;</c>, the channel as BVH spells it (<c>Hips.Xposition</c>). Unquoted.
    /// </summary>
    public static string[] Names(BvhSkeleton skeleton)
    {
        string[] names = new string[skeleton.ChannelCount];
        foreach (BvhJoint joint in skeleton.Joints)
        {
            for (int c = 0; c < joint.Channels.Count; c++)
            {
                names[joint.ChannelOffset + c] = joint.UniqueName + "." + joint.Channels[c].ToBvhName();
            }
        }

        return names;
    }
}
