using BvhAnimator.Internal;

namespace BvhAnimator;

/// <summary>Edits that make a new <see cref="BvhData"/> with the same motion in another form: range, rate, fewer or renamed joints, mirror image, in place, rotation order, scale, translation convention, axes.</summary>
/// <remarks>
/// Every edit keeps world positions (after the stated change of scale or axes, or the mirror image): the tests check
/// them through <see cref="ForwardKinematics"/>. The input is never modified. Angles are degrees.
/// </remarks>
public static class BvhEdit
{
    /// <summary>A change of basis from a Y-up to a Z-up frame: <c>Rx(90)</c>, so +Y becomes +Z and +Z becomes -Y.</summary>
    public static Matrix4d YUpToZUp => MatrixUtils.RotateX(90.0);

    /// <summary>A change of basis from a Z-up to a Y-up frame: <c>Rx(-90)</c>, the inverse of <see cref="YUpToZUp"/>.</summary>
    public static Matrix4d ZUpToYUp => MatrixUtils.RotateX(-90.0);

    /// <summary>
    /// From BVH's right-handed Y-up frame to Unity's left-handed Y-up frame: X is mirrored
    /// (<c>x' = -x</c>), as Unity's BVH importers do, so positions match what a Unity scene shows.
    /// </summary>
    public static Matrix4d RightToLeftHanded => MatrixUtils.Scale(-1.0, 1.0, 1.0);

    /// <summary>The most frames <see cref="Resample"/> makes.</summary>
    public static int MaxResampledFrames => 10_000_000;

    /// <summary>The most values (frames times channels, 128 MiB of doubles) <see cref="Resample"/> makes.</summary>
    public static long MaxResampledValues => 1L << 24;

    /// <summary>The number of frames resampling to <paramref name="fps"/> gives, <c>floor(lastFrameTime * fps + 1e-9) + 1</c>, without overflow.</summary>
    /// <param name="data">The take.</param>
    /// <param name="fps">The new frame rate, positive and finite.</param>
    /// <returns>The count (0 for a take without frames; <see cref="long.MaxValue"/> when it would not fit).</returns>
    /// <exception cref="BvhOverflowException">The last frame's time is not finite.</exception>
    public static long ResampledFrameCount(BvhData data, double fps)
    {
        ArgumentNullException.ThrowIfNull(data);
        if (!(fps > 0.0) || !double.IsFinite(fps))
        {
            throw new ArgumentOutOfRangeException(nameof(fps), fps, "The frame rate must be positive and finite.");
        }

        long count = FrameTiming.ResampledFrameCount(data.FrameCount, data.FrameTime, fps);
        return count >= 0 ? count : throw new BvhOverflowException(data.SourceName, data.FrameCount - 1, null, "time");
    }

    /// <summary>The number of frames resampling a take of <paramref name="frameCount"/> frames to <paramref name="fps"/> gives, <c>floor(lastFrameTime * fps + 1e-9) + 1</c>, without overflow: what a streamed source's <see cref="FrameSource.Resample"/> will count, known before it is made.</summary>
    /// <param name="frameCount">The take's frames.</param>
    /// <param name="frameTime">Its seconds per frame.</param>
    /// <param name="fps">The new frame rate, positive and finite.</param>
    /// <returns>The count: 0 for a take without frames, <see cref="long.MaxValue"/> when it would not fit, -1 when the last frame's time (<c>(frameCount - 1) * frameTime</c>) is not finite.</returns>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="frameCount"/> is negative, or <paramref name="fps"/> is not positive and finite.</exception>
    public static long ResampledFrameCount(int frameCount, double frameTime, double fps)
    {
        ArgumentOutOfRangeException.ThrowIfNegative(frameCount);
        if (!(fps > 0.0) || !double.IsFinite(fps))
        {
            throw new ArgumentOutOfRangeException(nameof(fps), fps, "The frame rate must be positive and finite.");
        }

        return FrameTiming.ResampledFrameCount(frameCount, frameTime, fps);
    }

