namespace BvhAnimator.Rotations;

/// <summary>The rotations sink: evaluates each frame's local rotations with <see cref="ForwardKinematics"/> and writes them through a <see cref="RotationWriter"/>.</summary>
/// <remarks>
/// Feed it with <see cref="FramePipeline.Run"/>. Rotations do not depend on position channels, so there is no translation mode; each frame
/// is written with its index and time (<c>Index * FrameTime</c> seconds), as <see cref="RotationExport"/> writes it.
/// </remarks>
public sealed class RotationFrameSink : IFrameSink
{
    private ForwardKinematics? _kinematics;
    private QuaternionD[] _rotations = [];

    /// <summary>Creates the sink.</summary>
    /// <param name="writer">The writer, made for the source's skeleton; <see cref="RotationWriter.Complete"/> is called by <see cref="Complete"/>. It is not disposed with the sink.</param>
    /// <exception cref="ArgumentNullException"><paramref name="writer"/> is null.</exception>
    public RotationFrameSink(RotationWriter writer)
    {
        ArgumentNullException.ThrowIfNull(writer);
        Writer = writer;
    }

    /// <summary>The writer the rotations go to.</summary>
    public RotationWriter Writer { get; }

    /// <inheritdoc/>
    /// <exception cref="ArgumentNullException"><paramref name="skeleton"/> or <paramref name="sourceName"/> is null.</exception>
    public void Begin(BvhSkeleton skeleton, double frameTime, string sourceName, int? frameCount)
    {
        ArgumentNullException.ThrowIfNull(skeleton);
        ArgumentNullException.ThrowIfNull(sourceName);
        _kinematics = new ForwardKinematics(skeleton);
        _rotations = new QuaternionD[_kinematics.NodeCount];
    }

    /// <inheritdoc/>
    /// <exception cref="InvalidOperationException"><see cref="Begin"/> was not called.</exception>
    /// <exception cref="BvhOverflowException">The time is not finite.</exception>
    public void WriteFrame(int index, double time, ReadOnlySpan<double> values)
    {
        ForwardKinematics kinematics = _kinematics ?? throw new InvalidOperationException("Begin was not called.");
        kinematics.ComputeLocalRotations(values, _rotations);
        Writer.WriteFrame(index, time, _rotations);
    }

    /// <inheritdoc/>
    public void Complete() => Writer.Complete();

    /// <summary>Does nothing: the writer belongs to the caller.</summary>
    public void Dispose()
    {
    }
}
