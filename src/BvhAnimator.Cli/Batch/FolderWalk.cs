using BvhAnimator.IO;

namespace BvhAnimator.Cli;

/// <summary>
/// The walk of one input folder (with <c>-r</c>, its subfolders' too), depth first, each folder's entries in
/// ordinal name order, so that every run finds the same files under the same relative paths (which
/// <c>--shard</c> hashes). Each real folder is walked once, known by device and inode: a link to a folder
/// walked already, to one being walked or to one that holds the input folder is skipped with a warning, so
/// links never loop. The <c>-o</c> folder is not walked (a run never reads its own outputs). Only regular
/// <c>.bvh</c> files are taken: a FIFO, socket or device of that name is skipped with a warning, never opened;
/// a folder the user may not read, or a broken link, is an error. Nothing is ever opened but folders.
/// </summary>
internal sealed class FolderWalk
{
    private const uint TypeMask = 0xF000;

    private readonly InputWalk _found;
    private readonly string _root;
    private readonly bool _recursive;
    private readonly FolderId? _output;
    private readonly Dictionary<FolderId, string> _walked = [];
    private readonly Dictionary<FolderId, string> _open = [];
    private readonly HashSet<FolderId> _holders = [];

    private FolderWalk(InputWalk found, string root, bool recursive, FolderId? output)
    {
        _found = found;
        _root = root;
        _recursive = recursive;
        _output = output;
    }

    private enum Kind
    {
        File,
        Folder,
        Special,
        Missing,
        Loop,
        Denied,
        Failed,
    }

    /// <summary>Adds what the folder <paramref name="root"/> (identified as <paramref name="rootId"/>) holds to <paramref name="found"/>.</summary>
    public static void Walk(InputWalk found, string root, FolderId rootId, bool recursive, FolderId? output) =>
        new FolderWalk(found, root, recursive, output).Run(rootId);

    private void Run(FolderId rootId)
    {
        if (_recursive)
        {
            FindHolders(rootId);
        }

        var stack = new Stack<Frame>();
        Enter(stack, _root, "", rootId);
        while (stack.TryPeek(out Frame? frame))
        {
            if (frame.Next == frame.Names.Length)
            {
                stack.Pop();
                _open.Remove(frame.Id);
                continue;
            }

            string name = frame.Names[frame.Next++];
            string path = Path.Combine(frame.Path, name);
            string relative = frame.Relative.Length == 0 ? name : Path.Combine(frame.Relative, name);
            bool bvh = name.EndsWith(".bvh", StringComparison.OrdinalIgnoreCase);
            if (!bvh && !_recursive)
            {
                continue;
            }

            (Kind kind, FolderId id, string what) = Classify(path, frame.Id, name);
            switch (kind)
            {
                case Kind.File when bvh:
                    _found.Files.Add(new BatchInput(path, relative));
                    break;
                case Kind.Folder when _recursive:
                    EnterSubfolder(stack, path, relative, id);
                    break;
                case Kind.Special when bvh:
                    Warn(path, relative, $"skipped: {what}, not a regular file (it is never opened)");
                    break;
                case Kind.Missing when bvh:
                    Error(path, relative, "a broken link: its target does not exist");
                    break;
                case Kind.Loop when bvh:
                    Error(path, relative, "a loop of symbolic links");
                    break;
                case Kind.Denied:
                    Error(path, relative, "cannot follow the link (permission denied)"); // its target is in a folder the user may not enter
                    break;
                case Kind.Failed when bvh:
                    Error(path, relative, what);
                    break;
                default:
                    break; // not a .bvh file, or (without -r) a folder
            }
        }
    }

    private void EnterSubfolder(Stack<Frame> stack, string path, string relative, FolderId id)
    {
        if (_output is FolderId output && id.Equals(output))
        {
            return; // the outputs' folder: a rerun does not read the first run's outputs
        }

        if (_open.TryGetValue(id, out string? open))
        {
            Warn(path, relative, $"skipped: it leads back to '{open}', which holds it (a loop)");
        }
        else if (_holders.Contains(id))
        {
            Warn(path, relative, $"skipped: it leads to a folder that holds '{_root}' (a loop)");
        }
        else if (_walked.TryGetValue(id, out string? first))
        {
            Warn(path, relative, $"skipped: the same folder as '{first}', walked already");
        }
        else
        {
            Enter(stack, path, relative, id);
        }
    }

