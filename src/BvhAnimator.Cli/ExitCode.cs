namespace BvhAnimator.Cli;

/// <summary>The program's exit status: the process exits with the number.</summary>
internal enum ExitCode
{
    /// <summary>Every input was done.</summary>
    Success = 0,

    /// <summary>Bad input or an unusable file: one line on stderr per failure.</summary>
    BadInput = 1,

    /// <summary>Bad usage: the error and a pointer to --help on stderr, before any work.</summary>
    BadUsage = 2,
}
