using System.Text;
using BvhAnimator.Rendering;

namespace BvhAnimator.Tests;

/// <summary>The renderers' one argument order: Write(data, [frame,] destination, options) to a stream, a text writer or a file, and WriteToString.</summary>
public sealed class RenderOverloadTests
{
    private static string Walk =>
        TestBvh.Root("Hips", (0, 0, 0), TestBvh.Positions, TestBvh.Joint("Head", (0, 10, 0), "", TestBvh.EndSite(0, 2, 0)))
            .FrameTime(0.25)
            .Frames([0, 0, 0], [1, 0, 0], [2, 0, 0])
            .ToString();

    private static readonly SvgRenderOptions s_svgOptions = new() { Width = 300, Height = 200, Margin = 10, Labels = true };

    private static readonly HtmlRenderOptions s_htmlOptions = new() { Width = 300, Height = 200, Margin = 10, Title = "walk" };

    private static BvhData Data() => BvhParser.ParseText(Walk, "walk.bvh");

    [Fact]
    public void SvgWrite_EveryDestination_WritesTheSameDocument()
    {
        BvhData data = Data();
        string expected = SvgRenderer.WriteToString(data, 2, s_svgOptions);

        using var text = new StringWriter();
        SvgRenderer.Write(data, 2, text, s_svgOptions);
        using var stream = new MemoryStream();
        SvgRenderer.Write(data, 2, stream, s_svgOptions);
        string path = TempPath(".svg");
        try
        {
            SvgRenderer.WriteFile(data, 2, path, s_svgOptions);
            Assert.Equal(expected, File.ReadAllText(path, Encoding.UTF8));
            Assert.Equal(stream.ToArray(), File.ReadAllBytes(path));
        }
        finally
        {
            File.Delete(path);
        }

        Assert.Equal(expected, text.ToString());
        Assert.Equal(expected, Encoding.UTF8.GetString(stream.ToArray()));
        Assert.Contains("data-frame=\"2\"", expected, StringComparison.Ordinal);
        Assert.Contains("width=\"300.00\"", expected, StringComparison.Ordinal);
    }

    [Fact]
    public void SvgWrite_NullOptions_AreTheDefaults()
    {
        BvhData data = Data();
        using var stream = new MemoryStream();

        SvgRenderer.Write(data, 0, stream);

        Assert.Equal(SvgRenderer.WriteToString(data, 0, new SvgRenderOptions()), Encoding.UTF8.GetString(stream.ToArray()));
        Assert.Contains("width=\"800.00\"", SvgRenderer.WriteToString(data, 0), StringComparison.Ordinal);
    }

    [Fact]
    public void SvgWriteFile_BadFrame_LeavesNoFile()
    {
        string path = TempPath(".svg");

        Assert.Throws<ArgumentOutOfRangeException>(() => SvgRenderer.WriteFile(Data(), 3, path));
        Assert.Throws<ArgumentException>(() => SvgRenderer.WriteFile(Data(), 0, string.Empty));

        Assert.False(File.Exists(path));
    }

    [Fact]
    public void HtmlWrite_EveryDestination_WritesTheSamePage()
    {
        BvhData data = Data();
        string expected = HtmlAnimationWriter.WriteToString(data, s_htmlOptions);

        using var text = new StringWriter();
        HtmlAnimationWriter.Write(data, text, s_htmlOptions);
        using var stream = new MemoryStream();
        HtmlAnimationWriter.Write(data, stream, s_htmlOptions);
        string path = TempPath(".html");
        try
        {
            HtmlAnimationWriter.WriteFile(data, path, s_htmlOptions);
            Assert.Equal(stream.ToArray(), File.ReadAllBytes(path));
        }
        finally
        {
            File.Delete(path);
        }

        Assert.Equal(expected, text.ToString());
        Assert.Equal(expected, Encoding.UTF8.GetString(stream.ToArray()));
        Assert.Contains("<title>walk</title>", expected, StringComparison.Ordinal);
        Assert.Contains("<canvas id=\"view\" width=\"300\" height=\"200\"", expected, StringComparison.Ordinal);
    }

    [Fact]
    public void HtmlWrite_NullOptions_AreTheDefaults()
    {
        BvhData data = Data();
        using var stream = new MemoryStream();

        HtmlAnimationWriter.Write(data, stream);

        Assert.Equal(HtmlAnimationWriter.WriteToString(data, new HtmlRenderOptions()), Encoding.UTF8.GetString(stream.ToArray()));
        Assert.Contains("<title>walk.bvh</title>", HtmlAnimationWriter.WriteToString(data), StringComparison.Ordinal);
    }

    [Fact]
    public void HtmlWriteFile_BadOptions_LeaveNoFile()
    {
        string path = TempPath(".html");

        Assert.Throws<ArgumentOutOfRangeException>(() => HtmlAnimationWriter.WriteFile(Data(), path, new HtmlRenderOptions { Margin = -1 }));
        Assert.Throws<ArgumentException>(() => HtmlAnimationWriter.WriteFile(Data(), string.Empty));

        Assert.False(File.Exists(path));
    }

    [Fact]
    public void Write_ReadOnlyStream_ThrowsBeforeWriting()
    {
        using var readOnly = new MemoryStream(new byte[16], writable: false);

        Assert.Equal("destination", Assert.Throws<ArgumentException>(() => SvgRenderer.Write(Data(), 0, readOnly)).ParamName);
        Assert.Equal("destination", Assert.Throws<ArgumentException>(() => HtmlAnimationWriter.Write(Data(), readOnly)).ParamName);
    }

    [Fact]
    public void WriteFile_ReplacesAnExistingFile()
    {
        string path = TempPath(".svg");
        File.WriteAllText(path, "old");
        try
        {
            SvgRenderer.WriteFile(Data(), 1, path);
            Assert.StartsWith("<?xml", File.ReadAllText(path), StringComparison.Ordinal);
            HtmlAnimationWriter.WriteFile(Data(), path);
            Assert.StartsWith("<!DOCTYPE html>", File.ReadAllText(path), StringComparison.Ordinal);
        }
        finally
        {
            File.Delete(path);
        }
    }

    private static string TempPath(string extension) => Path.Combine(Path.GetTempPath(), $"bvhanimator-render-{Guid.NewGuid():N}{extension}");
}