    /// <summary>Frames <c>[start, end)</c> (0-based, end clamped to the take).</summary>
    /// <param name="data">The take.</param>
    /// <param name="start">The first frame kept.</param>
    /// <param name="end">One past the last frame kept.</param>
    /// <returns>A take of <c>end - start</c> frames with the same hierarchy.</returns>
    public static BvhData Slice(BvhData data, int start, int end)
    {
        ArgumentNullException.ThrowIfNull(data);
        end = Math.Min(end, data.FrameCount);
        ArgumentOutOfRangeException.ThrowIfNegative(start);
        ArgumentOutOfRangeException.ThrowIfGreaterThan(start, end);
        int channels = data.Skeleton.ChannelCount;
        double[] motion = data.Motion.Span.Slice(start * channels, (end - start) * channels).ToArray();
        return new BvhData(Clone(data.Skeleton, (j, _) => j.Offset, j => [.. j.Channels]), end - start, data.FrameTime, motion, data.SourceName);
    }

    /// <summary>Resamples the take to <paramref name="fps"/> frames per second.</summary>
    /// <param name="data">The take; one without frames gives an empty take at the new rate.</param>
    /// <param name="fps">The new frame rate.</param>
    /// <param name="interpolation">Nearest frame, or SLERP (rotations) and linear (positions) per joint.</param>
    /// <returns>Frames at <c>k / fps</c> seconds, up to the last frame's time.</returns>
    /// <exception cref="ArgumentOutOfRangeException">The result would exceed <see cref="MaxResampledFrames"/> frames or <see cref="MaxResampledValues"/> values (checked before anything is allocated).</exception>
    /// <remarks>
    /// A joint whose three rotation channels form an Euler order is interpolated through quaternions and written back in its own order;
    /// one with fewer rotation channels has its angles interpolated linearly. <see cref="BvhResampler"/> does the same for frames that
    /// arrive one at a time.
    /// </remarks>
    public static BvhData Resample(BvhData data, double fps, InterpolationMode interpolation = InterpolationMode.Slerp)
    {
        ArgumentNullException.ThrowIfNull(data);
        Guard.Defined(interpolation);
        if (!(fps > 0.0) || !double.IsFinite(fps))
        {
            throw new ArgumentOutOfRangeException(nameof(fps), fps, "The frame rate must be positive.");
        }

        if (data.FrameCount == 0)
        {
            // Nothing to sample: the same empty take at the new rate.
            return new BvhData(Clone(data.Skeleton, (j, _) => j.Offset, j => [.. j.Channels]), 0, 1.0 / fps, [], data.SourceName);
        }

        var resampler = new BvhResampler(data.Skeleton, data.FrameCount, data.FrameTime, fps, interpolation);
        long frames = resampler.FrameCount;
        int channels = data.Skeleton.ChannelCount;
        if (frames > MaxResampledFrames || frames * channels > MaxResampledValues)
        {
            throw new ArgumentOutOfRangeException(nameof(fps), fps, $"Resampling makes {frames} frames of {channels} channels; at most {MaxResampledFrames} frames and {MaxResampledValues} values are made.");
        }

        double[] motion = new double[frames * channels];
        int k = 0;
        for (int f = 0; f < data.FrameCount; f++)
        {
            resampler.Add(data.GetFrame(f));
            while (k < frames && resampler.TryRead(motion.AsSpan(k * channels, channels)))
            {
                k++;
            }
        }

        return new BvhData(Clone(data.Skeleton, (j, _) => j.Offset, j => [.. j.Channels]), k, resampler.FrameTime, motion, data.SourceName);
    }

    /// <summary>Scales every length uniformly: OFFSETs and position channels.</summary>
    /// <param name="data">The take.</param>
    /// <param name="factor">The scale factor, finite and non-zero.</param>
    /// <returns>The take with every world position multiplied by <paramref name="factor"/>.</returns>
    /// <exception cref="BvhOverflowException">A scaled OFFSET is not finite.</exception>
    public static BvhData Scale(BvhData data, double factor)
    {
        ArgumentNullException.ThrowIfNull(data);
        return new ScaleEdit(data.Skeleton, factor).ApplyToTake(data);
    }

