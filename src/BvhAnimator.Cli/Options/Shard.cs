using System.Globalization;
using System.Text;

namespace BvhAnimator.Cli;

/// <summary>
/// <c>--shard K/N</c>, K from 1 to N: the inputs whose stable hash (FNV-1a, 64 bits, of the path below
/// the folder given, '/'-separated; a file given directly by its name) is K-1 modulo N. The N shards
/// partition the inputs, whatever the order of the command line.
/// </summary>
internal readonly record struct Shard(int Index, int Count)
{
    public const int MaxCount = 1_000_000;

    public static Shard Parse(string option, string text)
    {
        int slash = text.IndexOf('/', StringComparison.Ordinal);
        if (slash > 0
            && int.TryParse(text.AsSpan(0, slash), NumberStyles.None, CultureInfo.InvariantCulture, out int k)
            && int.TryParse(text.AsSpan(slash + 1), NumberStyles.None, CultureInfo.InvariantCulture, out int n)
            && n >= 1 && n <= MaxCount && k >= 1 && k <= n)
        {
            return new Shard(k, n);
        }

        throw new UsageException(string.Create(CultureInfo.InvariantCulture, $"{option} takes K/N, 1 <= K <= N <= {MaxCount} (shard K of N), not {BvhText.Quote(text)}"));
    }

    /// <summary>Whether the input at <paramref name="relativePath"/> belongs to this shard.</summary>
    public bool Contains(string relativePath) => (int)(Hash(relativePath.Replace('\\', '/')) % (ulong)Count) == Index - 1;

    private static ulong Hash(string text)
    {
        ulong hash = 14695981039346656037UL;
        foreach (byte b in Encoding.UTF8.GetBytes(text))
        {
            hash = (hash ^ b) * 1099511628211UL;
        }

        return hash;
    }
}
