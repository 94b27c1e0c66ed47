namespace BvhAnimator.Benchmarks;

/// <summary>What a <see cref="PairedGroup"/> measures.</summary>
internal enum GroupKind
{
    /// <summary>Whole processes on one input: the native reference and the CLI builds.</summary>
    Process,

    /// <summary>The in-process passes beside the native reference's parse and fk.</summary>
    InProcess,

    /// <summary>The CLI builds on a folder of inputs.</summary>
    Folder,
}
