using BvhAnimator.Rendering;

namespace BvhAnimator.Tests;

/// <summary>Views named in theory data, read as the command line reads <c>--view</c>.</summary>
internal static class TestViews
{
    public static SkeletonView Named(string name) =>
        SkeletonView.TryParse(name, out SkeletonView view) ? view : throw new ArgumentException($"no view named '{name}'", nameof(name));
}
