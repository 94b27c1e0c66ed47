namespace BvhAnimator.Internal;

/// <summary>A joint of the HIERARCHY being read: its '{' has been read and its '}' has not.</summary>
internal sealed class OpenJoint(string kind, string name, int line, bool isEndSite)
{
    /// <summary><c>ROOT</c>, <c>JOINT</c> or <c>End Site</c>, for messages.</summary>
    public string Kind { get; } = kind;

    /// <summary>The name; for an End Site <c>&lt;Parent&gt;_End</c>.</summary>
    public string Name { get; } = name;

    /// <summary>The 1-based line of the keyword.</summary>
    public int Line { get; } = line;

    public bool IsEndSite { get; } = isEndSite;

    public Vector3d? Offset { get; set; }

    public int OffsetLine { get; set; }

    public BvhChannel[]? Channels { get; set; }

    public int ChannelsLine { get; set; }

    /// <summary>The built joint, once its first child has been met or its '}' read.</summary>
    public BvhJoint? Joint { get; private set; }

    public BvhJoint Build() => Joint ??= new BvhJoint(Name, Offset ?? Vector3d.Zero, Channels ?? []);

    public string Describe() => IsEndSite ? $"the End Site of '{Name[..^4]}'" : $"{Kind} '{Name}'";
}
