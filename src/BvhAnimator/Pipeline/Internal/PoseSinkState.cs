namespace BvhAnimator.Internal;

/// <summary>
/// What every sink that evaluates poses keeps: its writer (made when the sink begins, for the source's skeleton, frame time and
/// name, and owned by the sink), forward kinematics of the skeleton it began with, and one frame's pose.
/// </summary>
/// <typeparam name="TWriter">The writer the poses go to.</typeparam>
/// <typeparam name="TPose">One node's pose: a position, a rotation or a matrix.</typeparam>
internal sealed class PoseSinkState<TWriter, TPose>
    where TWriter : class
{
    private readonly Func<BvhSkeleton, double, string, TWriter> _open;
    private TWriter? _writer;
    private ForwardKinematics? _kinematics;

    /// <summary>For a writer made by <paramref name="open"/> when the sink begins.</summary>
    public PoseSinkState(Func<BvhSkeleton, double, string, TWriter> open, BvhTranslationMode translationMode)
    {
        _open = open;
        TranslationMode = Guard.Defined(translationMode);
    }

    /// <summary>How position channels combine with OFFSETs.</summary>
    public BvhTranslationMode TranslationMode { get; }

    /// <summary>The writer, after <see cref="Begin"/>.</summary>
    public TWriter Writer => _writer ?? throw new InvalidOperationException("Begin was not called.");

    /// <summary>The writer when there is one yet.</summary>
    public TWriter? WriterOrNull => _writer;

    /// <summary>The forward kinematics of the skeleton begun with.</summary>
    public ForwardKinematics Kinematics => _kinematics ?? throw new InvalidOperationException("Begin was not called.");

    /// <summary>One frame's pose, a value per node.</summary>
    public TPose[] Pose { get; private set; } = [];

    /// <summary>Makes the writer, and the forward kinematics and pose for <paramref name="skeleton"/>.</summary>
    public void Begin(BvhSkeleton skeleton, double frameTime, string sourceName)
    {
        ArgumentNullException.ThrowIfNull(skeleton);
        ArgumentNullException.ThrowIfNull(sourceName);
        _writer ??= _open(skeleton, frameTime, sourceName);
        _kinematics = new ForwardKinematics(skeleton, TranslationMode);
        Pose = new TPose[_kinematics.NodeCount];
    }

    /// <summary>A worker's own forward kinematics, for the parallel pipeline's formatters.</summary>
    public ForwardKinematics WorkerKinematics() => new(Kinematics.Skeleton, TranslationMode);
}
