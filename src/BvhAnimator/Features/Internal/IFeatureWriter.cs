namespace BvhAnimator.Internal;

/// <summary>Where <see cref="Features.FeaturesFrameSink"/> writes: the archive or the CSV.</summary>
internal interface IFeatureWriter : IDisposable
{
    /// <summary>One frame's pose, as it arrives: its time, local rotations and translations (by <see cref="BvhJoint.Index"/>).</summary>
    void WritePose(double time, ReadOnlySpan<Quaterniond> rotations, ReadOnlySpan<Vector3d> translations);

    /// <summary>One frame's features, in frame order, once its neighbours are known.</summary>
    void WriteFeatures(FeatureFrame frame);

    /// <summary>Writes what follows the last frame and flushes the output.</summary>
    void Complete();
}
