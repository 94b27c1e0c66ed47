namespace BvhAnimator;

/// <summary>Where the first root is on the ground in one frame, and which way it faces.</summary>
/// <param name="First">The first horizontal coordinate of the root's world position: x.</param>
/// <param name="Second">The second horizontal coordinate: z when up is Y, y when up is Z. In the file's length unit.</param>
/// <param name="HeadingDegrees">
/// The heading in degrees: the angle about the up axis from the rest forward axis (+Z when up is Y, +Y when up is Z) to the
/// root's local forward axis projected on the ground, counter-clockwise seen from above; unwrapped by <see cref="RootMotion"/>
/// across frames (it may leave (-180, 180]), 0 when the forward axis points straight up or down.
/// </param>
public readonly record struct RootMotionSample(double First, double Second, double HeadingDegrees);
