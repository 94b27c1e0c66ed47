using System.Text.Json;
using System.Text.RegularExpressions;
using BvhAnimator.Internal;
using BvhAnimator.Rendering;

namespace BvhAnimator.Tests;

/// <summary>The HTML player's files (Rendering/Assets): embedded in the library, inlined into every page, and valid script.</summary>
public sealed class PlayerAssetsTests
{
    private static readonly Regex s_playerScript = new(
        "<script>\n(.*?)</script>\n</body>", RegexOptions.Singleline | RegexOptions.CultureInvariant);

    private static string OneBone => TestBvh.OneBone().FrameTime(0.5).Frames([0, 0, 0], [1, 0, 0]).ToString();

    [Fact]
    public void Resources_AreEmbeddedUnderTheirLogicalNames()
    {
        string[] names = typeof(HtmlAnimationWriter).Assembly.GetManifestResourceNames();

        Assert.Contains("BvhAnimator.Rendering.Assets.player.html", names);
        Assert.Contains("BvhAnimator.Rendering.Assets.player.css", names);
        Assert.Contains("BvhAnimator.Rendering.Assets.player.js", names);
        Assert.Contains("{{script}}", PlayerPage.ReadAsset(PlayerPage.HtmlResource), StringComparison.Ordinal);
        Assert.Contains("window.bvhViewer", PlayerPage.ReadAsset(PlayerPage.ScriptResource), StringComparison.Ordinal);
        Assert.Contains("#stage", PlayerPage.ReadAsset(PlayerPage.StyleResource), StringComparison.Ordinal);
        Assert.Throws<InvalidOperationException>(() => PlayerPage.ReadAsset("missing.js"));
    }

    [Fact]
    public void WrittenPage_FillsEveryPlaceholder_AndInlinesTheStyleAndScriptVerbatim()
    {
        BvhData data = BvhParser.ParseText(OneBone, "one.bvh");

        string html = HtmlAnimationWriter.WriteToString(data, new HtmlRenderOptions { Width = 321.4, Height = 123.6 });

        Assert.DoesNotContain("{{", html, StringComparison.Ordinal);
        Assert.Contains(PlayerPage.ReadAsset(PlayerPage.StyleResource), html, StringComparison.Ordinal);
        Assert.Equal(PlayerPage.ReadAsset(PlayerPage.ScriptResource), s_playerScript.Match(html).Groups[1].Value);
        Assert.Contains(":root { --page-width: 321px; }", html, StringComparison.Ordinal);
        Assert.Contains("<canvas id=\"view\" width=\"321\" height=\"124\"", html, StringComparison.Ordinal);
        Assert.Contains("<title>one.bvh</title>", html, StringComparison.Ordinal);
        Assert.Contains("<strong>one.bvh</strong>", html, StringComparison.Ordinal);
        Assert.EndsWith("</script>\n</body>\n</html>\n", html, StringComparison.Ordinal);
    }

    [Fact]
    public void Page_StartsFromTheTemplate_PartByPart()
    {
        IReadOnlyList<PlayerPage.Part> parts = PlayerPage.Instance.Parts;

        // title, style width, canvas width and height, title again, meta, data, then the rest.
        Assert.Equal(
            [PlayerPage.Slot.Title, PlayerPage.Slot.Width, PlayerPage.Slot.Width, PlayerPage.Slot.Height, PlayerPage.Slot.Title, PlayerPage.Slot.Meta, PlayerPage.Slot.Data, PlayerPage.Slot.None],
            parts.Select(p => p.Then));
        Assert.StartsWith("<!DOCTYPE html>", parts[0].Text, StringComparison.Ordinal);
        Assert.Same(PlayerPage.Instance, PlayerPage.Instance);
    }

    [Fact]
    public void Meta_EscapesAngleBrackets_SoNoNameEndsTheScript()
    {
        var root = new BvhJoint("</script><!--", Vector3d.Zero, [BvhChannel.XPosition]);
        root.AddEndSite(new Vector3d(0, 1, 0));
        var data = new BvhData(new BvhSkeleton([root]), 1, 0.1, [0.0]);

        string html = HtmlAnimationWriter.WriteToString(data);

        Assert.Contains("\\u003C/script\\u003E\\u003C!--", html, StringComparison.Ordinal);
        Assert.DoesNotContain("<!--", html, StringComparison.Ordinal);
        Assert.Equal(3, Regex.Matches(html, "</script>", RegexOptions.IgnoreCase).Count);
        Match meta = Regex.Match(html, "id=\"bvh-meta\">(.*?)</script>", RegexOptions.Singleline);
        using var document = JsonDocument.Parse(meta.Groups[1].Value);
        Assert.Equal("</script><!--", document.RootElement.GetProperty("names")[0].GetString());
    }

    [NodeFact]
    public void PlayerScript_PassesNodeCheck()
    {
        string path = Path.Combine(Path.GetTempPath(), $"bvhanimator-player-{Guid.NewGuid():N}.js");
        File.WriteAllText(path, PlayerPage.ReadAsset(PlayerPage.ScriptResource));
        try
        {
            (int exitCode, string output) = Node.Check(path);
            Assert.True(exitCode == 0, $"node --check failed ({exitCode}):\n{output}");
        }
        finally
        {
            File.Delete(path);
        }
    }

    [NodeFact]
    public void NodeCheck_RejectsABrokenScript()
    {
        // The check can fail: a script with a syntax error does not pass.
        string path = Path.Combine(Path.GetTempPath(), $"bvhanimator-broken-{Guid.NewGuid():N}.js");
        File.WriteAllText(path, PlayerPage.ReadAsset(PlayerPage.ScriptResource).Replace("function", "functio n", StringComparison.Ordinal));
        try
        {
            Assert.NotEqual(0, Node.Check(path).ExitCode);
        }
        finally
        {
            File.Delete(path);
        }
    }
}
