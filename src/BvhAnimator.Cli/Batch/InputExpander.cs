namespace BvhAnimator.Cli;

/// <summary>Turns the inputs given into files: a folder becomes its <c>.bvh</c> files (with <c>-r</c>, its subfolders' too), sorted.</summary>
internal static class InputExpander
{
    public static List<BatchInput> Expand(IReadOnlyList<string> inputs, bool recursive)
    {
        var files = new List<BatchInput>();
        foreach (string input in inputs)
        {
            if (input.Length == 0)
            {
                throw new UsageException("an input file name cannot be an empty string");
            }

            if (input == "-" || !Directory.Exists(input))
            {
                files.Add(new BatchInput(input, Path.GetFileName(input.TrimEnd('/', '\\'))));
                continue;
            }

            var options = new EnumerationOptions { RecurseSubdirectories = recursive, IgnoreInaccessible = true, AttributesToSkip = FileAttributes.None };
            BatchInput[] found = [.. Directory.EnumerateFiles(input, "*", options)
                .Where(f => f.EndsWith(".bvh", StringComparison.OrdinalIgnoreCase))
                .Order(StringComparer.Ordinal)
                .Select(f => new BatchInput(f, Path.GetRelativePath(input, f)))];
            if (found.Length == 0)
            {
                throw new CliErrorException($"{input}: error: the folder holds no .bvh files");
            }

            files.AddRange(found);
        }

        return files;
    }
}