    /// <summary>Puts a take in place: the first root's world position along the two horizontal axes is exactly 0 in every frame,
    /// its height and every rotation kept, every node moved with it; see <see cref="FrameSource.InPlace"/>.</summary>
    /// <param name="data">The take.</param>
    /// <param name="up">Which axis is up.</param>
    /// <param name="translationMode">How the take's position channels combine with OFFSETs.</param>
    /// <returns>The edited take; roots gain the horizontal position channels they need.</returns>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="up"/> or <paramref name="translationMode"/> is not defined.</exception>
    public static BvhData InPlace(BvhData data, UpAxis up = UpAxis.Y, BvhTranslationMode translationMode = BvhTranslationMode.Replace)
    {
        ArgumentNullException.ThrowIfNull(data);
        return RootTranslationEdit.Create(data.Skeleton, RootTranslationEdit.Horizontal(up), translationMode).ApplyToTake(data);
    }

    /// <summary>Moves a take so that its first root is at the origin in every frame (every node's world position minus the root's);
    /// see <see cref="FrameSource.RootRelative"/>.</summary>
    /// <param name="data">The take.</param>
    /// <param name="translationMode">How the take's position channels combine with OFFSETs.</param>
    /// <returns>The edited take; roots gain the position channels they need.</returns>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="translationMode"/> is not defined.</exception>
    public static BvhData RootRelative(BvhData data, BvhTranslationMode translationMode = BvhTranslationMode.Replace)
    {
        ArgumentNullException.ThrowIfNull(data);
        return RootTranslationEdit.Create(data.Skeleton, [true, true, true], translationMode).ApplyToTake(data);
    }

    /// <summary>Rewrites position channels from one translation convention to the other, keeping world positions.</summary>
    /// <param name="data">The take.</param>
    /// <param name="from">The convention the data is in.</param>
    /// <param name="to">The convention to write.</param>
    /// <returns>With <c>Replace</c> to <c>Add</c>, each position value becomes value - OFFSET axis; the other way, value + OFFSET axis.</returns>
    public static BvhData ConvertTranslation(BvhData data, BvhTranslationMode from, BvhTranslationMode to)
    {
        ArgumentNullException.ThrowIfNull(data);
        return new TranslationEdit(data.Skeleton, from, to).ApplyToTake(data);
    }

    /// <summary>Gives every joint's rotation channels one Euler order, with angles that give the same rotations.</summary>
    /// <param name="data">The take.</param>
    /// <param name="order">The new order, for example <see cref="EulerOrder.ZXY"/>.</param>
    /// <returns>Every joint with rotation channels gets three, in <paramref name="order"/>, after its position channels.</returns>
    public static BvhData ChangeRotationOrder(BvhData data, EulerOrder order)
    {
        ArgumentNullException.ThrowIfNull(data);
        return RebuildEdit.ChangeRotationOrder(data.Skeleton, order).ApplyToTake(data);
    }

    /// <summary>
    /// Expresses the take in another coordinate frame: world positions become <c>basis * p</c>. The
    /// basis must be orthonormal (a rotation, or a mirror such as <see cref="RightToLeftHanded"/>).
    /// </summary>
    /// <param name="data">The take.</param>
    /// <param name="basis">The change of basis, for example <see cref="YUpToZUp"/>.</param>
    /// <param name="translationMode">The convention the input's position channels follow; the output uses <see cref="BvhTranslationMode.Replace"/>.</param>
    /// <returns>OFFSETs become <c>basis * offset</c>, each local rotation <c>basis * R * basis^-1</c> in the joint's own order (XYZ where it had fewer than three rotation channels), and a joint with position channels gets all three.</returns>
    public static BvhData ChangeBasis(BvhData data, in Matrix4d basis, BvhTranslationMode translationMode = BvhTranslationMode.Replace)
    {
        ArgumentNullException.ThrowIfNull(data);
        return RebuildEdit.ChangeBasis(data.Skeleton, basis, translationMode).ApplyToTake(data);
    }

