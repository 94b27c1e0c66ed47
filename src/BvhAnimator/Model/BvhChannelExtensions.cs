using System.Text;

namespace BvhAnimator;

/// <summary>Helpers for <see cref="BvhChannel"/>, and the one table of the channels' BVH names.</summary>
/// <remarks>
/// Files write the names as <c>Xposition</c> ... <c>Zrotation</c>; reading accepts them in any ASCII case
/// (<c>XPOSITION</c>, <c>xRotation</c>), as exporters differ.
/// </remarks>
public static class BvhChannelExtensions
{
    // The names in enum order: the one place a channel's name is spelled.
    private static readonly string[] s_names = ["Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"];
    private static readonly byte[][] s_utf8Names = [.. s_names.Select(Encoding.ASCII.GetBytes)];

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
    public static string ToBvhName(this BvhChannel channel) => s_names[(int)Checked(channel)];

    /// <summary>The channel's name as written in BVH files, as UTF-8 (ASCII) bytes, for writers.</summary>
    /// <param name="channel">The channel.</param>
    /// <returns>The bytes of <see cref="ToBvhName(BvhChannel)"/>; the span must not be written to.</returns>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="channel"/> is not a defined value.</exception>
    public static ReadOnlySpan<byte> ToBvhNameUtf8(this BvhChannel channel) => s_utf8Names[(int)Checked(channel)];

    /// <summary>Parses a channel name such as <c>Zrotation</c>, in any ASCII case.</summary>
    /// <param name="name">The name, with nothing around it.</param>
    /// <param name="channel">The channel, or <c>default</c> when the name is not one.</param>
    /// <returns>Whether <paramref name="name"/> names a channel.</returns>
    /// <exception cref="ArgumentNullException"><paramref name="name"/> is null.</exception>
    public static bool TryParse(string name, out BvhChannel channel)
    {
        ArgumentNullException.ThrowIfNull(name);
        for (int i = 0; i < s_names.Length; i++)
        {
            if (Ascii.EqualsIgnoreCase(name, s_names[i]))
            {
                channel = (BvhChannel)i;
                return true;
            }
        }

        channel = default;
        return false;
    }

    /// <summary>Parses a channel name given as UTF-8 bytes, such as <c>Zrotation</c>, in any ASCII case.</summary>
    /// <param name="name">The name's bytes, with nothing around them.</param>
    /// <param name="channel">The channel, or <c>default</c> when the bytes are not a name.</param>
    /// <returns>Whether <paramref name="name"/> names a channel.</returns>
    public static bool TryParse(ReadOnlySpan<byte> name, out BvhChannel channel)
    {
        for (int i = 0; i < s_utf8Names.Length; i++)
        {
            if (Ascii.EqualsIgnoreCase(name, s_utf8Names[i]))
            {
                channel = (BvhChannel)i;
                return true;
            }
        }

        channel = default;
        return false;
    }

    private static BvhChannel Checked(BvhChannel channel) =>
        (uint)channel <= (uint)BvhChannel.ZRotation ? channel : throw new ArgumentOutOfRangeException(nameof(channel), channel, "Not a BVH channel.");
}
