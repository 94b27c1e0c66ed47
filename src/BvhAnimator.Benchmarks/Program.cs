using System.Globalization;
using BvhAnimator;
using BvhAnimator.Benchmarks;

if (args.Length == 1 && args[0] == "--empty")
{
    return 0; // the start-up baseline: an empty console app
}

CultureInfo.DefaultThreadCurrentCulture = CultureInfo.CurrentCulture = CultureInfo.InvariantCulture;
if (args.Contains("--help") || args.Contains("-h"))
{
    Console.WriteLine(Options.Usage);
    return 0;
}

try
{
    return new Benchmark(Options.Parse(args)).Run();
}
catch (ArgumentException e)
{
    Console.Error.WriteLine($"usage error: {e.Message}\n{Options.Usage}");
    return 2;
}
catch (Exception e) when (e is IOException or InvalidDataException or InvalidOperationException or BvhFormatException)
{
    Console.Error.WriteLine($"error: {e.Message}");
    return 1;
}
