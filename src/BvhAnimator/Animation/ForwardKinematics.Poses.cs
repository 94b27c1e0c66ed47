namespace BvhAnimator;

/// <content>Evaluation into new arrays, and local and world rotations as quaternions and local translations.</content>
public sealed partial class ForwardKinematics
{
    /// <summary>Computes every node's world position for one frame, into a new array.</summary>
    /// <param name="frame">One frame's values (<see cref="BvhSkeleton.ChannelCount"/> of them), such as <see cref="BvhData.GetFrame(int)"/> of a 0-based frame number.</param>
    /// <returns><see cref="NodeCount"/> positions, by <see cref="BvhJoint.Index"/>, in the file's length unit.</returns>
    /// <exception cref="ArgumentException"><paramref name="frame"/> holds too few values.</exception>
    public Vector3d[] ComputePositions(ReadOnlySpan<double> frame)
    {
        var positions = new Vector3d[NodeCount];
        ComputePositions(frame, positions);
        return positions;
    }

    /// <summary>Computes every node's world transform <c>M'</c> for one frame, into a new array.</summary>
    /// <param name="frame">One frame's values (<see cref="BvhSkeleton.ChannelCount"/> of them), such as <see cref="BvhData.GetFrame(int)"/> of a 0-based frame number.</param>
    /// <returns><see cref="NodeCount"/> matrices, by <see cref="BvhJoint.Index"/>, column-vector convention.</returns>
    /// <exception cref="ArgumentException"><paramref name="frame"/> holds too few values.</exception>
    public Matrix4d[] ComputeWorldMatrices(ReadOnlySpan<double> frame)
    {
        var worldMatrices = new Matrix4d[NodeCount];
        ComputeWorldMatrices(frame, worldMatrices);
        return worldMatrices;
    }

    /// <summary>Computes every node's local rotation, the <c>R</c> of <c>M = T * R</c>, for one frame.</summary>
    /// <param name="frame">One frame's values (<see cref="BvhSkeleton.ChannelCount"/> of them).</param>
    /// <param name="rotations">Receives <see cref="NodeCount"/> unit quaternions, by <see cref="BvhJoint.Index"/>.</param>
    /// <remarks>
    /// Each is the Hamilton product of its rotation channels' quaternions in the order the CHANNELS line lists them
    /// (<c>Zrotation Xrotation Yrotation</c> gives <c>qz * qx * qy</c>), each <c>(sin(θ/2) axis, cos(θ/2))</c> with
    /// θ in degrees, exact at multiples of 90 degrees. The sign is the product's (W may be negative; <c>q</c> and
    /// <c>-q</c> are the same rotation). A node without rotation channels, an End Site for one, gets the identity.
    /// <c>ToMatrix()</c> of it is the rotation block of <see cref="ComputeLocalMatrix"/>.
    /// </remarks>
    /// <exception cref="ArgumentException">A buffer is too short.</exception>
    public void ComputeLocalRotations(ReadOnlySpan<double> frame, Span<Quaterniond> rotations)
    {
        CheckFrame(frame);
        CheckBuffer(rotations.Length, nameof(rotations));
        for (int i = 0; i < NodeCount; i++)
        {
            rotations[i] = LocalRotation(frame, i);
        }
    }

    /// <summary>Computes every node's local rotation for one frame, into a new array.</summary>
    /// <param name="frame">One frame's values (<see cref="BvhSkeleton.ChannelCount"/> of them), such as <see cref="BvhData.GetFrame(int)"/> of a 0-based frame number.</param>
    /// <returns><see cref="NodeCount"/> unit quaternions, by <see cref="BvhJoint.Index"/>, as <see cref="ComputeLocalRotations(ReadOnlySpan{double}, Span{Quaterniond})"/> gives them.</returns>
    /// <exception cref="ArgumentException"><paramref name="frame"/> holds too few values.</exception>
    public Quaterniond[] ComputeLocalRotations(ReadOnlySpan<double> frame)
    {
        var rotations = new Quaterniond[NodeCount];
        ComputeLocalRotations(frame, rotations);
        return rotations;
    }

