using BvhAnimator.Internal;

namespace BvhAnimator;

/// <summary>
/// Frames of a take, pulled one at a time: the start of every export (source → edits → forward kinematics → sink,
/// driven by <see cref="FramePipeline.Run"/>).
/// </summary>
/// <remarks>
/// <para>
/// A source carries the <see cref="Skeleton"/> its frames are of, the <see cref="FrameTime"/>, the <see cref="SourceName"/>
/// used in messages and, when it is known in advance, the <see cref="FrameCount"/>. Each <see cref="MoveNext"/> moves to the
/// next frame; <see cref="Index"/>, <see cref="Time"/> and <see cref="Values"/> then describe it.
/// </para>
/// <para>
/// Sources are made from a <see cref="BvhReader"/> (<see cref="FromReader"/>, streaming in constant memory), from a
/// <see cref="BvhData"/> (<see cref="FromData"/>), and from another source: <see cref="Resample"/> and the per-frame edits
/// (<see cref="ChangeBasis"/>, <see cref="ChangeRotationOrder"/>, <see cref="Scale"/>, <see cref="ConvertTranslation"/>, <see cref="RemoveJoints(string, BvhTranslationMode)"/>, <see cref="KeepJoints(string, BvhTranslationMode)"/>, <see cref="RenameJoints"/>), which
/// give the very values <see cref="BvhEdit"/>'s functions of the same names give for a whole take. A source that wraps
/// another owns it: disposing it disposes the inner one.
/// </para>
/// <para>
/// Errors are raised as they happen; a <see cref="BvhOverflowException"/> raised while a frame is produced has no file or frame
/// yet: <see cref="FramePipeline.Run"/> fills them in (from <see cref="SourceName"/> and <see cref="Index"/>, which a source
/// sets before it computes the frame). An instance is not thread-safe.
/// </para>
/// </remarks>
public abstract class FrameSource : IDisposable
{
    /// <summary>Sets up the source, positioned before its first frame (<see cref="Index"/> is -1).</summary>
    /// <param name="skeleton">The hierarchy the frames are of.</param>
    /// <param name="frameTime">Seconds per frame, finite and not negative.</param>
    /// <param name="sourceName">The name used in messages, usually the file's.</param>
    /// <param name="frameCount">The number of frames <see cref="MoveNext"/> will give, when it is known; null otherwise.</param>
    /// <exception cref="ArgumentNullException"><paramref name="skeleton"/> or <paramref name="sourceName"/> is null.</exception>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="frameCount"/> is negative, or <paramref name="frameTime"/> is negative or not finite.</exception>
    protected FrameSource(BvhSkeleton skeleton, double frameTime, string sourceName, int? frameCount)
    {
        ArgumentNullException.ThrowIfNull(skeleton);
        ArgumentNullException.ThrowIfNull(sourceName);
        if (!double.IsFinite(frameTime) || frameTime < 0.0)
        {
            throw new ArgumentOutOfRangeException(nameof(frameTime), frameTime, "The frame time must be finite and not negative.");
        }

        if (frameCount is int count)
        {
            ArgumentOutOfRangeException.ThrowIfNegative(count, nameof(frameCount));
        }

        Skeleton = skeleton;
        FrameTime = frameTime;
        SourceName = sourceName;
        FrameCount = frameCount;
    }

    /// <summary>The hierarchy the frames are of: <see cref="Values"/> holds its <see cref="BvhSkeleton.ChannelCount"/> values, in CHANNELS order.</summary>
    public BvhSkeleton Skeleton { get; }

    /// <summary>Seconds per frame.</summary>
    public double FrameTime { get; }

    /// <summary>The name used in messages, usually the file's.</summary>
    public string SourceName { get; }

    /// <summary>
    /// The number of frames <see cref="MoveNext"/> gives in all, or null when it is not known in advance (a lenient reader,
    /// which keeps the frames a short file has).
    /// </summary>
    public int? FrameCount { get; }

