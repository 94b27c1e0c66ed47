using System.Globalization;
using System.Reflection;
using System.Text;

namespace BvhAnimator.Tests;

/// <summary>
/// The library's whole public surface, written by reflection (sorted, with full signatures), against the snapshot checked in
/// beside this file: an API change fails here until <c>BvhAnimator.api.txt</c> is updated in the same commit.
/// </summary>
/// <remarks>
/// To update the snapshot after a deliberate change, run the test with <c>BVHANIMATOR_UPDATE_API=1</c>: it rewrites the file
/// (and still fails once, so that the change is seen). Nothing else is written: the test runs beside others that watch the
/// output folder for strays.
/// </remarks>
public sealed class PublicApiTests
{
    private const string SnapshotName = "BvhAnimator.api.txt";

    private static readonly NullabilityInfoContext s_nullability = new();

    [Fact]
    public void PublicSurface_OfTheLibrary_MatchesTheCheckedInSnapshot()
    {
        string actual = Describe(typeof(BvhData).Assembly);
        string path = Path.Combine(TestPaths.RepoRoot, "tests", "BvhAnimator.Tests", "Api", SnapshotName);
        string expected = File.Exists(path) ? File.ReadAllText(path).ReplaceLineEndings("\n") : "";
        if (expected != actual && Environment.GetEnvironmentVariable("BVHANIMATOR_UPDATE_API") == "1")
        {
            File.WriteAllText(path, actual);
        }

        Assert.True(expected == actual, $"The public API differs from {SnapshotName}:\n{Difference(expected, actual)}\nIf the change is meant, run the test with BVHANIMATOR_UPDATE_API=1 and commit the file.");
    }

    [Fact]
    public void Describe_AnInternalMemberOrAPublicOne_ListsOnlyThePublicOne()
    {
        string surface = Describe(typeof(BvhData).Assembly);
        Assert.Contains("  public static BvhAnimator.BvhData BvhAnimator.BvhParser.ParseFile(string path, BvhAnimator.BvhParseOptions? options = null)", surface, StringComparison.Ordinal);
        Assert.DoesNotContain("Guard", surface, StringComparison.Ordinal);
        Assert.DoesNotContain("BvhAnimator.Internal", surface, StringComparison.Ordinal);
    }

    /// <summary>Every public type, sorted by name, each followed by its public members, one line each, sorted.</summary>
    private static string Describe(Assembly assembly)
    {
        var text = new StringBuilder();
        foreach (Type type in assembly.GetExportedTypes().OrderBy(Name, StringComparer.Ordinal))
        {
            const BindingFlags Declared = BindingFlags.Public | BindingFlags.Instance | BindingFlags.Static | BindingFlags.DeclaredOnly;
            text.Append(TypeLine(type)).Append('\n');
            foreach (string line in type.GetMembers(Declared).Select(m => MemberLine(type, m)).OfType<string>().Order(StringComparer.Ordinal))
            {
                text.Append("  ").Append(line).Append('\n');
            }
        }

        return text.ToString();
    }

    private static string TypeLine(Type type)
    {
        string kind = type switch
        {
            { IsEnum: true } => "enum",
            { IsInterface: true } => "interface",
            { IsValueType: true } => type.IsDefined(typeof(System.Runtime.CompilerServices.IsReadOnlyAttribute)) ? "readonly struct" : "struct",
            { IsAbstract: true, IsSealed: true } => "static class",
            { IsAbstract: true } => "abstract class",
            { IsSealed: true } => "sealed class",
            _ => "class",
        };
        var bases = new List<string>();
        if (type.BaseType is Type baseType && baseType != typeof(object) && baseType != typeof(ValueType) && baseType != typeof(Enum))
        {
            bases.Add(Name(baseType));
        }

        bases.AddRange(type.GetInterfaces().Where(i => i.IsPublic || i.IsNestedPublic).Select(Name).Order(StringComparer.Ordinal));
        return $"{kind} {Name(type)}{(bases.Count > 0 ? " : " + string.Join(", ", bases) : "")}";
    }

    private static string? MemberLine(Type type, MemberInfo member)
    {
        string owner = Name(type);
        switch (member)
        {
            case ConstructorInfo ctor:
                return $"public {owner}({Parameters(ctor.GetParameters())})";
            case MethodInfo method when !method.IsSpecialName || method.Name.StartsWith("op_", StringComparison.Ordinal):
                string modifiers = (method.IsStatic ? "static " : "") + (method.IsAbstract && !type.IsInterface ? "abstract " : method.IsVirtual && !method.IsFinal && !type.IsInterface ? "virtual " : "");
                string generic = method.IsGenericMethod ? "<" + string.Join(", ", method.GetGenericArguments().Select(a => a.Name)) + ">" : "";
                return $"public {modifiers}{Nullable(method.ReturnParameter)} {owner}.{method.Name}{generic}({Parameters(method.GetParameters())})";
            case PropertyInfo property:
                MethodInfo? getter = property.GetMethod is { IsPublic: true } g ? g : null;
                MethodInfo? setter = property.SetMethod is { IsPublic: true } s ? s : null;
                if (getter is null && setter is null)
                {
                    return null;
                }

                bool init = setter?.ReturnParameter.GetRequiredCustomModifiers().Any(m => m.Name == "IsExternalInit") == true;
                string accessors = (getter is null ? "" : "get; ") + (setter is null ? "" : init ? "init; " : "set; ");
                string index = property.GetIndexParameters() is { Length: > 0 } ps ? $"[{Parameters(ps)}]" : "";
                string isStatic = (getter ?? setter)!.IsStatic ? "static " : "";
                return $"public {isStatic}{NullableProperty(property)} {owner}.{property.Name}{index} {{ {accessors}}}";
            case FieldInfo field when type.IsEnum:
                return field.IsLiteral ? $"enum {owner}.{field.Name} = {Convert.ToInt64(field.GetRawConstantValue(), CultureInfo.InvariantCulture)}" : null;
            case FieldInfo field:
                string value = field.IsLiteral ? " = " + Literal(field.GetRawConstantValue()) : "";
                return $"public {(field.IsLiteral ? "const " : field.IsStatic ? "static " : "")}{(field.IsInitOnly ? "readonly " : "")}{Name(field.FieldType)} {owner}.{field.Name}{value}";
            case EventInfo e:
                return $"public event {Name(e.EventHandlerType!)} {owner}.{e.Name}";
            default:
                return null;
        }
    }

