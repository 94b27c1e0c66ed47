namespace BvhAnimator.Benchmarks;

/// <summary>A program to run as a child process; <see cref="Output"/> (a file or a folder) is deleted before every run.</summary>
internal sealed record Command(string FileName, IReadOnlyList<string> Arguments, string? Output)
{
    /// <summary>Bytes written to <see cref="Output"/>: the file, or every file in the folder; null when there is none.</summary>
    public long? OutputBytes()
    {
        if (Output is null)
        {
            return null;
        }

        if (Directory.Exists(Output))
        {
            return new DirectoryInfo(Output).EnumerateFiles("*", SearchOption.AllDirectories).Sum(f => f.Length);
        }

        return File.Exists(Output) ? new FileInfo(Output).Length : null;
    }

    /// <summary>Removes <see cref="Output"/>, so that no run pays for deleting the previous run's output.</summary>
    public void DeleteOutput()
    {
        if (Output is null)
        {
            return;
        }

        if (Directory.Exists(Output))
        {
            Directory.Delete(Output, recursive: true);
        }
        else
        {
            File.Delete(Output);
        }
    }
}