    /// <summary>
    /// The current frame's 0-based number: the frame's number in the file for <see cref="FromReader"/> and <see cref="FromData"/>
    /// (so a range starting at 10 begins at 10), the resampled frame's number after <see cref="Resample"/>. -1 before the first
    /// <see cref="MoveNext"/>; set before the frame is computed, so that an error names it.
    /// </summary>
    public int Index { get; protected set; } = -1;

    /// <summary>The current frame's time in seconds: the time the writers write. <c>Index * FrameTime</c>, except for a source that samples chosen times (<see cref="SampledFrameSource.AtTimes"/>).</summary>
    public virtual double Time => Index * FrameTime;

    /// <summary>The current frame's values, in CHANNELS order (<see cref="BvhJoint.ChannelOffset"/>): positions in the file's unit, angles in degrees.</summary>
    /// <remarks>Valid until the next <see cref="MoveNext"/>; empty before the first frame.</remarks>
    public abstract ReadOnlySpan<double> Values { get; }

    /// <summary>Frames <c>[start, end)</c> (0-based) of a reader, read one at a time in constant memory.</summary>
    /// <param name="reader">A reader positioned at its first frame; it is not disposed with the source.</param>
    /// <param name="start">The first frame given; frames before it are read (and checked) but not given.</param>
    /// <param name="end">One past the last frame given; frames past the file's end are not an error.</param>
    /// <param name="progress">Told the number of frames read so far, every 1,024 frames and at the end.</param>
    /// <returns>
    /// The source. Once every declared frame is read, its last <see cref="MoveNext"/> checks what follows them in the file
    /// (warnings in <see cref="BvhReader.Warnings"/>); a range that ends before the last frame leaves the rest unread.
    /// <see cref="FrameCount"/> is null for a lenient reader.
    /// </returns>
    /// <exception cref="ArgumentNullException"><paramref name="reader"/> is null.</exception>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="start"/> is negative.</exception>
    public static FrameSource FromReader(BvhReader reader, int start = 0, int end = int.MaxValue, IProgress<int>? progress = null)
    {
        ArgumentNullException.ThrowIfNull(reader);
        ArgumentOutOfRangeException.ThrowIfNegative(start);
        return new ReaderFrameSource(reader, start, end, progress);
    }

    /// <summary>Frames <c>[start, end)</c> (0-based) of a take in memory.</summary>
    /// <param name="data">The take.</param>
    /// <param name="start">The first frame given.</param>
    /// <param name="end">One past the last frame given; clamped to the take.</param>
    /// <returns>The source; its <see cref="FrameCount"/> is <c>max(0, min(end, data.FrameCount) - start)</c>.</returns>
    /// <exception cref="ArgumentNullException"><paramref name="data"/> is null.</exception>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="start"/> is negative.</exception>
    public static FrameSource FromData(BvhData data, int start = 0, int end = int.MaxValue)
    {
        ArgumentNullException.ThrowIfNull(data);
        ArgumentOutOfRangeException.ThrowIfNegative(start);
        return new DataFrameSource(data, start, end);
    }

    /// <summary>Moves to the next frame.</summary>
    /// <returns><see langword="false"/> after the last frame (and from then on).</returns>
    /// <exception cref="BvhFormatException">A read frame is malformed.</exception>
    /// <exception cref="BvhOverflowException">A computed value is not finite (without the file and frame: see the remarks).</exception>
    public abstract bool MoveNext();

    /// <summary>This source resampled to <paramref name="fps"/> frames per second, as <see cref="BvhResampler"/> does (holding two frames).</summary>
    /// <param name="fps">The new frame rate, positive and finite.</param>
    /// <param name="interpolation">SLERP (rotations) and linear (the rest) per joint, or the nearest frame.</param>
    /// <returns>
    /// A source of the resampled frames, numbered from 0 (this source's first frame is time 0) with <c>FrameTime = 1 / fps</c>;
    /// it owns this one.
    /// </returns>
    /// <exception cref="InvalidOperationException"><see cref="FrameCount"/> is not known, or this source has started.</exception>
    /// <exception cref="ArgumentOutOfRangeException">The rate is not positive and finite, the interpolation is not defined, or resampling makes more than <see cref="int.MaxValue"/> frames.</exception>
    /// <exception cref="BvhOverflowException">The last frame's time is not finite; the message names this source and that frame (counted from this source's first).</exception>
    public FrameSource Resample(double fps, InterpolationMode interpolation = InterpolationMode.Slerp) =>
        Named(() => new ResampledFrameSource(Unstarted(), fps, interpolation));

