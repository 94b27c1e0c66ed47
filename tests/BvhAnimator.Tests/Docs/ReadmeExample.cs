// The README's library example. ReadmeTests checks that the README shows this code verbatim and
// that its output there is what it prints.
using System.Globalization;

namespace BvhAnimator.Tests;

internal static class ReadmeExample
{
    // README begin
    public static void PrintHeadPath(string path, TextWriter output)
    {
        BvhData data = BvhParser.ParseFile(path);              // a path; ParseText reads BVH text
        var kinematics = new ForwardKinematics(data.Skeleton); // BvhTranslationMode.Replace by default
        BvhJoint head = data.Skeleton["head_End"];             // the End Site above the head; throws with a suggestion if absent

        output.WriteLine(string.Create(CultureInfo.InvariantCulture, $"{data.FrameCount} frames, {1.0 / data.FrameTime:0} fps"));
        for (int frame = 0; frame < data.FrameCount; frame += 30)
        {
            Vector3d[] positions = kinematics.ComputePositions(data.GetFrame(frame)); // one per joint and End Site
            output.WriteLine(string.Create(CultureInfo.InvariantCulture, $"frame {frame,2}: top of head at {positions[head.Index]:F2}"));
        }
    }
    // README end
}
