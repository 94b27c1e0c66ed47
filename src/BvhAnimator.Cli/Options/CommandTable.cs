namespace BvhAnimator.Cli;

/// <summary>Every command: its one-line summary and its run step (its help is in <c>Help/commands.txt</c>, see <see cref="CommandHelp"/>).</summary>
internal static class CommandTable
{
    public static readonly CommandSpec[] All =
    [
        new(OptionTable.Positions, "every joint's world position, every frame (the default command)") { RunFile = PositionsCommand.Run, Validate = PositionsCommand.Validate },
        new(OptionTable.Info, "the hierarchy, frame count, frame time, duration") { RunFile = InfoCommand.Run, Validate = InfoCommand.Validate, Extension = InfoCommand.Extension },
        new(OptionTable.Sample, "positions at any time, between frames too") { RunFile = SampleCommand.Run, Validate = SampleCommand.Validate },
        new(OptionTable.Matrices, "every joint's world 4x4 matrix, every frame") { RunFile = MatricesCommand.Run },
        new(OptionTable.Rotations, "every joint's local or world rotation, every frame") { RunFile = RotationsCommand.Run, Validate = RotationsCommand.Validate },
        new(OptionTable.Features, "training features: positions, velocities, accelerations, foot contacts, root trajectory (npz or csv)") { RunFile = FeaturesCommand.Run, Validate = FeaturesCommand.Validate },
        new(OptionTable.Channels, "the raw channel values, one row per frame (CSV that convert reads back)") { RunFile = ChannelsCommand.Run, Extension = _ => ".csv" },
        new(OptionTable.Convert, "rewrite: frames, frame rate, axes, rotation order, scale") { RunFile = ConvertCommand.Run, NeedsOutput = "convert needs -o OUT.bvh (or -o - for standard output)", Validate = ConvertCommand.Validate, Extension = GltfOutput.Extension },
        new(OptionTable.Retarget, "copy a take's motion onto another skeleton (its hierarchy, offsets and channels)") { RunFile = RetargetCommand.Run, NeedsOutput = "retarget needs -o OUT.bvh (or -o - for standard output)", Validate = RetargetCommand.Validate, Extension = _ => ".bvh" },
        new(OptionTable.Concat, "join takes of one skeleton into one BVH file, one after the other") { RunAll = ConcatCommand.Run },
        new(OptionTable.Render, "a picture of a pose (.svg), or a page that plays the take (.html)") { RunFile = RenderCommand.Run, NeedsOutput = "render needs -o pose.svg or -o take.html", Extension = RenderCommand.Extension },
        new(OptionTable.Completion, "a shell completion script: bash, zsh or pwsh"),
    ];

    public static CommandSpec? Find(string name) => All.FirstOrDefault(c => c.Name == name);
}
