namespace BvhAnimator;

/// <summary>A BVH motion channel, as named on a <c>CHANNELS</c> line.</summary>
/// <remarks>Position channels are in the file's length unit; rotation channels in degrees.</remarks>
public enum BvhChannel
{
    /// <summary><c>Xposition</c>: translation along X.</summary>
    XPosition,

    /// <summary><c>Yposition</c>: translation along Y.</summary>
    YPosition,

    /// <summary><c>Zposition</c>: translation along Z.</summary>
    ZPosition,

    /// <summary><c>Xrotation</c>: rotation about X, in degrees.</summary>
    XRotation,

    /// <summary><c>Yrotation</c>: rotation about Y, in degrees.</summary>
    YRotation,

    /// <summary><c>Zrotation</c>: rotation about Z, in degrees.</summary>
    ZRotation,
}

/// <summary>Helpers for <see cref="BvhChannel"/>.</summary>
public static class BvhChannelExtensions
{
    /// <summary>Whether the channel is a translation (<c>Xposition</c>, <c>Yposition</c>, <c>Zposition</c>).</summary>
    /// <param name="channel">The channel.</param>
    /// <returns><see langword="true"/> for a position channel.</returns>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="channel"/> is not a defined value.</exception>
    public static bool IsPosition(this BvhChannel channel) => Checked(channel) <= BvhChannel.ZPosition;

    /// <summary>Whether the channel is a rotation.</summary>
    /// <param name="channel">The channel.</param>
    /// <returns><see langword="true"/> for a rotation channel.</returns>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="channel"/> is not a defined value.</exception>
    public static bool IsRotation(this BvhChannel channel) => Checked(channel) >= BvhChannel.XRotation;

    /// <summary>The channel's axis: 0 for X, 1 for Y, 2 for Z.</summary>
    /// <param name="channel">The channel.</param>
    /// <returns>The 0-based axis index.</returns>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="channel"/> is not a defined value.</exception>
    public static int Axis(this BvhChannel channel) => (int)Checked(channel) % 3;

    /// <summary>The channel's name as written in BVH files, for example <c>Zrotation</c>.</summary>
    /// <param name="channel">The channel.</param>
    /// <returns>The file name of the channel.</returns>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="channel"/> is not a defined value.</exception>
    public static string ToBvhName(this BvhChannel channel) => channel switch
    {
        BvhChannel.XPosition => "Xposition",
        BvhChannel.YPosition => "Yposition",
        BvhChannel.ZPosition => "Zposition",
        BvhChannel.XRotation => "Xrotation",
        BvhChannel.YRotation => "Yrotation",
        BvhChannel.ZRotation => "Zrotation",
        _ => throw new ArgumentOutOfRangeException(nameof(channel), channel, "Not a BVH channel."),
    };

    private static BvhChannel Checked(BvhChannel channel) =>
        (uint)channel <= (uint)BvhChannel.ZRotation ? channel : throw new ArgumentOutOfRangeException(nameof(channel), channel, "Not a BVH channel.");
}
