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

    /// <summary>Another input shape (a further --source) at 100,000 frames: the native reference and the CLI's csv wide on 2 threads and on 1.</summary>
    Shape,

    /// <summary>Every streaming output of the CLI on one input, each against positions csv wide on the same threads.</summary>
    Outputs,
}
