git-meshlog(1)

# NAME

git-meshlog - the part-level history of a 3D model

# SYNOPSIS

*git meshlog --no-index* [_options_] _file_...

# DESCRIPTION

*git-meshlog* reads versions of a 3D model as keyframes, oldest first, splits each into parts
(connected components after joining exactly-equal positions), tracks every part across the
versions, and prints what happened to which part at each step: added, deleted, duplicated,
instanced, copied in a row, moved, resized, refined or coarsened.

The method is that of "3D Timeline: Reverse Engineering of a Part-based Provenance from
Consecutive 3D Models" (Doboš, Mitra, Steed, 2014): parts are described by area-weighted PCA
boxes, corresponded greedily from the last frame to the first by an affinity of shape and
location, and the operations are read off the resulting flows.

With *--no-index*, the keyframes are files given on the command line (the "disk full of
models" case); no repository is needed.

Formats: STL (binary and ASCII), OBJ, PLY (ASCII, binary little and big endian) and OFF are
read natively; glTF/GLB, FBX, DAE, 3DS, 3MF and the other formats Assimp knows are read through
Assimp. A file that cannot be read is reported with the reason and skipped; the rest of the
sequence is analysed.

# OPTIONS

*--no-index*
	Analyse the files given, oldest first.

*--format*=_text_|_json_
	Output format. _json_ prints one document with the schema *git-meshlog/1*: frames, flows
	(tracked parts) and events (operations); see the README for the contract.

*--compress*, *--no-compress*
	Show the compressed timeline (instances folded into their templates, independent
	neighbouring steps merged, unchanged steps dropped), or every step (the default).

*--color*[=_when_], *--no-color*
	Colour the output: _always_, _never_, or _auto_ (the default: when standard output is a
	terminal and *NO_COLOR* is not set).

*--alpha*=_a_
	Weight of the shape error against the location error when matching parts, between 0 and
	1 (default 0.3, as in the paper).

*--sigma*=_s_
	Tolerance of repeated-copy detection, relative to the model size (default 0.0001).

*-h*
	Print the usage.

*--version*
	Print the version.

# EXIT STATUS

0 on success, 128 for a fatal error (a file that does not exist), 129 for bad usage.

# EXAMPLES

	git meshlog --no-index v1.obj v2.obj v3.obj
	git meshlog --no-index --format=json scans/\*.stl

# SEE ALSO

*git-log*(1), *git-diff*(1)
