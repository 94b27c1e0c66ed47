using System.Text;

namespace BvhAnimator.Cli;

/// <summary><c>bvhanimator completion bash|zsh|pwsh</c>: completion scripts made from <see cref="OptionTable"/>.</summary>
internal static class Completion
{
    public static readonly string[] Shells = ["bash", "zsh", "pwsh"];

    public static string Script(string shell) => shell switch
    {
        "bash" => Bash(),
        "zsh" => "#compdef bvhanimator\n# zsh runs the bash completion through bashcompinit.\nautoload -U +X bashcompinit && bashcompinit\n" + Bash(),
        "pwsh" => Pwsh(),
        _ => throw new UsageException($"completion takes {Suggest.JoinOr(Shells)}, not {BvhText.Quote(shell)}"),
    };

    private static string[] Commands => [.. CommandTable.All.Select(c => c.Name), "help"];

    private static string Bash()
    {
        var s = new StringBuilder();
        s.Append("# bash completion for bvhanimator: source <(bvhanimator completion bash)\n");
        s.Append(Dequote);
        s.Append("_bvhanimator() {\n");
        s.Append("    local cur=\"${COMP_WORDS[COMP_CWORD]}\" prev=\"${COMP_WORDS[COMP_CWORD-1]}\" cmd=positions w i\n");
        // An index loop: zsh (bashcompinit) reads the length in ${COMP_WORDS[@]:1:COMP_CWORD-1} as a modifier.
        s.Append("    for ((i = 1; i < COMP_CWORD; i++)); do\n        w=\"${COMP_WORDS[i]}\"\n");
        s.Append("        case \"$w\" in ").Append(string.Join('|', Commands)).Append(") cmd=\"$w\"; break ;; esac\n");
        s.Append("    done\n");
        s.Append("    case \"$prev\" in\n");
        foreach (OptionSpec option in OptionTable.All.Where(o => o.Kind == OptionKind.Choice))
        {
            s.Append("        ").Append(string.Join('|', option.Names)).Append(")\n");
            s.Append("            case \"$cmd\" in\n");
            foreach (string command in option.Commands)
            {
                s.Append("                ").Append(command).Append(") COMPREPLY=($(compgen -W \"").AppendJoin(' ', option.ChoicesFor(command)).Append("\" -- \"$cur\")) ;;\n");
            }

            s.Append("            esac\n            return ;;\n");
        }

        s.Append("    esac\n");
        s.Append("    if [[ \"$cur\" == -* ]]; then\n        case \"$cmd\" in\n");
        foreach (CommandSpec command in CommandTable.All)
        {
            s.Append("            ").Append(command.Name).Append(") COMPREPLY=($(compgen -W \"").AppendJoin(' ', OptionTable.For(command.Name).SelectMany(o => o.Names)).Append("\" -- \"$cur\")) ;;\n");
        }

        s.Append("        esac\n        return\n    fi\n");
        s.Append("    if [[ \"$cmd\" == completion ]]; then COMPREPLY=($(compgen -W \"").AppendJoin(' ', Shells).Append("\" -- \"$cur\")); return; fi\n");
        s.Append("    if [[ \"$COMP_CWORD\" -eq 1 ]]; then COMPREPLY=($(compgen -W \"").AppendJoin(' ', Commands).Append("\" -- \"$cur\")); fi\n");
        // One file name a line, each one word: never split at spaces nor expanded as a pattern.
        s.Append("    local REPLY\n    _bvhanimator_dequote \"$cur\"\n");
        s.Append("    if [[ -n ${ZSH_VERSION-} ]]; then\n");
        // zsh's compgen -f (bashcompinit) reads the typed prefix as a pattern: list the files here instead,
        // the prefix taken literally; zsh keeps the part after the last '/' and quotes what it inserts.
        s.Append("        setopt localoptions nullglob\n");
        s.Append("        [[ $REPLY == '~/'* ]] && REPLY=\"$HOME/${REPLY#??}\"\n");
        s.Append("        for w in \"$REPLY\"*; do COMPREPLY+=(\"$w\"); done\n");
        s.Append("    else\n");
        s.Append("        while IFS= read -r w; do COMPREPLY+=(\"$w\"); done < <(compgen -f -- \"$REPLY\")\n");
        s.Append("    fi\n");
        s.Append("}\ncomplete -o filenames -F _bvhanimator bvhanimator\n");
        return s.ToString();
    }

