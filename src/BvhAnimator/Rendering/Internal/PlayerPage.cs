using System.Text;

namespace BvhAnimator.Internal;

/// <summary>
/// The HTML player's page: <c>Rendering/Assets/player.html</c> with <c>player.css</c> and <c>player.js</c>
/// inlined, read once from the assembly's resources and cut at its placeholders.
/// </summary>
/// <remarks>
/// <c>player.html</c> holds <c>{{style}}</c> and <c>{{script}}</c>, filled here once, and the placeholders
/// <see cref="Slot"/> names, filled for each page. Any other <c>{{name}}</c> is an error, as is a style or
/// script that would end its element early.
/// </remarks>
internal sealed class PlayerPage
{
    /// <summary>The prefix of the resources' logical names (see BvhAnimator.csproj).</summary>
    internal const string ResourcePrefix = "BvhAnimator.Rendering.Assets.";

    internal const string HtmlResource = "player.html";
    internal const string StyleResource = "player.css";
    internal const string ScriptResource = "player.js";

    private static readonly Lazy<PlayerPage> s_page = new(Load);

    private PlayerPage(IReadOnlyList<Part> parts) => Parts = parts;

    /// <summary>What goes into a placeholder when a page is written.</summary>
    internal enum Slot
    {
        /// <summary>Nothing: the last part.</summary>
        None,

        /// <summary><c>{{title}}</c>: the title, HTML-escaped.</summary>
        Title,

        /// <summary><c>{{width}}</c>: the canvas width, whole pixels.</summary>
        Width,

        /// <summary><c>{{height}}</c>: the canvas height, whole pixels.</summary>
        Height,

        /// <summary><c>{{meta}}</c>: the JSON description, with <c>&lt;</c> escaped.</summary>
        Meta,

        /// <summary><c>{{data}}</c>: the base64 positions.</summary>
        Data,
    }

    /// <summary>The page, read on first use.</summary>
    public static PlayerPage Instance => s_page.Value;

    /// <summary>The page in order: each part's literal text, then what follows it.</summary>
    public IReadOnlyList<Part> Parts { get; }

    /// <summary>One of the assets as text, line ends as LF.</summary>
    /// <exception cref="InvalidOperationException">The assembly lacks it.</exception>
    public static string ReadAsset(string name)
    {
        using Stream stream = typeof(PlayerPage).Assembly.GetManifestResourceStream(ResourcePrefix + name)
            ?? throw new InvalidOperationException($"The library lacks its resource {ResourcePrefix + name}.");
        using var reader = new StreamReader(stream, Encoding.UTF8);
        return reader.ReadToEnd().Replace("\r\n", "\n", StringComparison.Ordinal);
    }

    private static PlayerPage Load()
    {
        string style = ReadAsset(StyleResource);
        string script = ReadAsset(ScriptResource);
        if (style.Contains("</style", StringComparison.OrdinalIgnoreCase))
        {
            throw new InvalidOperationException($"{StyleResource} would end its <style> element early.");
        }

        if (script.Contains("</script", StringComparison.OrdinalIgnoreCase) || script.Contains("<!--", StringComparison.Ordinal))
        {
            throw new InvalidOperationException($"{ScriptResource} would end its <script> element early.");
        }

        string html = ReadAsset(HtmlResource);
        var parts = new List<Part>();
        var literal = new StringBuilder();
        int at = 0;
        while (html.IndexOf("{{", at, StringComparison.Ordinal) is int open and >= 0)
        {
            int close = html.IndexOf("}}", open, StringComparison.Ordinal);
            if (close < 0)
            {
                throw new InvalidOperationException($"{HtmlResource} has an unclosed placeholder at {open}.");
            }

            literal.Append(html, at, open - at);
            string name = html[(open + 2)..close];
            at = close + 2;
            switch (name)
            {
                case "style":
                    literal.Append(style);
                    continue;
                case "script":
                    literal.Append(script);
                    continue;
            }

            parts.Add(new Part(literal.ToString(), SlotNamed(name)));
            literal.Clear();
        }

        literal.Append(html, at, html.Length - at);
        parts.Add(new Part(literal.ToString(), Slot.None));
        return new PlayerPage(parts);
    }

    private static Slot SlotNamed(string name) => name switch
    {
        "title" => Slot.Title,
        "width" => Slot.Width,
        "height" => Slot.Height,
        "meta" => Slot.Meta,
        "data" => Slot.Data,
        _ => throw new InvalidOperationException($"{HtmlResource} has an unknown placeholder {{{{{name}}}}}."),
    };

    /// <summary>Literal text, then a placeholder's content.</summary>
    internal readonly record struct Part(string Text, Slot Then);
}
