git-meshlog(1)

# NAME

git-meshlog - the part-level history of a 3D model in git

# SYNOPSIS

*git meshlog* [_options_] [_revision-range_] [*--*] _path_

*git meshlog --no-index* [_options_] _file_...

*git meshlog diff* [*--format*=_fmt_] [*--exit-code*] [*--lfs-fetch*] _old_ _new_

*git meshlog summary* _file_

*git meshlog blame* [*--format*=_fmt_] [*--lfs-fetch*] _path_ [_rev_]

*git meshlog check* _path_ *--part* _selector_ [*--against* _rev_] [*--rev* _rev_] [*--lfs-fetch*]

*git meshlog setup* [*--global*]

*git meshlog cache* (*--export* [_revision_] [*--*] _path_ | *--import*)

# DESCRIPTION

*git meshlog* walks the commits that changed a model file, reads every version straight from
the object database (no checkout; nothing written but its own cache, see KEYFRAME CACHE),
splits each version into parts (connected components after joining exactly-equal positions),
tracks every part across the versions, and prints, commit by commit, what happened to which
part: added, deleted, duplicated, instanced, copied in a row, moved, turned, resized, reshaped,
refined or coarsened, and when the whole model was turned, scaled or shifted. It is a *git log* for parts.

The versions are the commits *git log -- *_path_ lists: git's history simplification, merged
branches included (see *--first-parent* and *--full-history*). Each version's step is computed
against its parent's version of the file (for a merge, its first parent), never against the
version before it in the log, and a part is one flow on every branch that keeps it. Merges are
marked (*Merge:* with the parents, *merge;* in *--oneline*). Renames are followed. A commit that
deletes the file is a version of its own; a version added back later is compared with the last
version before the deletion. A shallow clone's history ends at its shallow commits, and the
oldest version says that the history is cut there. In a partial clone (a blob-less *git
clone*) the blobs of the versions are fetched from the promisor remote in one
batch, with git's own lazy-fetch command; a blob that still cannot be had is a frame with status
*missing*, and the exit status stays 0. A version that cannot be read (a truncated export, a
Git LFS pointer whose object is not in the local LFS store, a file on disk that got shorter
while it was read) is shown with the reason and the analysis goes on around it. Models in Git LFS are read from the local LFS store; see GIT LFS.

