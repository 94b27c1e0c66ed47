using System.Globalization;

namespace BvhAnimator.Cli;

/// <summary>Parses a command's arguments against <see cref="OptionTable"/>: names, values, ranges, and which command takes what.</summary>
internal static class OptionParser
{
    public static ParsedArgs Parse(string command, IReadOnlyList<string> args)
    {
        var parsed = new ParsedArgs(command);
        var reader = new ArgumentReader(args);
        while (!reader.AtEnd)
        {
            string arg = reader.Next();
            if (arg == "-" || !ArgumentReader.IsOption(arg))
            {
                parsed.Inputs.Add(arg);
                continue;
            }

            OptionSpec spec = Resolve(command, arg);
            if (spec.Kind == OptionKind.Flag)
            {
                reader.RejectInlineValue(arg);
                parsed.Set(spec.Name, true);
                if (spec.Name == "--help")
                {
                    return parsed;
                }

                continue;
            }

            string text = reader.TakeValue(arg);
            parsed.Set(spec.Name, Value(spec, command, arg, text, parsed.Raw(spec.Name)));
        }

        return parsed;
    }

    /// <summary>The option <paramref name="arg"/> names for <paramref name="command"/>, or the usage error saying why it cannot be used.</summary>
    private static OptionSpec Resolve(string command, string arg)
    {
        OptionSpec? spec = OptionTable.Find(arg);
        if (spec is not null && spec.Commands.Contains(command))
        {
            return spec;
        }

        string? closest = Suggest.Closest(arg, OptionTable.For(command).SelectMany(o => o.Names)) ?? Suggest.Renamed(arg, command);
        string hint = closest is null ? "" : $"; did you mean '{closest}'?";
        if (spec is not null)
        {
            throw new UsageException($"'{arg}' is an option of {Suggest.JoinAnd(spec.Commands)}; {command} does not take it{hint}");
        }

        throw new UsageException($"unknown option {BvhText.Quote(arg)}{hint}");
    }

    private static object Value(OptionSpec spec, string command, string option, string text, object? previous) => spec.Kind switch
    {
        OptionKind.Text => text,
        OptionKind.Choice => Choice(spec, command, option, text),
        OptionKind.Int => Int(spec, option, text),
        OptionKind.Number => OptionRanges.Number(option, text, spec.Range),
        OptionKind.Scale => OptionRanges.Scale(option, text),
        OptionKind.Frames => FrameRange.ParseNonEmpty(text),
        OptionKind.Shard => Shard.Parse(option, text),
        OptionKind.Times => Times(option, text, previous as List<double> ?? []),
        _ => throw new InvalidOperationException($"{spec.Kind} takes no value"),
    };

    private static string Choice(OptionSpec spec, string command, string option, string text)
    {
        string[] choices = spec.ChoicesFor(command);
        return choices.FirstOrDefault(c => string.Equals(c, text, StringComparison.OrdinalIgnoreCase))
            ?? throw new UsageException($"{option} takes {Suggest.JoinOr(choices)}, not {BvhText.Quote(text)}");
    }

    private static int Int(OptionSpec spec, string option, string text)
    {
        if (!int.TryParse(text, NumberStyles.AllowLeadingSign, CultureInfo.InvariantCulture, out int value) || !spec.Range.Contains(value))
        {
            throw new UsageException(string.Create(CultureInfo.InvariantCulture, $"{option} takes a whole number from {spec.Range.Min} to {spec.Range.Max}, not {BvhText.Quote(text)}"));
        }

        return value;
    }

    private static List<double> Times(string option, string text, List<double> times)
    {
        foreach (string part in text.Split(',', StringSplitOptions.RemoveEmptyEntries | StringSplitOptions.TrimEntries))
        {
            times.Add(OptionRanges.Finite(option, part));
        }

        return times;
    }
}
