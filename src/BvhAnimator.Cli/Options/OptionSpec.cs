using System.Globalization;

namespace BvhAnimator.Cli;

/// <summary>One command-line option: its names, value, range, default, the commands that take it and its help line.</summary>
/// <param name="Name">The long name, <c>--name</c>: the key its value is stored under.</param>
/// <param name="Short">The one-letter alias, <c>-x</c>, or null.</param>
/// <param name="Kind">How the value is parsed.</param>
/// <param name="Value">The value's placeholder in help (empty for a switch).</param>
/// <param name="Help">One line of help.</param>
/// <param name="Commands">The commands that take it.</param>
internal sealed record OptionSpec(string Name, string? Short, OptionKind Kind, string Value, string Help, string[] Commands)
{
    /// <summary>The words a <see cref="OptionKind.Choice"/> takes.</summary>
    public string[] Choices { get; init; } = [];

    /// <summary>The default, as shown in help; null when there is none (or it depends on other options).</summary>
    public string? Default { get; init; }

    /// <summary>The values of an <see cref="OptionKind.Int"/> or <see cref="OptionKind.Number"/>.</summary>
    public NumberRange Range { get; init; }

    /// <summary>Per-command choices, default and help, where they differ.</summary>
    public IReadOnlyDictionary<string, OptionVariant> Variants { get; init; } = new Dictionary<string, OptionVariant>(StringComparer.Ordinal);

    /// <summary>Every name: the long one and the alias.</summary>
    public IEnumerable<string> Names => Short is null ? [Name] : [Short, Name];

    public bool TakesValue => Kind != OptionKind.Flag;

    public string[] ChoicesFor(string command) => Variants.TryGetValue(command, out OptionVariant? v) ? v.Choices : Choices;

    public string? DefaultFor(string command) => Variants.TryGetValue(command, out OptionVariant? v) ? v.Default : Default;

    public string HelpFor(string command) => Variants.TryGetValue(command, out OptionVariant? v) ? v.Help : Help;

    /// <summary>The value's placeholder for a command: its choices joined with '|', or <see cref="Value"/>.</summary>
    public string ValueFor(string command) => Kind == OptionKind.Choice ? string.Join('|', ChoicesFor(command)) : Value;

    /// <summary>The option as help shows it: <c>-f, --format text|csv|json</c>.</summary>
    public string Synopsis(string command)
    {
        string names = Short is null ? $"    {Name}" : $"{Short}, {Name}";
        string value = ValueFor(command);
        return value.Length == 0 ? names : $"{names} {value}";
    }

    /// <summary>The range of a numeric option in words, or null.</summary>
    public string? RangeText => Kind switch
    {
        OptionKind.Int when Range.Min <= int.MinValue => "any whole number",
        OptionKind.Int => string.Create(CultureInfo.InvariantCulture, $"whole number, {Bound(Range.Min)} to {Bound(Range.Max)}"),
        OptionKind.Number => string.Create(CultureInfo.InvariantCulture, $"{Bound(Range.Min)} to {Bound(Range.Max)}"),
        OptionKind.Scale => string.Create(CultureInfo.InvariantCulture, $"size {OptionRanges.ScaleSize.Min:0.##########} to {OptionRanges.ScaleSize.Max:0.##########}, either sign"),
        OptionKind.Times => "finite numbers",
        _ => null,
    };

    private static string Bound(double value) => value.ToString("0.##########", CultureInfo.InvariantCulture);
}
