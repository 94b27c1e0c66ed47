using System.Globalization;

namespace BvhAnimator.Cli;

/// <summary>Walks a command line: options with values (<c>--name value</c> or <c>--name=value</c>) and positional arguments.</summary>
internal sealed class ArgumentReader(IReadOnlyList<string> args)
{
    private int _index;
    private string? _inlineValue;

    public bool AtEnd => _index >= args.Count;

    /// <summary>Reads the next argument; an option's inline <c>=value</c> is kept for <see cref="TakeValue"/>.</summary>
    public string Next()
    {
        string arg = args[_index++];
        _inlineValue = null;
        if (arg.StartsWith("--", StringComparison.Ordinal) && arg.IndexOf('=', StringComparison.Ordinal) is int eq and > 2)
        {
            _inlineValue = arg[(eq + 1)..];
            return arg[..eq];
        }

        return arg;
    }

    public string TakeValue(string option)
    {
        if (_inlineValue is not null)
        {
            string value = _inlineValue;
            _inlineValue = null;
            return value;
        }

        if (_index >= args.Count)
        {
            throw new UsageException($"{option} needs a value");
        }

        return args[_index++];
    }

    public void RejectInlineValue(string option)
    {
        if (_inlineValue is not null)
        {
            throw new UsageException($"{option} takes no value");
        }
    }

    public int TakeInt(string option, int min, int max)
    {
        string text = TakeValue(option);
        if (!int.TryParse(text, NumberStyles.AllowLeadingSign, CultureInfo.InvariantCulture, out int value) || value < min || value > max)
        {
            throw new UsageException($"{option} takes a whole number from {min} to {max}, not '{text}'");
        }

        return value;
    }

    public static bool IsOption(string arg) => arg.Length > 1 && arg[0] == '-' && !IsNumber(arg);

    private static bool IsNumber(string arg) => double.TryParse(arg, NumberStyles.Float, CultureInfo.InvariantCulture, out _);
}
