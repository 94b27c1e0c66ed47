using System.Globalization;

namespace BvhAnimator.Cli;

/// <summary>Walks a command line: options with values (<c>--name value</c> or <c>--name=value</c>) and positional arguments.</summary>
/// <remarks>
/// <c>--</c> ends the options: every later argument is an input, and one that starts with <c>-</c> (other than
/// <c>-</c>, standard input) comes back as <c>./-name</c>, the same file, so no command can take it for an option.
/// </remarks>
internal sealed class ArgumentReader(IReadOnlyList<string> args)
{
    private int _index;
    private string? _inlineValue;
    private bool _optionsEnded;

    public bool AtEnd
    {
        get
        {
            SkipEndOfOptions();
            return _index >= args.Count;
        }
    }

    /// <summary>Reads the next argument; an option's inline <c>=value</c> is kept for <see cref="TakeValue"/>.</summary>
    public string Next()
    {
        SkipEndOfOptions();
        string arg = args[_index++];
        _inlineValue = null;
        if (_optionsEnded)
        {
            return arg.Length > 1 && arg[0] == '-' ? "./" + arg : arg;
        }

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
            throw new UsageException($"{option} takes a whole number from {min} to {max}, not {BvhText.Quote(text)}");
        }

        return value;
    }

    private void SkipEndOfOptions()
    {
        if (!_optionsEnded && _index < args.Count && args[_index] == "--")
        {
            _optionsEnded = true;
            _index++;
        }
    }

    public static bool IsOption(string arg) => arg.Length > 1 && arg[0] == '-' && !IsNumber(arg);

    private static bool IsNumber(string arg) => double.TryParse(arg, NumberStyles.Float, CultureInfo.InvariantCulture, out _);
}
