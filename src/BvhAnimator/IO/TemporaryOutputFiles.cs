using BvhAnimator.Internal;

namespace BvhAnimator.IO;

/// <summary>
/// The temporary files that outputs in progress hold: <c>-o</c>-style files written beside their target and
/// renamed over it when complete (<see cref="BvhWriter.WriteFile(BvhData, string, BvhWriteOptions?)"/> and
/// the other <c>WriteFile</c> methods), and, on Windows, the spill files in the temporary folder.
/// </summary>
/// <remarks>
/// <para>
/// The library registers no signal handler and changes no signal disposition: what SIGINT, SIGTERM, SIGHUP or
/// SIGXFSZ does in a process is the host's decision. Without a handler of the host's, a signal that ends the
/// process leaves an unfinished output's temporary file behind (the target itself is never touched before the
/// final rename). Every failure (an exception) and every disposal still removes it.
/// </para>
/// <para>
/// A host that ends the process on a signal and wants those files gone calls <see cref="Abandon"/> from the
/// handler it registers for that signal (with <c>System.Runtime.InteropServices</c>' signal registration), as the
/// <c>bvhanimator</c> command does, and lets the signal's default action end the process afterwards.
/// A host that shuts down gracefully instead (it cancels the signal and finishes its work) does not call it,
/// and its writes go on succeeding.
/// </para>
/// <para>
/// The library no longer ignores SIGXFSZ: a process under a file-size limit (<c>ulimit -f</c>) that writes past
/// it meets the signal's default action (the process ends) unless the host ignores the signal itself; where it
/// is ignored, the write fails with an <see cref="IOException"/> and the temporary file is removed.
/// </para>
/// </remarks>
public static class TemporaryOutputFiles
{
    /// <summary>
    /// Abandons every output in progress, for a process that is ending: deletes their temporary files now, and makes
    /// every later attempt to create or commit one fail with an <see cref="IOException"/> ("the process is ending"),
    /// so that no new temporary file appears and no half-written output is renamed into place. Safe to call from a
    /// signal handler's thread, and more than once. It cannot be undone.
    /// </summary>
    /// <returns>The number of temporary files that were in progress.</returns>
    public static int Abandon() => TemporaryFiles.Abandon();
}
