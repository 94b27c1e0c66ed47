using System.Globalization;

namespace BvhAnimator.Benchmarks;

/// <summary>Command-line options.</summary>
internal sealed class Options
{
    public const string Usage = """
        usage: dotnet run -c Release --project src/BvhAnimator.Benchmarks -- [options]
          --source LIST     BVH files whose MOTION lines are repeated, comma-separated (default data/bvh/threejs_pirouette.bvh):
                            the first gets every measurement; each further one (another input shape) its 100,000 frames
                            against the native reference, csv wide on 2 threads and on 1
          --frames LIST     input sizes (default 1000,10000,100000); 1,000 frames (start-up) is always measured
          --runs N          rounds per measurement, the median reported (default 5; 3 for 100,000+ frames; at least 15 for 1,000)
          --work DIR        inputs and outputs (default a folder under the temp folder)
          --report FILE     also write the Markdown report to FILE
          --cli PATH        BvhAnimator.Cli.dll to use instead of building it
          --aot PATH        a Native AOT build of the CLI to use instead of publishing one
          --no-aot          leave the Native AOT build out
          --native PATH     a built native_reference binary instead of building it with rustc
        """;

    public string Source => Sources[0];

    public string[] Sources { get; private set; } = ["data/bvh/threejs_pirouette.bvh"];

    public int[] Frames { get; private set; } = [1000, 10000, 100000];

    public int? Runs { get; private set; }

    public string Work { get; private set; } = Path.Combine(Path.GetTempPath(), "bvhanimator-bench");

    public string? ReportPath { get; private set; }

    public string? Cli { get; private set; }

    public string? Aot { get; private set; }

    public bool NoAot { get; private set; }

    public string? Native { get; private set; }

    public static Options Parse(string[] args)
    {
        Options options = new();
        for (int i = 0; i < args.Length; i++)
        {
            string Value() => i + 1 < args.Length ? args[++i] : throw new ArgumentException($"{args[i]} needs a value");
            switch (args[i])
            {
                case "--source": options.Sources = Value().Split(',', StringSplitOptions.RemoveEmptyEntries | StringSplitOptions.TrimEntries); break;
                case "--frames": options.Frames = [.. Value().Split(',').Select(PositiveInt)]; break;
                case "--runs": options.Runs = PositiveInt(Value()); break;
                case "--work": options.Work = Value(); break;
                case "--report": options.ReportPath = Value(); break;
                case "--cli": options.Cli = Value(); break;
                case "--aot": options.Aot = Value(); break;
                case "--no-aot": options.NoAot = true; break;
                case "--native": options.Native = Value(); break;
                default: throw new ArgumentException($"unknown option '{args[i]}'");
            }
        }

        return options.NoAot && options.Aot is not null ? throw new ArgumentException("--aot and --no-aot exclude each other") : options;
    }

    /// <summary>Rounds for an input of <paramref name="frames"/> frames: at least 15 for the start-up size, whose runs take some 25 ms and whose median needs more of them.</summary>
    public int RunsFor(int frames) => frames <= 1000 ? Math.Max(15, Runs ?? 15) : Runs ?? (frames >= 100_000 ? 3 : 5);

    private static int PositiveInt(string text) =>
        int.TryParse(text.Replace("_", ""), NumberStyles.None, CultureInfo.InvariantCulture, out int n) && n > 0
            ? n : throw new ArgumentException($"'{text}' is not a positive integer");
}
