namespace BvhAnimator.Output;

/// <summary>The output formats of <see cref="RotationWriter"/>.</summary>
public enum RotationFormat
{
    /// <summary>A readable block per frame: a legend line once, then per frame a heading and one aligned line per joint and space.</summary>
    Text,

    /// <summary>CSV, one row per joint per space per frame: <c>frame,time,joint,space,</c> then the representation's columns.</summary>
    Csv,

    /// <summary>One JSON document: source, frame time, joints, parents and the representation once, then every frame's rotations.</summary>
    Json,
}
