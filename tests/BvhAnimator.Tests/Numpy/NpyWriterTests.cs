using System.Text;
using BvhAnimator.Numpy;

namespace BvhAnimator.Tests;

/// <summary><see cref="NpyWriter"/> and <see cref="NpzWriter"/>: the header byte for byte, element counts, strings, names.</summary>
public sealed class NpyWriterTests
{
    [Fact]
    public void Create_Float64Matrix_WritesNumpysHeaderByteForByte()
    {
        using var output = new MemoryStream();
        var writer = NpyWriter.Create(output, NpyDataType.Float64, [2, 3]);
        writer.Write([1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
        writer.Complete();
        byte[] bytes = output.ToArray();
        // What np.save(f, np.arange(1.0, 7.0).reshape(2, 3)) writes: 10 bytes of magic, version and length, the dict padded to 64 bytes.
        string dict = "{'descr': '<f8', 'fortran_order': False, 'shape': (2, 3), }";
        byte[] expectedHeader = [0x93, .. "NUMPY"u8, 1, 0, 118, 0, .. Encoding.ASCII.GetBytes(dict.PadRight(117)), (byte)'\n'];
        Assert.Equal(expectedHeader, bytes[..128]);
        Assert.Equal(128 + 48, bytes.Length);
        Assert.Equal([1.0, 2.0, 3.0, 4.0, 5.0, 6.0], NpyReader.Read(bytes).Doubles());
    }

    [Theory]
    [InlineData(new long[0], "()")]
    [InlineData(new long[] { 5 }, "(5,)")]
    [InlineData(new long[] { 0, 66, 3 }, "(0, 66, 3)")]
    public void Create_Shapes_WritesPythonTuples(long[] shape, string tuple)
    {
        using var output = new MemoryStream();
        var writer = NpyWriter.Create(output, NpyDataType.Int64, shape);
        writer.Write(new long[writer.ElementCount]);
        writer.Complete();
        Assert.Contains($"'shape': {tuple}, }}", Encoding.ASCII.GetString(output.ToArray()), StringComparison.Ordinal);
        Assert.Equal(shape, NpyReader.Read(output.ToArray()).Shape);
    }

    [Fact]
    public void Create_HeaderAbove64KiB_WritesVersion2()
    {
        using var output = new MemoryStream();
        long[] shape = [.. Enumerable.Repeat(1L, 30_000)];
        var writer = NpyWriter.Create(output, NpyDataType.Float64, shape);
        writer.Write([42.0]);
        writer.Complete();
        NpyArray array = NpyReader.Read(output.ToArray());
        Assert.Equal(2, array.MajorVersion);
        Assert.Equal([42.0], array.Doubles());
    }

    [Fact]
    public void Write_TooManyOrTooFewElementsOrWrongType_Throws()
    {
        var writer = NpyWriter.Create(new MemoryStream(), NpyDataType.Float64, [2]);
        Assert.Throws<InvalidOperationException>(() => writer.Write([1L]));
        writer.Write([1.0]);
        Assert.Throws<InvalidOperationException>(() => writer.Complete());
        Assert.Throws<InvalidOperationException>(() => writer.Write([2.0, 3.0]));
        writer.Write([2.0]);
        writer.Complete();
    }

    [Fact]
    public void Write_Strings_PadsUtf32AndCountsSurrogatePairsAsOne()
    {
        using var output = new MemoryStream();
        var writer = NpyWriter.Create(output, NpyDataType.Unicode(3), [3]);
        writer.Write("a");
        writer.Write("é\U0001F600b");
        Assert.Throws<ArgumentException>(() => writer.Write("four"));
        writer.Write("");
        writer.Complete();
        NpyArray array = NpyReader.Read(output.ToArray());
        Assert.Equal("<U3", array.Descr);
        Assert.Equal(["a", "é\U0001F600b", ""], array.Strings());
    }

    [Fact]
    public void NpzWriter_NamesAndStreamedArrays_WritesEntriesInOrder()
    {
        using var output = new MemoryStream();
        using (var npz = new NpzWriter(output))
        {
            NpzStreamedArray rows = npz.AddStreamedArray("rows", [2]);
            npz.WriteScalar("scale", 0.5);
            rows.WriteRow([1.0, 2.0]);
            rows.WriteRow([3.0, 4.0]);
            Assert.Throws<ArgumentException>(() => rows.WriteRow([1.0]));
            Assert.Throws<ArgumentException>(() => npz.WriteScalar("scale", 1.0));
            Assert.Throws<ArgumentException>(() => npz.WriteScalar("a/b", 1.0));
            npz.WriteStrings("names", ["x", "yz"]);
            npz.Complete();
            Assert.Throws<InvalidOperationException>(() => npz.WriteScalar("late", 1.0));
        }

        Dictionary<string, NpyArray> arrays = NpyReader.ReadArchive(output.ToArray());
        Assert.Equal(["scale", "names", "rows"], arrays.Keys);
        Assert.Equal([2, 2], arrays["rows"].Shape);
        Assert.Equal([1.0, 2.0, 3.0, 4.0], arrays["rows"].Doubles());
        Assert.Equal([0.5], arrays["scale"].Doubles());
        Assert.Equal(["x", "yz"], arrays["names"].Strings());
    }

    [Fact]
    public void AddStreamedArray_Int64WithScalarRows_WritesAOneDimensionalInt64Array()
    {
        using var output = new MemoryStream();
        using (var npz = new NpzWriter(output))
        {
            NpzStreamedArray frames = npz.AddStreamedArray("frames", NpyDataType.Int64, []);
            NpzStreamedArray pairs = npz.AddStreamedArray("pairs", NpyDataType.Int64, [2]);
            Assert.Equal(NpyDataType.Int64, frames.DataType);
            Assert.Equal(1, frames.RowLength);
            long[] numbers = [7, 8, long.MinValue];
            foreach (long frame in numbers)
            {
                frames.WriteRow([frame]);
            }

            pairs.WriteRow([-1L, long.MaxValue]);
            Assert.Throws<InvalidOperationException>(() => frames.WriteRow([1.0]));
            Assert.Throws<ArgumentException>(() => pairs.WriteRow([1L]));
            Assert.Throws<ArgumentException>(() => npz.AddStreamedArray("names", NpyDataType.Unicode(4), [1]));
            npz.WriteStrings("names", ["a"]); // the refused type did not take the name
            npz.Complete();
        }

        Dictionary<string, NpyArray> arrays = NpyReader.ReadArchive(output.ToArray());
        Assert.Equal(["names", "frames", "pairs"], arrays.Keys);
        Assert.Equal("<i8", arrays["frames"].Descr);
        Assert.Equal([3], arrays["frames"].Shape);
        Assert.Equal([7, 8, long.MinValue], arrays["frames"].Int64s());
        Assert.Equal([1, 2], arrays["pairs"].Shape);
        Assert.Equal([-1, long.MaxValue], arrays["pairs"].Int64s());
    }

    [Fact]
    public void AddStreamedArray_Float64Array_RefusesInt64Rows()
    {
        using var npz = new NpzWriter(new MemoryStream());
        NpzStreamedArray rows = npz.AddStreamedArray("rows", [1]);
        Assert.Equal(NpyDataType.Float64, rows.DataType);
        Assert.Throws<InvalidOperationException>(() => rows.WriteRow([1L]));
        rows.WriteRow([1.0]);
        Assert.Equal(1, rows.Rows);
    }
}
