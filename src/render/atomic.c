/* atomic.c - files written whole or not at all (see atomic.h). */
#include <errno.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "atomic.h"

/* the temporary's suffix, which commit strips to find the final name */
#define TMP_SUFFIX ".tmpXXXXXX"

unsigned mob_atomic_file_mode(void)
{
	mode_t mask = umask(0);

	umask(mask);
	return 0666u & ~(unsigned)mask;
}

const char *mob_atomic_follow(const char *path, char *buf)
{
	struct stat st;

	if (lstat(path, &st) != 0 || !S_ISLNK(st.st_mode)
	    || stat(path, &st) != 0 || !S_ISREG(st.st_mode)
	    || !realpath(path, buf))
		return path;
	return buf;
}

/* A path that is there and no regular file: opened in place. */
static FILE *open_in_place(const char *path, const struct stat *st)
{
	if (S_ISDIR(st->st_mode)) {
		errno = EISDIR;
		return NULL;
	}
	return fopen(path, "w");
}

FILE *mob_atomic_open(const char *path, char **tmp)
{
	char real[PATH_MAX];
	const char *target = mob_atomic_follow(path, real);
	size_t n = strlen(target) + sizeof TMP_SUFFIX;
	struct stat st;
	FILE *f = NULL;
	int fd, err;

	*tmp = malloc(n);
	if (!*tmp) {
		errno = ENOMEM;
		return NULL;
	}
	if (target == path && stat(path, &st) == 0 && !S_ISREG(st.st_mode)) {
		**tmp = '\0';
		if ((f = open_in_place(path, &st)))
			return f;
		goto fail;
	}
	snprintf(*tmp, n, "%s" TMP_SUFFIX, target);
	fd = mkstemp(*tmp);
	if (fd < 0)
		goto fail;
	fchmod(fd, (mode_t)mob_atomic_file_mode()); /* not mkstemp's 0600 */
	f = fdopen(fd, "w");
	if (f)
		return f;
	err = errno;
	close(fd);
	unlink(*tmp);
	errno = err;
fail:
	err = errno;
	free(*tmp);
	*tmp = NULL;
	errno = err;
	return NULL;
}

/* Closes f; the first failure's errno, flush and sync included. */
static int finish(FILE *f, int in_place)
{
	int bad = fflush(f) != 0 || ferror(f) ||
		  (!in_place && fsync(fileno(f)) != 0);
	int err = bad ? (errno ? errno : EIO) : 0;

	if (fclose(f) != 0 && !err)
		err = errno ? errno : EIO;
	return err;
}

int mob_atomic_commit(FILE *f, const char *tmp)
{
	char target[PATH_MAX];
	int err = finish(f, !*tmp);

	if (!*tmp)
		return err;
	/* the final name is the temporary's without its suffix (for a
	 * symbolic link, its target's) */
	snprintf(target, sizeof target, "%.*s",
		 (int)(strlen(tmp) - (sizeof TMP_SUFFIX - 1)), tmp);
	if (!err && rename(tmp, target) != 0)
		err = errno;
	if (err)
		unlink(tmp);
	return err;
}

void mob_atomic_abort(FILE *f, const char *tmp)
{
	fclose(f);
	if (*tmp)
		unlink(tmp);
}