    /// <summary>
    /// The word being completed as typed (<c>my\ fi</c>, <c>"my fi</c>, <c>'my fi</c>) without its quotes, in
    /// <c>$REPLY</c>, for <c>compgen -f</c>, which takes its prefix literally; nothing is evaluated.
    /// </summary>
    private const string Dequote = """
        _bvhanimator_dequote() {
            local s="$1" c q="" i
            REPLY=""
            for ((i = 0; i < ${#s}; i++)); do
                c="${s:$i:1}"
                if [[ $q == "'" ]]; then
                    if [[ $c == "'" ]]; then q=""; else REPLY+="$c"; fi
                elif [[ $c == '\' && ( -z $q || '$`"\' == *"${s:$((i + 1)):1}"* ) ]]; then
                    REPLY+="${s:$((i + 1)):1}"; i=$((i + 1))
                elif [[ $c == '"' ]]; then
                    if [[ -z $q ]]; then q='"'; else q=""; fi
                elif [[ $c == "'" && -z $q ]]; then
                    q="'"
                else
                    REPLY+="$c"
                fi
            done
        }

        """;

    private static string Pwsh()
    {
        var s = new StringBuilder();
        s.Append("# PowerShell completion for bvhanimator: bvhanimator completion pwsh | Out-String | Invoke-Expression\n");
        s.Append("$bvhanimatorOptions = @{\n");
        foreach (CommandSpec command in CommandTable.All)
        {
            s.Append("    '").Append(command.Name).Append("' = @(").AppendJoin(", ", OptionTable.For(command.Name).SelectMany(o => o.Names).Select(n => $"'{n}'")).Append(")\n");
        }

        s.Append("}\n$bvhanimatorChoices = @{\n");
        foreach (OptionSpec option in OptionTable.All.Where(o => o.Kind == OptionKind.Choice))
        {
            foreach (string command in option.Commands)
            {
                foreach (string name in option.Names)
                {
                    s.Append("    '").Append(command).Append(' ').Append(name).Append("' = @(").AppendJoin(", ", option.ChoicesFor(command).Select(c => $"'{c}'")).Append(")\n");
                }
            }
        }

        s.Append("}\n");
        s.Append("Register-ArgumentCompleter -Native -CommandName bvhanimator -ScriptBlock {\n");
        s.Append("    param($wordToComplete, $commandAst, $cursorPosition)\n");
        s.Append("    $words = @($commandAst.CommandElements | Select-Object -Skip 1 | ForEach-Object { $_.ToString() })\n");
        s.Append("    $commands = @(").AppendJoin(", ", Commands.Select(c => $"'{c}'")).Append(")\n");
        s.Append("    $cmd = 'positions'\n");
        s.Append("    foreach ($w in $words) { if ($commands -contains $w) { $cmd = $w; break } }\n");
        s.Append("    $before = if ($wordToComplete) { @($words | Select-Object -First ([Math]::Max(0, $words.Count - 1))) } else { $words }\n");
        s.Append("    $prev = if ($before.Count -gt 0) { $before[-1] } else { '' }\n");
        s.Append("    $candidates = if ($bvhanimatorChoices.ContainsKey(\"$cmd $prev\")) { $bvhanimatorChoices[\"$cmd $prev\"] }\n");
        s.Append("        elseif ($cmd -eq 'completion' -and $wordToComplete -notlike '-*') { @(").AppendJoin(", ", Shells.Select(c => $"'{c}'")).Append(") }\n");
        s.Append("        elseif ($wordToComplete -like '-*') { $bvhanimatorOptions[$cmd] }\n");
        s.Append("        elseif ($words.Count -le 1) { $commands }\n");
        s.Append("        else { @() }\n");
        s.Append("    $candidates | Where-Object { $_ -like \"$wordToComplete*\" } | ForEach-Object {\n");
        s.Append("        [System.Management.Automation.CompletionResult]::new($_, $_, 'ParameterValue', $_)\n    }\n}\n");
        return s.ToString();
    }
}
