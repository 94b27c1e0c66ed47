namespace BvhAnimator.Cli;

/// <summary>The --help texts.</summary>
internal static class HelpText
{
    public const string TryHelp = "Try 'bvhanimator --help' for more information.";

    public const string Main = """
        bvhanimator: world positions and structure of BVH motion-capture files

        Usage:
          bvhanimator FILE.bvh [options]            every joint's world position, every frame
          bvhanimator positions FILE.bvh [options]  the same
          bvhanimator FILE... FOLDER... -o DIR      many files in parallel, one output each in DIR
          bvhanimator info FILE.bvh                 the hierarchy, frame count, frame time, duration
          bvhanimator sample FILE.bvh --time T      positions at any time, between frames too
          bvhanimator matrices FILE.bvh             every joint's world 4x4 matrix, every frame
          bvhanimator convert IN.bvh -o OUT.bvh     rewrite: frames, frame rate, rotation order, scale, axes
          bvhanimator render FILE.bvh -o pose.svg   a picture of one pose (--frame N, --view ...)
          bvhanimator render FILE.bvh -o take.html  one self-contained page that plays the take
          bvhanimator help COMMAND                  help for one command

        FILE may be '-' for standard input.

        Options for positions:
          -f, --format text|csv|json    output format (default text)
              --layout long|wide        csv: one row per joint per frame (long), or per frame (wide)
              --frames A:B              frames A to B-1 (0-based); also A:, :B, N; negatives count from the end
          -t, --translation replace|add how position channels combine with OFFSET (default replace)
          -p, --precision N             decimals, 0 to 15 (default 6)
          -o, --output FILE             write to FILE (replaced only when the run succeeds)
              --lenient                 salvage damaged motion data, reporting each problem as a warning
          -j, --threads N               threads, 0 = one per core (default), at most 4 per core used
          -h, --help                    this help
              --version                 the version

        Exit codes: 0 success, 1 bad input, 2 bad usage.

        Example:
          bvhanimator data/bvh/opencollar_foot-top.bvh --format csv --frames 0 -o pose.csv

        """;

    public const string Positions = """
        Usage: bvhanimator [positions] FILE.bvh [options]
               bvhanimator [positions] FILE... FOLDER... -o DIR [options]

        Prints the world position of every joint and End Site (named <Parent>_End) for every frame,
        in HIERARCHY order. Local transform M = T * R, R composed in the CHANNELS order; world
        M' = parent M' * M.

          -f, --format text|csv|json    text (default): a block per frame; csv: frame,time,joint,x,y,z;
                                        json: one document with joint names once and every frame
              --layout long|wide        with csv: long (default) one row per joint per frame; wide one
                                        row per frame: frame,time,<joint>.x,<joint>.y,<joint>.z,...
              --frames A:B              frames A to B-1 (0-based, end exclusive); A:, :B and N too;
                                        negative numbers count from the end (-10: is the last ten)
          -t, --translation replace|add replace (default): position channels replace the OFFSET's axes;
                                        add: they are added to it (the old Biovision wording)
          -p, --precision N             decimals per coordinate, 0 to 15 (default 6)
          -o, --output FILE             write to FILE through a temporary file, renamed on success;
                                        with several inputs or a folder, an existing folder for the
                                        outputs (NAME.bvh becomes NAME.csv, .txt or .json)
          -j, --threads N               threads, 0 = one per core (default), 1 = no parallelism;
                                        0 to 1024, at most 4 per core used; the output is
                                        byte-identical whatever N
              --lenient                 salvage damaged motion data: bad or missing values take the
                                        previous frame's, extra values are ignored, a short file keeps
                                        the frames it has; each problem is a warning on stderr

        Example:
          bvhanimator walk.bvh --format csv --frames 0:100 -o walk.csv

        """;

    public const string Info = """
        Usage: bvhanimator info FILE.bvh [--lenient]

        Prints the hierarchy as an indented tree (kind, name, OFFSET, channels), the frame count,
        frame time, duration and channel count, and a note when the translation convention changes
        the result for this file (a joint with position channels and a non-zero OFFSET).

        Example:
          bvhanimator info walk.bvh

        """;