    private static string Parameters(ParameterInfo[] parameters) => string.Join(", ", parameters.Select(p =>
    {
        string modifier = p.IsOut ? "out " : p.ParameterType.IsByRef ? (p.IsIn ? "in " : "ref ") : p.IsDefined(typeof(ParamArrayAttribute)) ? "params " : "";
        string value = p.HasDefaultValue ? " = " + Literal(p.RawDefaultValue) : "";
        return $"{modifier}{Nullable(p)} {p.Name}{value}";
    }));

    private static string Nullable(ParameterInfo parameter)
    {
        Type type = parameter.ParameterType.IsByRef ? parameter.ParameterType.GetElementType()! : parameter.ParameterType;
        if (type.IsValueType || type.IsGenericParameter)
        {
            return Name(type);
        }

        return s_nullability.Create(parameter).ReadState == NullabilityState.Nullable || s_nullability.Create(parameter).WriteState == NullabilityState.Nullable ? Name(type) + "?" : Name(type);
    }

    private static string NullableProperty(PropertyInfo property) =>
        !property.PropertyType.IsValueType && s_nullability.Create(property).ReadState == NullabilityState.Nullable ? Name(property.PropertyType) + "?" : Name(property.PropertyType);

    private static string Literal(object? value) => value switch
    {
        null => "null",
        string s => "\"" + s + "\"",
        bool b => b ? "true" : "false",
        IFormattable f => f.ToString(null, CultureInfo.InvariantCulture),
        _ => value.ToString() ?? "",
    };

    private static string Name(Type type)
    {
        if (s_aliases.TryGetValue(type, out string? alias))
        {
            return alias;
        }

        if (System.Nullable.GetUnderlyingType(type) is Type underlying)
        {
            return Name(underlying) + "?";
        }

        if (type.IsArray)
        {
            return Name(type.GetElementType()!) + "[" + new string(',', type.GetArrayRank() - 1) + "]";
        }

        if (type.IsByRef)
        {
            return Name(type.GetElementType()!);
        }

        if (type.IsGenericParameter)
        {
            return type.Name;
        }

        string name = type.IsNested ? Name(type.DeclaringType!) + "." + type.Name : (type.Namespace is null ? "" : type.Namespace + ".") + type.Name;
        if (type.IsGenericType)
        {
            int tick = name.IndexOf('`', StringComparison.Ordinal);
            name = (tick < 0 ? name : name[..tick]) + "<" + string.Join(", ", type.GetGenericArguments().Select(Name)) + ">";
        }

        return name;
    }

    private static readonly Dictionary<Type, string> s_aliases = new()
    {
        [typeof(void)] = "void",
        [typeof(bool)] = "bool",
        [typeof(byte)] = "byte",
        [typeof(sbyte)] = "sbyte",
        [typeof(char)] = "char",
        [typeof(short)] = "short",
        [typeof(ushort)] = "ushort",
        [typeof(int)] = "int",
        [typeof(uint)] = "uint",
        [typeof(long)] = "long",
        [typeof(ulong)] = "ulong",
        [typeof(float)] = "float",
        [typeof(double)] = "double",
        [typeof(decimal)] = "decimal",
        [typeof(string)] = "string",
        [typeof(object)] = "object",
    };

    /// <summary>The lines only in one of the two texts, at most 40 of each.</summary>
    private static string Difference(string expected, string actual)
    {
        var before = new HashSet<string>(expected.Split('\n', StringSplitOptions.RemoveEmptyEntries | StringSplitOptions.TrimEntries), StringComparer.Ordinal);
        var after = new HashSet<string>(actual.Split('\n', StringSplitOptions.RemoveEmptyEntries | StringSplitOptions.TrimEntries), StringComparer.Ordinal);
        var text = new StringBuilder();
        foreach (string line in before.Where(l => !after.Contains(l)).Take(40))
        {
            text.Append("- ").AppendLine(line);
        }

        foreach (string line in after.Where(l => !before.Contains(l)).Take(40))
        {
            text.Append("+ ").AppendLine(line);
        }

        return text.ToString();
    }
}
