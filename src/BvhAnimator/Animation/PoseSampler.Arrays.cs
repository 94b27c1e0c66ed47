namespace BvhAnimator;

/// <content>The sampling methods that return new arrays.</content>
public sealed partial class PoseSampler
{
    /// <summary>Computes every node's world transform at playback time <paramref name="time"/>.</summary>
    /// <param name="time">Playback time in seconds.</param>
    /// <returns><see cref="NodeCount"/> matrices, by <see cref="BvhJoint.Index"/>, as <see cref="SampleWorldMatrices(double, Span{Matrix4d})"/> gives them.</returns>
    public Matrix4d[] SampleWorldMatrices(double time)
    {
        var result = new Matrix4d[NodeCount];
        SampleWorldMatrices(time, result);
        return result;
    }

    /// <summary>Computes every node's world position at playback time <paramref name="time"/>.</summary>
    /// <param name="time">Playback time in seconds.</param>
    /// <returns><see cref="NodeCount"/> positions, by <see cref="BvhJoint.Index"/>, as <see cref="SamplePositions(double, Span{Vector3d})"/> gives them.</returns>
    public Vector3d[] SamplePositions(double time)
    {
        var result = new Vector3d[NodeCount];
        SamplePositions(time, result);
        return result;
    }

    /// <summary>Computes every node's local rotation at playback time <paramref name="time"/>.</summary>
    /// <param name="time">Playback time in seconds.</param>
    /// <returns><see cref="NodeCount"/> unit quaternions, by <see cref="BvhJoint.Index"/>, as <see cref="SampleLocalRotations(double, Span{Quaterniond})"/> gives them.</returns>
    public Quaterniond[] SampleLocalRotations(double time)
    {
        var result = new Quaterniond[NodeCount];
        SampleLocalRotations(time, result);
        return result;
    }

    /// <summary>Computes every node's world rotation at playback time <paramref name="time"/>.</summary>
    /// <param name="time">Playback time in seconds.</param>
    /// <returns><see cref="NodeCount"/> unit quaternions, by <see cref="BvhJoint.Index"/>, as <see cref="SampleWorldRotations(double, Span{Quaterniond})"/> gives them.</returns>
    public Quaterniond[] SampleWorldRotations(double time)
    {
        var result = new Quaterniond[NodeCount];
        SampleWorldRotations(time, result);
        return result;
    }

    /// <summary>Computes every node's local translation at playback time <paramref name="time"/>.</summary>
    /// <param name="time">Playback time in seconds.</param>
    /// <returns><see cref="NodeCount"/> vectors, by <see cref="BvhJoint.Index"/>, as <see cref="SampleLocalTranslations(double, Span{Vector3d})"/> gives them.</returns>
    public Vector3d[] SampleLocalTranslations(double time)
    {
        var result = new Vector3d[NodeCount];
        SampleLocalTranslations(time, result);
        return result;
    }
}