With *--no-index*, the keyframes are files given on the command line, oldest first (the "disk
full of models" case); no repository is needed. *--oneline*, *--stat*, *-n*, *--reverse*
and *--part* work as in the log, each file in the place of a commit (newest first unless
*--reverse*; *-n* reads the file before the window as context).

The method is that of "3D Timeline: Reverse Engineering of a Part-based Provenance from
Consecutive 3D Models" (Doboš, Mitra, Steed, 2014): parts are described by area-weighted PCA
boxes, corresponded greedily by an affinity of shape and location, and the operations are read
off the resulting flows. Parts are named by a flow id that stays the same across the versions,
and by their source name (OBJ *o*/*g*, scene node names) when the file has one.

Formats: STL (binary and ASCII), OBJ, PLY (ASCII, binary little and big endian) and OFF are
read natively; glTF/GLB, FBX, DAE, 3DS, 3MF and the other formats Assimp knows are read through
Assimp, with files they refer to (a *.gltf*'s *.bin*) taken from the same commit's tree.

# OPTIONS

*-n* _n_, *--max-count*=_n_, *-*_n_
	Show at most the _n_ newest versions. The newest readable version before them is read
	too, so that the oldest one shown has its operations (versions that cannot be read, such
	as LFS pointers, are passed over); in JSON these are frames marked *context*.

*--skip*=_n_
	Skip the _n_ newest versions.

*--since*=_date_, *--after*=_date_, *--until*=_date_, *--before*=_date_
	Only versions committed in that time. Dates as git takes them: ISO 8601, a unix
	timestamp, "2 weeks ago".

_revision-range_
	As *git log* takes it: *A..B*, *A...B*, *^A*, branches, tags. Default: *HEAD*.

*--reverse*
	Show the oldest version first.

*--first-parent*
	Follow only the first parent of each merge, as *git log --first-parent*: one straight
	line of versions, a merge being the version that brought a branch's changes in.

*--full-history*
	Follow every parent of every merge, as *git log --full-history*: a merge is a version
	when its file differs from any parent's. Without either option, history is simplified as
	*git log* does it: a merge that took one side's file is not shown and only that side is
	followed.

*--graph*
	Draw git's history graph beside the log, as *git log --graph* draws it for the same
	commits (git is asked for it). Not with *--reverse*, *--timeline* or *--format=json*.

*--no-follow*
	Stop where the file was renamed.

*--oneline*
	One line per version with a count of each kind of operation.

*--stat*
	Parts and polygons before and after, per version.

*--timeline*
	The timeline of the paper's §6.1 in the terminal: one row per part flow, one column per
	step, a glyph per cell, fitted to the terminal width (older columns fold behind a *«*
	marker). Compressed by default (instances folded into their templates, independent
	neighbouring steps merged, parts that never changed summed up in one line);
	*--no-compress* shows every row and step.

*--part*=_selector_
	Only what happened to one part: a flow id from the output, a source name (every part of
	that name), or *@*_x_,_y_,_z_ for the part of the newest version nearest that point.

*--format*=_text_|_json_
	Output format. _json_ prints one document with the schema *git-meshlog/1*: frames (with
	commit, blob, path, author, date, subject, parents and the frame each step is from), flows (tracked parts) and events
	(operations); the README documents the contract.

*--html*[=_file_]
	The history as one self-contained HTML page, written to _file_ (or to standard output,
	never to a terminal): the timeline of §6.1 in SVG (one row per flow, compressed as
	*--timeline* is with a button for every row, one column per version with its commit,
	subject, author and date, the op glyphs, a curve from a template to each copy), a WebGL2
	view of the selected version in the flows' colours with the step's changes on the model
	(added and copied parts boxed, deleted ones as a red ghost of the version before, moved and
	turned ones with a ghost at the old place, reshaped regions boxed; drag to turn, shift-drag
	to pan, wheel to zoom, *fit*), a slider over the versions and a play button that blends
	each version into the next as §6 does (moves and turns carried along, added parts fading
	in, deleted ones out). A click on a part or a row highlights that flow in both, with its
	blame beside the view. Everything is in the file (no network, opens from _file://_);
	each distinct part surface is stored once, its points quantized to 16 bits, and past
	400,000 distinct triangles the stored copy is coarsened by vertex clustering, which the
	page says. A version that cannot be read is named in the heading. With *--no-index*
	too.

*--png*=_dir_
	One PNG per shown step into _dir_ (made when missing), named _NNN-commit.png_
	(_NNN.png_ with *--no-index*), each path printed on a line: the version before and the
	version after side by side, the parts the step changed in the colour of their operation
	(green added, red deleted, blue copied, cyan moved or turned, yellow resized or reshaped,
	magenta refined or coarsened), the others grey, under one fixed camera that frames the
	model over the whole history. Drawn by a software rasterizer: no GPU, no browser.

*--up*=_y_|_z_
	The axis *--html* and *--png* stand the model on. By default the one of the planes
	y = 0 and z = 0 the model's box sits on (on both, the axis it is flattest along); on
	neither, z for an STL (3D printing's axes) and y for the other formats. The page has a
	button to switch.

*--compress*, *--no-compress*
	With *--no-index*, print the compressed log (§5.3). With *--timeline*, compress the
	timeline (the default) or not.

*--color*[=_when_], *--no-color*
	Colour the output: _always_, _never_, or _auto_ (the default: when standard output is a
	terminal and *NO_COLOR* is not set). *color.meshlog*, then *color.ui*, give the default.

*--no-pager*, *--paginate*
	Do not pipe the output into a pager, or do even when *pager.meshlog* is false. Otherwise,
	when standard output is a terminal, the pager is *GIT_PAGER*, *core.pager*, *PAGER* or
	*less* (with *LESS=FRX*), as for git. The text of *diff* and *blame* is paged the same way
	and they take the same two options; JSON is never paged.

*-v*, *--verbose*
	What a reader tolerated in a version (a binary STL's padding, a facet count of 0 read from
	the length), one *warning:* line per version on standard error. The JSON output has it in
	the frame's *warning* field whether or not *-v* is given.

*-q*, *--quiet*
	No progress on standard error. Progress is otherwise shown when standard error is a
	terminal and reading the versions takes over a second.

*--lfs-fetch*, *--no-lfs-fetch*
	Before reading, fetch the Git LFS objects that the versions to be read need and the local
	LFS store lacks, with *git lfs fetch* (see GIT LFS). Also taken by *diff*, *blame* and
	*check*. Default: *meshlog.lfsFetch*, else off.

*--cache*, *--no-cache*
	Read and store each version's keyframe, the comparisons into its parts and its matching
	in the keyframe cache (see KEYFRAME CACHE), or neither read nor store them. Also taken by *blame* and
	*check*. Default: *meshlog.cache*, else on.

*--alpha*=_a_
	Weight of the shape error against the location error when matching parts, between 0 and
	1 (default 0.3, as in the paper). Also *meshlog.alpha*.

*--sigma*=_s_
	Tolerance of repeated-copy detection, relative to the model size (default 0.0001). Also
	*meshlog.sigma*.

*--tolerance*=_t_
	Below this distance, relative to the model size (default 0.0001), two versions of a part
	are the same shape, and a move or a turn is no move or turn; never below 0.001 in file
	units (capped at 1% of the model size), where float storage and exporters' rounding live,
	so a re-export that rounds coordinates to three decimals is no change. Also
	*meshlog.tolerance*.

*-C* _dir_
	Run as if started in _dir_.

*-h*
	Print the usage. *--help* opens this page, or prints the usage when the page is not
	installed.

*--version*
	Print the version.

# OPERATIONS

Every matched pair of parts is compared by registration: the rigid motion that best lays the
old version onto the new one (turns by any angle, including exact quarter and half turns) is
found from the parts' PCA frames and refined on their surfaces, then the surfaces are compared
after it. One glyph per operation, the same in the log and the timeline:

[[ *glyph*
:< *operation*
:< *meaning*
|  +
:  added
:  a part with no predecessor and no copy source
|  -
:  deleted
:  the part is gone; the line says how long it lived
|  ⧉
:  duplicated
:  a copy of an older part of the same shape, with its offset
|  ≡
:  instanced
:  a copy that shares every later edit with its template
|  ⋯
:  repeated_copy
:  one of a row of equally spaced copies (§5.2)
|  →
:  translated
:  the part moved: how far its centroid went under the registered motion (a reshape that
   shifts the centroid is not a move)
|  ↻
:  rotated
:  the part turned about its centroid: axis and degrees
|  ▲ ▼
:  polycount_increased, _decreased
:  the triangle count changed; "same surface" when nothing else did (re-tessellation)
|  ⤢ ⤡
:  size_increased, _decreased
:  the part's box grew or shrank: the box before and after in the model's axes (turned with
   the part when it turned), and the sides that changed
|  ✎
:  reshaped
:  the surface changed inside the same box
|  ⟲
:  model_transformed
:  most parts share one turn, scale or shift: reported once, and the parts' own operations
   are measured after it

Resized and reshaped parts also say where they changed: the changed surface grouped into
connected regions, the largest three named with their centre, box, surface added and removed,
and the largest deviation; a resize whose one region is the whole part (as large as its new
box, or as its old and new boxes together) names no place. Parts with the same name and the same operations in one step are
folded into one line ("16 × "link" (parts 3, 4, ...) turned 90° about z"); JSON stays per part.
A version whose geometry equals an earlier one's says "restores the version of" that commit.
A part missing from some versions and back later with its own shape (hidden, or joined to
another part for a while), where it was or moved by less than a quarter of its size, keeps its
flow; the log says "◌ part N not in this version (back in
_commit_)" where it went and "◌ part N back, after K versions without it" where it came back
(*--oneline*: "N missing", "N back"; JSON: the gap in the flow's *components*).

# SUBCOMMANDS

*diff* _old_ _new_
	The part operations between two versions, each a file or _rev_:_path_, in the log's
	style. *--format=json* prints the JSON document with two frames; *--exit-code* exits 1
	when any part changed; *--html*[=_file_] writes the page of *--html* for the two versions,
	with a button between the two drawn over each other and side by side (*git difftool -t
	meshlog-html*, which *setup* configures, writes it to a new folder under *TMPDIR*, prints
	its path and opens it with *BROWSER* or *xdg-open*). Also accepts git's 7-argument external-diff call (_path_
	_old-file_ _old-hex_ _old-mode_ _new-file_ _new-hex_ _new-mode_, with /dev/null for an
	added or deleted file), so it serves as *diff.external*, *GIT_EXTERNAL_DIFF* and, with
	*difftool.meshlog.cmd = git-meshlog diff "$LOCAL" "$REMOTE"*, as *git difftool -t meshlog*.
	/dev/null on either side is a model with no parts, so an added file shows every part
	added and a deleted one every part deleted. A side that cannot be read is reported in the
	output (and as its frame's status in JSON) with exit 0, so git goes on. A _.gltf_ reads
	its buffers from the same commit's tree for _rev_:_path_, and from its own folder (never
	outside it) for a file on disk.

*summary* _file_
	A stable, line-oriented description of a model for *diff.*_driver_*.textconv*: format,
	parts, polygons and bounding box, then one sorted line per part (name, polygons, centroid
	and box rounded relative to the model size). A file that is not a readable model prints
	*unreadable:*, its size and git blob id and the reason, a Git LFS pointer whose object is
	not in the store *lfs-pointer:* and the object's id, and exits 0, since git stops the whole
	diff when a textconv fails; two different unreadable versions still differ. What was
	tolerated (a padded binary STL) is a *warning:* on stderr.

*blame* _path_ [_rev_]
	For every part of the file at _rev_ (default HEAD): the commit that added it (through its
	flow: a copy reports the commit that copied it) and the commit that last changed it, with
	the operation. *--format=json* too.

*check* _path_ *--part* _selector_ [*--against* _rev_]
	For *git bisect run*: exit 0 when the selected part (taken at the known-good *--against*)
	is present and unchanged in the version under test (HEAD's tree, or *--rev*), 1 when it is
	missing or changed (one line says how: moved, turned, resized or reshaped, by the log's
	comparison), 125 when that version cannot be read. Tolerances: *--tolerance*=_rel_ (as the
	log's *--tolerance*: relative to the model size, default *meshlog.tolerance*, else 0.0001) and
	*--polygons*=_n_ (default 0). During a bisect, *--against* defaults to the newest
	*refs/bisect/good-\** revision.

		git bisect start bad good++
git bisect run git meshlog check model.obj --part leg --against good

*setup* [*--global*]
	Writes the textconv, cachetextconv and difftool settings (*meshlog* and *meshlog-html*)
	into the repository's config and
	the model patterns (*\*.obj diff=mesh*, ...) into *.git/info/attributes*, or with
	*--global* into the user's config and attributes file; prints every line it adds and adds
	nothing twice. Both files are staged beside themselves and renamed over only when both
	were staged, so a failure half way writes neither. A pattern the user already gave an
	attribute of their own (*\*.obj -diff*) is left alone, with a warning. With
	*cache --export*, the only command that writes outside the keyframe cache.

*cache --export* [_revision_] [*--*] _path_
	Analyses _path_'s history up to _revision_ (default HEAD) as the log does, which fills the
	keyframe cache, and writes the cache entries of its versions as notes on
	*refs/notes/meshlog*: one note per blob, text (base64 of the entries), in one commit on
	that ref, which moves only if nothing else moved it meanwhile. Entries of other builds
	already in a note are kept. Writes objects and that ref, nothing else; nothing when the
	notes already hold the entries.

*cache --import*
	Takes the entries of *refs/notes/meshlog* that this build can use into the keyframe
	cache, each checked as a cache read checks it and against the blob its note is on. A CI
	job that runs *cache --export* and pushes *refs/notes/meshlog* lets everyone who fetches
	it (*git fetch origin refs/notes/meshlog:refs/notes/meshlog*) and imports it run warm.
	Import notes only from where you would take the model's history itself: an entry is
	believed, not recomputed.

# CONFIGURATION

*meshlog.alpha*, *meshlog.sigma*, *meshlog.tolerance*
	Defaults for *--alpha*, *--sigma* and *--tolerance*.

*meshlog.compress*
	Default for *--compress*.

*meshlog.lfsFetch*
	Default for *--lfs-fetch* (a boolean), for every subcommand that takes it.

*meshlog.cache*
	Default for *--cache* (a boolean; default true).

*meshlog.cacheSize*
	The keyframe cache's size bound, in git's spelling (default 512m).

*lfs.storage*
	Where git-lfs keeps its store, as git-lfs reads it (see GIT LFS).

*meshlog.maxSize*
	The size limit for one version, in git's spelling (*800m*, *2g*; default 512m). A larger
	file or blob is an unreadable version, refused before it is read, and the message names
	the limit and this key. The triangle budget (2^25 = 33,554,432 triangles by default) and the
	memory an Assimp import may use (2 GiB) grow in proportion.

*color.meshlog*, *color.diff*, *color.ui*, *core.pager*, *pager.meshlog*
	As for git (*pager.meshlog* = false turns the pager off, another value is the pager). *diff*
	takes its colour from *color.diff*, then *color.ui*; the log, *--no-index* and *blame* from
	*color.meshlog*, then *color.ui*. A colour other than _always_, _never_, _auto_ or a boolean
	is an error. Every subcommand reads *meshlog.alpha*, *meshlog.sigma*,
	*meshlog.tolerance*, *meshlog.maxSize* and *meshlog.lfsFetch* (*check* takes
	*meshlog.tolerance* as the default of its own *--tolerance*); the log, *diff* and *blame*
	page.

Settings given as *git -c* _key_=_value_ (GIT_CONFIG_PARAMETERS, and *git --config-env*'s
GIT_CONFIG_COUNT) win over the config files and are checked the same way.

# KEYFRAME CACHE

The log, *blame* and *check* keep what they computed from each version in
_common git dir_*/meshlog/cache/*: its keyframe (the parts' descriptors, names, hierarchy and
groups, and each part's welded surface, which the comparison of matched parts measures
distances to; never the file's mesh), the comparisons of matched parts that lead into it, and
its matching to the version before it. A later run takes them from there instead of reading the
blob, registering the parts and matching the versions again, and prints exactly what it would have printed without the cache. It is the only place
*git meshlog* writes in a repository, and it may be deleted at any time.

A keyframe is keyed by the blob id, the reader the file's extension picks, the read limits
(*meshlog.maxSize*) and a hash of the sources that build keyframes, so another build or other
limits never read it; a comparison by everything it is computed from (both surfaces, both
parts, the tolerance, the model's transform). A version
stored in Git LFS is taken from the cache only while its object is in the local LFS store. A
model made of several files (a glTF and its buffers) is not cached. Entries are written to a
temporary file and renamed into place, and the least recently used go when the cache is over
*meshlog.cacheSize*. A corrupt entry is a miss. Where the git directory is read-only or belongs
to another user, the cache is only read, and nothing is said. *--no-cache* or
*meshlog.cache* = false turn it off.

# GIT LFS

A version committed through Git LFS is a small pointer in the object database. *git meshlog*
reads its object straight from the local LFS store, git-lfs's documented layout
_store_*/objects/*_oid[0:2]_*/*_oid[2:4]_*/*_oid_, where _store_ is *lfs.storage* (absolute,
or relative to the common git directory) or *lfs* in the common git directory, which linked
worktrees share; then the store of a repository whose objects this one borrows
(*objects/info/alternates*). The object is used only when its size and SHA-256 are the
pointer's. git-lfs is never run to read, so reading writes nothing, with or without git-lfs
installed. This holds for every subcommand: the log, *blame*, *check*, *diff* (_rev_:_path_,
and files that are pointers, as git's external diff passes them) and *summary* (git hands a
textconv driver the pointer when git-lfs's filter is not configured; the object comes from
the store of the repository it is run in).

A version whose object is not in the store is a frame with status *lfs-pointer* and the hint
to run *git lfs fetch* (or *git lfs pull*). With *--lfs-fetch*, the missing objects of the
versions about to be read are fetched once, up front, one call per path:

	git --git-dir=_dir_ --work-tree=_top_ -c lfs.fetchrecentalways=false lfs fetch --include=/_path_ --exclude= _remote_ _commit_...

_remote_ is git-lfs's default (the current branch's remote, *remote.lfsdefault*, the only
remote, or *origin*). *git lfs fetch* downloads into the LFS store only: it installs no hooks
and touches neither the work tree nor the index, unlike *git lfs pull*, *git lfs checkout* or
*git lfs smudge*, which are never run. The first time any git-lfs command runs in a
repository, git-lfs itself records *lfs.repositoryformatversion = 0* in its config. When the
fetch fails, a warning says so and the versions stay *lfs-pointer*. *summary* and the
external-diff form of *diff* read temporary files, not commits, and never fetch.

# LIMITS

Only regular files and blobs are read: /dev/zero, a FIFO or a directory is a fatal error at
once. STL, OBJ, PLY and OFF are read by native readers. Every other format goes through Assimp
in a child process with an address-space limit (2 GiB beyond what the process holds), 60 s of
CPU time and 180 s of wall-clock time, and the mesh comes back over a socket in a
length-checked format; a crash, an abort or an exhausted limit is that version's status, in
plain words (*the COLLADA importer crashed on this file*, *...needed more than 2 GiB on this
file*), and the rest of the history is analysed. A binary STL longer than its facet count
needs (padding, a trailing newline) is read with a warning, as is one whose count is 0 before
whole facets (see *-v*). A model far outside ordinary sizes (1e-160 or 1e308 across) is
analysed in a power-of-two unit of its own size, so it keeps its parts at any scale; its
numbers are printed in the file's units. Every byte from a file (part names, quoted bytes in errors, paths) is printed
with control characters escaped (*\\x1b*, *\\n*) in every text output; JSON keeps its own
escapes.

# EXIT STATUS

0 on success; 128 for a fatal error (not a repository, a bad revision, a path that does not
exist in the range — with suggestions of paths of the same name that do — or a directory);
129 for bad usage.

# EXAMPLES

	git meshlog model.obj++
git meshlog --oneline -n 10 assets/chair.glb++
git meshlog --timeline v1.0..main -- plate.stl++
git meshlog --part=leg --format=json table.obj++
git meshlog --no-index v1.obj v2.obj v3.obj

# SEE ALSO

*git-log*(1), *git-diff*(1)
