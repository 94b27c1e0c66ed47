using BvhAnimator.Numpy;

namespace BvhAnimator.Internal;

/// <summary>
/// The per-frame arrays every archive that holds local rotations carries beside them, in one place: <c>times</c> (float64 [F],
/// each row's time in seconds) and <c>local_translations</c> (float64 [F, J, 3], each selected joint's translation in its parent:
/// its OFFSET, or its position channels as the translation mode applies them), so that positions rebuild from
/// <c>offsets</c> (End Sites), <c>local_translations</c> and <c>local_rotations</c> alone.
/// </summary>
internal sealed class NpzTakeRows
{
    private readonly int[] _joints;
    private readonly NpzStreamedArray _times;
    private readonly NpzStreamedArray _translations;
    private readonly double[] _row;

    /// <summary>Adds <c>times</c> and <c>local_translations</c> to <paramref name="npz"/>, after the arrays added before them.</summary>
    /// <param name="npz">The archive.</param>
    /// <param name="joints">The joints of the per-joint arrays, as skeleton indices (<see cref="NpzSkeleton.Joints"/>).</param>
    /// <param name="rows">The number of frames that will be written (then the arrays are declared with it), or null when not known.</param>
    public NpzTakeRows(NpzWriter npz, int[] joints, int? rows)
    {
        _joints = joints;
        _times = npz.AddGrowingArray("times", [], rows);
        _translations = npz.AddGrowingArray("local_translations", [joints.Length, 3], rows);
        _row = new double[joints.Length * 3];
    }

    /// <summary>Appends one frame: its time and the joints' translations already laid out as a row (<c>x, y, z</c> per joint, in the order given).</summary>
    public void WriteRow(double time, ReadOnlySpan<double> row)
    {
        _times.WriteRow([time]);
        _translations.WriteRow(row);
    }

    /// <summary>Appends one frame: its time and every node's local translation (by <see cref="BvhJoint.Index"/>).</summary>
    public void Write(double time, ReadOnlySpan<Vector3d> translations)
    {
        _times.WriteRow([time]);
        for (int k = 0; k < _joints.Length; k++)
        {
            Vector3d t = translations[_joints[k]];
            (_row[3 * k], _row[(3 * k) + 1], _row[(3 * k) + 2]) = (t.X, t.Y, t.Z);
        }

        _translations.WriteRow(_row);
    }
}
