namespace BvhAnimator.Tests;

/// <summary>Text and files reach the parser through different doors: a path is never read as BVH text.</summary>
public sealed class ParseEntryPointTests
{
    private static string Small => TestBvh.Root("Hips", (0, 0, 0), "Xposition").FrameTime(0.25).Frame(7.5).ToString();

    [Fact]
    public void ParseText_Bvh_ReadsIt()
    {
        BvhData data = BvhParser.ParseText(Small, "small.bvh");

        Assert.Equal("small.bvh", data.SourceName);
        Assert.Equal(7.5, data.GetFrame(0)[0]);
        Assert.Equal(0.25, data.FrameTime);
    }

    [Fact]
    public void ParseText_DefaultSourceName_IsText()
    {
        Assert.Equal("<text>", BvhParser.ParseText(Small).SourceName);
    }

    [Theory]
    [InlineData("path/to/file.bvh")]
    [InlineData("C:\\mocap\\WALK.BVH")]
    [InlineData("  walk.bvh  ")]
    public void ParseText_LooksLikePath_SaysToUseParseFile(string text)
    {
        BvhFormatException e = Assert.Throws<BvhFormatException>(() => BvhParser.ParseText(text));

        Assert.StartsWith("expected the file to start with HIERARCHY, found", e.Reason, StringComparison.Ordinal);
        Assert.EndsWith("; to read a file, use BvhParser.ParseFile", e.Message, StringComparison.Ordinal);
        Assert.Equal(1, e.Line);
    }

    [Fact]
    public void ParseText_NameOfExistingFile_SaysToUseParseFile()
    {
        string path = Path.Combine(Path.GetTempPath(), $"bvh-entry-{Guid.NewGuid():N}.txt");
        File.WriteAllText(path, Small);
        try
        {
            BvhFormatException e = Assert.Throws<BvhFormatException>(() => BvhParser.ParseText(path));

            Assert.EndsWith("; to read a file, use BvhParser.ParseFile", e.Reason, StringComparison.Ordinal);
            Assert.Equal(7.5, BvhParser.ParseFile(path).GetFrame(0)[0]);
        }
        finally
        {
            File.Delete(path);
        }
    }

    [Theory]
    [InlineData("hello")]
    [InlineData("walk.bvh\nROOT Hips")]
    [InlineData("HIERARCHY\nROOT Hips\n{\n}\n")]
    public void ParseText_NotBvhNotPath_HasNoParseFileHint(string text)
    {
        BvhFormatException e = Assert.Throws<BvhFormatException>(() => BvhParser.ParseText(text));

        Assert.DoesNotContain("ParseFile", e.Message, StringComparison.Ordinal);
    }

    [Fact]
    public void ParseFile_MissingFile_ThrowsFileNotFound()
    {
        Assert.Throws<FileNotFoundException>(() => BvhParser.ParseFile(Path.Combine(Path.GetTempPath(), $"no-{Guid.NewGuid():N}.bvh")));
    }
}
