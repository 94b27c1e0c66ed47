using System.Globalization;
using System.Text;
using System.Text.Json;

namespace BvhAnimator.Cli;

/// <summary><c>bvhanimator info FILE</c>: the hierarchy as a tree (or JSON), frame count, frame time, duration, and notes.</summary>
internal static class InfoCommand
{
    public static string Extension(ParsedArgs args) => args.Choice("--format") == "json" ? ".json" : ".txt";

    /// <summary>--mirror-pairs changes the pairs the JSON lists (the text has none); its syntax is checked before any work.</summary>
    public static void Validate(ParsedArgs args)
    {
        if (args.Has("--mirror-pairs") && args.Choice("--format") != "json")
        {
            throw new UsageException("--mirror-pairs goes with --format json, whose \"mirrorPairs\" it changes");
        }

        OptionValues.MirrorOverrides(args);
    }

    public static void Run(ParsedArgs args, FileJob job)
    {
        BvhData data = CliApp.Load(job.Input, job.Stdin, args.Lenient);
        job.Warn(data.Warnings);
        job.Frames = data.FrameCount;
        byte[] bytes = args.Choice("--format") == "json" ? Json(data, OptionValues.Mirror(args, data.Skeleton)) : Encoding.UTF8.GetBytes(Describe(data));
        using var target = OutputTarget.Open(job.Output, job.Stdout, job.Input);
        target.Stream.Write(bytes);
        target.Commit();
    }

    /// <summary>
    /// <c>{"source", "frames", "frameTime", "joints": [{"name", "parent" (index, -1 for a root), "offset": [x, y, z],
    /// "channels": [names], "endSite"}], "mirrorPairs": [[left, right], ...] (the joints --mirror swaps, by unique name),
    /// "warnings": [texts]}</c>, indented, numbers in the invariant round-trip form.
    /// </summary>
    public static byte[] Json(BvhData data, MirrorPairs mirror)
    {
        var buffer = new MemoryStream();
        using (var json = new Utf8JsonWriter(buffer, new JsonWriterOptions { Indented = true }))
        {
            json.WriteStartObject();
            json.WriteString("source", data.SourceName);
            json.WriteNumber("frames", data.FrameCount);
            json.WriteNumber("frameTime", data.FrameTime);
            json.WriteStartArray("joints");
            foreach (BvhJoint joint in data.Skeleton.Joints)
            {
                json.WriteStartObject();
                json.WriteString("name", joint.UniqueName);
                json.WriteNumber("parent", joint.Parent?.Index ?? -1);
                json.WriteStartArray("offset");
                json.WriteNumberValue(Zero(joint.Offset.X));
                json.WriteNumberValue(Zero(joint.Offset.Y));
                json.WriteNumberValue(Zero(joint.Offset.Z));
                json.WriteEndArray();
                json.WriteStartArray("channels");
                foreach (BvhChannel channel in joint.Channels)
                {
                    json.WriteStringValue(channel.ToBvhName());
                }

                json.WriteEndArray();
                json.WriteBoolean("endSite", joint.IsEndSite);
                json.WriteEndObject();
            }

            json.WriteEndArray();
            json.WriteStartArray("mirrorPairs");
            foreach ((BvhJoint first, BvhJoint second) in mirror.Pairs)
            {
                json.WriteStartArray();
                json.WriteStringValue(first.UniqueName);
                json.WriteStringValue(second.UniqueName);
                json.WriteEndArray();
            }

            json.WriteEndArray();
            json.WriteStartArray("warnings");
            foreach (BvhWarning warning in data.Warnings)
            {
                json.WriteStringValue(warning.ToString());
            }

            json.WriteEndArray();
            json.WriteEndObject();
        }

        buffer.WriteByte((byte)'\n');
        return buffer.ToArray();
    }

    private static double Zero(double value) => value == 0.0 ? 0.0 : value;

    private const int MaxIndentDepth = 32;

    public static string Describe(BvhData data)
    {
        CultureInfo inv = CultureInfo.InvariantCulture;
        var text = new StringBuilder();
        int endSites = data.Skeleton.Joints.Count(j => j.IsEndSite);
        if (data.FrameCount > 0 && !double.IsFinite((data.FrameCount - 1) * data.FrameTime))
        {
            // The last frame's time overflows, as the positions output would report.
            throw new BvhOverflowException(data.SourceName, data.FrameCount - 1, null, "time");
        }

        // The rate is shown where it says something: finite and at least 0.01 fps.
        double rate = 1.0 / data.FrameTime;
        string fps = data.FrameTime > 0.0 && double.IsFinite(rate) && rate >= 0.01 ? string.Create(inv, $" ({rate:0.##} fps)") : "";
        text.Append(inv, $"File:        {BvhText.ForDisplay(data.SourceName)}\n");
        text.Append(inv, $"Frames:      {data.FrameCount}\n");
        text.Append(inv, $"Frame time:  {data.FrameTime:0.#########} s{fps}\n");
        text.Append(double.IsFinite(data.Duration) ? string.Create(inv, $"Duration:    {data.Duration:0.###} s\n") : "Duration:    more than a double holds\n");
        text.Append(inv, $"Joints:      {data.Skeleton.Joints.Count - endSites} + {endSites} End Sites, {data.Skeleton.Roots.Count} root{(data.Skeleton.Roots.Count == 1 ? "" : "s")}\n");
        text.Append(inv, $"Channels:    {data.Skeleton.ChannelCount} per frame\n");
        text.Append('\n');
        foreach (BvhJoint joint in data.Skeleton.Joints)
        {
            // Indent by depth, but keep lines short for absurdly deep chains.
            if (joint.Depth <= MaxIndentDepth)
            {
                text.Append(' ', joint.Depth * 2);
            }
            else
            {
                text.Append(' ', MaxIndentDepth * 2).Append(inv, $"[depth {joint.Depth}] ");
            }

            string kind = joint.IsEndSite ? "End Site" : joint.IsRoot ? "ROOT" : "JOINT";
            text.Append(inv, $"{kind} {BvhText.ForDisplay(joint.UniqueName)}  offset ({Number(joint.Offset.X)}, {Number(joint.Offset.Y)}, {Number(joint.Offset.Z)})");
            if (joint.Channels.Count > 0)
            {
                text.Append("  channels ").AppendJoin(' ', joint.Channels.Select(c => c.ToBvhName()));
            }

            text.Append('\n');
        }

        List<BvhJoint> sensitive = [.. data.Skeleton.Joints.Where(j => j.HasPositionChannels && j.Offset != Vector3d.Zero)];
        if (sensitive.Count > 0)
        {
            string names = string.Join(", ", sensitive.Take(5).Select(j => BvhText.ForDisplay(j.UniqueName))) + (sensitive.Count > 5 ? $", and {sensitive.Count - 5} more" : "");
            text.Append('\n');
            text.Append(inv, $"Note: {sensitive.Count} joint{(sensitive.Count == 1 ? " has" : "s have")} position channels and a non-zero OFFSET ({names}).\n");
            text.Append("      Their positions depend on --translation: 'replace' (the default) uses the channel values in place\n");
            text.Append("      of the OFFSET, 'add' adds them to it, which doubles bones in files that store absolute positions.\n");
        }

        return text.ToString();
    }

    private static string Number(double value) => (value == 0.0 ? 0.0 : value).ToString("R", CultureInfo.InvariantCulture);
}
