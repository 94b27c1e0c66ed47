namespace BvhAnimator.Rotations;

/// <summary>The output formats of <see cref="WorldMatrixFrameSink"/>.</summary>
public enum MatrixFormat
{
    /// <summary>CSV with the header <c>frame,time,joint,m11,...,m44</c>, one row per node per frame.</summary>
    Csv,

    /// <summary>One JSON document: source, frame time, node names and parents once, then every frame's matrices.</summary>
    Json,
}
