using BvhAnimator.Internal;

namespace BvhAnimator;

/// <summary>How <see cref="BvhWriter"/> lays out its text.</summary>
/// <remarks>Every property is checked when it is set, so an options object is always valid.</remarks>
public sealed class BvhWriteOptions : IFrameOutput
{
    private readonly string _indent = "\t";
    private readonly string _newLine = "\n";

    /// <summary>
    /// Digits after the decimal point per motion value, 0 to <see cref="MotionWriteOptions.MaxPrecision"/> (the one limit of every writer); 6 by default. Values are rounded to the
    /// nearest such decimal, as the runtime's <c>"F"</c> format rounds, so a value read back differs
    /// from the one written by at most half a unit in the last place: 0.5e-6 for 6 decimals, in the
    /// channel's unit (the file's length unit for positions, degrees for rotations).
    /// </summary>
    /// <remarks>OFFSETs use at least this many decimals, and more when fewer would not read back exactly.</remarks>
    /// <exception cref="ArgumentOutOfRangeException">The value is negative or above <see cref="MotionWriteOptions.MaxPrecision"/>.</exception>
    public int Precision { get; init => field = Guard.Precision(value); } = 6;

    /// <summary>The text written once per level of depth before each HIERARCHY line; one tab by default.</summary>
    /// <remarks>
    /// Spaces and tabs only (the empty string too: no indentation). Indentation stops growing past
    /// 64 levels, so that absurdly deep chains still give output linear in their size.
    /// </remarks>
    /// <exception cref="ArgumentNullException">The value is null.</exception>
    /// <exception cref="ArgumentException">The value holds something other than spaces and tabs.</exception>
    public string Indent
    {
        get => _indent;
        init
        {
            ArgumentNullException.ThrowIfNull(value);
            if (value.AsSpan().IndexOfAnyExcept(' ', '\t') >= 0)
            {
                throw new ArgumentException("The indent may hold only spaces and tabs.", nameof(value));
            }

            _indent = value;
        }
    }

    /// <summary>The line end: <c>"\n"</c> (the default), <c>"\r\n"</c> or <c>"\r"</c>. Every line, the last included, ends with it.</summary>
    /// <exception cref="ArgumentException">The value is not one of the three line ends.</exception>
    public string NewLine
    {
        get => _newLine;
        init
        {
            if (value is not ("\n" or "\r\n" or "\r"))
            {
                throw new ArgumentException("The line end must be \"\\n\", \"\\r\\n\" or \"\\r\".", nameof(value));
            }

            _newLine = value;
        }
    }

    /// <summary>True: BVH is text.</summary>
    public bool IsText => true;

    /// <summary>Creates a <see cref="BvhFrameSink"/> writing to <paramref name="destination"/> with these options, so that <see cref="FrameWriter"/> writes any source as BVH.</summary>
    /// <param name="destination">The stream written to; flushed on completion, never closed.</param>
    /// <returns>A new sink.</returns>
    public IFrameSink CreateSink(Stream destination) => new BvhFrameSink(destination, this);
}
