namespace BvhAnimator.Positions;

/// <summary>The output formats of <see cref="PositionFrameSink"/>.</summary>
public enum PositionFormat
{
    /// <summary>A readable block per frame: a heading, then one aligned line per node.</summary>
    Text,

    /// <summary>CSV with the header <c>frame,time,joint,x,y,z</c>, one row per node per frame.</summary>
    Csv,

    /// <summary>CSV with one row per frame: <c>frame,time,&lt;node&gt;.x,&lt;node&gt;.y,&lt;node&gt;.z,...</c> for every node in HIERARCHY order.</summary>
    WideCsv,

    /// <summary>One JSON document: source, frame time, node names and parents once, then every frame's positions.</summary>
    Json,
}
