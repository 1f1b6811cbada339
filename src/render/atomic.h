/* atomic.h - a file written whole or not at all: figures (the render
 * backends) and tables, `save` and `> FILE` (the shell) alike.
 *
 * The output goes to a temporary beside its final name and is renamed
 * over it once complete, so a reader never sees half a file and a failed
 * write leaves the old one.  A symbolic link to a regular file is written
 * through: its target is replaced, the link kept.  Nothing is printed:
 * failures return an errno value (or NULL with errno set).
 */
#ifndef MOB_RENDER_ATOMIC_H
#define MOB_RENDER_ATOMIC_H

#include <stdio.h>

/* The mode for a new output file: 0666 less the umask (a temporary from
 * mkstemp is 0600 and would keep that through the rename). */
unsigned mob_atomic_file_mode(void);

/* The file an output path names: the target of a symbolic link that
 * leads to a regular file (written there, the link kept), else path.
 * buf holds PATH_MAX bytes. */
const char *mob_atomic_follow(const char *path, char *buf);

/* Opens the temporary for path; *tmp (malloc'd, the caller frees it after
 * commit or abort) is its name.  A path that exists and is no regular
 * file (/dev/full, /dev/stdout, a FIFO) is written in place, as renaming
 * over it would replace the device: *tmp is then "".  NULL with errno
 * set (and *tmp NULL) when it cannot be opened. */
FILE *mob_atomic_open(const char *path, char **tmp);

/* Flushes, syncs and closes f, then renames tmp to its final name.
 * Returns 0, or the errno value of what failed (the temporary removed). */
int mob_atomic_commit(FILE *f, const char *tmp);

/* Closes f and removes the temporary. */
void mob_atomic_abort(FILE *f, const char *tmp);

#endif