    /// <summary>
    /// The mirror image of the take, across the plane through the origin normal to <paramref name="axis"/>: every node's world
    /// position becomes the reflection of its partner's (<see cref="MirrorPairs"/>), its world rotation <c>S * R_partner * S</c>
    /// (<c>S</c> the reflection, so the result is a proper rotation), and every OFFSET the reflection of its partner's, so an
    /// asymmetric rig mirrors exactly too.
    /// </summary>
    /// <param name="data">The take.</param>
    /// <param name="axis">The mirror's normal: <see cref="MirrorAxis.X"/> (the default) swaps left and right in a Y-up take.</param>
    /// <param name="pairs">The partners, of <paramref name="data"/>'s skeleton; by default <see cref="MirrorPairs.Find"/>'s.</param>
    /// <param name="translationMode">The convention the input's position channels follow; the output follows it too.</param>
    /// <returns>
    /// The same names, hierarchy and channels, except that a joint gains the position channels its partner has and it lacks
    /// (before its own). Where both partners list the same rotation axes, the angles are the partner's, negated about the two
    /// axes other than <paramref name="axis"/>; otherwise they are re-extracted in the joint's own order (equivalent angles).
    /// Mirroring twice gives back the original world positions and rotations.
    /// </returns>
    /// <remarks>
    /// World positions are exact where each joint's partner hangs under its parent's partner (or both are roots), as in every
    /// rig the name rules pair. Elsewhere the rotation is still mirrored, but a joint without position channels keeps its
    /// OFFSET's place under its parent; a joint with one or two rotation channels, listed in another order than its
    /// partner's, takes its partner's angle about each of its axes.
    /// </remarks>
    /// <exception cref="ArgumentException"><paramref name="pairs"/> are another skeleton's.</exception>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="axis"/> or <paramref name="translationMode"/> is not defined.</exception>
    /// <exception cref="BvhOverflowException">A mirrored OFFSET is not finite.</exception>
    public static BvhData Mirror(BvhData data, MirrorAxis axis = MirrorAxis.X, MirrorPairs? pairs = null, BvhTranslationMode translationMode = BvhTranslationMode.Replace)
    {
        ArgumentNullException.ThrowIfNull(data);
        return MirrorEdit.Create(PairsOf(data.Skeleton, pairs), axis, translationMode).ApplyToTake(data);
    }

    /// <summary>The pairs given, checked to be <paramref name="skeleton"/>'s, or the ones its names give.</summary>
    internal static MirrorPairs PairsOf(BvhSkeleton skeleton, MirrorPairs? pairs) =>
        pairs is null ? MirrorPairs.Find(skeleton)
        : ReferenceEquals(pairs.Skeleton, skeleton) ? pairs
        : throw new ArgumentException("The mirror pairs are another skeleton's: find them with MirrorPairs.Find(skeleton).", nameof(pairs));

    /// <summary>
    /// Removes the joints whose names match <paramref name="patterns"/>, each folded into its children so that every kept
    /// node's world position is unchanged in every frame.
    /// </summary>
    /// <param name="data">The take.</param>
    /// <param name="patterns">Comma-separated joint names with <c>*</c> and <c>?</c>, any case (as <see cref="NodeSelection.Parse"/>), for example <c>*Thumb*,*Index*</c>; they match joints, never End Sites.</param>
    /// <param name="translationMode">The convention the take's position channels follow; the result keeps it.</param>
    /// <returns>
    /// The take without those joints. A kept joint whose parent is removed gets, as OFFSET, the sum of its own and those of the
    /// removed joints above it (up to its nearest kept ancestor, which becomes its parent; none makes it a root), and as local
    /// transform theirs times its own: it gains all three position channels when one of those removed joints has a channel, and
    /// three rotation channels when one has a rotation channel (in its own order, else that of the nearest of them with three,
    /// else XYZ), positions first. A removed joint's End Sites go with it; a kept joint left without children gets one End Site
    /// at its first removed child's OFFSET. Other nodes keep their OFFSETs, channels and values.
    /// </returns>
    /// <exception cref="ArgumentException">A pattern is empty, or every joint would be removed.</exception>
    /// <exception cref="KeyNotFoundException">A pattern matches no joint; the message suggests the closest names.</exception>
    public static BvhData RemoveJoints(BvhData data, string patterns, BvhTranslationMode translationMode = BvhTranslationMode.Replace)
    {
        ArgumentNullException.ThrowIfNull(data);
        return RemoveJointsEdit.Create(data.Skeleton, () => JointSets.Match(data.Skeleton, patterns), translationMode, nameof(patterns)).ApplyToTake(data);
    }

