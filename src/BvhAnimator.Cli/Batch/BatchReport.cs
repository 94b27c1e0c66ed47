using System.Text.Json;

namespace BvhAnimator.Cli;

/// <summary>
/// <c>--report FILE.json</c>: <c>{"command", "inputs", "failed", "files": [{"input", "status" ("ok" or "failed"),
/// "output" (null for standard output), "frames", "warningCount", "warnings": [texts], "error" (null when ok)}],
/// "warnings": [the folders' walk: what it skipped]}</c>.
/// </summary>
internal static class BatchReport
{
    public static void Write(string path, string command, IReadOnlyList<BatchResult> results, Stream stdout, IReadOnlyList<string>? walkWarnings = null)
    {
        using var target = OutputTarget.Open(path, stdout, input: null);
        using (var json = new Utf8JsonWriter(target.Stream, new JsonWriterOptions { Indented = true }))
        {
            json.WriteStartObject();
            json.WriteString("command", command);
            json.WriteNumber("inputs", results.Count);
            json.WriteNumber("failed", results.Count(r => !r.Ok));
            json.WriteStartArray("files");
            foreach (BatchResult result in results)
            {
                json.WriteStartObject();
                json.WriteString("input", result.Input);
                json.WriteString("status", result.Ok ? "ok" : "failed");
                json.WriteString("output", result.Output);
                json.WriteNumber("frames", result.Frames);
                json.WriteNumber("warningCount", result.Warnings.Count);
                json.WriteStartArray("warnings");
                foreach (string warning in result.Warnings)
                {
                    json.WriteStringValue(warning);
                }

                json.WriteEndArray();
                json.WriteString("error", result.Error);
                json.WriteEndObject();
            }

            json.WriteEndArray();
            json.WriteStartArray("warnings");
            foreach (string warning in walkWarnings ?? [])
            {
                json.WriteStringValue(warning);
            }

            json.WriteEndArray();
            json.WriteEndObject();
        }

        target.Stream.WriteByte((byte)'\n');
        target.Commit();
    }
}
