using BvhAnimator.Features;
using BvhAnimator.Numpy;
using BvhAnimator.Rotations;

namespace BvhAnimator.Internal;

/// <summary>
/// The features archive: the skeleton (<see cref="NpzSkeleton"/>), <c>quaternion_order</c>, <c>edges</c>, <c>mirror_pairs</c> and
/// <c>contact_names</c> at once, then every growing array (positions, root-relative positions, velocities, accelerations,
/// contacts, root trajectory, local rotations, and <see cref="NpzTakeRows"/>'s times and local translations) as an
/// <see cref="NpzStreamedArray"/>, so memory stays bounded whatever the take's length.
/// </summary>
internal sealed class FeaturesNpzWriter : IFeatureWriter
{
    private readonly Stream _destination;
    private readonly NpzWriter _npz;
    private readonly int[] _feet;
    private readonly int[] _joints;
    private readonly bool _wxyz;
    private readonly NpzStreamedArray _positions;
    private readonly NpzStreamedArray _relative;
    private readonly NpzStreamedArray _velocities;
    private readonly NpzStreamedArray _accelerations;
    private readonly NpzStreamedArray _contacts;
    private readonly NpzStreamedArray _trajectory;
    private readonly NpzStreamedArray _rotations;
    private readonly NpzTakeRows _takeRows;
    private readonly double[] _row;

    public FeaturesNpzWriter(Stream destination, BvhSkeleton skeleton, double frameTime, int[] feet, FeaturesWriteOptions options, int? rows)
    {
        _destination = destination;
        _feet = feet;
        _wxyz = options.QuaternionOrder == QuaternionOrder.Wxyz;
        IReadOnlyList<BvhJoint> all = skeleton.Joints;
        int n = all.Count;
        var selection = NodeSelection.All(skeleton);
        _joints = NpzSkeleton.Joints(skeleton, selection);
        _npz = new NpzWriter(destination, options.Compression);
        try
        {
            NpzSkeleton.Write(_npz, skeleton, selection, frameTime);
            _npz.WriteArray("quaternion_order", NpyDataType.Unicode(4), [], writer => writer.Write(_wxyz ? "wxyz" : "xyzw"));
            long[] edges = [.. all.Where(j => j.Parent is not null).SelectMany(j => new long[] { j.Parent!.Index, j.Index })];
            _npz.WriteInt64("edges", edges, [edges.Length / 2, 2]);
            var mirror = MirrorPairs.Find(skeleton);
            long[] pairs = [.. all.Where(j => mirror.PartnerOf(j).Index > j.Index).SelectMany(j => new long[] { j.Index, mirror.PartnerOf(j).Index })];
            _npz.WriteInt64("mirror_pairs", pairs, [pairs.Length / 2, 2]);
            _npz.WriteStrings("contact_names", [.. feet.Select(f => all[f].UniqueName)]);
            _positions = _npz.AddGrowingArray("positions", [n, 3], rows);
            _relative = _npz.AddGrowingArray("root_relative_positions", [n, 3], rows);
            _velocities = _npz.AddGrowingArray("velocities", [n, 3], rows);
            _accelerations = _npz.AddGrowingArray("accelerations", [n, 3], rows);
            _contacts = _npz.AddGrowingArray("contacts", [feet.Length], rows, NpyDataType.UInt8);
            _trajectory = _npz.AddGrowingArray("root_trajectory", [4], rows);
            _rotations = _npz.AddGrowingArray("local_rotations", [_joints.Length, 4], rows);
            _takeRows = new NpzTakeRows(_npz, _joints, rows);
        }
        catch
        {
            _npz.Dispose();
            throw;
        }

        _row = new double[n * 3];
    }

    public bool WritesPoses => true;

    public void WritePose(double time, ReadOnlySpan<double> rotationRow, ReadOnlySpan<double> translationRow)
    {
        _rotations.WriteRow(rotationRow);
        _takeRows.WriteRow(time, translationRow);
    }

    public void WriteFeatures(FeatureFrame frame)
    {
        Write(_positions, frame.Positions, default);
        Write(_relative, frame.Positions, frame.Root);
        Write(_velocities, frame.Velocities, default);
        Write(_accelerations, frame.Accelerations, default);
        _contacts.WriteRow(frame.Contacts);
        _trajectory.WriteRow(frame.Trajectory);
    }

    public void Complete()
    {
        _npz.Complete();
        _destination.Flush();
    }

    public void Dispose() => _npz.Dispose();

    private void Write(NpzStreamedArray array, Vector3d[] vectors, Vector3d minus)
    {
        for (int k = 0; k < vectors.Length; k++)
        {
            Vector3d v = vectors[k] - minus;
            (_row[3 * k], _row[(3 * k) + 1], _row[(3 * k) + 2]) = (v.X, v.Y, v.Z);
        }

        array.WriteRow(_row);
    }
}
