using System.Globalization;

namespace BvhAnimator;

/// <summary>A computed world position, matrix or time overflowed a double (it is infinite or NaN); says where.</summary>
/// <remarks>
/// <see cref="Exception.Message"/> is one line, <c>file: error: frame N, joint 'J': the world position is not finite ...</c>.
/// <see cref="ForwardKinematics"/> detects it (once per frame, cheaply) and the loops that know the
/// file and frame fill them in, so every output format reports the same error.
/// </remarks>
public sealed class BvhOverflowException : ArithmeticException
{
    /// <summary>Creates the exception.</summary>
    /// <param name="sourceName">The file name, or <see langword="null"/> when not yet known.</param>
    /// <param name="frame">The 0-based frame (or sample) number, or -1 when not yet known.</param>
    /// <param name="jointName">The joint whose value overflowed, or <see langword="null"/> for a frame's time.</param>
    /// <param name="quantity">What overflowed, for example "world position" or "time".</param>
    /// <exception cref="ArgumentNullException"><paramref name="quantity"/> is null.</exception>
    public BvhOverflowException(string? sourceName, int frame, string? jointName, string quantity)
    {
        ArgumentNullException.ThrowIfNull(quantity);
        SourceName = sourceName;
        Frame = frame;
        JointName = jointName;
        Quantity = quantity;
    }

    /// <summary>The file name, or <see langword="null"/> when not known.</summary>
    public string? SourceName { get; }

    /// <summary>The 0-based frame (or sample) number, or -1 when not known.</summary>
    public int Frame { get; }

    /// <summary>The joint, or <see langword="null"/> when a time overflowed.</summary>
    public string? JointName { get; }

    /// <summary>What overflowed: "world position" or "time".</summary>
    public string Quantity { get; }

    /// <inheritdoc/>
    public override string Message
    {
        get
        {
            string frame = Frame >= 0 ? string.Create(CultureInfo.InvariantCulture, $"frame {Frame}: ") : "";
            string joint = JointName is null ? "" : $"joint '{BvhText.EscapeControls(JointName)}': ";
            string where = frame.Length > 0 && joint.Length > 0 ? $"{frame[..^2]}, {joint}" : frame + joint;
            return $"{BvhText.EscapeControls(SourceName ?? "input")}: error: {where}the {Quantity} is not finite (it overflows a double)";
        }
    }

    /// <summary>This error with the file and frame filled in where they were not known.</summary>
    /// <param name="sourceName">The file name, used when <see cref="SourceName"/> is not known.</param>
    /// <param name="frame">The frame, used when <see cref="Frame"/> is not known.</param>
    /// <returns>A new exception.</returns>
    /// <exception cref="ArgumentNullException"><paramref name="sourceName"/> is null.</exception>
    internal BvhOverflowException At(string sourceName, int frame)
    {
        ArgumentNullException.ThrowIfNull(sourceName);
        return new(SourceName ?? sourceName, Frame >= 0 ? Frame : frame, JointName, Quantity);
    }

    /// <summary>Throws for a time that is not finite.</summary>
    internal static void CheckTime(double time, int frame)
    {
        if (!double.IsFinite(time))
        {
            throw new BvhOverflowException(null, frame, null, "time");
        }
    }
}
