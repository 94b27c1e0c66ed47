namespace BvhAnimator;

/// <summary>Parsing and axis look-up for <see cref="EulerOrder"/>.</summary>
public static class EulerOrders
{
    /// <summary>Parses an order written as its three axis letters, for example <c>ZXY</c> or <c>zxy</c>.</summary>
    /// <param name="order">Three distinct letters from X, Y and Z, in any case, with no other characters.</param>
    /// <returns>The order.</returns>
    /// <exception cref="ArgumentNullException"><paramref name="order"/> is <see langword="null"/>.</exception>
    /// <exception cref="ArgumentException"><paramref name="order"/> is not three distinct axis letters.</exception>
    public static EulerOrder Parse(string order)
    {
        ArgumentNullException.ThrowIfNull(order);
        if (!TryParse(order, out EulerOrder result))
        {
            throw new ArgumentException(
                $"'{order}' is not a rotation order; expected three distinct axis letters such as ZXY.", nameof(order));
        }

        return result;
    }

    /// <summary>Tries to parse an order written as its three axis letters, for example <c>ZXY</c> or <c>zxy</c>.</summary>
    /// <param name="order">The text; three distinct letters from X, Y and Z, in any case.</param>
    /// <param name="result">The order, or <see cref="EulerOrder.XYZ"/> when parsing fails.</param>
    /// <returns><see langword="true"/> when <paramref name="order"/> is three distinct axis letters.</returns>
    public static bool TryParse(string? order, out EulerOrder result)
    {
        result = EulerOrder.XYZ;
        if (order is null || order.Length != 3)
        {
            return false;
        }

        int first = AxisOfLetter(order[0]);
        int second = AxisOfLetter(order[1]);
        int third = AxisOfLetter(order[2]);
        if (first < 0 || second < 0 || third < 0 || first == second || first == third || second == third)
        {
            return false;
        }

        result = (first, second) switch
        {
            (0, 1) => EulerOrder.XYZ,
            (0, _) => EulerOrder.XZY,
            (1, 0) => EulerOrder.YXZ,
            (1, _) => EulerOrder.YZX,
            (2, 0) => EulerOrder.ZXY,
            _ => EulerOrder.ZYX,
        };
        return true;
    }

    /// <summary>The axis of the angle at <paramref name="position"/>: 0 for X, 1 for Y, 2 for Z.</summary>
    /// <param name="order">The order.</param>
    /// <param name="position">0 for the first angle, 1 for the second, 2 for the third.</param>
    /// <returns>The 0-based axis index, as <see cref="BvhChannelExtensions.Axis(BvhChannel)"/> numbers axes.</returns>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="order"/> is not defined, or <paramref name="position"/> is not 0, 1 or 2.</exception>
    public static int Axis(this EulerOrder order, int position)
    {
        if ((uint)position > 2)
        {
            throw new ArgumentOutOfRangeException(nameof(position), position, "An Euler angle position is 0, 1 or 2.");
        }

        int axes = order switch
        {
            EulerOrder.XYZ => 0x012,
            EulerOrder.XZY => 0x021,
            EulerOrder.YXZ => 0x102,
            EulerOrder.YZX => 0x120,
            EulerOrder.ZXY => 0x201,
            EulerOrder.ZYX => 0x210,
            _ => throw new ArgumentOutOfRangeException(nameof(order), order, "Not a defined Euler order."),
        };
        return (axes >> (4 * (2 - position))) & 0xF;
    }

    private static int AxisOfLetter(char letter) => letter switch
    {
        'X' or 'x' => 0,
        'Y' or 'y' => 1,
        'Z' or 'z' => 2,
        _ => -1,
    };
}
