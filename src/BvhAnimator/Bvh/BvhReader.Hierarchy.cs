using System.Text;
using BvhAnimator.Internal;

namespace BvhAnimator;

/// <content>Reading the HIERARCHY: the joint tree, OFFSET and CHANNELS lines.</content>
public sealed partial class BvhReader
{
    private void ReadHeader()
    {
        ExpectKeyword("HIERARCHY", "the file to start with HIERARCHY");
        var roots = new List<BvhJoint>();
        while (true)
        {
            int c = _tokens.SkipWhitespace();
            if (c < 0)
            {
                _tokens.Fail(_tokens.Position(), roots.Count == 0 ? "expected ROOT, found the end of the file" : "expected ROOT or MOTION, found the end of the file");
            }

            ReadOnlySpan<byte> token = _tokens.ReadToken();
            if (Is(token, "ROOT"))
            {
                roots.Add(ReadJointTree());
            }
            else if (Is(token, "MOTION") && roots.Count > 0)
            {
                break;
            }
            else
            {
                _tokens.Fail(_tokens.TokenPosition(), $"expected {(roots.Count == 0 ? "ROOT" : "ROOT or MOTION")}, found {BvhTokenizer.Describe(token)}{Utf16Hint()}");
            }
        }

        Skeleton = new BvhSkeleton(roots);
        WarnAboutRenamedNodes();
        ReadMotionHeader();
    }

    /// <summary>Warns about each node whose output name is not its name, because an earlier node has that name.</summary>
    private void WarnAboutRenamedNodes()
    {
        // Nodes start in HIERARCHY order, so the i-th position recorded is that of Joints[i].
        foreach (BvhJoint joint in Skeleton.Joints)
        {
            if (!ReferenceEquals(joint.UniqueName, joint.Name))
            {
                int firstLine = _nodePositions[Skeleton.FindJoint(joint.Name)!.Index].Line;
                Warn(
                    _nodePositions[joint.Index],
                    $"the {(joint.IsEndSite ? "End Site" : "joint")} name '{joint.Name}' is used again (first on line {firstLine}); FindJoint returns the first, outputs call this one '{joint.UniqueName}'");
            }
        }
    }

    /// <summary>Reads one ROOT (its keyword has been read) and everything under it, with an explicit stack.</summary>
    private BvhJoint ReadJointTree()
    {
        // Each stack entry is an open joint waiting for its '}'.
        var open = new Stack<OpenJoint>();
        open.Push(ReadJointStart("ROOT"));
        while (true)
        {
            OpenJoint current = open.Peek();
            int c = _tokens.SkipWhitespace();
            if (c < 0)
            {
                _tokens.Fail(_tokens.Position(), $"the file ends inside {current.Describe()} (opened on line {current.Line}); expected '}}'");
            }

            ReadOnlySpan<byte> token = _tokens.ReadToken();
            if (Is(token, "OFFSET"))
            {
                ReadOffsetOf(current);
            }
            else if (Is(token, "CHANNELS"))
            {
                ReadChannelsOf(current);
            }
            else if (Is(token, "JOINT") || Is(token, "End"))
            {
                open.Push(OpenChild(current, token));
            }
            else if (token.Length == 1 && token[0] == '}')
            {
                BvhJoint? root = Close(open);
                if (root is not null)
                {
                    return root;
                }
            }
            else if (Is(token, "MOTION") || Is(token, "ROOT"))
            {
                _tokens.Fail(
                    _tokens.TokenPosition(),
                    $"expected '}}' to close {current.Describe()} (opened on line {current.Line}) before {Encoding.ASCII.GetString(token).ToUpperInvariant()}");
            }
            else
            {
                string expected = current.IsEndSite ? "OFFSET or '}'" : "OFFSET, CHANNELS, JOINT, End Site or '}'";
                _tokens.Fail(_tokens.TokenPosition(), $"expected {expected} in {current.Describe()}, found {BvhTokenizer.Describe(token)}");
            }
        }
    }

    /// <summary>The OFFSET keyword of <paramref name="current"/> has been read: reads its numbers.</summary>
    private void ReadOffsetOf(OpenJoint current)
    {
        if (current.Offset is not null)
        {
            _tokens.Fail(_tokens.TokenPosition(), $"{current.Describe()} has a second OFFSET (the first is on line {current.OffsetLine})");
        }

        current.OffsetLine = _tokens.Line;
        current.Offset = ReadOffset();
    }