    /// <summary>This source's mirror image, frame by frame, as <see cref="BvhEdit.Mirror"/>: each node at the reflection of its partner's world position.</summary>
    /// <param name="axis">The normal of the mirror, a plane through the origin: <see cref="MirrorAxis.X"/> swaps left and right in a Y-up take.</param>
    /// <param name="pairs">The partners, of this source's <see cref="Skeleton"/>; by default <see cref="MirrorPairs.Find"/>'s.</param>
    /// <param name="translationMode">The convention this source's position channels follow; the result follows it too.</param>
    /// <returns>A source of the mirrored frames, on the mirrored skeleton; it owns this one.</returns>
    /// <exception cref="ArgumentException"><paramref name="pairs"/> are another skeleton's.</exception>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="axis"/> or <paramref name="translationMode"/> is not defined.</exception>
    /// <exception cref="BvhOverflowException">A mirrored OFFSET is not finite; the message names this source and the joint.</exception>
    /// <exception cref="InvalidOperationException">This source has started.</exception>
    public FrameSource Mirror(MirrorAxis axis = MirrorAxis.X, MirrorPairs? pairs = null, BvhTranslationMode translationMode = BvhTranslationMode.Replace)
    {
        MirrorPairs partners = BvhEdit.PairsOf(Skeleton, pairs);
        return Named(() => new EditedFrameSource(Unstarted(), MirrorEdit.Create(partners, axis, translationMode)));
    }

    /// <summary>This source in another coordinate frame, frame by frame, as <see cref="BvhEdit.ChangeBasis"/>.</summary>
    /// <param name="basis">The change of basis: orthonormal, without translation (for example <see cref="BvhEdit.YUpToZUp"/>).</param>
    /// <param name="translationMode">The convention this source's position channels follow; the result's is <see cref="BvhTranslationMode.Replace"/>.</param>
    /// <returns>A source of the edited frames, on the edited skeleton; it owns this one.</returns>
    /// <exception cref="ArgumentException">The basis is not orthonormal or has a translation.</exception>
    /// <exception cref="InvalidOperationException">This source has started.</exception>
    public FrameSource ChangeBasis(in Matrix4d basis, BvhTranslationMode translationMode = BvhTranslationMode.Replace) =>
        new EditedFrameSource(Unstarted(), RebuildEdit.ChangeBasis(Skeleton, basis, translationMode));

    /// <summary>This source with one Euler order for every joint's rotation channels, frame by frame, as <see cref="BvhEdit.ChangeRotationOrder"/>.</summary>
    /// <param name="order">The new order.</param>
    /// <returns>A source of the edited frames, on the edited skeleton; it owns this one.</returns>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="order"/> is not defined.</exception>
    /// <exception cref="InvalidOperationException">This source has started.</exception>
    public FrameSource ChangeRotationOrder(EulerOrder order) =>
        new EditedFrameSource(Unstarted(), RebuildEdit.ChangeRotationOrder(Skeleton, order));

    /// <summary>This source with every length multiplied by <paramref name="factor"/> (OFFSETs and position channels), as <see cref="BvhEdit.Scale"/>.</summary>
    /// <param name="factor">The scale factor, finite and non-zero.</param>
    /// <returns>A source of the edited frames, on the scaled skeleton; it owns this one.</returns>
    /// <exception cref="ArgumentOutOfRangeException">The factor is zero or not finite.</exception>
    /// <exception cref="BvhOverflowException">A scaled OFFSET is not finite; the message names this source and the joint.</exception>
    /// <exception cref="InvalidOperationException">This source has started.</exception>
    public FrameSource Scale(double factor) => Named(() => new EditedFrameSource(Unstarted(), new ScaleEdit(Skeleton, factor)));

