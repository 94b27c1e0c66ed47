namespace BvhAnimator.Cli;

/// <summary>The values a numeric option takes: <see cref="Min"/> to <see cref="Max"/>, both included.</summary>
/// <param name="Min">The lower bound.</param>
/// <param name="Max">The upper bound.</param>
internal readonly record struct NumberRange(double Min, double Max)
{
    public bool Contains(double value) => value >= Min && value <= Max;
}