    /// <summary>The CHANNELS keyword of <paramref name="current"/> has been read: reads the count and names.</summary>
    private void ReadChannelsOf(OpenJoint current)
    {
        if (current.IsEndSite)
        {
            _tokens.Fail(_tokens.TokenPosition(), "an End Site has no channels; expected OFFSET or '}'");
        }

        if (current.Joint is not null)
        {
            _tokens.Fail(_tokens.TokenPosition(), $"the CHANNELS of {current.Describe()} must come before its children");
        }

        if (current.Channels is not null)
        {
            _tokens.Fail(_tokens.TokenPosition(), $"{current.Describe()} has a second CHANNELS line (the first is on line {current.ChannelsLine})");
        }

        current.ChannelsLine = _tokens.Line;
        current.Channels = ReadChannels();
    }

    /// <summary>A JOINT or End keyword (<paramref name="keyword"/>) inside <paramref name="current"/>: builds the parent and opens the child.</summary>
    private OpenJoint OpenChild(OpenJoint current, ReadOnlySpan<byte> keyword)
    {
        if (current.IsEndSite)
        {
            _tokens.Fail(_tokens.TokenPosition(), $"an End Site has no children; expected OFFSET or '}}', found {BvhTokenizer.Describe(keyword)}");
        }

        if (current.Offset is null)
        {
            _tokens.Fail(_tokens.TokenPosition(), $"{current.Describe()} needs its OFFSET before its children");
        }

        current.Build();
        return Is(keyword, "JOINT") ? ReadJointStart("JOINT") : ReadEndSiteStart(current);
    }

    /// <summary>A '}': closes the innermost open joint and links it to its parent.</summary>
    /// <returns>The root when the '}' closes it; otherwise <see langword="null"/>.</returns>
    private BvhJoint? Close(Stack<OpenJoint> open)
    {
        OpenJoint current = open.Pop();
        if (current.Offset is null)
        {
            _tokens.Fail(_tokens.TokenPosition(), $"{current.Describe()} has no OFFSET; expected OFFSET before '}}'");
        }

        if (current.IsEndSite)
        {
            open.Peek().Joint!.AddEndSite(current.Offset!.Value);
            return null;
        }

        if (open.Count > 0)
        {
            open.Peek().Joint!.AddChild(current.Build());
            return null;
        }

        return current.Build();
    }

    private OpenJoint ReadJointStart(string keyword)
    {
        (int Line, int Column) keywordEnd = _tokens.Position();
        ReadOnlySpan<byte> nameBytes = _tokens.ReadRestOfLine();
        bool braceOnNameLine = false;
        if (nameBytes.Length > 0 && nameBytes[^1] == '{')
        {
            braceOnNameLine = true;
            nameBytes = nameBytes[..^1].TrimEnd(" \t"u8);
        }

        if (nameBytes.Length == 0)
        {
            _tokens.Fail(keywordEnd, $"{keyword} needs a name on the same line");
        }

        string name = Encoding.UTF8.GetString(nameBytes);
        if (name.Contains('\uFFFD', StringComparison.Ordinal) || name.Contains('\0', StringComparison.Ordinal))
        {
            _tokens.Fail(_tokens.TokenPosition(), $"the {keyword} name {BvhTokenizer.Describe(nameBytes)} is not valid UTF-8 text");
        }

        if (string.IsNullOrWhiteSpace(name))
        {
            _tokens.Fail(_tokens.TokenPosition(), $"{keyword} needs a name, found only white space");
        }

        string? problem = BvhText.NameProblem(name);
        if (problem is not null)
        {
            _tokens.Fail(_tokens.TokenPosition(), $"the {keyword} name '{name}' {problem}");
        }

        _nodePositions.Add(_tokens.TokenPosition());
        var joint = new OpenJoint(keyword == "ROOT" ? "ROOT" : "JOINT", name, _tokens.Line, isEndSite: false);
        if (!braceOnNameLine)
        {
            ExpectOpenBrace(joint);
        }

        return joint;
    }

    private OpenJoint ReadEndSiteStart(OpenJoint parent)
    {
        (int Line, int Column) at = _tokens.TokenPosition();
        if (_tokens.AtLineEnd())
        {
            _tokens.Fail(_tokens.Position(), "expected 'Site' after 'End'");
        }

        ReadOnlySpan<byte> site = _tokens.ReadToken();
        bool braceJoined = false;
        if (site.Length == 5 && site[4] == '{')
        {
            site = site[..4];
            braceJoined = true;
        }

        if (!Is(site, "Site"))
        {
            _tokens.Fail(_tokens.TokenPosition(), $"expected 'Site' after 'End', found {BvhTokenizer.Describe(site)}");
        }

        _nodePositions.Add(at);
        var endSite = new OpenJoint("End Site", parent.Name + "_End", at.Line, isEndSite: true);
        if (!braceJoined)
        {
            ExpectOpenBrace(endSite);
        }

        return endSite;
    }

