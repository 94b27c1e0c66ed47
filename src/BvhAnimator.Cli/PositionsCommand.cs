namespace BvhAnimator.Cli;

/// <summary><c>bvhanimator [positions] FILE [options]</c>: every node's world position for every selected frame.</summary>
internal static class PositionsCommand
{
    public static int Run(string[] args, Stream stdin, Stream stdout, TextWriter stderr)
    {
        var reader = new ArgumentReader(args);
        string? input = null;
        string? output = null;
        PositionFormat format = PositionFormat.Text;
        FrameRange frames = FrameRange.All;
        BvhTranslationMode translation = BvhTranslationMode.Replace;
        int precision = 6;
        bool lenient = false;
        while (!reader.AtEnd)
        {
            string arg = reader.Next();
            switch (arg)
            {
                case "-h" or "--help":
                    stdout.Write(System.Text.Encoding.UTF8.GetBytes(HelpText.Positions));
                    return CliApp.Success;
                case "-f" or "--format":
                    format = ParseFormat(reader.TakeValue(arg));
                    break;
                case "--frames":
                    frames = FrameRange.Parse(reader.TakeValue(arg));
                    break;
                case "-t" or "--translation":
                    translation = ParseTranslation(reader.TakeValue(arg));
                    break;
                case "-p" or "--precision":
                    precision = reader.TakeInt(arg, 0, 15);
                    break;
                case "-o" or "--output":
                    output = reader.TakeValue(arg);
                    break;
                case "--lenient":
                    reader.RejectInlineValue(arg);
                    lenient = true;
                    break;
                default:
                    if (arg != "-" && ArgumentReader.IsOption(arg))
                    {
                        throw new UsageException($"unknown option '{arg}'");
                    }

                    if (input is not null)
                    {
                        throw new UsageException($"one input file is expected, but '{input}' and '{arg}' were given");
                    }

                    input = arg;
                    break;
            }
        }

        if (input is null)
        {
            throw new UsageException("no input file");
        }

        BvhData data = CliApp.Load(input, stdin, lenient);
        CliApp.WriteWarnings(data, stderr);
        (int start, int end) = frames.Resolve(data.FrameCount);

        using var target = OutputTarget.Open(output, stdout);
        WritePositions(data, format, translation, precision, start, end, target.Stream);
        target.Commit();
        return CliApp.Success;
    }

    /// <summary>Evaluates and writes frames <c>[start, end)</c>.</summary>
    public static void WritePositions(BvhData data, PositionFormat format, BvhTranslationMode translation, int precision, int start, int end, Stream output)
    {
        var kinematics = new ForwardKinematics(data.Skeleton, translation);
        var writer = BvhPositionWriter.Create(format, output, data, precision);
        var positions = new Vector3d[kinematics.NodeCount];
        for (int frame = start; frame < end; frame++)
        {
            kinematics.ComputePositions(data.GetFrame(frame), positions);
            writer.WriteFrame(frame, positions);
        }

        writer.Complete();
    }

    public static PositionFormat ParseFormat(string text) => text.ToUpperInvariant() switch
    {
        "TEXT" => PositionFormat.Text,
        "CSV" => PositionFormat.Csv,
        "JSON" => PositionFormat.Json,
        _ => throw new UsageException($"--format takes text, csv or json, not '{text}'"),
    };

    public static BvhTranslationMode ParseTranslation(string text) => text.ToUpperInvariant() switch
    {
        "REPLACE" => BvhTranslationMode.Replace,
        "ADD" => BvhTranslationMode.Add,
        _ => throw new UsageException($"--translation takes replace or add, not '{text}'"),
    };
}
