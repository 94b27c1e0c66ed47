namespace BvhAnimator;

/// <content>Evaluation by frame number into new arrays, and local and world rotations as quaternions and local translations.</content>
public sealed partial class ForwardKinematics
{
    /// <summary>Computes every node's world position for frame <paramref name="frame"/> of <see cref="Data"/>.</summary>
    /// <param name="frame">The 0-based frame number.</param>
    /// <returns><see cref="NodeCount"/> positions, by <see cref="BvhJoint.Index"/>, in the file's length unit.</returns>
    /// <exception cref="InvalidOperationException">This instance was built from a skeleton, without a take.</exception>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="frame"/> is not a frame of the take.</exception>
    public Vector3d[] ComputePositions(int frame)
    {
        var positions = new Vector3d[NodeCount];
        ComputePositions(FrameValues(frame), positions);
        return positions;
    }

    /// <summary>Computes every node's world transform <c>M'</c> for frame <paramref name="frame"/> of <see cref="Data"/>.</summary>
    /// <param name="frame">The 0-based frame number.</param>
    /// <returns><see cref="NodeCount"/> matrices, by <see cref="BvhJoint.Index"/>, column-vector convention.</returns>
    /// <exception cref="InvalidOperationException">This instance was built from a skeleton, without a take.</exception>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="frame"/> is not a frame of the take.</exception>
    public Matrix4d[] ComputeWorldMatrices(int frame)
    {
        var worldMatrices = new Matrix4d[NodeCount];
        ComputeWorldMatrices(FrameValues(frame), worldMatrices);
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

    /// <summary>Computes every node's local rotation for frame <paramref name="frame"/> of <see cref="Data"/>.</summary>
    /// <param name="frame">The 0-based frame number.</param>
    /// <returns><see cref="NodeCount"/> unit quaternions, by <see cref="BvhJoint.Index"/>, as <see cref="ComputeLocalRotations(ReadOnlySpan{double}, Span{Quaterniond})"/> gives them.</returns>
    /// <exception cref="InvalidOperationException">This instance was built from a skeleton, without a take.</exception>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="frame"/> is not a frame of the take.</exception>
    public Quaterniond[] ComputeLocalRotations(int frame)
    {
        var rotations = new Quaterniond[NodeCount];
        ComputeLocalRotations(FrameValues(frame), rotations);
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

    /// <summary>Computes every node's world rotation for frame <paramref name="frame"/> of <see cref="Data"/>.</summary>
    /// <param name="frame">The 0-based frame number.</param>
    /// <returns><see cref="NodeCount"/> unit quaternions, by <see cref="BvhJoint.Index"/>, as <see cref="ComputeWorldRotations(ReadOnlySpan{double}, Span{Quaterniond})"/> gives them.</returns>
    /// <exception cref="InvalidOperationException">This instance was built from a skeleton, without a take.</exception>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="frame"/> is not a frame of the take.</exception>
    public Quaterniond[] ComputeWorldRotations(int frame)
    {
        var rotations = new Quaterniond[NodeCount];
        ComputeWorldRotations(FrameValues(frame), rotations);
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

    /// <summary>Computes every node's local translation for frame <paramref name="frame"/> of <see cref="Data"/>.</summary>
    /// <param name="frame">The 0-based frame number.</param>
    /// <returns><see cref="NodeCount"/> vectors, by <see cref="BvhJoint.Index"/>, as <see cref="ComputeLocalTranslations(ReadOnlySpan{double}, Span{Vector3d})"/> gives them.</returns>
    /// <exception cref="InvalidOperationException">This instance was built from a skeleton, without a take.</exception>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="frame"/> is not a frame of the take.</exception>
    public Vector3d[] ComputeLocalTranslations(int frame)
    {
        var translations = new Vector3d[NodeCount];
        ComputeLocalTranslations(FrameValues(frame), translations);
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

    private ReadOnlySpan<double> FrameValues(int frame)
    {
        BvhData data = Data ?? throw new InvalidOperationException("This ForwardKinematics was built from a skeleton; build it from a BvhData to evaluate by frame number.");
        ArgumentOutOfRangeException.ThrowIfNegative(frame);
        ArgumentOutOfRangeException.ThrowIfGreaterThanOrEqual(frame, data.FrameCount);
        return data.GetFrame(frame);
    }
}