    private void ExpectOpenBrace(OpenJoint joint)
    {
        int c = _tokens.SkipWhitespace();
        if (c < 0)
        {
            _tokens.Fail(_tokens.Position(), $"expected '{{' after {joint.Describe()}, found the end of the file");
        }

        ReadOnlySpan<byte> token = _tokens.ReadToken();
        if (token.Length != 1 || token[0] != '{')
        {
            _tokens.Fail(_tokens.TokenPosition(), $"expected '{{' after {joint.Describe()}, found {BvhTokenizer.Describe(token)}");
        }
    }

    private Vector3d ReadOffset()
    {
        Span<double> xyz = stackalloc double[3];
        for (int i = 0; i < 3; i++)
        {
            if (_tokens.AtLineEnd())
            {
                _tokens.Fail(_tokens.Position(), $"OFFSET needs 3 numbers on its line, found {i}");
            }

            ReadOnlySpan<byte> token = _tokens.ReadToken();
            if (!BvhNumber.TryParse(token, out xyz[i]) || !double.IsFinite(xyz[i]))
            {
                NotANumber(token, $"the OFFSET's {"XYZ"[i]}", salvageable: false);
            }
        }

        if (!_tokens.AtLineEnd())
        {
            ReadOnlySpan<byte> extra = _tokens.ReadToken();
            _tokens.Fail(_tokens.TokenPosition(), $"OFFSET takes 3 numbers; found a fourth value {BvhTokenizer.Describe(extra)}");
        }

        return new Vector3d(xyz[0], xyz[1], xyz[2]);
    }

    private BvhChannel[] ReadChannels()
    {
        if (_tokens.AtLineEnd())
        {
            _tokens.Fail(_tokens.Position(), "CHANNELS needs a channel count");
        }

        ReadOnlySpan<byte> countToken = _tokens.ReadToken();
        (int Line, int Column) countAt = _tokens.TokenPosition();
        if (!TryParseCount(countToken, out long count))
        {
            _tokens.Fail(countAt, $"expected the number of channels (0 to {MaxChannelsPerJoint}), found {BvhTokenizer.Describe(countToken)}");
        }

        if (count > MaxChannelsPerJoint)
        {
            _tokens.Fail(countAt, $"a joint has at most {MaxChannelsPerJoint} channels, but CHANNELS declares {Encoding.ASCII.GetString(countToken)}");
        }

        var channels = new List<BvhChannel>(MaxChannelsPerJoint);
        int seen = 0;
        while (!_tokens.AtLineEnd())
        {
            ReadOnlySpan<byte> name = _tokens.ReadToken();
            if (channels.Count == MaxChannelsPerJoint)
            {
                _tokens.Fail(_tokens.TokenPosition(), $"CHANNELS declares {count} channels but lists more; found {BvhTokenizer.Describe(name)}");
            }

            if (!BvhChannelExtensions.TryParse(name, out BvhChannel channel))
            {
                _tokens.Fail(
                    _tokens.TokenPosition(),
                    $"unknown channel {BvhTokenizer.Describe(name)}; expected Xposition, Yposition, Zposition, Xrotation, Yrotation or Zrotation");
            }

            if ((seen & (1 << (int)channel)) != 0)
            {
                _tokens.Fail(_tokens.TokenPosition(), $"the channel {channel.ToBvhName()} is listed twice");
            }

            seen |= 1 << (int)channel;
            channels.Add(channel);
        }

        if (channels.Count != count)
        {
            _tokens.Fail(countAt, $"CHANNELS declares {count} channel{(count == 1 ? "" : "s")} but lists {channels.Count}");
        }

        return [.. channels];
    }

    private void ExpectKeyword(string keyword, string what)
    {
        int c = _tokens.SkipWhitespace();
        if (c < 0)
        {
            _tokens.Fail(_tokens.Position(), $"expected {what}, found {(_tokens.Line == 1 ? "an empty file" : "only blank lines")}");
        }

        ReadOnlySpan<byte> token = _tokens.ReadToken();
        if (!Is(token, keyword))
        {
            _tokens.Fail(_tokens.TokenPosition(), $"expected {what}, found {BvhTokenizer.Describe(token)}{Utf16Hint()}");
        }
    }
}