    public const string Sample = """
        Usage: bvhanimator sample FILE.bvh --time T[,T2,...] [options]

        Prints every joint's world position at playback time T seconds (several: --time 0.5,1,1.5),
        between frames too: per joint, local translations linearly and rotations by quaternion SLERP.
        Samples are numbered from 0 and carry their time.

              --time T[,T2,...]         playback times in seconds
              --interpolate slerp|nearest   slerp (default) or the nearest frame
              --speed S                 playback speed, 0.000001 to 1000000 (2 = twice as fast)
              --end clamp|loop|error    past the last frame: hold it (default), loop, or fail
          -f, --format text|csv|json    as for positions; also -p, -t, -o, --lenient

        Example:
          bvhanimator sample walk.bvh --time 1.25 --format csv

        """;

    public const string Matrices = """
        Usage: bvhanimator matrices FILE.bvh [options]

        Prints every joint's (and End Site's) world matrix M' = parent M' * M per frame, 16 elements
        row by row (column vectors: the translation is m14, m24, m34).

          -f, --format csv|json         csv (default): frame,time,joint,m11,...,m44; json: one document
              --frames A:B              as for positions; also -p, -t, -o, --lenient

        Example:
          bvhanimator matrices walk.bvh --frames 0 -f json

        """;

    public const string Convert = """
        Usage: bvhanimator convert IN.bvh -o OUT.bvh [edits]

        Rewrites a BVH file; every edit keeps the world positions (after the scale or axis change).
        Edits apply in this order:

              --frames A:B              keep frames A to B-1
              --fps N                   resample to N frames per second, 0.001 to 100000
                                        (--interpolate slerp|nearest)
              --axes y-up-to-z-up|z-up-to-y-up|unity
                                        change of axes; unity = Unity's left-handed frame (x' = -x)
              --rotation-order ORDER    every joint's rotations in one Euler order (XYZ ... ZYX)
              --scale S                 multiply every length by S (|S| from 0.000001 to 1000000)
              --to-translation add|replace
                                        rewrite position channels to the other convention
          -t, --translation replace|add the convention the input follows (default replace)
              --decimals N              decimals written, 0 to 15 (default 6)

        Example:
          bvhanimator convert walk.bvh -o walk_zup.bvh --axes y-up-to-z-up --fps 30

        """;

    public const string Render = """
        Usage: bvhanimator render FILE.bvh -o pose.svg [--frame N] [options]
               bvhanimator render FILE.bvh -o take.html [options]

        Draws the skeleton: a sphere at each joint, a bone to its parent, a larger head, a ground grid,
        framed on the whole take. An .svg is one pose; an .html is one self-contained page (no network)
        that plays the take, with play/pause, a frame slider, speed, orbit by dragging and joint names
        on hover.

          -o, --output FILE             .svg or .html (or give --format svg|html)
              --frame N                 the pose drawn in an SVG, 0-based (default 0; negative from the end)
              --view front|side|top|three-quarter
                                        the camera (default front: looking along -Z, Y up)
              --yaw D --pitch D         or any camera: degrees about +Y, and of elevation (90 looks down)
              --width W --height H      pixels (default 800 x 800)
              --labels                  joint names in the SVG
              --no-grid                 no ground grid
          -t, --translation replace|add as for positions; also --lenient

        Examples:
          bvhanimator render walk.bvh --frame 40 --view three-quarter -o pose.svg
          bvhanimator render walk.bvh -o walk.html

        """;

    public static string ForCommand(string command) => command switch
    {
        "render" => Render,
        "positions" => Positions,
        "info" => Info,
        "sample" => Sample,
        "matrices" => Matrices,
        "convert" => Convert,
        _ => throw new UsageException($"no help for '{command}'; the commands are positions, info, sample, matrices, convert and render"),
    };
}