    /// <summary>Removes <paramref name="joints"/>, as <see cref="RemoveJoints(BvhData, string, BvhTranslationMode)"/> does.</summary>
    /// <param name="data">The take.</param>
    /// <param name="joints">Joints of the take's skeleton (not End Sites).</param>
    /// <param name="translationMode">The convention the take's position channels follow; the result keeps it.</param>
    /// <returns>The take without those joints, every kept node's world position unchanged.</returns>
    /// <exception cref="ArgumentException">A joint is not one of the skeleton's, or is an End Site; or every joint would be removed.</exception>
    public static BvhData RemoveJoints(BvhData data, IEnumerable<BvhJoint> joints, BvhTranslationMode translationMode = BvhTranslationMode.Replace)
    {
        ArgumentNullException.ThrowIfNull(data);
        return RemoveJointsEdit.Create(data.Skeleton, () => JointSets.Of(data.Skeleton, joints, nameof(joints)), translationMode, nameof(joints)).ApplyToTake(data);
    }

    /// <summary>
    /// Keeps only the joints whose names match <paramref name="patterns"/>: removes every other one, as
    /// <see cref="RemoveJoints(BvhData, string, BvhTranslationMode)"/> does. Their ancestors are removed too unless they
    /// match (a kept joint without a kept ancestor becomes a root): name the root to keep one hierarchy.
    /// </summary>
    /// <param name="data">The take.</param>
    /// <param name="patterns">Comma-separated joint names with <c>*</c> and <c>?</c>, any case; they match joints, never End Sites.</param>
    /// <param name="translationMode">The convention the take's position channels follow; the result keeps it.</param>
    /// <returns>The take with only those joints (and the End Sites they keep or gain), every kept node's world position unchanged.</returns>
    /// <exception cref="ArgumentException">A pattern is empty.</exception>
    /// <exception cref="KeyNotFoundException">A pattern matches no joint; the message suggests the closest names.</exception>
    public static BvhData KeepJoints(BvhData data, string patterns, BvhTranslationMode translationMode = BvhTranslationMode.Replace)
    {
        ArgumentNullException.ThrowIfNull(data);
        return RemoveJointsEdit.Create(data.Skeleton, () => JointSets.Complement(data.Skeleton, JointSets.Match(data.Skeleton, patterns)), translationMode, nameof(patterns)).ApplyToTake(data);
    }

    /// <summary>Keeps only <paramref name="joints"/>, as <see cref="KeepJoints(BvhData, string, BvhTranslationMode)"/> does.</summary>
    /// <param name="data">The take.</param>
    /// <param name="joints">Joints of the take's skeleton (not End Sites), at least one.</param>
    /// <param name="translationMode">The convention the take's position channels follow; the result keeps it.</param>
    /// <returns>The take with only those joints, every kept node's world position unchanged.</returns>
    /// <exception cref="ArgumentException">A joint is not one of the skeleton's, or is an End Site; or none is given.</exception>
    public static BvhData KeepJoints(BvhData data, IEnumerable<BvhJoint> joints, BvhTranslationMode translationMode = BvhTranslationMode.Replace)
    {
        ArgumentNullException.ThrowIfNull(data);
        return RemoveJointsEdit.Create(data.Skeleton, () => JointSets.Complement(data.Skeleton, JointSets.Of(data.Skeleton, joints, nameof(joints))), translationMode, nameof(joints)).ApplyToTake(data);
    }

