using System.Text;

namespace BvhAnimator.Internal;

/// <summary>
/// The features CSV: <c>frame,time,node,x,y,z,rel_x,rel_y,rel_z,vx,vy,vz,ax,ay,az,contact</c>, one row per frame and node, in
/// HIERARCHY order; <c>contact</c> 0 or 1 for the feet, empty for the other nodes. Streamed through a buffer.
/// </summary>
internal sealed class FeaturesCsvWriter : IFeatureWriter
{
    private readonly Stream _destination;
    private readonly Utf8Buffer _buffer;
    private readonly byte[][] _names;
    private readonly int[] _footOf;
    private readonly int _precision;

    public FeaturesCsvWriter(Stream destination, BvhSkeleton skeleton, int[] feet, int precision)
    {
        _destination = destination;
        _buffer = new Utf8Buffer(destination);
        _precision = precision;
        _names = [.. skeleton.Joints.Select(j => Encoding.UTF8.GetBytes(CsvText.Quote(j.UniqueName)))];
        _footOf = new int[skeleton.Joints.Count];
        Array.Fill(_footOf, -1);
        for (int k = 0; k < feet.Length; k++)
        {
            _footOf[feet[k]] = k;
        }

        _buffer.Append("frame,time,node,x,y,z,rel_x,rel_y,rel_z,vx,vy,vz,ax,ay,az,contact\n"u8);
    }

    public bool WritesPoses => false;

    public void WritePose(double time, ReadOnlySpan<double> rotationRow, ReadOnlySpan<double> translationRow)
    {
    }

    public void WriteFeatures(FeatureFrame frame)
    {
        Span<byte> prefix = stackalloc byte[CsvText.RowStartLength];
        prefix = prefix[..CsvText.FormatRowStart(frame.Index, frame.Time, _precision, prefix)];
        for (int i = 0; i < _names.Length; i++)
        {
            _buffer.Append(prefix);
            _buffer.Append(_names[i]);
            Vector(frame.Positions[i]);
            Vector(frame.Positions[i] - frame.Root);
            Vector(frame.Velocities[i]);
            Vector(frame.Accelerations[i]);
            _buffer.Append((byte)',');
            if (_footOf[i] >= 0)
            {
                _buffer.Append(frame.Contacts[_footOf[i]] == 1 ? (byte)'1' : (byte)'0');
            }

            _buffer.Append((byte)'\n');
        }
    }

    public void Complete()
    {
        _buffer.Flush();
        _destination.Flush();
    }

    public void Dispose()
    {
    }

    private void Vector(Vector3d v)
    {
        Number(v.X);
        Number(v.Y);
        Number(v.Z);
    }

    private void Number(double value)
    {
        Span<byte> free = _buffer.Free;
        free[0] = (byte)',';
        _buffer.Advance(1 + FixedFormatter.Format(value, _precision, free[1..]));
    }
}
