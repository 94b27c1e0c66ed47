namespace BvhAnimator.Internal;

/// <summary>One animation of a glTF being written: its name, frame time, the take's skeleton (the writer's layout, its own OFFSETs) and its keys.</summary>
/// <param name="Name">The animation's name, unique in the file.</param>
/// <param name="FrameTime">Seconds per frame: key <c>f</c> is at <c>f * FrameTime</c>.</param>
/// <param name="Skeleton">The take's skeleton, whose OFFSETs its translations use.</param>
/// <param name="Keys">The frames' keys.</param>
internal sealed record GltfClip(string Name, double FrameTime, BvhSkeleton Skeleton, GltfKeys Keys);
