namespace BvhAnimator.Cli;

/// <summary>Every command: its help (synopsis, description, examples) and its run step.</summary>
internal static class CommandTable
{
    public static readonly CommandSpec[] All =
    [
        new(OptionTable.Positions, "every joint's world position, every frame (the default command)",
            ["bvhanimator [positions] FILE.bvh [options]", "bvhanimator [positions] FILE... FOLDER... -o DIR [options]"],
            "Prints the world position of every joint and End Site (named <Parent>_End) for every frame,\nin HIERARCHY order. Local transform M = T * R, R composed in the CHANNELS order; world\nM' = parent M' * M.",
            ["bvhanimator walk.bvh --format csv --frames 0:100 -o walk.csv", "bvhanimator -r data -o out -f json"])
        {
            RunFile = PositionsCommand.Run,
            Validate = PositionsCommand.Validate,
        },
        new(OptionTable.Info, "the hierarchy, frame count, frame time, duration",
            ["bvhanimator info FILE.bvh [options]", "bvhanimator info FILE... FOLDER... -o DIR [options]"],
            "Prints the hierarchy as an indented tree (kind, name, OFFSET, channels), the frame count,\nframe time, duration and channel count, and a note when the translation convention changes\nthe result for this file; --format json prints one document instead.",
            ["bvhanimator info walk.bvh", "bvhanimator info walk.bvh --format json"])
        {
            RunFile = InfoCommand.Run,
            Extension = InfoCommand.Extension,
        },
        new(OptionTable.Sample, "positions at any time, between frames too",
            ["bvhanimator sample FILE.bvh --time T[,T2,...] [options]"],
            "Prints every joint's world position at playback time T seconds (several: --time 0.5,1,1.5),\nbetween frames too: per joint, local translations linearly and rotations by quaternion SLERP.\nSamples are numbered from 0 and carry their time.",
            ["bvhanimator sample walk.bvh --time 1.25 --format csv", "bvhanimator sample walk.bvh --time 0,0.5,1 --end loop --speed 2"])
        {
            RunFile = SampleCommand.Run,
            Validate = SampleCommand.Validate,
        },
        new(OptionTable.Matrices, "every joint's world 4x4 matrix, every frame",
            ["bvhanimator matrices FILE.bvh [options]"],
            "Prints every joint's (and End Site's) world matrix M' = parent M' * M per frame, 16 elements\nrow by row (column vectors: the translation is m14, m24, m34).",
            ["bvhanimator matrices walk.bvh --frames 0 -f json", "bvhanimator matrices walk.bvh -p 3 -o walk-matrices.csv"])
        {
            RunFile = MatricesCommand.Run,
        },
        new(OptionTable.Rotations, "every joint's local or world rotation, every frame",
            ["bvhanimator rotations FILE.bvh [options]"],
            "Prints every joint's rotation per frame (End Sites have none): local, the R of M = T * R,\nthe rotation channels composed in CHANNELS order (Zrotation Xrotation Yrotation: R = Rz * Rx * Ry,\ncolumn vectors); world, parent world * local. As quaternions (w >= 0), Euler angles in degrees\nor 3x3 matrices.",
            ["bvhanimator rotations walk.bvh --space world --as euler -f csv", "bvhanimator rotations walk.bvh --joints 'Hips,*Arm' --as quaternion --quaternion-order xyzw -f json"])
        {
            RunFile = RotationsCommand.Run,
            Validate = RotationsCommand.Validate,
        },
        new(OptionTable.Channels, "the raw channel values, one row per frame (CSV that convert reads back)",
            ["bvhanimator channels FILE.bvh [-o OUT.csv] [options]", "bvhanimator channels FILE... FOLDER... -o DIR [options]"],
            "Writes the MOTION values as a table: frame,time, then one column per channel in frame order,\nnamed <joint>.<channel> (Hips.Xposition). Values are in the file's units (length unit, degrees),\neach in the shortest form that reads back exactly: edit them, then\n'bvhanimator convert OUT.csv --hierarchy FILE.bvh -o NEW.bvh' rebuilds the file.",
            ["bvhanimator channels walk.bvh -o walk.csv", "bvhanimator convert walk.csv --hierarchy walk.bvh -o walk-edited.bvh"])
        {
            RunFile = ChannelsCommand.Run,
            Extension = _ => ".csv",
        },
        new(OptionTable.Convert, "rewrite: frames, frame rate, axes, rotation order, scale",
            ["bvhanimator convert IN.bvh -o OUT.bvh|- [edits]", "bvhanimator convert IN.bvh -o OUT.glb|OUT.gltf [edits]", "bvhanimator convert TABLE.csv --hierarchy IN.bvh -o OUT.bvh|- [edits]", "bvhanimator convert FILE... FOLDER... -o DIR [--format bvh|glb|gltf] [edits]"],
            "Rewrites a BVH file, or exports it as glTF 2.0 (-o NAME.glb or NAME.gltf, or --format glb|gltf: a\nfolder's files, standard output), streamed in bounded memory (--fps too, unless --lenient); every\nedit keeps the world positions (after the scale or axis change).\nEdits apply in this order: --frames, --fps, --axes, --rotation-order, --scale, --to-translation.\nA channel table (.csv, from 'channels'; '-' with --hierarchy) is rebuilt into BVH on the\nhierarchy and frame time of --hierarchy FILE.bvh, then edited the same way.",
            ["bvhanimator convert walk.bvh -o walk_zup.bvh --axes y-up-to-z-up --fps 30", "bvhanimator convert walk.bvh -o walk.glb --scale 0.01"])
        {
            RunFile = ConvertCommand.Run,
            NeedsOutput = "convert needs -o OUT.bvh (or -o - for standard output)",
            Validate = ConvertCommand.Validate,
            Extension = GltfOutput.Extension,
        },
        new(OptionTable.Render, "a picture of a pose (.svg), or a page that plays the take (.html)",
            ["bvhanimator render FILE.bvh -o pose.svg [--frame N] [options]", "bvhanimator render FILE.bvh -o take.html [options]"],
            "Draws the skeleton: a sphere at each joint, a bone to its parent, a larger head, a ground grid,\nframed on the whole take. An .svg is one pose; an .html is one self-contained page (no network)\nthat plays the take, with play/pause, a frame slider, speed, orbit by dragging and joint names\non hover.",
            ["bvhanimator render walk.bvh --frame 40 --view three-quarter -o pose.svg", "bvhanimator render walk.bvh -o walk.html"])
        {
            RunFile = RenderCommand.Run,
            NeedsOutput = "render needs -o pose.svg or -o take.html",
            Extension = RenderCommand.Extension,
        },
        new(OptionTable.Completion, "a shell completion script: bash, zsh or pwsh",
            ["bvhanimator completion bash|zsh|pwsh"],
            "Prints a completion script for the shell, made from the option table: the commands, each\ncommand's options, and the choices of options that take a word.",
            ["source <(bvhanimator completion bash)", "bvhanimator completion zsh > ~/.zfunc/_bvhanimator"]),
    ];

    public static CommandSpec? Find(string name) => All.FirstOrDefault(c => c.Name == name);
}
