namespace BvhAnimator.Internal;

/// <summary>
/// What every sink that evaluates poses keeps: its writer (given, or made when the sink begins, for the source's skeleton, frame
/// time and name), forward kinematics of the skeleton it began with, and one frame's pose.
/// </summary>
/// <typeparam name="TWriter">The writer the poses go to.</typeparam>
/// <typeparam name="TPose">One node's pose: a position, a rotation or a matrix.</typeparam>
internal sealed class PoseSinkState<TWriter, TPose>
    where TWriter : class
{
    private readonly Func<BvhSkeleton, double, string, TWriter>? _open;
    private TWriter? _writer;
    private ForwardKinematics? _kinematics;

    /// <summary>For a writer the caller made (and owns).</summary>
    public PoseSinkState(TWriter writer, BvhTranslationMode translationMode)
    {
        ArgumentNullException.ThrowIfNull(writer);
        _writer = writer;
        TranslationMode = Guard.Defined(translationMode);
    }

    /// <summary>For a writer made by <paramref name="open"/> when the sink begins (and owned by the sink).</summary>
    public PoseSinkState(Func<BvhSkeleton, double, string, TWriter> open, BvhTranslationMode translationMode)
    {
        _open = open;
        TranslationMode = Guard.Defined(translationMode);
    }

    /// <summary>How position channels combine with OFFSETs.</summary>
    public BvhTranslationMode TranslationMode { get; }

    /// <summary>Whether the sink made its writer, so disposes it.</summary>
    public bool OwnsWriter => _open is not null;

    /// <summary>The writer; for one made at <see cref="Begin"/>, only after it.</summary>
    public TWriter Writer => _writer ?? throw new InvalidOperationException("Begin was not called.");

    /// <summary>The writer when there is one yet.</summary>
    public TWriter? WriterOrNull => _writer;

    /// <summary>The forward kinematics of the skeleton begun with.</summary>
    public ForwardKinematics Kinematics => _kinematics ?? throw new InvalidOperationException("Begin was not called.");

    /// <summary>One frame's pose, a value per node.</summary>
    public TPose[] Pose { get; private set; } = [];

    /// <summary>Makes the writer if the sink makes it, and the forward kinematics and pose for <paramref name="skeleton"/>.</summary>
    public void Begin(BvhSkeleton skeleton, double frameTime, string sourceName)
    {
        ArgumentNullException.ThrowIfNull(skeleton);
        ArgumentNullException.ThrowIfNull(sourceName);
        _writer ??= _open!(skeleton, frameTime, sourceName);
        _kinematics = new ForwardKinematics(skeleton, TranslationMode);
        Pose = new TPose[_kinematics.NodeCount];
    }

    /// <summary>A worker's own forward kinematics, for the parallel pipeline's formatters.</summary>
    public ForwardKinematics WorkerKinematics(BvhSkeleton writerSkeleton) => new(_kinematics?.Skeleton ?? writerSkeleton, TranslationMode);
}
