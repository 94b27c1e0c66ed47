using BvhAnimator.Cli;

using Stream stdin = Console.OpenStandardInput();
using Stream stdout = Console.OpenStandardOutput();
return CliApp.Run(args, stdin, stdout, Console.Error);