    /// <summary>This source with its position channels rewritten from one translation convention to the other, as <see cref="BvhEdit.ConvertTranslation"/>.</summary>
    /// <param name="from">The convention this source follows.</param>
    /// <param name="to">The convention of the result.</param>
    /// <returns>A source of the edited frames; it owns this one.</returns>
    /// <exception cref="ArgumentOutOfRangeException">A mode is not defined.</exception>
    /// <exception cref="InvalidOperationException">This source has started.</exception>
    public FrameSource ConvertTranslation(BvhTranslationMode from, BvhTranslationMode to) =>
        new EditedFrameSource(Unstarted(), new TranslationEdit(Skeleton, from, to));

    /// <summary>The frames of <paramref name="sources"/> one after the other, unchanged, as <see cref="BvhEdit.Concatenate"/>.</summary>
    /// <param name="sources">Takes of one hierarchy (names, parents, End Sites and channels, in file order) and one frame time; the first's skeleton (its OFFSETs) is the result's.</param>
    /// <returns>A source numbered from 0 across the takes; its <see cref="FrameCount"/> is the sum when every source knows its own. It owns the sources.</returns>
    /// <exception cref="ArgumentException">There is no source, or a source's hierarchy or frame time (by more than 1e-9 relative) is not the first's: the message names the take and the first difference.</exception>
    /// <exception cref="InvalidOperationException">A source has started.</exception>
    public static FrameSource Concatenate(params FrameSource[] sources) => Concatenate(sources, alignRoot: false);

    /// <summary>The frames of <paramref name="sources"/> one after the other, as <see cref="BvhEdit.Concatenate"/>; with <paramref name="alignRoot"/>, each take starts where the one before ended.</summary>
    /// <param name="sources">Takes of one hierarchy and one frame time (see <see cref="Concatenate(FrameSource[])"/>); resample them first (<see cref="Resample"/>) to join takes of other rates.</param>
    /// <param name="alignRoot">
    /// Whether every frame of each take after the first is moved as one rigid body on the ground (Y up): turned about +Y by the
    /// difference of headings, then shifted along x and z, so that its first frame's root stands where the previous take's last
    /// frame (as given) left it, facing the same way; its height is kept. The heading is the angle about +Y of the first root's
    /// local +Z projected on the ground. Position channels are read and written as <see cref="BvhTranslationMode.Replace"/>; a root turns
    /// when it has three rotation channels (or a Yrotation alone) and moves along the axes it has position channels for.
    /// </param>
    /// <returns>A source numbered from 0 across the takes; it owns the sources.</returns>
    /// <exception cref="ArgumentException">There is no source, or a source's hierarchy or frame time is not the first's.</exception>
    /// <exception cref="InvalidOperationException">A source has started.</exception>
    public static FrameSource Concatenate(IEnumerable<FrameSource> sources, bool alignRoot)
    {
        ArgumentNullException.ThrowIfNull(sources);
        return new ConcatenatedFrameSource([.. sources], alignRoot);
    }

    /// <summary>This source's motion on another skeleton, frame by frame, as <see cref="BvhEdit.Retarget"/> (see <see cref="BvhRetargeter"/>).</summary>
    /// <param name="target">The skeleton the motion is put on: its hierarchy, OFFSETs and channel layout.</param>
    /// <param name="options">The joint map and the up axis the hip heights are measured along; the defaults when null.</param>
    /// <returns>A source of the retargeted frames, on <paramref name="target"/>; it owns this one.</returns>
    /// <exception cref="ArgumentException">A map pair names no joint of its skeleton, or a target joint twice.</exception>
    /// <exception cref="InvalidOperationException">This source has started.</exception>
    public FrameSource Retarget(BvhSkeleton target, RetargetOptions? options = null) =>
        new BvhRetargeter(Skeleton, target, options).Retarget(Unstarted());