    private void Enter(Stack<Frame> stack, string path, string relative, FolderId id)
    {
        string[] names;
        try
        {
            // Listing needs the right to read the folder (r), and looking at its entries the right to enter it (x).
            if (FileStatus.Get(Path.Combine(path, "."), out int errno) is { Exists: false } && errno == 13)
            {
                throw new UnauthorizedAccessException();
            }

            var options = new EnumerationOptions { AttributesToSkip = 0, IgnoreInaccessible = false, RecurseSubdirectories = false, MatchType = MatchType.Simple };
            names = [.. Directory.EnumerateFileSystemEntries(path, "*", options).Select(p => Path.GetFileName(p))];
        }
        catch (UnauthorizedAccessException)
        {
            Error(path, relative, "cannot read the folder (permission denied)");
            return;
        }
        catch (IOException e)
        {
            Error(path, relative, $"cannot read the folder: {e.Message}");
            return;
        }

        Array.Sort(names, StringComparer.Ordinal);
        _walked[id] = path;
        _open[id] = path;
        stack.Push(new Frame(path, relative, id, names));
    }

    /// <summary>The folders that hold the input folder (its parent, and so on up to <c>/</c>): a link to one of them leads back into the walk.</summary>
    private void FindHolders(FolderId rootId)
    {
        if (rootId.RealPath is string real)
        {
            for (string? parent = Path.GetDirectoryName(real); parent is not null; parent = Path.GetDirectoryName(parent))
            {
                _holders.Add(new FolderId(0, 0, 0, parent));
            }

            return;
        }

        FolderId previous = rootId;
        string path = _root;
        for (int level = 0; level < 1000; level++)
        {
            path = Path.Combine(path, "..");
            if (FileStatus.Get(path, out _) is not { Exists: true } status || FolderId.FromStatus(status).Equals(previous))
            {
                return; // "/.." is "/"
            }

            previous = FolderId.FromStatus(status);
            _holders.Add(previous);
        }
    }

    /// <summary>What an entry is, links followed, without opening it.</summary>
    private static (Kind Kind, FolderId Id, string What) Classify(string path, FolderId parent, string name)
    {
        FileStatus? status = FileStatus.Get(path, out int errno);
        if (status is null)
        {
            return ClassifyWithoutStatx(path, parent, name);
        }

        if (!status.Value.Exists)
        {
            return errno switch
            {
                2 or 20 => (Kind.Missing, default, ""), // ENOENT, ENOTDIR
                40 => (Kind.Loop, default, ""), // ELOOP
                13 => (Kind.Denied, default, ""), // EACCES
                36 => (Kind.Failed, default, "its path is too long"), // ENAMETOOLONG
                _ => (Kind.Failed, default, $"cannot read its type (errno {errno})"),
            };
        }

        return (status.Value.Mode & TypeMask) switch
        {
            0x8000 => (Kind.File, default, ""),
            0x4000 => (Kind.Folder, FolderId.FromStatus(status.Value), ""),
            0x1000 => (Kind.Special, default, "a FIFO"),
            0xC000 => (Kind.Special, default, "a socket"),
            0x2000 => (Kind.Special, default, "a character device"),
            0x6000 => (Kind.Special, default, "a block device"),
            _ => (Kind.Special, default, "of an unknown type"),
        };
    }

    /// <summary>Without statx (not Linux): the BCL's view, which tells folders from files but not a FIFO from a file.</summary>
    private static (Kind Kind, FolderId Id, string What) ClassifyWithoutStatx(string path, FolderId parent, string name)
    {
        try
        {
            var info = new FileInfo(path);
            if (Directory.Exists(path))
            {
                string real = info.LinkTarget is null && parent.RealPath is string p ? Path.Combine(p, name) : FolderId.ResolvedPath(path);
                return (Kind.Folder, new FolderId(0, 0, 0, real), "");
            }

            return File.Exists(path) ? (Kind.File, default, "") : info.LinkTarget is not null ? (Kind.Missing, default, "") : (Kind.Failed, default, "cannot read its type");
        }
        catch (UnauthorizedAccessException)
        {
            return (Kind.Denied, default, "");
        }
        catch (IOException)
        {
            return (Kind.Loop, default, "");
        }
    }

    private void Warn(string path, string relative, string message) =>
        _found.Findings.Add(new WalkFinding(path, relative, $"{path}: warning: {message}", IsError: false));

    private void Error(string path, string relative, string message) =>
        _found.Findings.Add(new WalkFinding(path, relative, $"{path}: error: {message}", IsError: true));

    private sealed class Frame(string path, string relative, FolderId id, string[] names)
    {
        public string Path { get; } = path;

        public string Relative { get; } = relative;

        public FolderId Id { get; } = id;

        public string[] Names { get; } = names;

        public int Next { get; set; }
    }
}
