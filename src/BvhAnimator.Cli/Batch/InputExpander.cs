namespace BvhAnimator.Cli;

/// <summary>
/// Turns the inputs given into files: a folder becomes its <c>.bvh</c> files (with <c>-r</c>, its subfolders'
/// too), walked as <see cref="FolderWalk"/> says, with what it skipped or could not read.
/// </summary>
internal static class InputExpander
{
    /// <param name="inputs">The inputs as given.</param>
    /// <param name="recursive">Whether to walk subfolders (<c>-r</c>).</param>
    /// <param name="output">The <c>-o</c> folder, or null: it may not be an input folder, and is not walked.</param>
    public static InputWalk Expand(IReadOnlyList<string> inputs, bool recursive, string? output)
    {
        var walk = new InputWalk();
        FolderId? outputId = output is null or "-" ? null : FolderId.Of(output);
        foreach (string input in inputs)
        {
            if (input.Length == 0)
            {
                throw new UsageException("an input file name cannot be an empty string");
            }

            if (input == "-" || !Directory.Exists(input) || FolderId.Of(input) is not FolderId id)
            {
                walk.Files.Add(new BatchInput(input, Path.GetFileName(input.TrimEnd('/', '\\'))));
                continue;
            }

            if (outputId is FolderId o && o.Equals(id))
            {
                throw new UsageException($"-o '{output}' is the input folder '{input}': a run never reads its own outputs; write them to another folder");
            }

            int files = walk.Files.Count, findings = walk.Findings.Count;
            FolderWalk.Walk(walk, input, id, recursive, outputId);
            if (walk.Files.Count == files && !walk.Findings.Skip(findings).Any(f => f.IsError))
            {
                throw new CliErrorException($"{input}: error: the folder holds no .bvh files" + Skipped(walk.Findings[findings..]));
            }
        }

        return walk;
    }

    private static string Skipped(List<WalkFinding> skipped) =>
        skipped.Count == 0
            ? ""
            : $" to read: '{skipped[0].Path}' {skipped[0].Text[(skipped[0].Path.Length + ": warning: ".Length)..]}{(skipped.Count > 1 ? $", and {skipped.Count - 1} more" : "")}";
}
