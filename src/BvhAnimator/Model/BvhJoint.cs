using System.Collections.ObjectModel;
using BvhAnimator.Internal;

namespace BvhAnimator;

/// <summary>A node of a BVH hierarchy: a <c>ROOT</c>, a <c>JOINT</c> or an <c>End Site</c>.</summary>
/// <remarks>
/// <para>
/// A joint is built with its name, OFFSET and channels and linked with <see cref="AddChild"/> or
/// <see cref="AddEndSite"/>. Once a <see cref="BvhSkeleton"/> holds it, it is frozen: its
/// <see cref="Index"/>, <see cref="Depth"/> and <see cref="ChannelOffset"/> are set and it can no
/// longer change.
/// </para>
/// <para>End Sites have no channels and are named <c>&lt;ParentName&gt;_End</c>.</para>
/// </remarks>
public sealed class BvhJoint
{
    private readonly List<BvhJoint> _children = [];
    private readonly BvhChannel[] _channels;
    private bool _frozen;

    /// <summary>Creates a joint that is not yet part of a hierarchy.</summary>
    /// <param name="name">The joint name (any text, including spaces, <c>:</c> and <c>.</c>).</param>
    /// <param name="offset">The OFFSET: the joint's position in its parent's frame in the rest pose.</param>
    /// <param name="channels">The channels in the order the CHANNELS line lists them (0 to 6, each at most once).</param>
    /// <exception cref="ArgumentNullException"><paramref name="name"/> or <paramref name="channels"/> is null.</exception>
    /// <exception cref="ArgumentException">The name is empty, a channel is repeated or unknown, or the offset is not finite.</exception>
    public BvhJoint(string name, Vector3d offset, IEnumerable<BvhChannel> channels)
        : this(name, offset, [.. channels ?? throw new ArgumentNullException(nameof(channels))], isEndSite: false)
    {
    }

    private BvhJoint(string name, Vector3d offset, BvhChannel[] channels, bool isEndSite)
    {
        ArgumentException.ThrowIfNullOrWhiteSpace(name);
        if (!double.IsFinite(offset.X) || !double.IsFinite(offset.Y) || !double.IsFinite(offset.Z))
        {
            throw new ArgumentException("The offset must be finite.", nameof(offset));
        }

        int seen = 0;
        foreach (BvhChannel channel in channels)
        {
            if (!Enum.IsDefined(channel))
            {
                throw new ArgumentException($"Unknown channel {(int)channel}.", nameof(channels));
            }

            int bit = 1 << (int)channel;
            if ((seen & bit) != 0)
            {
                throw new ArgumentException($"The channel {channel.ToBvhName()} is listed twice.", nameof(channels));
            }

            seen |= bit;
        }

        Name = name;
        UniqueName = name;
        Offset = offset;
        _channels = channels;
        IsEndSite = isEndSite;
        Channels = new ReadOnlyCollection<BvhChannel>(_channels);
        Children = _children.AsReadOnly();
        HasPositionChannels = (seen & 0b000111) != 0;
        HasRotationChannels = (seen & 0b111000) != 0;
        RotationOrder = (seen & 0b111000) == 0b111000
            ? EulerOrders.Parse(string.Concat(channels.Where(c => c.IsRotation()).Select(c => "XYZ"[c.Axis()])))
            : null;
    }

    /// <summary>The name: for a ROOT or JOINT the rest of its line, trimmed; for an End Site <c>&lt;ParentName&gt;_End</c>.</summary>
    public string Name { get; }

    /// <summary>
    /// The name outputs use: <see cref="Name"/>, unless an earlier node of the skeleton has the same name (a
    /// duplicate joint name, or a joint called <c>X_End</c> beside X's End Site); then <c>Name~2</c>, <c>Name~3</c>, ...
    /// </summary>
    /// <remarks>Distinct within a skeleton once frozen; <see cref="Name"/> until then.</remarks>
    public string UniqueName { get; internal set; }

    /// <summary>The OFFSET, in the file's length unit, in the parent's frame.</summary>
    public Vector3d Offset { get; }

    /// <summary>The channels in the order the CHANNELS line lists them; empty for End Sites.</summary>
    public IReadOnlyList<BvhChannel> Channels { get; }