    /// <summary>
    /// This source with the take put in place: the first root's world position along the two horizontal axes is exactly 0 in
    /// every frame, its height and every rotation kept (the heading is not removed), every node moved with it, as
    /// <see cref="BvhEdit.InPlace"/>. A take with several roots moves them all by the first root's path.
    /// </summary>
    /// <param name="up">Which axis is up: the other two are zeroed.</param>
    /// <param name="translationMode">How this source's position channels combine with OFFSETs; the result follows the same.</param>
    /// <returns>A source of the edited frames; roots gain the horizontal position channels they need. It owns this one.</returns>
    /// <remarks><see cref="RootMotion"/> measures what is removed (and the heading) from the frames before this edit.</remarks>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="up"/> or <paramref name="translationMode"/> is not defined.</exception>
    /// <exception cref="InvalidOperationException">This source has started.</exception>
    public FrameSource InPlace(UpAxis up = UpAxis.Y, BvhTranslationMode translationMode = BvhTranslationMode.Replace) =>
        new EditedFrameSource(Unstarted(), RootTranslationEdit.Create(Skeleton, RootTranslationEdit.Horizontal(up), translationMode));

    /// <summary>
    /// This source moved so that the first root is at the origin in every frame: every node's world position becomes its position
    /// minus the first root's (world axes; rotations kept), as <see cref="BvhEdit.RootRelative"/> and <c>positions --root-relative</c>.
    /// </summary>
    /// <param name="translationMode">How this source's position channels combine with OFFSETs; the result follows the same.</param>
    /// <returns>A source of the edited frames; roots gain the position channels they need. It owns this one.</returns>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="translationMode"/> is not defined.</exception>
    /// <exception cref="InvalidOperationException">This source has started.</exception>
    public FrameSource RootRelative(BvhTranslationMode translationMode = BvhTranslationMode.Replace) =>
        new EditedFrameSource(Unstarted(), RootTranslationEdit.Create(Skeleton, [true, true, true], translationMode));
    /// <summary>This source without the joints whose names match <paramref name="patterns"/>, each folded into its children, as <see cref="BvhEdit.RemoveJoints(BvhData, string, BvhTranslationMode)"/>.</summary>
    /// <param name="patterns">Comma-separated joint names with <c>*</c> and <c>?</c>, any case (as <see cref="NodeSelection.Parse"/>); they match joints, never End Sites.</param>
    /// <param name="translationMode">The convention this source's position channels follow; the result keeps it.</param>
    /// <returns>A source of the edited frames, on the edited skeleton; it owns this one.</returns>
    /// <exception cref="ArgumentException">A pattern is empty, or every joint would be removed.</exception>
    /// <exception cref="KeyNotFoundException">A pattern matches no joint.</exception>
    /// <exception cref="InvalidOperationException">This source has started.</exception>
    public FrameSource RemoveJoints(string patterns, BvhTranslationMode translationMode = BvhTranslationMode.Replace) =>
        new EditedFrameSource(Unstarted(), RemoveJointsEdit.Create(Skeleton, () => JointSets.Match(Skeleton, patterns), translationMode, nameof(patterns)));

    /// <summary>This source without <paramref name="joints"/>, each folded into its children, as <see cref="BvhEdit.RemoveJoints(BvhData, IEnumerable{BvhJoint}, BvhTranslationMode)"/>.</summary>
    /// <param name="joints">Joints of <see cref="Skeleton"/> (not End Sites).</param>
    /// <param name="translationMode">The convention this source's position channels follow; the result keeps it.</param>
    /// <returns>A source of the edited frames, on the edited skeleton; it owns this one.</returns>
    /// <exception cref="ArgumentException">A joint is not one of this skeleton's, or is an End Site; or every joint would be removed.</exception>
    /// <exception cref="InvalidOperationException">This source has started.</exception>
    public FrameSource RemoveJoints(IEnumerable<BvhJoint> joints, BvhTranslationMode translationMode = BvhTranslationMode.Replace) =>
        new EditedFrameSource(Unstarted(), RemoveJointsEdit.Create(Skeleton, () => JointSets.Of(Skeleton, joints, nameof(joints)), translationMode, nameof(joints)));

