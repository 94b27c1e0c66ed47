using System.Globalization;
using System.Xml;

namespace BvhAnimator.Internal;

/// <summary>How the SVG renderer writes numbers, attributes and text: two decimals in the invariant culture, XML-escaped.</summary>
internal static class SvgMarkup
{
    public static void WriteAttribute(TextWriter w, string name, double value)
    {
        w.Write(' ');
        w.Write(name);
        w.Write("=\"");
        WriteNumber(w, value);
        w.Write('"');
    }

    public static void WriteAttribute(TextWriter w, string name, string value)
    {
        w.Write(' ');
        w.Write(name);
        w.Write("=\"");
        WriteEscaped(w, value);
        w.Write('"');
    }

    /// <summary>Two decimals, invariant culture, no minus sign on a value that rounds to zero.</summary>
    public static void WriteNumber(TextWriter w, double value)
    {
        Span<char> buffer = stackalloc char[64];
        if (value.TryFormat(buffer, out int written, "F2", CultureInfo.InvariantCulture))
        {
            ReadOnlySpan<char> text = buffer[..written];
            w.Write(text is "-0.00" ? "0.00" : text);
            return;
        }

        w.Write(Format(value));
    }

    public static string Format(double value)
    {
        string text = value.ToString("F2", CultureInfo.InvariantCulture);
        return text == "-0.00" ? "0.00" : text;
    }

    /// <summary>Escapes text for an attribute value or element content; characters XML 1.0 cannot hold become U+FFFD.</summary>
    public static void WriteEscaped(TextWriter w, string text)
    {
        for (int i = 0; i < text.Length; i++)
        {
            char c = text[i];
            switch (c)
            {
                case '&':
                    w.Write("&amp;");
                    break;
                case '<':
                    w.Write("&lt;");
                    break;
                case '>':
                    w.Write("&gt;");
                    break;
                case '"':
                    w.Write("&quot;");
                    break;
                case '\'':
                    w.Write("&apos;");
                    break;
                case '\t':
                    w.Write("&#9;");
                    break;
                case '\n':
                    w.Write("&#10;");
                    break;
                case '\r':
                    w.Write("&#13;");
                    break;
                default:
                    if (char.IsHighSurrogate(c) && i + 1 < text.Length && char.IsLowSurrogate(text[i + 1]))
                    {
                        w.Write(c);
                        w.Write(text[++i]);
                    }
                    else
                    {
                        w.Write(XmlConvert.IsXmlChar(c) ? c : '\uFFFD');
                    }

                    break;
            }
        }
    }
}
