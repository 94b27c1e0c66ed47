using System.Reflection;
using System.Text;
using BvhAnimator.ChannelTables;
using BvhAnimator.Features;
using BvhAnimator.Gltf;
using BvhAnimator.Internal;
using BvhAnimator.Numpy;
using BvhAnimator.Positions;
using BvhAnimator.Rendering;
using BvhAnimator.Rotations;

namespace BvhAnimator.Tests;

/// <summary>The library's public surface throws only documented exceptions: null and undefined arguments, disposed readers, shared joints.</summary>
public sealed class LibraryContractTests
{
    private static string Small => TestBvh.OneBone(TestBvh.PositionsZxy).Frames([1, 2, 3, 0, 0, 0], [4, 5, 6, 0, 0, 0]).ToString();

    private static readonly NullabilityInfoContext s_nullability = new();

    [Fact]
    public void EveryPublicMember_NullReferenceArgument_ThrowsArgumentNullException()
    {
        var failures = new List<string>();
        foreach ((MethodBase member, ParameterInfo[] parameters) in Invocable())
        {
            for (int i = 0; i < parameters.Length; i++)
            {
                Type type = parameters[i].ParameterType;
                if (type.IsValueType || type.IsByRef || s_nullability.Create(parameters[i]).WriteState == NullabilityState.Nullable)
                {
                    continue;
                }

                object?[] args = [.. parameters.Select(p => Sample(p.ParameterType))];
                args[i] = null;
                Exception? thrown = Call(member, args);
                if (thrown is not ArgumentNullException e || e.ParamName != parameters[i].Name)
                {
                    failures.Add($"{Describe(member)} with {parameters[i].Name} = null: {thrown?.GetType().Name ?? "no exception"} {(thrown as ArgumentException)?.ParamName}");
                }
            }
        }

        Assert.True(failures.Count == 0, string.Join('\n', failures));
    }

    [Fact]
    public void EveryPublicMember_UndefinedEnumArgument_ThrowsArgumentOutOfRangeException()
    {
        var failures = new List<string>();
        foreach ((MethodBase member, ParameterInfo[] parameters) in Invocable())
        {
            for (int i = 0; i < parameters.Length; i++)
            {
                Type type = parameters[i].ParameterType;
                if (!type.IsEnum)
                {
                    continue;
                }

                object?[] args = [.. parameters.Select(p => Sample(p.ParameterType))];
                args[i] = Enum.ToObject(type, 42);
                Exception? thrown = Call(member, args);
                if (thrown is not ArgumentOutOfRangeException)
                {
                    failures.Add($"{Describe(member)} with {parameters[i].Name} = 42: {thrown?.GetType().Name ?? "no exception"}");
                }
            }
        }

        Assert.True(failures.Count == 0, string.Join('\n', failures));
    }

    [Fact]
    public void Skeleton_JointOfAnotherSkeleton_ThrowsArgumentExceptionAndLeavesTheFirstWhole()
    {
        var root = new BvhJoint("Hips", Vector3d.Zero, [BvhChannel.XPosition]);
        root.AddEndSite(new Vector3d(0, 1, 0));
        var first = new BvhSkeleton([root]);
        var other = new BvhJoint("Other", Vector3d.Zero, []);
        other.AddEndSite(Vector3d.Zero);

        ArgumentException e = Assert.Throws<ArgumentException>(() => new BvhSkeleton([other, root]));
        Assert.Contains("already belongs to another skeleton", e.Message, StringComparison.Ordinal);
        Assert.Equal([0, 1], first.Joints.Select(j => j.Index));
        Assert.Equal(-1, other.Index);
        var fk = new ForwardKinematics(first);
        var positions = new Vector3d[2];
        fk.ComputePositions([1.0], positions);
        Assert.Equal(new Vector3d(1, 1, 0), positions[1]);
    }

    [Fact]
    public void ReadFrame_AfterDispose_ThrowsObjectDisposedException()
    {
        var reader = BvhReader.Create(new MemoryStream(Encoding.UTF8.GetBytes(Small)), "x.bvh");
        reader.Dispose();
        double[] frame = new double[reader.ChannelCount];
        Assert.Throws<ObjectDisposedException>(() => reader.ReadFrame(frame));
    }

