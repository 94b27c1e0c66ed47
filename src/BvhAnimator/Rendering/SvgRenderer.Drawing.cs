using System.Globalization;
using BvhAnimator.Internal;
using static BvhAnimator.Internal.SvgMarkup;

namespace BvhAnimator.Rendering;

/// <summary>The SVG document itself: the parts <see cref="SvgRenderer"/>'s remarks describe, written in order.</summary>
public static partial class SvgRenderer
{
    private const string BackgroundColor = "#ffffff";
    private const string GridColor = "#d5d9de";
    private const string BoneColor = "#36475a";
    private const string JointColor = "#f0932b";
    private const string HeadColor = "#f6b26b";
    private const string OutlineColor = "#ffffff";
    private const string LabelColor = "#22313f";
    private const double GridStrokeWidth = 1.0;
    private const double BoneWidthPerHeight = 0.018;
    private const double MinBoneWidth = 3.0;
    private const double MaxBoneWidth = 14.0;
    private const double JointRadiusPerBoneWidth = 0.75;
    private const double HeadRadiusPerJointRadius = 3.0;
    private const double JointOutlineWidth = 1.0;
    private const double LabelFontSize = 11.0;

    private enum ItemKind
    {
        Bone,
        Joint,
    }

    private static void WriteScene(Scene scene, TextWriter w)
    {
        SvgRenderOptions options = scene.Options;
        w.Write("<?xml version=\"1.0\" encoding=\"utf-8\"?>\n");
        w.Write("<svg xmlns=\"http://www.w3.org/2000/svg\"");
        WriteAttribute(w, "width", options.Width);
        WriteAttribute(w, "height", options.Height);
        w.Write(" viewBox=\"0 0 ");
        WriteNumber(w, options.Width);
        w.Write(' ');
        WriteNumber(w, options.Height);
        w.Write("\">\n");

        w.Write("  <g class=\"pose\" data-frame=\"");
        w.Write(scene.Frame.ToString(CultureInfo.InvariantCulture));
        w.Write("\">\n");

        w.Write("    <rect class=\"background\"");
        WriteAttribute(w, "x", 0.0);
        WriteAttribute(w, "y", 0.0);
        WriteAttribute(w, "width", options.Width);
        WriteAttribute(w, "height", options.Height);
        w.Write(" fill=\"" + BackgroundColor + "\"/>\n");

        if (options.Grid)
        {
            WriteGrid(scene, w);
        }

        WriteSkeleton(scene, w);
        if (options.Labels)
        {
            WriteLabels(scene, w);
        }

        w.Write("  </g>\n</svg>\n");
    }

    private static void WriteGrid(Scene scene, TextWriter w)
    {
        w.Write("    <g class=\"grid\" fill=\"none\" stroke=\"" + GridColor + "\"");
        WriteAttribute(w, "stroke-width", GridStrokeWidth);
        w.Write(">\n");
        foreach (FloorGrid.Segment line in scene.Grid)
        {
            w.Write("      <line");
            WriteAttribute(w, "x1", line.X1);
            WriteAttribute(w, "y1", line.Y1);
            WriteAttribute(w, "x2", line.X2);
            WriteAttribute(w, "y2", line.Y2);
            w.Write("/>\n");
        }

        w.Write("    </g>\n");
    }

