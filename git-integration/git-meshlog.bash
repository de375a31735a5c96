# bash completion for git-meshlog.
#
# Needs git's own bash completion (the bash-completion package, or git's
# contrib/completion/git-completion.bash), which calls _git_meshlog for `git meshlog …`.
# Install either way:
#   - copy to /usr/share/bash-completion/completions/git-meshlog (git's completion loads it
#     on demand through bash-completion's loader), or
#   - source it from ~/.bashrc after git's completion.

# Option lists: each is the option table of its command (src/cli/command.cpp kOptions for the
# log, src/cli/run_<sub>.cpp for the others), as tests/cli/test_subcommands.cpp checks; --help is
# added to every list below.
__git_meshlog_subcommands="diff summary blame check setup cache"
__git_meshlog_log_opts="
	--max-count= --skip= --since= --until= --after= --before=
	--reverse --no-reverse --full-history --no-full-history --first-parent --no-first-parent
	--graph --no-graph
	--follow --no-follow --oneline --stat --timeline --part= --no-index
	--format= --html --html= --no-html --png= --up= --compress --no-compress --color --color= --no-color
	--no-pager --paginate --quiet --no-quiet --verbose --no-verbose
	--lfs-fetch --no-lfs-fetch --cache --no-cache --alpha= --sigma= --tolerance= --version
"
__git_meshlog_diff_opts="--format= --html --html= --no-html --color --color= --no-color
	--exit-code --no-exit-code --lfs-fetch --no-lfs-fetch --no-pager --paginate"
__git_meshlog_summary_opts=""
__git_meshlog_blame_opts="--format= --color --color= --no-color --lfs-fetch --no-lfs-fetch
	--cache --no-cache --no-pager --paginate"
__git_meshlog_check_opts="--part= --against= --rev= --tolerance= --polygons= --quiet
	--lfs-fetch --no-lfs-fetch --cache --no-cache"
__git_meshlog_setup_opts="--global --no-global"
__git_meshlog_cache_opts="--export --import"

# Adds the model files (by extension, any case) and directories that start with $cur to
# COMPREPLY, in file mode so bash quotes them and ends directories with '/'.
__git_meshlog_models ()
{
	local IFS=$'\n' f
	for f in $(compgen -f -- "${1-$cur}"); do
		# Hidden entries (.git) only when asked for with a leading dot, as ls does.
		if [[ ${f##*/} == .* && ${cur##*/} != .* ]]; then
			continue
		fi
		if [ -d "$f" ]; then
			COMPREPLY+=("$f")
			continue
		fi
		case "${f,,}" in
		*.obj|*.stl|*.ply|*.off|*.gltf|*.glb|*.fbx|*.dae|*.3mf|*.3ds)
			COMPREPLY+=("$f") ;;
		esac
	done
	compopt -o filenames +o nospace 2>/dev/null || true
}

# Completes the value of an option written as --name=value or --name value. Returns 1 when
# the current word is not such a value.
__git_meshlog_option_value ()
{
	case "$cur" in
	--format=*)  __gitcomp "text json" "" "${cur##--format=}"; return 0 ;;
	--up=*)      __gitcomp "y z" "" "${cur##--up=}"; return 0 ;;
	--color=*)   __gitcomp "always never auto" "" "${cur##--color=}"; return 0 ;;
	--against=*|--rev=*)
		__git_complete_refs --cur="${cur#*=}"; return 0 ;;
	--html=*|--png=*)
		local value=${cur#*=}
		COMPREPLY=($(compgen -f -P "${cur%%=*}=" -- "$value")); compopt -o filenames +o nospace 2>/dev/null
		return 0 ;;
	--part=*|--tolerance=*|--polygons=*|--alpha=*|--sigma=*|--max-count=*|--skip=*|\
	--since=*|--until=*|--after=*|--before=*)
		return 0 ;;
	esac
	case "$prev" in
	--format)    __gitcomp "text json"; return 0 ;;
	--against|--rev)
		__git_complete_refs; return 0 ;;
	-C|--png)    COMPREPLY=($(compgen -d -- "$cur")); compopt -o filenames +o nospace 2>/dev/null; return 0 ;;
	--part|--tolerance|--polygons|-n|--max-count|--skip|--alpha|--sigma)
		return 0 ;;
	esac
	return 1
}

_git_meshlog ()
{
	local subcommand
	subcommand="$(__git_find_on_cmdline "$__git_meshlog_subcommands")"
	# A subcommand only counts as the first word after `meshlog`.
	if [ -n "$subcommand" ] && [ "${words[__git_cmd_idx+1]}" != "$subcommand" ]; then
		subcommand=""
	fi

	__git_meshlog_option_value && return

	local opts
	case "$subcommand" in
	"")      opts="$__git_meshlog_log_opts" ;;
	*)       eval "opts=\"\$__git_meshlog_${subcommand}_opts\"" ;;
	esac
	case "$cur" in
	--*)
		__gitcomp "$opts --help"
		return
		;;
	esac

	case "$subcommand" in
	"")
		# After `--` only paths; <rev>..<rev> and <rev>:<path> are revisions.
		if [ -n "$(__git_find_on_cmdline "--")" ]; then
			__git_meshlog_models
			return
		fi
		case "$cur" in
		*..*|*:*) __git_complete_revlist_file; return ;;
		esac
		COMPREPLY=()
		if [ "$cword" -eq "$((__git_cmd_idx + 1))" ]; then
			local s
			for s in $__git_meshlog_subcommands; do
				[[ $s == "$cur"* ]] && COMPREPLY+=("$s")
			done
		fi
		__git_meshlog_models
		if [ ${#COMPREPLY[@]} -eq 0 ]; then
			__git_complete_refs
		fi
		;;
	diff|summary|check)
		# diff takes files or <rev>:<path>; check and summary take a path.
		case "$cur" in
		?*:*) __git_complete_revlist_file; return ;;
		esac
		COMPREPLY=()
		__git_meshlog_models
		;;
	blame)
		# <path> [<rev>]: a revision once a model path is on the line.
		local i have_path=""
		for ((i = __git_cmd_idx + 2; i < cword; i++)); do
			case "${words[i]}" in
			-*) ;;
			*) have_path=y ;;
			esac
		done
		if [ -n "$have_path" ]; then
			__git_complete_refs
		else
			COMPREPLY=()
			__git_meshlog_models
		fi
		;;
	setup)
		COMPREPLY=()
		;;
	cache)
		COMPREPLY=()
		__git_meshlog_models
		;;
	esac
}

# `git-meshlog …` typed directly completes the same way as `git meshlog …`.
if declare -f __git_complete >/dev/null 2>&1; then
	__git_complete git-meshlog _git_meshlog
fi
