using System.Globalization;

namespace BvhAnimator.Tests;

/// <summary>
/// Sets <see cref="CultureInfo.CurrentCulture"/> and <see cref="CultureInfo.CurrentUICulture"/>
/// for the lifetime of the scope and restores both previous values on <see cref="Dispose"/>.
/// </summary>
/// <example><code>using var scope = new CultureScope("de-DE");</code></example>
internal sealed class CultureScope : IDisposable
{
    private readonly CultureInfo _savedCulture;
    private readonly CultureInfo _savedUiCulture;

    /// <summary>Switches to the culture named <paramref name="cultureName"/> ("" is the invariant culture).</summary>
    public CultureScope(string cultureName)
        : this(CultureInfo.GetCultureInfo(cultureName))
    {
    }

    /// <summary>Switches to <paramref name="culture"/>.</summary>
    public CultureScope(CultureInfo culture)
    {
        ArgumentNullException.ThrowIfNull(culture);
        _savedCulture = CultureInfo.CurrentCulture;
        _savedUiCulture = CultureInfo.CurrentUICulture;
        CultureInfo.CurrentCulture = culture;
        CultureInfo.CurrentUICulture = culture;
    }

    /// <summary>Restores the culture and UI culture that were current when the scope was created.</summary>
    public void Dispose()
    {
        CultureInfo.CurrentCulture = _savedCulture;
        CultureInfo.CurrentUICulture = _savedUiCulture;
    }
}