    private static IEnumerable<(MethodBase Member, ParameterInfo[] Parameters)> Invocable()
    {
        foreach (Type type in typeof(BvhParser).Assembly.GetExportedTypes().Where(t => !t.IsEnum && !t.IsInterface && !typeof(Delegate).IsAssignableFrom(t)))
        {
            IEnumerable<MethodBase> members = type.IsAbstract && !type.IsSealed
                ? []
                : type.GetConstructors();
            members = members.Concat(type.GetMethods(BindingFlags.Public | BindingFlags.Static | BindingFlags.Instance | BindingFlags.DeclaredOnly)
                .Where(m => !m.IsSpecialName && !m.IsAbstract && !m.IsGenericMethodDefinition && !m.IsDefined(typeof(System.Runtime.CompilerServices.CompilerGeneratedAttribute))));
            foreach (MethodBase member in members)
            {
                ParameterInfo[] parameters = member.GetParameters();

                // Spans cannot pass through reflection, in or out; their members have tests of their own (BvhChannelTests).
                if (parameters.Any(p => p.ParameterType.IsByRefLike || (p.ParameterType.IsByRef && p.ParameterType.GetElementType()!.IsByRefLike))
                    || member is MethodInfo { ReturnType.IsByRefLike: true })
                {
                    continue;
                }

                yield return (member, parameters);
            }
        }
    }

    private static Exception? Call(MethodBase member, object?[] args)
    {
        try
        {
            if (member is ConstructorInfo constructor)
            {
                constructor.Invoke(args);
            }
            else
            {
                member.Invoke(member.IsStatic ? null : Instance(member.DeclaringType!), args);
            }

            return null;
        }
        catch (TargetInvocationException e)
        {
            return e.InnerException;
        }
    }

    private static string Describe(MethodBase member) =>
        $"{member.DeclaringType!.Name}.{member.Name}({string.Join(", ", member.GetParameters().Select(p => p.ParameterType.Name))})";

    private static BvhData Data() => BvhParser.ParseText(Small, "x.bvh");

    /// <summary>An instance to call an instance method on.</summary>
    private static object Instance(Type type) => type switch
    {
        _ when type == typeof(BvhReader) => BvhReader.Create(new MemoryStream(Encoding.UTF8.GetBytes(Small)), "x.bvh"),
        _ when type == typeof(ForwardKinematics) => new ForwardKinematics(Data().Skeleton),
        _ when type == typeof(PoseSampler) => new PoseSampler(Data()),
        _ when typeof(BvhPositionWriter).IsAssignableFrom(type) => BvhPositionWriter.Create(
            type == typeof(CsvPositionWriter) ? PositionFormat.Csv
            : type == typeof(WideCsvPositionWriter) ? PositionFormat.WideCsv
            : type == typeof(JsonPositionWriter) ? PositionFormat.Json
            : PositionFormat.Text,
            new MemoryStream(),
            Data()),
        _ when type == typeof(WorldMatrixWriter) => Activator.CreateInstance(type, new MemoryStream(), Data().Skeleton, 0.1, "x", MatrixFormat.Csv, 6)!,
        _ when type == typeof(RotationWriter) => new RotationWriter(new MemoryStream(), Data().Skeleton, 0.1, "x"),
        _ when type == typeof(GltfStreamWriter) => new GltfStreamWriter(Data().Skeleton, 0.1, "x"),
        _ when type == typeof(BvhResampler) => new BvhResampler(Data().Skeleton, 2, 0.1, 30.0),
        _ when type == typeof(MirrorPairs) => MirrorPairs.Find(Data().Skeleton),
        _ => Sample(type) ?? throw new InvalidOperationException($"no instance of {type.Name}"),
    };

    /// <summary>A valid argument of <paramref name="type"/>.</summary>
    private static object? Sample(Type type)
    {
        if (type.IsByRef)
        {
            return Sample(type.GetElementType()!);
        }

        if (type.IsEnum)
        {
            return Enum.GetValues(type).GetValue(0);
        }

        if (Nullable.GetUnderlyingType(type) is not null)
        {
            return null;
        }

