namespace BvhAnimator.Internal;

/// <summary>Where <see cref="Features.FeaturesFrameSink"/> writes: the archive or the CSV.</summary>
internal interface IFeatureWriter : IDisposable
{
    /// <summary>Whether <see cref="WritePose"/> writes the poses (else they need not be computed).</summary>
    bool WritesPoses { get; }

    /// <summary>
    /// One frame's pose, in frame order, as it arrives: its time and its rows of the joints' local rotations (4 per joint, in the
    /// options' quaternion order) and translations (3 per joint), over <see cref="NpzSkeleton.Joints"/>; empty when the writer
    /// does not write poses (<see cref="WritesPoses"/>).
    /// </summary>
    void WritePose(double time, ReadOnlySpan<double> rotationRow, ReadOnlySpan<double> translationRow);

    /// <summary>One frame's features, in frame order, once its neighbours are known.</summary>
    void WriteFeatures(FeatureFrame frame);

    /// <summary>Writes what follows the last frame and flushes the output.</summary>
    void Complete();
}