    private static void WriteSkeleton(Scene scene, TextWriter w)
    {
        SkeletonView view = scene.View;
        IReadOnlyList<BvhJoint> joints = scene.Data.Skeleton.Joints;
        double jointRadius = JointRadiusPerBoneWidth * scene.BoneWidth;
        double headRadius = HeadRadiusPerJointRadius * jointRadius;
        w.Write("    <g class=\"skeleton\">\n");
        foreach (Item item in SortedItems(scene))
        {
            BvhJoint joint = joints[item.Index];
            (double x, double y) = view.Project(scene.Positions[item.Index]);
            if (item.Kind == ItemKind.Bone)
            {
                (double px, double py) = view.Project(scene.Positions[joint.Parent!.Index]);
                w.Write("      <line class=\"bone\"");
                WriteAttribute(w, "data-bone", joint.UniqueName);
                WriteAttribute(w, "x1", px);
                WriteAttribute(w, "y1", py);
                WriteAttribute(w, "x2", x);
                WriteAttribute(w, "y2", y);
                w.Write(" stroke=\"" + BoneColor + "\"");
                WriteAttribute(w, "stroke-width", scene.BoneWidth);
                w.Write(" stroke-linecap=\"round\"/>\n");
                continue;
            }

            bool isHead = item.Index == scene.Head;
            w.Write(joint.IsEndSite ? "      <circle class=\"head end-site\"" : isHead ? "      <circle class=\"joint head\"" : "      <circle class=\"joint\"");
            WriteAttribute(w, joint.IsEndSite ? "data-end-site" : "data-joint", joint.UniqueName);
            WriteAttribute(w, "cx", x);
            WriteAttribute(w, "cy", y);
            WriteAttribute(w, "r", isHead ? headRadius : jointRadius);
            w.Write(isHead ? " fill=\"" + HeadColor + "\"" : " fill=\"" + JointColor + "\"");
            w.Write(" stroke=\"" + OutlineColor + "\"");
            WriteAttribute(w, "stroke-width", JointOutlineWidth);
            w.Write("><title>");
            WriteEscaped(w, joint.UniqueName);
            w.Write("</title></circle>\n");
        }

        w.Write("    </g>\n");
    }

    private static void WriteLabels(Scene scene, TextWriter w)
    {
        double jointRadius = JointRadiusPerBoneWidth * scene.BoneWidth;
        double headRadius = HeadRadiusPerJointRadius * jointRadius;
        w.Write("    <g class=\"labels\" font-family=\"sans-serif\"");
        WriteAttribute(w, "font-size", LabelFontSize);
        w.Write(" fill=\"" + LabelColor + "\">\n");
        foreach (BvhJoint joint in scene.Data.Skeleton.Joints)
        {
            Vector3d p = scene.Positions[joint.Index];
            if ((joint.IsEndSite && joint.Index != scene.Head) || !IsFinite(p))
            {
                continue;
            }

            (double x, double y) = scene.View.Project(p);
            double r = joint.Index == scene.Head ? headRadius : jointRadius;
            w.Write("      <text class=\"label\"");
            WriteAttribute(w, "data-label", joint.UniqueName);
            WriteAttribute(w, "x", x + r + 2.0);
            WriteAttribute(w, "y", y - r - 2.0);
            w.Write('>');
            WriteEscaped(w, joint.UniqueName);
            w.Write("</text>\n");
        }

        w.Write("    </g>\n");
    }

    /// <summary>
    /// Bones (at their midpoint's depth) and joint circles, farthest first; at equal depth bones before
    /// circles, then HIERARCHY order. Bones from the head to its children are drawn under the head circle.
    /// </summary>
    private static List<Item> SortedItems(Scene scene)
    {
        SkeletonView view = scene.View;
        Vector3d[] positions = scene.Positions;
        var items = new List<Item>(positions.Length * 2);
        foreach (BvhJoint joint in scene.Data.Skeleton.Joints)
        {
            Vector3d p = positions[joint.Index];
            if (!IsFinite(p))
            {
                continue;
            }

            if (joint.Parent is { } parent && IsFinite(positions[parent.Index]))
            {
                // A bone's depth is its midpoint's; bones out of the head go under the head circle.
                double depth = (view.Depth(p) + view.Depth(positions[parent.Index])) / 2.0;
                if (parent.Index == scene.Head)
                {
                    depth = Math.Max(depth, view.Depth(positions[parent.Index]));
                }

                items.Add(new Item(depth, ItemKind.Bone, joint.Index));
            }

            if (!joint.IsEndSite || joint.Index == scene.Head)
            {
                items.Add(new Item(view.Depth(p), ItemKind.Joint, joint.Index));
            }
        }

        items.Sort(static (a, b) =>
        {
            int byDepth = b.Depth.CompareTo(a.Depth);
            if (byDepth != 0)
            {
                return byDepth;
            }

            int byKind = a.Kind.CompareTo(b.Kind);
            return byKind != 0 ? byKind : a.Index.CompareTo(b.Index);
        });
        return items;
    }

    private static bool IsFinite(Vector3d p) => double.IsFinite(p.X) && double.IsFinite(p.Y) && double.IsFinite(p.Z);

    private readonly record struct Item(double Depth, ItemKind Kind, int Index);
}
