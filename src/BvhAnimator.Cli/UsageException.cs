namespace BvhAnimator.Cli;

/// <summary>The command line is wrong: exit code 2, the reason and a pointer to --help.</summary>
internal sealed class UsageException(string message) : Exception(message);
