using BvhAnimator.IO;

namespace BvhAnimator.Internal;

/// <summary>
/// The process's live temporary output files: each is recorded while it exists, so that
/// <see cref="TemporaryOutputFiles.Abandon"/> can delete them all when the host ends the process.
/// </summary>
/// <remarks>
/// The library registers no signal handler and changes no signal disposition: a host decides what a
/// signal does. Writers remove their own temporary files on every failure and on disposal; a host that
/// wants them gone on a signal too calls <see cref="TemporaryOutputFiles.Abandon"/> from its handler.
/// </remarks>
internal static class TemporaryFiles
{
    private static readonly object s_lock = new(); // not System.Threading.Lock: the library also targets .NET 8
    private static readonly HashSet<string> s_live = new(StringComparer.Ordinal);
    private static bool s_abandoned;

    /// <summary>Records <paramref name="path"/> as live; false once the host has abandoned every output (create nothing then).</summary>
    public static bool TryAdd(string path)
    {
        lock (s_lock)
        {
            if (s_abandoned)
            {
                return false;
            }

            s_live.Add(path);
            return true;
        }
    }

    /// <summary>
    /// Runs <paramref name="commit"/> (the rename that makes the file final) and forgets <paramref name="path"/>,
    /// unless the host has abandoned every output: then the file is already gone and nothing is renamed.
    /// </summary>
    public static bool TryCommit(string path, Action commit)
    {
        lock (s_lock)
        {
            if (s_abandoned)
            {
                return false;
            }

            commit();
            s_live.Remove(path);
            return true;
        }
    }

    /// <summary>Deletes <paramref name="path"/> (best effort) and forgets it.</summary>
    public static void Delete(string path)
    {
        lock (s_lock)
        {
            TryDelete(path);
            s_live.Remove(path);
        }
    }

    /// <summary>Deletes every live temporary file and refuses any new one or any commit from now on.</summary>
    /// <returns>The number of files that were live.</returns>
    public static int Abandon()
    {
        lock (s_lock)
        {
            s_abandoned = true;
            int count = s_live.Count;
            foreach (string path in s_live)
            {
                TryDelete(path);
            }

            s_live.Clear();
            return count;
        }
    }

    private static void TryDelete(string path)
    {
        try
        {
            File.Delete(path);
        }
        catch (IOException)
        {
            // Best effort: nothing else can be done about a file that cannot be deleted.
        }
        catch (UnauthorizedAccessException)
        {
            // As above.
        }
    }
}