    /// <summary>Renames joints; their End Sites become <c>NEW_End</c>. OFFSETs, channels and motion are unchanged.</summary>
    /// <param name="data">The take.</param>
    /// <param name="renames">
    /// Pairs of (old, new): the old name is a joint's name or <see cref="BvhJoint.UniqueName"/> (<c>Leg~2</c>), exactly (case
    /// counts), never an End Site's; each joint at most once. Swaps (<c>A=B</c>, <c>B=A</c>) work.
    /// </param>
    /// <returns>The renamed take.</returns>
    /// <exception cref="KeyNotFoundException">An old name is no joint's; the message suggests the closest names.</exception>
    /// <exception cref="ArgumentException">
    /// A joint is renamed twice, a new name cannot be written in a BVH file (empty, a line break, white space at an end), or a
    /// renamed node would have the same final name as another node, renamed or not (names already repeated in the input and
    /// left alone are not refused).
    /// </exception>
    public static BvhData RenameJoints(BvhData data, IEnumerable<KeyValuePair<string, string>> renames)
    {
        ArgumentNullException.ThrowIfNull(data);
        return RenameEdit.Create(data.Skeleton, renames, nameof(renames)).ApplyToTake(data);
    }

    /// <summary>
    /// Reads a rename table: a header line <c>old,new</c> (any case), then one <c>OLD,NEW</c> pair a line (spaces around a name
    /// dropped, blank lines skipped), checked against <paramref name="skeleton"/> as <see cref="RenameJoints"/> checks them.
    /// </summary>
    /// <param name="reader">The table's text.</param>
    /// <param name="sourceName">The name errors give, usually the file's.</param>
    /// <param name="skeleton">The skeleton whose joints the old names name.</param>
    /// <returns>The pairs in file order, for <see cref="RenameJoints"/> or <see cref="FrameSource.RenameJoints"/>.</returns>
    /// <exception cref="BvhFormatException">
    /// The header is missing, a line is not two names and one comma, an old name is unknown or repeated, or a new name
    /// cannot be written or collides: the message gives the line and the column of the name.
    /// </exception>
    public static IReadOnlyList<KeyValuePair<string, string>> ReadJointRenames(TextReader reader, string sourceName, BvhSkeleton skeleton)
    {
        ArgumentNullException.ThrowIfNull(reader);
        ArgumentNullException.ThrowIfNull(sourceName);
        ArgumentNullException.ThrowIfNull(skeleton);
        return JointRenameFile.Read(reader, sourceName, skeleton);
    }

    /// <summary>Joins takes of one hierarchy: their frames one after the other, unchanged (or resampled to <paramref name="fps"/>).</summary>
    /// <param name="takes">The takes, in order: the same joint names, parents, End Sites and channels in file order. The result has the first's OFFSETs and name.</param>
    /// <param name="fps">When given, every take is resampled to this rate first (<see cref="Resample"/>); otherwise their frame times must agree to 1e-9 relative.</param>
    /// <param name="alignRoot">Whether each take starts where the one before ended, heading included (see <see cref="FrameSource.Concatenate(IEnumerable{FrameSource}, bool)"/>).</param>
    /// <param name="interpolation">How <paramref name="fps"/> resamples.</param>
    /// <returns>A take with as many frames as the takes have together.</returns>
    /// <exception cref="ArgumentException">There is no take; a take's hierarchy is not the first's, or, without <paramref name="fps"/>, its frame time: the message names the take and the first difference (<see cref="FindDifference"/>).</exception>
    public static BvhData Concatenate(IEnumerable<BvhData> takes, double? fps = null, bool alignRoot = false, InterpolationMode interpolation = InterpolationMode.Slerp)
    {
        ArgumentNullException.ThrowIfNull(takes);
        Guard.Defined(interpolation);
        BvhData[] all = [.. takes];
        if (all.Length == 0)
        {
            throw new ArgumentException("Concatenation needs at least one take.", nameof(takes));
        }

        foreach (BvhData take in all)
        {
            ArgumentNullException.ThrowIfNull(take, nameof(takes));
            TakeMatch.Check(all[0].Skeleton, all[0].SourceName, take.Skeleton, take.SourceName);
        }

        if (fps is double rate)
        {
            all = [.. all.Select(t => Resample(t, rate, interpolation))];
        }

        long values = all.Sum(t => (long)t.FrameCount * t.Skeleton.ChannelCount);
        long frames = all.Sum(t => (long)t.FrameCount);
        if (frames > int.MaxValue || values > Array.MaxLength)
        {
            throw new ArgumentException($"The takes have {frames} frames of {all[0].Skeleton.ChannelCount} channels together: more than one take holds.", nameof(takes));
        }

        using var joined = FrameSource.Concatenate(all.Select(t => FrameSource.FromData(t)), alignRoot);
        int channels = joined.Skeleton.ChannelCount;
        double[] motion = new double[values];
        int f = 0;
        while (joined.MoveNext())
        {
            joined.Values.CopyTo(motion.AsSpan(f++ * channels, channels));
        }

        return new BvhData(Clone(all[0].Skeleton, (j, _) => j.Offset, j => [.. j.Channels]), f, joined.FrameTime, motion, all[0].SourceName);
    }

