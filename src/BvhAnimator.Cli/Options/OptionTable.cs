namespace BvhAnimator.Cli;

/// <summary>
/// Every option of every command, declared once: the parser, the range checks, each command's help,
/// "did you mean", the shell completions and the option table of the CLI guide (src/BvhAnimator.Cli/README.md) all come from here.
/// </summary>
internal static class OptionTable
{
    public const string Positions = "positions";
    public const string Info = "info";
    public const string Sample = "sample";
    public const string Matrices = "matrices";
    public const string Rotations = "rotations";
    public const string Channels = "channels";
    public const string Convert = "convert";
    public const string Render = "render";
    public const string Completion = "completion";
    public const string Concat = "concat";
    public const string Retarget = "retarget";
    public const string Features = "features";

    /// <summary>The commands that read BVH files.</summary>
    public static readonly string[] FileCommands = [Positions, Info, Sample, Matrices, Rotations, Channels, Convert, Render, Retarget, Features];

    private static readonly string[] s_all = [.. FileCommands, Concat, Completion];
    private static readonly string[] s_poses = [Positions, Sample, Matrices, Convert, Render, Features];

    public static readonly OptionSpec[] All =
    [
        new("--output", "-o", OptionKind.Text, "FILE|DIR", "write to FILE ('-': standard output), replaced only when the run succeeds; with several inputs, a folder (created if missing) for one output each (concat: the one file)", [.. FileCommands, Concat]),
        new("--format", "-f", OptionKind.Choice, "", "output format", [Positions, Info, Sample, Matrices, Rotations, Render, Convert, Features])
        {
            Choices = ["text", "csv", "json"],
            Default = "text",
            Variants = new Dictionary<string, OptionVariant>(StringComparer.Ordinal)
            {
                [Info] = new(["text", "json"], "text", "text: the tree; json: one document (schema in the CLI guide)"),
                [Matrices] = new(["csv", "json"], "csv", "csv: frame,time,joint,m11,...,m44; json: one document"),
                [Rotations] = new(["text", "csv", "json", "npz"], "text", "text: a block per frame; csv: frame,time,joint,space, then the --as columns; json: one document; npz: NumPy arrays (local_rotations and/or world_rotations, frames, names, parents, frame_time, components)"),
                [Render] = new(["svg", "html"], null, "svg: one pose; html: a page that plays the take; by default from the -o name, svg for a folder"),
                [Convert] = new(["bvh", "glb", "gltf"], null, "bvh; glb: binary glTF 2.0; gltf: glTF JSON, buffer embedded (or beside it with --bin); by default from the -o name, bvh for a folder or -"),
                [Features] = new(["npz", "csv"], "npz", "npz: NumPy arrays (positions, root_relative_positions, velocities, accelerations, contacts, root_trajectory, the skeleton, edges, mirror_pairs); csv: frame,time,node,x,y,z,rel_x,...,contact"),
                [Positions] = new(["text", "csv", "json", "npy", "npz"], "text", "text: a block per frame; csv: frame,time,joint,x,y,z; json: one document; npy: NumPy float64 [frames, nodes, 3]; npz: NumPy arrays (positions, local_rotations, names, parents, offsets, frame_time)"),
            },
        },
        new("--layout", null, OptionKind.Choice, "", "with csv: long, one row per joint per frame; wide, one row per frame", [Positions]) { Choices = ["long", "wide"], Default = "long" },
        new("--frames", null, OptionKind.Frames, "A:B", "frames A to B-1 (0-based); also A:, :B, N; negatives count from the end", [Positions, Matrices, Rotations, Channels, Convert, Features]),
        new("--translation", "-t", OptionKind.Choice, "", "how position channels combine with OFFSET; for convert, the input's convention", s_poses) { Choices = ["replace", "add"], Default = "replace" },
        new("--precision", "-p", OptionKind.Int, "N", "digits after the decimal point per number", [Positions, Sample, Matrices, Rotations, Convert, Concat, Retarget, Features]) { Range = OptionRanges.Precision, Default = "6" },
        new("--joints", null, OptionKind.Text, "LIST", "only these nodes, in HIERARCHY order: comma-separated names, any case, * and ? wildcards; End Sites are PARENT_End", [Positions, Sample, Matrices, Rotations]),
        new("--space", null, OptionKind.Choice, "", "local: each joint's R, relative to its parent; world: parent world * local; both: a local then a world row per joint", [Rotations]) { Choices = ["local", "world", "both"], Default = "local" },
        new("--as", null, OptionKind.Choice, "", "rotations as unit quaternions (w >= 0), Euler angles in degrees (rx,ry,rz by axis, with their order), 3x3 matrices row by row, 6D (the matrix's first two columns: r00,r10,r20,r01,r11,r21) or axis-angle (axis times angle in radians, angle in [0, pi]: ax,ay,az)", [Rotations]) { Choices = ["quaternion", "euler", "matrix", "6d", "axis-angle"], Default = "quaternion" },
        new("--quaternion-order", null, OptionKind.Choice, "", "quaternion components: scalar first (w,x,y,z) or last (x,y,z,w, as SciPy); for positions and features, of local_rotations with -f npz", [Positions, Rotations, Features]) { Choices = ["wxyz", "xyzw"], Default = "wxyz" },
        new("--euler-order", null, OptionKind.Choice, "", "with --as euler: one order for every joint, R = R_first * R_second * R_third; by default each joint's CHANNELS order", [Rotations]) { Choices = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"] },
        new("--fps", null, OptionKind.Number, "N", "resample to N frames per second (positions loads the whole file; convert, matrices, rotations and features stream, holding two frames, except with --lenient or a channel table; concat resamples each take)", [Positions, Matrices, Rotations, Features, Convert, Concat]) { Range = OptionRanges.Fps },
        new("--interpolate", null, OptionKind.Choice, "", "poses between frames: quaternion SLERP, or the nearest frame; sample always, the others only with --fps", [Positions, Sample, Matrices, Rotations, Features, Convert, Concat]) { Choices = ["slerp", "nearest"], Default = "slerp" },
        new("--time", "-T", OptionKind.Times, "T[,T2...]", "playback times in seconds; repeatable", [Sample]),
        new("--speed", null, OptionKind.Number, "S", "playback speed: 2 is twice as fast", [Sample]) { Range = OptionRanges.Speed, Default = "1" },
        new("--end", null, OptionKind.Choice, "", "past the last frame: hold it, loop, or fail", [Sample]) { Choices = ["clamp", "loop", "error"], Default = "clamp" },
        new("--mirror", null, OptionKind.Flag, "", "the mirror image: each node at the reflection of its partner's pose (LeftArm and RightArm swap, Hips mirrors itself)", [Convert]),
        new("--mirror-axis", null, OptionKind.Choice, "", "with --mirror: the mirror's normal, the plane through the origin", [Convert]) { Choices = ["x", "y", "z"], Default = "x" },
        new("--mirror-pairs", null, OptionKind.Text, "A=B,...", "mirror partners added to (or overriding) the ones the names give, both ways, by the input's joint names; for info, the pairs --format json lists", [Convert, Info]),
        new("--axes", null, OptionKind.Choice, "", "change of axes; unity = Unity's left-handed frame (x' = -x)", [Convert]) { Choices = ["y-up-to-z-up", "z-up-to-y-up", "unity"] },
        new("--rotation-order", null, OptionKind.Choice, "", "every joint's rotations in one Euler order", [Convert]) { Choices = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"] },
        new("--scale", null, OptionKind.Scale, "S", "multiply every length by S", [Convert]),
        new("--to-translation", null, OptionKind.Choice, "", "rewrite position channels to the other convention", [Convert]) { Choices = ["replace", "add"] },
        new("--in-place", null, OptionKind.Flag, "", "put the take in place: the root's horizontal world position is 0 in every frame; height, rotations and heading kept", [Convert]),
        new("--up", null, OptionKind.Choice, "", "the up axis: for convert --in-place and --root-motion (the other two are horizontal), for retarget the axis the rest hip heights are measured along, for features the axis of heights (contacts) and of root_trajectory's ground", [Convert, Retarget, Features]) { Choices = ["y", "z"], Default = "y" },
        new("--root-motion", null, OptionKind.Text, "FILE.csv", "write the root's path per frame: frame,time, the two horizontal coordinates --in-place removes, heading in degrees (unwrapped)", [Convert]),
        new("--root-relative", null, OptionKind.Flag, "", "each node's world position minus the root's, per frame (world axes)", [Positions]),
        new("--feet", null, OptionKind.Text, "GLOBS", "the nodes whose contacts features writes, names as --joints (End Sites as PARENT_End, e.g. LeftToe_End); by default on each side the lowest rest End Site of a joint named *toe*, *foot* or *ankle*", [Features]),
        new("--contact-height", null, OptionKind.Number, "N", "a foot is in contact only below this height along --up, in file units; by default 0.05 x the rest height (the rest pose's extent along --up)", [Features]) { Range = OptionRanges.Threshold },
        new("--contact-speed", null, OptionKind.Number, "N", "a foot is in contact only below this speed, in file units per second; by default 0.25 x the rest height per second", [Features]) { Range = OptionRanges.Threshold },
        new("--remove-joints", null, OptionKind.Text, "LIST", "remove these joints (names as --joints; End Sites go with their joint), each folded into its children: every kept node's world position is unchanged", [Convert]),
        new("--keep-joints", null, OptionKind.Text, "LIST", "keep only these joints (names as --joints; ancestors only if listed) and remove the rest as --remove-joints does", [Convert]),
        new("--rename", null, OptionKind.Text, "OLD=NEW,...|FILE.csv", "rename joints (the input's names, exactly); FILE.csv: a header line old,new, then one pair a line; unknown names and two nodes with one name are refused", [Convert]),
        new("--hierarchy", null, OptionKind.Text, "FILE.bvh", "with a channel table (.csv) as input: the BVH file whose hierarchy and frame time it goes with", [Convert]),
        new("--bin", null, OptionKind.Flag, "", "with -o OUT.gltf: the buffer in OUT.bin beside it, not embedded as base64", [Convert]),
        new("--merge", null, OptionKind.Flag, "", "with several inputs (or folders) and -o NAME.glb|NAME.gltf: one glTF on the first input's skeleton, one animation per input named after its file (~2 for a repeated name), each input edited as convert edits one; names, hierarchy and channels must match", [Convert]),
        new("--no-mesh", null, OptionKind.Flag, "", "glTF without the bone mesh skinned to the joints (nodes and animation only)", [Convert]),
        new("--align-root", null, OptionKind.Flag, "", "each take starts where the one before ended, heading included: turned about +Y and moved along x and z (height kept)", [Concat]),
        new("--to", null, OptionKind.Text, "TARGET.bvh", "the BVH file whose skeleton (hierarchy, offsets, channels) the motion is put on; its motion is not read", [Retarget]),
        new("--map", null, OptionKind.Text, "FILE.csv", "joint pairs matched first: a header line source,target, then one pair a line (then exact names, then names in any case)", [Retarget]),
        new("--frame", null, OptionKind.Int, "N", "the pose drawn in an SVG, 0-based; negative from the end", [Render]) { Range = new(int.MinValue, int.MaxValue), Default = "0" },
        new("--view", null, OptionKind.Choice, "", "the camera; front looks along -Z, Y up", [Render]) { Choices = ["front", "side", "top", "three-quarter"], Default = "front" },
        new("--yaw", null, OptionKind.Number, "D", "camera degrees about +Y; with --pitch, in place of --view", [Render]) { Range = new(-3600, 3600) },
        new("--pitch", null, OptionKind.Number, "D", "camera elevation in degrees; 90 looks down", [Render]) { Range = new(-90, 90) },
        new("--width", null, OptionKind.Int, "W", "picture width in pixels", [Render]) { Range = new(64, 8192), Default = "800" },
        new("--height", null, OptionKind.Int, "H", "picture height in pixels", [Render]) { Range = new(64, 8192), Default = "800" },
        new("--labels", null, OptionKind.Flag, "", "joint names in the SVG", [Render]),
        new("--no-grid", null, OptionKind.Flag, "", "no ground grid", [Render]),
        new("--lenient", null, OptionKind.Flag, "", "salvage damaged motion data, each problem a warning", FileCommands),
        new("--recursive", "-r", OptionKind.Flag, "", "walk folders' subfolders too, mirroring the tree under -o DIR", FileCommands),
        new("--threads", "-j", OptionKind.Int, "N", "threads (files in parallel for many inputs); 0 = one per core, at most 4 per core used", FileCommands) { Range = OptionRanges.Threads, Default = "0" },
        new("--shard", null, OptionKind.Shard, "K/N", "only shard K of N (1-based) of the inputs, by a stable hash of each path below its folder", FileCommands),
        new("--report", null, OptionKind.Text, "FILE.json", "write a JSON report: per input its status, output, frames, warnings and error", FileCommands),
        new("--quiet", "-q", OptionKind.Flag, "", "print errors only: no warnings, no summary", [.. FileCommands, Concat]),
        new("--help", "-h", OptionKind.Flag, "", "this help", s_all),
    ];

    /// <summary>The option named <paramref name="name"/> (long name or alias), or null.</summary>
    public static OptionSpec? Find(string name) => All.FirstOrDefault(o => o.Name == name || o.Short == name);

    /// <summary>The options <paramref name="command"/> takes, in table order.</summary>
    public static IEnumerable<OptionSpec> For(string command) => All.Where(o => o.Commands.Contains(command));

    /// <summary>The spec of an option by long name (a programming error if missing).</summary>
    public static OptionSpec Get(string name) => Find(name) ?? throw new InvalidOperationException($"no option {name}");
}
