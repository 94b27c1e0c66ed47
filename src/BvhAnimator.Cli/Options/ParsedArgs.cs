namespace BvhAnimator.Cli;

/// <summary>A command line parsed against <see cref="OptionTable"/>: the inputs, and each option given, by its long name.</summary>
internal sealed class ParsedArgs(string command)
{
    private readonly Dictionary<string, object> _values = new(StringComparer.Ordinal);

    public string Command { get; } = command;

    public List<string> Inputs { get; } = [];

    public bool Help => Has("--help");

    public bool Has(string name) => _values.ContainsKey(name);

    public void Set(string name, object value) => _values[name] = value;

    public object? Raw(string name) => _values.GetValueOrDefault(name);

    public bool Flag(string name) => Has(name);

    public string? Text(string name) => _values.GetValueOrDefault(name) as string;

    /// <summary>The choice given, else the command's default (null when it has none).</summary>
    public string? Choice(string name) => Text(name) ?? OptionTable.Get(name).DefaultFor(Command);

    public int Int(string name) => _values.TryGetValue(name, out object? v) ? (int)v : int.Parse(OptionTable.Get(name).DefaultFor(Command) ?? "0", System.Globalization.CultureInfo.InvariantCulture);

    public int? IntOrNull(string name) => _values.TryGetValue(name, out object? v) ? (int)v : null;

    public double? Number(string name) => _values.TryGetValue(name, out object? v) ? (double)v : null;

    public FrameRange Frames => _values.TryGetValue("--frames", out object? v) ? (FrameRange)v : FrameRange.All;

    public Shard? Shard => _values.TryGetValue("--shard", out object? v) ? (Shard)v : null;

    public List<double> Times => _values.TryGetValue("--time", out object? v) ? (List<double>)v : [];

    public string? Output => Text("--output");

    public bool Quiet => Has("--quiet");

    public bool Lenient => Has("--lenient");
}