        return type switch
        {
            _ when type == typeof(string) => "x",
            _ when type == typeof(object) => new object(),
            _ when type == typeof(IProgress<int>) => new Progress<int>(),
            _ when type == typeof(int) => 1,
            _ when type == typeof(long) => 1L,
            _ when type == typeof(double) => 1.0,
            _ when type == typeof(bool) => false,
            _ when type == typeof(Matrix4d) => Matrix4d.Identity,
            _ when type == typeof(Quaterniond) => Quaterniond.Identity,
            _ when type == typeof(SkeletonView) => SkeletonView.FromPreset(SkeletonViewPreset.Front),
            _ when type == typeof(BvhOverflowException) => new BvhOverflowException("x.bvh", 0, "Hips", "world position"),
            _ when type.IsValueType => Activator.CreateInstance(type),
            _ when type == typeof(FileStream) => new FileStream(Path.GetTempFileName(), FileMode.Open, FileAccess.Read, FileShare.ReadWrite | FileShare.Delete, 1, FileOptions.DeleteOnClose),
            _ when type == typeof(Stream) => new MemoryStream(Encoding.UTF8.GetBytes(Small)),
            _ when type == typeof(TextReader) => new StringReader(Small),
            _ when type == typeof(TextWriter) => new StringWriter(),
            _ when type == typeof(BvhData) => Data(),
            _ when type == typeof(BvhSkeleton) => Data().Skeleton,
            _ when type == typeof(BvhJoint) => new BvhJoint("j", Vector3d.Zero, []),
            _ when type == typeof(double[]) => new double[6],
            _ when type == typeof(BvhParseOptions) => new BvhParseOptions(),
            _ when type == typeof(BvhWriteOptions) => new BvhWriteOptions(),
            _ when type == typeof(PositionWriteOptions) || type == typeof(IFrameOutput) => new PositionWriteOptions(),
            _ when type == typeof(WorldMatrixWriteOptions) => new WorldMatrixWriteOptions(),
            _ when type == typeof(RotationWriteOptions) => new RotationWriteOptions(),
            _ when type == typeof(RotationWriter) => Instance(type),
            _ when type == typeof(SvgRenderOptions) => new SvgRenderOptions(),
            _ when type == typeof(HtmlRenderOptions) => new HtmlRenderOptions(),
            _ when type == typeof(GltfWriteOptions) => new GltfWriteOptions(),
            _ when type == typeof(NumpyWriteOptions) => new NumpyWriteOptions(),
            _ when type == typeof(FeaturesWriteOptions) => new FeaturesWriteOptions(),
            _ when type == typeof(NpyWriter) => NpyWriter.Create(new MemoryStream(), NpyDataType.Unicode(1), [1]),
            _ when type == typeof(NpzWriter) => new NpzWriter(new MemoryStream()),
            _ when type == typeof(NpzStreamedArray) => new NpzWriter(new MemoryStream()).AddStreamedArray("x", [1]),
            _ when type == typeof(Action<NpyWriter>) => new Action<NpyWriter>(_ => { }),
            _ when type == typeof(NodeSelection) => null, // every node: a selection must be of the writer's own skeleton, and each sample skeleton is new
            _ when type == typeof(MirrorPairs) => null, // the skeleton's own pairs: pairs must be of the edit's skeleton, and each sample skeleton is new
            _ when type == typeof(BvhReader) => Instance(type),
            _ when type == typeof(FrameSource) => FrameSource.FromData(Data()),
            _ when type == typeof(PoseSampler) => new PoseSampler(Data()),
            _ when type == typeof(SampledFrameSource) => SampledFrameSource.AtRate(new PoseSampler(Data()), 30.0),
            _ when type == typeof(NumpyFrameSink) => new NumpyFrameSink(new MemoryStream()),
            _ when type == typeof(FeaturesFrameSink) => new FeaturesFrameSink(new MemoryStream()),
            _ when type == typeof(WorldMatrixWriter) => new WorldMatrixWriter(new MemoryStream(), Data().Skeleton, 0.1, "x", MatrixFormat.Csv),
            _ when type == typeof(ChannelTableWriter) => new ChannelTableWriter(new MemoryStream(), Data().Skeleton, 0.1),
            _ when type == typeof(WorldMatrixFrameSink) => new WorldMatrixFrameSink(new MemoryStream(), new WorldMatrixWriteOptions()),
            _ when type == typeof(ChannelTableFrameSink) => new ChannelTableFrameSink(new ChannelTableWriter(new MemoryStream(), Data().Skeleton, 0.1)),
            _ when type == typeof(BvhFrameSink) => new BvhFrameSink(new MemoryStream()),
            _ when type == typeof(RetargetOptions) => new RetargetOptions(),
            _ when type == typeof(FrameSource[]) => new[] { FrameSource.FromData(Data()) },
            _ when type == typeof(BvhRetargeter) => new BvhRetargeter(Data().Skeleton, Data().Skeleton),
            _ when type == typeof(GltfStreamWriter) => new GltfStreamWriter(Data().Skeleton, 0.1, "x"),
            _ when type == typeof(GltfFrameSink) => new GltfFrameSink(new GltfStreamWriter(Data().Skeleton, 0.1, "x"), new MemoryStream()),
            _ when type == typeof(Action<GltfStreamWriter>) => new Action<GltfStreamWriter>(_ => { }),
            _ when type == typeof(RotationFrameSink) => new RotationFrameSink(new MemoryStream()),
            _ when type == typeof(IFrameSink) || type == typeof(PositionFrameSink) => new PositionFrameSink(new MemoryStream(), new PositionWriteOptions()),
            _ when typeof(BvhPositionWriter).IsAssignableFrom(type) => Instance(typeof(TextPositionWriter)),
            _ when type.IsGenericType && type.GetGenericArguments().Length == 1 && type.IsAssignableFrom(type.GetGenericArguments()[0].MakeArrayType()) =>
                OneElementArray(type.GetGenericArguments()[0]),
            _ => throw new InvalidOperationException($"no sample argument of type {type}"),
        };
    }

    private static Array OneElementArray(Type element)
    {
        var array = Array.CreateInstance(element, 1);
        array.SetValue(element == typeof(BvhJoint) ? new BvhJoint("r", Vector3d.Zero, []) : Sample(element), 0);
        return array;
    }
}