    /// <summary>This source with only the joints whose names match <paramref name="patterns"/>: every other joint removed, as <see cref="RemoveJoints(string, BvhTranslationMode)"/> does.</summary>
    /// <param name="patterns">Comma-separated joint names with <c>*</c> and <c>?</c>, any case; they match joints, never End Sites. Ancestors are not kept unless they match.</param>
    /// <param name="translationMode">The convention this source's position channels follow; the result keeps it.</param>
    /// <returns>A source of the edited frames, on the edited skeleton; it owns this one.</returns>
    /// <exception cref="ArgumentException">A pattern is empty.</exception>
    /// <exception cref="KeyNotFoundException">A pattern matches no joint.</exception>
    /// <exception cref="InvalidOperationException">This source has started.</exception>
    public FrameSource KeepJoints(string patterns, BvhTranslationMode translationMode = BvhTranslationMode.Replace) =>
        new EditedFrameSource(Unstarted(), RemoveJointsEdit.Create(Skeleton, () => JointSets.Complement(Skeleton, JointSets.Match(Skeleton, patterns)), translationMode, nameof(patterns)));

    /// <summary>This source with only <paramref name="joints"/>: every other joint removed, as <see cref="RemoveJoints(IEnumerable{BvhJoint}, BvhTranslationMode)"/> does.</summary>
    /// <param name="joints">Joints of <see cref="Skeleton"/> (not End Sites), at least one.</param>
    /// <param name="translationMode">The convention this source's position channels follow; the result keeps it.</param>
    /// <returns>A source of the edited frames, on the edited skeleton; it owns this one.</returns>
    /// <exception cref="ArgumentException">A joint is not one of this skeleton's, or is an End Site; or none is given.</exception>
    /// <exception cref="InvalidOperationException">This source has started.</exception>
    public FrameSource KeepJoints(IEnumerable<BvhJoint> joints, BvhTranslationMode translationMode = BvhTranslationMode.Replace) =>
        new EditedFrameSource(Unstarted(), RemoveJointsEdit.Create(Skeleton, () => JointSets.Complement(Skeleton, JointSets.Of(Skeleton, joints, nameof(joints))), translationMode, nameof(joints)));

    /// <summary>This source with joints renamed, as <see cref="BvhEdit.RenameJoints"/>.</summary>
    /// <param name="renames">Pairs of (a joint's name or <see cref="BvhJoint.UniqueName"/>, exactly; its new name).</param>
    /// <returns>A source of the same frames on the renamed skeleton; it owns this one.</returns>
    /// <exception cref="KeyNotFoundException">An old name is no joint's (End Sites are named after their joint).</exception>
    /// <exception cref="ArgumentException">A joint is renamed twice, a new name cannot be written in a BVH file, or two nodes would have the same name.</exception>
    /// <exception cref="InvalidOperationException">This source has started.</exception>
    public FrameSource RenameJoints(IEnumerable<KeyValuePair<string, string>> renames) =>
        new EditedFrameSource(Unstarted(), RenameEdit.Create(Skeleton, renames, nameof(renames)));

    /// <summary>Releases the source and any source it wraps.</summary>
    public void Dispose()
    {
        Dispose(disposing: true);
        GC.SuppressFinalize(this);
    }

    /// <summary>Releases what the source owns.</summary>
    /// <param name="disposing">Whether called from <see cref="Dispose()"/>.</param>
    protected virtual void Dispose(bool disposing)
    {
    }

    /// <summary>Makes a wrapping source; an overflow while it is set up (a scaled OFFSET, the last frame's time) is named after this source.</summary>
    private FrameSource Named(Func<FrameSource> make)
    {
        try
        {
            return make();
        }
        catch (BvhOverflowException e)
        {
            throw e.At(SourceName, -1);
        }
    }

    /// <summary>This source, checked not to have started: an edit or a resampler sees every frame.</summary>
    private FrameSource Unstarted() =>
        Index < 0 ? this : throw new InvalidOperationException("The source has started: wrap it before its first MoveNext.");
}