    /// <summary>The first difference between two takes' hierarchies, in words, or null when they match: joint names, parents, End Sites and channels, node by node in file order (OFFSETs may differ).</summary>
    /// <param name="first">The hierarchy compared with.</param>
    /// <param name="other">The hierarchy checked; the words speak of it as "here".</param>
    /// <param name="firstName">How the words name <paramref name="first"/>, usually its file.</param>
    /// <returns>For example <c>the joint 'LeftArm' has the channels Zrotation Xrotation here, Zrotation Xrotation Yrotation in a.bvh</c>; null when they match.</returns>
    public static string? FindDifference(BvhSkeleton first, BvhSkeleton other, string firstName)
    {
        ArgumentNullException.ThrowIfNull(first);
        ArgumentNullException.ThrowIfNull(other);
        ArgumentNullException.ThrowIfNull(firstName);
        return TakeMatch.Difference(first, other, firstName);
    }

    /// <summary>Copies a take's motion onto another skeleton (see <see cref="BvhRetargeter"/>, which also tells the matches, the root's scale and the warnings).</summary>
    /// <param name="data">The take.</param>
    /// <param name="target">The skeleton the motion is put on: its hierarchy, OFFSETs and channel layout.</param>
    /// <param name="options">The joint map and the up axis the hip heights are measured along; the defaults when null.</param>
    /// <returns>The take on <paramref name="target"/>: the same frames, frame time and name.</returns>
    /// <exception cref="ArgumentException">A map pair names no joint of its skeleton, or a target joint twice.</exception>
    public static BvhData Retarget(BvhData data, BvhSkeleton target, RetargetOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(data);
        return new BvhRetargeter(data.Skeleton, target, options).Retarget(data);
    }

    /// <summary>Copies a hierarchy with new OFFSETs and channels, iteratively (no recursion on depth); an OFFSET that overflows throws <see cref="BvhOverflowException"/>.</summary>
    internal static BvhSkeleton Clone(BvhSkeleton skeleton, Func<BvhJoint, int, Vector3d> offset, Func<BvhJoint, BvhChannel[]> channels, Func<BvhJoint, string>? name = null)
    {
        var copies = new BvhJoint[skeleton.Joints.Count];
        var roots = new List<BvhJoint>();
        foreach (BvhJoint joint in skeleton.Joints)
        {
            Vector3d newOffset = offset(joint, joint.Index);
            if (!double.IsFinite(newOffset.X) || !double.IsFinite(newOffset.Y) || !double.IsFinite(newOffset.Z))
            {
                throw new BvhOverflowException(null, -1, joint.Name, "edited OFFSET");
            }

            if (joint.IsEndSite)
            {
                copies[joint.Index] = copies[joint.Parent!.Index].AddEndSite(newOffset);
                continue;
            }

            var copy = new BvhJoint(name?.Invoke(joint) ?? joint.Name, newOffset, channels(joint));
            copies[joint.Index] = copy;
            if (joint.Parent is null)
            {
                roots.Add(copy);
            }
            else
            {
                copies[joint.Parent.Index].AddChild(copy);
            }
        }

        return new BvhSkeleton(roots);
    }
}