    /// <summary>
    /// The order of the three rotation channels as listed, for example <see cref="EulerOrder.ZXY"/> for
    /// <c>Zrotation Xrotation Yrotation</c>; <see langword="null"/> unless the joint has all three.
    /// </summary>
    /// <remarks>
    /// The local rotation is the product in this order, column vectors: <c>ZXY</c> means <c>R = Rz * Rx * Ry</c>
    /// (angles in degrees). A joint with one or two rotation channels rotates about those in listed order;
    /// read them from <see cref="Channels"/>.
    /// </remarks>
    public EulerOrder? RotationOrder { get; }

    /// <summary>Whether any of the channels is a position channel.</summary>
    public bool HasPositionChannels { get; }

    /// <summary>Whether any of the channels is a rotation channel.</summary>
    public bool HasRotationChannels { get; }

    /// <summary>Whether this node is an End Site (a leaf with an OFFSET and no channels).</summary>
    public bool IsEndSite { get; }

    /// <summary>Whether this node has no parent.</summary>
    public bool IsRoot => Parent is null;

    /// <summary>The parent, or <see langword="null"/> for a root.</summary>
    public BvhJoint? Parent { get; private set; }

    /// <summary>The children in file order, End Sites included.</summary>
    public IReadOnlyList<BvhJoint> Children { get; }

    /// <summary>The 0-based position in <see cref="BvhSkeleton.Joints"/> (HIERARCHY order, End Sites included); -1 until frozen.</summary>
    public int Index { get; private set; } = -1;

    /// <summary>The 0-based depth: 0 for a root; -1 until frozen.</summary>
    public int Depth { get; private set; } = -1;

    /// <summary>The 0-based column of this joint's first channel in a frame of motion data; -1 until frozen.</summary>
    /// <remarks>For a node without channels, the column where its channels would start.</remarks>
    public int ChannelOffset { get; private set; } = -1;

    /// <summary>The 0-based column of one of this joint's channels in a frame of motion data (the exercise's <c>positionChannels</c> and <c>rotationChannels</c>).</summary>
    /// <param name="channel">The channel.</param>
    /// <returns><see cref="ChannelOffset"/> plus the channel's place on the CHANNELS line; -1 when the joint does not have the channel or is not yet in a skeleton.</returns>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="channel"/> is not a defined value.</exception>
    /// <example><c>frame[hips.ColumnOf(BvhChannel.XPosition)]</c> is the root's X translation in that frame.</example>
    public int ColumnOf(BvhChannel channel)
    {
        int index = Array.IndexOf(_channels, Guard.Defined(channel));
        return index < 0 || ChannelOffset < 0 ? -1 : ChannelOffset + index;
    }

    /// <summary>Adds <paramref name="child"/> as the last child.</summary>
    /// <param name="child">A joint without a parent.</param>
    /// <returns><paramref name="child"/>.</returns>
    /// <exception cref="ArgumentNullException"><paramref name="child"/> is null.</exception>
    /// <exception cref="InvalidOperationException">This node is an End Site or frozen, or the child already has a parent or belongs to a skeleton.</exception>
    public BvhJoint AddChild(BvhJoint child)
    {
        ArgumentNullException.ThrowIfNull(child);
        ThrowIfFrozen();
        if (IsEndSite)
        {
            throw new InvalidOperationException("An End Site cannot have children.");
        }

        if (child.Parent is not null || child._frozen || ReferenceEquals(child, this))
        {
            throw new InvalidOperationException($"The joint '{child.Name}' already belongs to a hierarchy.");
        }

        child.Parent = this;
        _children.Add(child);
        return child;
    }

    /// <summary>Adds an End Site named <c>&lt;ThisName&gt;_End</c> as the last child.</summary>
    /// <param name="offset">The End Site's OFFSET.</param>
    /// <returns>The new End Site.</returns>
    /// <exception cref="InvalidOperationException">This node is an End Site or frozen.</exception>
    /// <exception cref="ArgumentException">The offset is not finite.</exception>
    public BvhJoint AddEndSite(Vector3d offset) => AddChild(new BvhJoint(Name + "_End", offset, [], isEndSite: true));

    /// <summary>Returns the name.</summary>
    /// <returns><see cref="Name"/>.</returns>
    public override string ToString() => Name;

    internal BvhChannel[] ChannelArray => _channels;

    internal void Freeze(int index, int depth, int channelOffset)
    {
        _frozen = true;
        Index = index;
        Depth = depth;
        ChannelOffset = channelOffset;
    }

    private void ThrowIfFrozen()
    {
        if (_frozen)
        {
            throw new InvalidOperationException($"The joint '{Name}' belongs to a skeleton and can no longer change.");
        }
    }
}