    /// <summary>Computes every node's world rotation, the rotation of <c>M'</c>, for one frame.</summary>
    /// <param name="frame">One frame's values (<see cref="BvhSkeleton.ChannelCount"/> of them).</param>
    /// <param name="rotations">Receives <see cref="NodeCount"/> unit quaternions, by <see cref="BvhJoint.Index"/>.</param>
    /// <remarks>
    /// A root's is its local rotation; any other node's is <c>parent world * local</c> (Hamilton product, the local
    /// rotation applied first), as <c>M' = parent M' * M</c> composes. <c>ToMatrix()</c> of it is the rotation block of
    /// <see cref="ComputeWorldMatrices(ReadOnlySpan{double}, Span{Matrix4d})"/> to rounding; the sign is the product's.
    /// </remarks>
    /// <exception cref="ArgumentException">A buffer is too short.</exception>
    public void ComputeWorldRotations(ReadOnlySpan<double> frame, Span<Quaterniond> rotations)
    {
        ComputeLocalRotations(frame, rotations);
        ComposeWorldRotations(rotations);
    }

    /// <summary>Computes every node's world rotation for one frame, into a new array.</summary>
    /// <param name="frame">One frame's values (<see cref="BvhSkeleton.ChannelCount"/> of them), such as <see cref="BvhData.GetFrame(int)"/> of a 0-based frame number.</param>
    /// <returns><see cref="NodeCount"/> unit quaternions, by <see cref="BvhJoint.Index"/>, as <see cref="ComputeWorldRotations(ReadOnlySpan{double}, Span{Quaterniond})"/> gives them.</returns>
    /// <exception cref="ArgumentException"><paramref name="frame"/> holds too few values.</exception>
    public Quaterniond[] ComputeWorldRotations(ReadOnlySpan<double> frame)
    {
        var rotations = new Quaterniond[NodeCount];
        ComputeWorldRotations(frame, rotations);
        return rotations;
    }

    /// <summary>Computes every node's local translation, the <c>T</c> of <c>M = T * R</c>, for one frame.</summary>
    /// <param name="frame">One frame's values (<see cref="BvhSkeleton.ChannelCount"/> of them).</param>
    /// <param name="translations">Receives <see cref="NodeCount"/> vectors, by <see cref="BvhJoint.Index"/>, in the file's length unit.</param>
    /// <remarks>The OFFSET, with position channels replacing or adding to their axes as <see cref="TranslationMode"/> says:
    /// the translation of <see cref="ComputeLocalMatrix"/>, relative to the parent.</remarks>
    /// <exception cref="ArgumentException">A buffer is too short.</exception>
    public void ComputeLocalTranslations(ReadOnlySpan<double> frame, Span<Vector3d> translations)
    {
        CheckFrame(frame);
        CheckBuffer(translations.Length, nameof(translations));
        for (int i = 0; i < NodeCount; i++)
        {
            translations[i] = LocalTranslation(frame, i);
        }
    }

    /// <summary>Computes every node's local translation for one frame, into a new array.</summary>
    /// <param name="frame">One frame's values (<see cref="BvhSkeleton.ChannelCount"/> of them), such as <see cref="BvhData.GetFrame(int)"/> of a 0-based frame number.</param>
    /// <returns><see cref="NodeCount"/> vectors, by <see cref="BvhJoint.Index"/>, as <see cref="ComputeLocalTranslations(ReadOnlySpan{double}, Span{Vector3d})"/> gives them.</returns>
    /// <exception cref="ArgumentException"><paramref name="frame"/> holds too few values.</exception>
    public Vector3d[] ComputeLocalTranslations(ReadOnlySpan<double> frame)
    {
        var translations = new Vector3d[NodeCount];
        ComputeLocalTranslations(frame, translations);
        return translations;
    }

    /// <summary>Turns local rotations, by node index, into world rotations in place: <c>world = parent world * local</c>.</summary>
    internal void ComposeWorldRotations(Span<Quaterniond> rotations)
    {
        for (int i = 0; i < NodeCount; i++)
        {
            int parent = _parents[i];
            if (parent >= 0)
            {
                rotations[i] = rotations[parent] * rotations[i];
            }
        }
    }

    /// <summary>Throws when an output buffer holds fewer than <see cref="NodeCount"/> values.</summary>
    internal void CheckBuffer(int length, string name)
    {
        if (length < NodeCount)
        {
            throw new ArgumentException($"The buffer holds {length} values; {NodeCount} are needed.", name);
        }
    }
}
