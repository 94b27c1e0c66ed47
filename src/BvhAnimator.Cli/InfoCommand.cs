using System.Globalization;
using System.Text;

namespace BvhAnimator.Cli;

/// <summary><c>bvhanimator info FILE</c>: the hierarchy as a tree, frame count, frame time, duration, and notes.</summary>
internal static class InfoCommand
{
    public static int Run(string[] args, Stream stdin, Stream stdout, TextWriter stderr)
    {
        var reader = new ArgumentReader(args);
        string? input = null;
        bool lenient = false;
        while (!reader.AtEnd)
        {
            string arg = reader.Next();
            if (arg is "-h" or "--help")
            {
                stdout.Write(Encoding.UTF8.GetBytes(HelpText.Info));
                return CliApp.Success;
            }

            if (arg == "--lenient")
            {
                reader.RejectInlineValue(arg);
                lenient = true;
                continue;
            }

            if (arg != "-" && ArgumentReader.IsOption(arg))
            {
                throw Suggest.UnknownOption(arg, ["--lenient", "--help", "-h"]);
            }

            if (input is not null)
            {
                throw new UsageException($"info takes one file, but '{input}' and '{arg}' were given");
            }

            input = arg;
        }

        if (input is null)
        {
            throw new UsageException("info needs an input file");
        }

        BvhData data = CliApp.Load(input, stdin, lenient);
        CliApp.WriteWarnings(data.Warnings, stderr);
        stdout.Write(Encoding.UTF8.GetBytes(Describe(data)));
        stdout.Flush();
        return CliApp.Success;
    }

    private const int MaxIndentDepth = 32;

    public static string Describe(BvhData data)
    {
        CultureInfo inv = CultureInfo.InvariantCulture;
        var text = new StringBuilder();
        int endSites = data.Joints.Count(j => j.IsEndSite);
        if (data.FrameCount > 0 && !double.IsFinite((data.FrameCount - 1) * data.FrameTime))
        {
            // The last frame's time overflows, as the positions output would report.
            throw new BvhOverflowException(data.SourceName, data.FrameCount - 1, null, "time");
        }

        // The rate is shown where it says something: finite and at least 0.01 fps.
        double rate = 1.0 / data.FrameTime;
        string fps = data.FrameTime > 0.0 && double.IsFinite(rate) && rate >= 0.01 ? string.Create(inv, $" ({rate:0.##} fps)") : "";
        text.Append(inv, $"File:        {BvhText.EscapeControls(data.SourceName)}\n");
        text.Append(inv, $"Frames:      {data.FrameCount}\n");
        text.Append(inv, $"Frame time:  {data.FrameTime:0.#########} s{fps}\n");
        text.Append(double.IsFinite(data.Duration) ? string.Create(inv, $"Duration:    {data.Duration:0.###} s\n") : "Duration:    more than a double holds\n");
        text.Append(inv, $"Joints:      {data.Joints.Count - endSites} + {endSites} End Sites, {data.Roots.Count} root{(data.Roots.Count == 1 ? "" : "s")}\n");
        text.Append(inv, $"Channels:    {data.ChannelCount} per frame\n");
        text.Append('\n');
        foreach (BvhJoint joint in data.Joints)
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
            text.Append(inv, $"{kind} {BvhText.EscapeControls(joint.UniqueName)}  offset ({Number(joint.Offset.X)}, {Number(joint.Offset.Y)}, {Number(joint.Offset.Z)})");
            if (joint.Channels.Count > 0)
            {
                text.Append("  channels ").AppendJoin(' ', joint.Channels.Select(c => c.ToBvhName()));
            }

            text.Append('\n');
        }

        List<BvhJoint> sensitive = [.. data.Joints.Where(j => j.HasPositionChannels && j.Offset != Vector3d.Zero)];
        if (sensitive.Count > 0)
        {
            string names = string.Join(", ", sensitive.Take(5).Select(j => BvhText.EscapeControls(j.UniqueName))) + (sensitive.Count > 5 ? $", and {sensitive.Count - 5} more" : "");
            text.Append('\n');
            text.Append(inv, $"Note: {sensitive.Count} joint{(sensitive.Count == 1 ? " has" : "s have")} position channels and a non-zero OFFSET ({names}).\n");
            text.Append("      Their positions depend on --translation: 'replace' (the default) uses the channel values in place\n");
            text.Append("      of the OFFSET, 'add' adds them to it, which doubles bones in files that store absolute positions.\n");
        }

        return text.ToString();
    }

    private static string Number(double value) => (value == 0.0 ? 0.0 : value).ToString("R", CultureInfo.InvariantCulture);
}
