using BvhAnimator.Rotations;

namespace BvhAnimator.Cli;

/// <summary><c>bvhanimator matrices FILE [options]</c>: every node's world 4x4 matrix per frame.</summary>
internal static class MatricesCommand
{
    public static void Run(ParsedArgs args, FileJob job) => StreamedExport.Run(args, job, source =>
    {
        NodeSelection? nodes = OptionValues.Nodes(args, source.Skeleton);
        MatrixFormat format = args.Choice("--format") == "json" ? MatrixFormat.Json : MatrixFormat.Csv;
        var options = new WorldMatrixWriteOptions { Format = format, Precision = args.Int("--precision"), Nodes = nodes, TranslationMode = OptionValues.Translation(args) };
        return output => new WorldMatrixFrameSink(output, options);
    }, job.Threads);
}
