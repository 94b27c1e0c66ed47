namespace BvhAnimator.Rotations;

/// <summary>The output formats of a rotations export (<see cref="RotationWriteOptions.Format"/>).</summary>
public enum RotationFormat
{
    /// <summary>A readable block per frame: a legend line once, then per frame a heading and one aligned line per joint and space.</summary>
    Text,

    /// <summary>CSV, one row per joint per space per frame: <c>frame,time,joint,space,</c> then the representation's columns.</summary>
    Csv,

    /// <summary>One JSON document: source, frame time, joints, parents and the representation once, then every frame's rotations.</summary>
    Json,

    /// <summary>A NumPy <c>.npz</c> archive of float64 arrays, the numbers unrounded (<see cref="RotationWriteOptions.Precision"/> does not apply).</summary>
    /// <remarks>
    /// Entries in this order: <c>names</c>, <c>parents</c>, <c>frame_time</c>, <c>representation</c>, <c>components</c>,
    /// <c>euler_orders</c> (Euler only) or <c>quaternion_order</c> (quaternions only), <c>frames</c> (int64, 0-based frame numbers),
    /// then <c>local_rotations</c> and/or <c>world_rotations</c>: <c>[frames, joints, 4]</c> quaternions, <c>[frames, joints, 3]</c>
    /// degrees by axis, or <c>[frames, joints, 3, 3]</c> matrices. <see cref="RotationFrameSink"/>'s remarks give each one.
    /// Binary: <see cref="FrameWriter.WriteToString(FrameSource, IFrameOutput, int)"/> and the <see cref="TextWriter"/> overload refuse it.
    /// </remarks>
    Npz,
}
