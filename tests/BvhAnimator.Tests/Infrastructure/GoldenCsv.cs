using System.Globalization;
using System.IO.Compression;
using Xunit.Sdk;

namespace BvhAnimator.Tests;

/// <summary>Compares the CLI's CSV with a reference CSV (<c>frame,joint,x,y,z</c>) row by row, within a tolerance.</summary>
internal static class GoldenCsv
{
    public const double Tolerance = 1e-4;

    /// <summary>Opens <c>name.csv.gz</c> (every frame) if present, else <c>name.csv</c>.</summary>
    public static TextReader OpenExpected(string expectedDir, string name)
    {
        string fullGz = Path.Combine(expectedDir, "full", name + ".csv.gz");
        string gz = Path.Combine(expectedDir, name + ".csv.gz");
        string plain = Path.Combine(expectedDir, name + ".csv");
        string? gzPath = File.Exists(fullGz) ? fullGz : File.Exists(gz) ? gz : null;
        return gzPath is null
            ? new StreamReader(plain)
            : new StreamReader(new GZipStream(File.OpenRead(gzPath), CompressionMode.Decompress));
    }

    /// <summary>Checks every row; returns the number of rows compared.</summary>
    public static int Compare(TextReader expected, string actualCsv, string name)
    {
        using var actual = new StringReader(actualCsv);
        string? expectedHeader = expected.ReadLine();
        string? actualHeader = actual.ReadLine();
        Assert.Equal("frame,joint,x,y,z", expectedHeader?.TrimEnd('\r'));
        Assert.Equal("frame,time,joint,x,y,z", actualHeader);
        int row = 0;
        while (true)
        {
            string? e = expected.ReadLine();
            string? a = actual.ReadLine();
            if (e is null || a is null)
            {
                if (e is not null || a is not null)
                {
                    throw new XunitException($"{name}: row {row + 1}: expected {(e is null ? "the end" : $"'{e}'")}, got {(a is null ? "the end" : $"'{a}'")}");
                }

                return row;
            }

            row++;
            string[] ef = e.TrimEnd('\r').Split(',');
            string[] af = a.Split(',');
            string where = $"{name}: row {row} (frame {ef[0]}, {ef[1]})";
            if (af.Length != 6 || ef.Length != 5)
            {
                throw new XunitException($"{where}: malformed row '{a}'");
            }

            Assert.True(ef[0] == af[0], $"{where}: frame {af[0]} instead of {ef[0]}");
            Assert.True(ef[1] == af[2], $"{where}: joint '{af[2]}' instead of '{ef[1]}'");
            for (int axis = 0; axis < 3; axis++)
            {
                Approx.Equal(Parse(ef[2 + axis]), Parse(af[3 + axis]), Tolerance, $"{where} {"xyz"[axis]}");
            }
        }
    }

    private static double Parse(string s) => double.Parse(s, NumberStyles.Float, CultureInfo.InvariantCulture);
}
