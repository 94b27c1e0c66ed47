namespace BvhAnimator.Cli;

/// <summary>What an option means to one command where it differs from the option's own declaration (for example the formats of render).</summary>
internal sealed record OptionVariant(string[] Choices, string? Default, string Help);
