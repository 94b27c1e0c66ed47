namespace BvhAnimator.Features;

/// <summary>The layout of a features export (<see cref="FeaturesWriteOptions.Format"/>).</summary>
public enum FeaturesFormat
{
    /// <summary>A NumPy <c>.npz</c> archive: the skeleton and one array per feature (binary).</summary>
    Npz,

    /// <summary>CSV: <c>frame,time,node,x,y,z,rel_x,rel_y,rel_z,vx,vy,vz,ax,ay,az,contact</c>, one row per frame and node.</summary>
    Csv,
}
