using System.Text;

namespace BvhAnimator.Internal;

/// <summary>The three name rules that find a joint's mirror partner, in the order <see cref="MirrorPairs.Find"/> tries them.</summary>
internal static class MirrorNames
{
    /// <summary>The characters that bound a side token (<c>L_Wrist</c>, <c>upper_arm.L</c>, <c>Bip01 L Thigh</c>).</summary>
    private const string Separators = "_.:- ";

    /// <summary>The name each rule makes of <paramref name="name"/>, in order; a rule that changes nothing gives the name itself.</summary>
    public static IEnumerable<string> Candidates(string name)
    {
        yield return SwapWords(name);
        yield return SwapTokens(name);
        yield return SwapLeading(name);
    }

    /// <summary>Rule 1: every <c>Left</c> and <c>Right</c>, in any case, swapped, keeping the case (<c>leftEye</c> → <c>rightEye</c>).</summary>
    public static string SwapWords(string name)
    {
        var text = new StringBuilder(name.Length + 4);
        int i = 0;
        while (i < name.Length)
        {
            ReadOnlySpan<char> rest = name.AsSpan(i);
            if (rest.StartsWith("left", StringComparison.OrdinalIgnoreCase))
            {
                text.Append(CasedLike("right", rest[..4]));
                i += 4;
            }
            else if (rest.StartsWith("right", StringComparison.OrdinalIgnoreCase))
            {
                text.Append(CasedLike("left", rest[..5]));
                i += 5;
            }
            else
            {
                text.Append(name[i++]);
            }
        }

        return text.ToString();
    }

    /// <summary>Rule 2: every token <c>L</c>, <c>R</c>, <c>l</c> or <c>r</c> between the start, the end or a separator (<c>_ . : -</c>, space), swapped.</summary>
    public static string SwapTokens(string name)
    {
        char[] chars = name.ToCharArray();
        for (int i = 0; i < chars.Length; i++)
        {
            bool bounded = (i == 0 || Separators.Contains(chars[i - 1], StringComparison.Ordinal))
                && (i == chars.Length - 1 || Separators.Contains(chars[i + 1], StringComparison.Ordinal));
            if (bounded)
            {
                chars[i] = Swap(chars[i]);
            }
        }

        return new string(chars);
    }

    /// <summary>Rule 3: a leading <c>L</c>, <c>R</c>, <c>l</c> or <c>r</c> swapped (<c>LHipJoint</c>, <c>lShldr</c>, <c>lhand</c>).</summary>
    public static string SwapLeading(string name) => name.Length == 0 ? name : Swap(name[0]) + name[1..];

    private static char Swap(char c) => c switch
    {
        'L' => 'R',
        'R' => 'L',
        'l' => 'r',
        'r' => 'l',
        _ => c,
    };

    /// <summary>
    /// <paramref name="word"/> (lower case) in the case of <paramref name="original"/>: its first letter's case, then the rest
    /// upper case if the original's rest is, else lower case (<c>LEFT</c> → <c>RIGHT</c>, <c>Left</c> → <c>Right</c>, <c>left</c> → <c>right</c>).
    /// </summary>
    private static string CasedLike(string word, ReadOnlySpan<char> original)
    {
        bool restUpper = true;
        foreach (char c in original[1..])
        {
            restUpper &= char.IsUpper(c);
        }

        string first = char.IsUpper(original[0]) ? word[..1].ToUpperInvariant() : word[..1];
        string rest = restUpper ? word[1..].ToUpperInvariant() : word[1..];
        return first + rest;
    }
}
