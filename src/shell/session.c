/* session.c - one reader for every input (keyboard, -c, scripts, stdin,
 * source), dispatch through the command table, and error reports with
 * FILE:LINE: and a caret. */
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdio_ext.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <sys/stat.h>
#include <unistd.h>
#include "atomic.h"
#include "commands.h"
#include "figures.h"
#include "lines.h"
#include "lexer.h"
#include "session.h"

void mob_session_init(mob_session *s)
{
	memset(s, 0, sizeof *s);
	mob_set_init(&s->sets[0], "rbc", NULL);
	s->nsets = 1;
	s->precision = 10;
	s->out = stdout;
	s->msg = stderr;
	s->file = "-";
	mob_scene_init(&s->scene);
}

/* Closes an `output FILE` and returns tables to stdout. */
static void close_output(mob_session *s)
{
	if (s->out_path) {
		if (fclose(s->out) != 0)
			fprintf(s->msg, "mobsh: cannot write '%s': %s\n",
				s->out_path, strerror(errno));
		s->out = stdout;
	}
	free(s->out_path);
	s->out_path = NULL;
}

void mob_session_free(mob_session *s)
{
	if (s->record) {
		fclose(s->record);
		s->record = NULL;
	}
	close_output(s);
	mob_figures_clear(s);
	for (int i = 0; i <= MOB_MAX_DEPTH; i++) {
		free(s->lines[i]);
		s->lines[i] = NULL;
	}
}

mob_set *mob_session_set(mob_session *s)
{
	return &s->sets[s->cur];
}

mob_set *mob_session_find(mob_session *s, const char *name)
{
	for (int i = 0; i < s->nsets; i++)
		if (!strcmp(s->sets[i].name, name))
			return &s->sets[i];
	return NULL;
}

/* Length of the printable UTF-8 character at p (n bytes left), or 0 when
 * the byte is shown as '?': a control character (C0 but tab, DEL, C1), or
 * a malformed, overlong or surrogate sequence.  A script's text reaches
 * the terminal in error reports, and must not carry escape sequences. */
static size_t visible_len(const unsigned char *p, size_t n)
{
	unsigned c = p[0];
	size_t k;

	if (c == '\t' || (c >= 0x20 && c < 0x7f))
		return 1;
	if (c < 0xc2 || c > 0xf4)
		return 0;
	k = c < 0xe0 ? 2 : c < 0xf0 ? 3 : 4;
	if (k > n)
		return 0;
	for (size_t i = 1; i < k; i++)
		if ((p[i] & 0xc0) != 0x80)
			return 0;
	if ((c == 0xc2 && p[1] < 0xa0) || (c == 0xe0 && p[1] < 0xa0) ||
	    (c == 0xed && p[1] > 0x9f) || (c == 0xf0 && p[1] < 0x90) ||
	    (c == 0xf4 && p[1] > 0x8f))
		return 0;
	return k;
}

/* Writes n bytes of text with what visible_len refuses as '?'. */
static void put_visible(FILE *f, const char *text, size_t n)
{
	const unsigned char *p = (const unsigned char *)text;

	for (size_t i = 0; i < n;) {
		size_t k = visible_len(p + i, n - i);

		if (k)
			fwrite(p + i, 1, k, f);
		else
			fputc('?', f);
		i += k ? k : 1;
	}
}

static void put_visible_str(FILE *f, const char *text)
{
	put_visible(f, text, strlen(text));
}

/* The caret line under bytes a..b of line: one column per character. */
static void put_caret(FILE *f, const char *line, size_t a, size_t b,
		      const mob_error *e)
{
	const unsigned char *p = (const unsigned char *)line;

	for (size_t i = a; i < e->off && i < b;) {
		size_t k = visible_len(p + i, b - i);

		fputc(line[i] == '\t' ? '\t' : ' ', f);
		i += k ? k : 1;
	}
	fputc('^', f);
	for (size_t i = 1; i < e->len && e->off + i < b; i++)
		if ((p[e->off + i] & 0xc0) != 0x80) /* not a continuation */
			fputc('~', f);
	fputc('\n', f);
}

void mob_session_report(mob_session *s, const char *line, const mob_error *e)
{
	if (e->kind == MOB_ERR_NONE)
		return; /* already reported where it happened */
	if (s->interactive && s->depth == 0) {
		fputs("error: ", s->msg);
	} else {
		put_visible_str(s->msg, s->file);
		fprintf(s->msg, ":%ld: ", s->line);
	}
	put_visible_str(s->msg, e->msg);
	fputc('\n', s->msg);
	if (e->has_pos && line) {
		/* a long line is shown as a window of it around the caret */
		enum { W = 160 };
		size_t n = strcspn(line, "\n"), a = 0, b = n;

		if (n > W) {
			a = e->off > W / 2 ? e->off - W / 2 : 0;
			if (a > n - W)
				a = n - W;
			b = a + W;
		}
		fprintf(s->msg, "    %s", a ? "..." : "");
		put_visible(s->msg, line + a, b - a);
		fprintf(s->msg, "%s\n    %s", b < n ? "..." : "", a ? "   " : "");
		put_caret(s->msg, line, a, b, e);
	}
}

/* Prints the set's validity warnings once. */
void mob_session_warn_once(mob_session *s, mob_set *set)
{
	const mob_params *p = &set->p;
	unsigned notes = mob_params_notes(p);

	if (set->warned)
		return;
	set->warned = 1;
	if (notes & MOB_NOTE_BEYOND_VALIDATED)
		fprintf(s->msg,
			"warning: set %s: R/z0 = %.4g exceeds 2/3, beyond the R/z0 = 100/153 the paper validated\n",
			set->name, mob_ratio(p));
	if (notes & MOB_NOTE_PERP_NOT_POSITIVE)
		fprintf(s->msg,
			"warning: set %s: z0 <= 9R/8, the first-order theory gives a non-positive perpendicular mobility\n",
			set->name);
}

/* ---- appending output (`>> FILE`) ---------------------------------------- */

/* The table is written to an anonymous temporary and appended whole when
 * the command succeeded, so that a command that fails appends nothing. */

static int cannot_write(mob_error *e, const char *path, int err)
{
	return mob_error_set(e, MOB_ERR_IO, "cannot write '%s': %s", path,
			     strerror(err));
}

/* Opens path for appending if it exists, so that a file that cannot be
 * written is refused before the computation (*fd is -1 for a file that
 * is still to be made).  *nonempty: it already holds something.  Returns
 * the temporary the table goes to. */
static FILE *append_open(const char *path, int *fd, int *nonempty,
			 mob_error *e)
{
	struct stat st;
	FILE *f;

	*nonempty = 0;
	*fd = open(path, O_WRONLY | O_APPEND);
	if (*fd < 0 && errno != ENOENT) {
		cannot_write(e, path, errno);
		return NULL;
	}
	if (*fd >= 0 && fstat(*fd, &st) == 0 && S_ISREG(st.st_mode))
		*nonempty = st.st_size > 0;
	f = tmpfile();
	if (!f) {
		mob_error_set(e, MOB_ERR_IO,
			      "cannot make a temporary file for '%s': %s", path,
			      strerror(errno));
		if (*fd >= 0)
			close(*fd);
	}
	return f;
}

static int write_all(int fd, const char *buf, size_t n)
{
	while (n > 0) {
		ssize_t w = write(fd, buf, n);

		if (w < 0 && errno == EINTR)
			continue;
		if (w < 0)
			return -1;
		buf += w;
		n -= (size_t)w;
	}
	return 0;
}

/* Copies what was written to tmp to the end of fd. */
static int copy_to(FILE *tmp, int fd)
{
	char buf[1 << 16];
	size_t n;

	if (fflush(tmp) != 0 || ferror(tmp) || fseek(tmp, 0, SEEK_SET) != 0)
		return -1;
	while ((n = fread(buf, 1, sizeof buf, tmp)) > 0)
		if (write_all(fd, buf, n))
			return -1;
	return ferror(tmp) ? -1 : 0;
}

/* Appends the table in tmp to path (made now if it was not there).  A
 * write that fails (a full disk) cuts the file back to what it held, or
 * removes the file it made. */
static int append_commit(FILE *tmp, int fd, const char *path, mob_error *e)
{
	struct stat st;
	off_t old = -1;
	int made = 0, err = 0, left = 0;

	if (fd < 0) {
		fd = open(path, O_WRONLY | O_APPEND | O_CREAT | O_EXCL, 0666);
		made = fd >= 0;
		if (fd < 0 && errno == EEXIST) /* made meanwhile */
			fd = open(path, O_WRONLY | O_APPEND);
	}
	if (fd < 0) {
		err = errno;
		fclose(tmp);
		return cannot_write(e, path, err);
	}
	if (fstat(fd, &st) == 0 && S_ISREG(st.st_mode))
		old = st.st_size;
	errno = 0;
	if (copy_to(tmp, fd) != 0) {
		err = errno ? errno : EIO;
		if (old >= 0 && ftruncate(fd, old) != 0)
			left = 1;
	}
	if (close(fd) != 0 && !err)
		err = errno;
	fclose(tmp);
	if (!err)
		return 0;
	if (made)
		unlink(path);
	else if (left)
		return mob_error_set(e, MOB_ERR_IO,
				     "cannot write '%s': %s (a part of the table is left at its end)",
				     path, strerror(err));
	return cannot_write(e, path, err);
}

static void append_abort(FILE *tmp, int fd)
{
	fclose(tmp);
	if (fd >= 0)
		close(fd);
}

/* ---- running commands --------------------------------------------------- */

static double clock_s(clockid_t id)
{
	struct timespec ts;

	clock_gettime(id, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double now(void)
{
	return clock_s(CLOCK_MONOTONIC);
}

/* The process's CPU time, all threads: on a loaded machine the wall
 * time of a command says more about the others than about it. */
static double cpu_now(void)
{
	return clock_s(CLOCK_PROCESS_CPUTIME_ID);
}

/* Where f stands if it is a regular file (that can be cut back), else -1. */
static off_t regular_offset(FILE *f)
{
	struct stat st;

	if (fstat(fileno(f), &st) != 0 || !S_ISREG(st.st_mode))
		return -1;
	return ftello(f);
}

/* `output FILE` / `output -`: tables go to FILE, written in place as they
 * come and flushed after each command (`tail -f` follows it, a crash
 * loses only the command running), or back to standard output. */
static int set_output(mob_session *s, mob_command_line *cl, mob_error *e)
{
	FILE *f = NULL;
	char *path = NULL;
	int to_file;

	if (cl->n != 2)
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[0].off,
				    cl->w[0].len, "usage: output FILE|-");
	to_file = strcmp(cl->w[1].text, "-") != 0;
	if (to_file) {
		path = strdup(cl->w[1].text);
		f = path ? fopen(path, "w") : NULL;
		if (!f) {
			free(path);
			return mob_error_at(e, MOB_ERR_IO, cl->w[1].off,
					    cl->w[1].len,
					    "cannot write '%s': %s",
					    cl->w[1].text, strerror(errno));
		}
	}
	close_output(s);
	if (to_file) {
		s->out = f;
		s->out_path = path;
		s->out_good = regular_offset(f);
	}
	s->tables = 0;
	return 0;
}

/* After a command, with an `output FILE`: flushes what it wrote, or, when
 * it failed, cuts FILE back to the end of the last command that succeeded
 * (s->out_good), so that FILE holds whole tables only.  A command that
 * runs others (`source`) finds those that succeeded already settled.
 * Returns the command's status, or -1 when the flush failed. */
static int output_settle(mob_session *s, int status, mob_error *e)
{
	if (!s->out_path)
		return status;
	if (status && s->out_good >= 0) {
		/* what is still buffered is the failed command's: drop it */
		__fpurge(s->out);
		clearerr(s->out);
		if (ftruncate(fileno(s->out), s->out_good) != 0 ||
		    fseeko(s->out, s->out_good, SEEK_SET) != 0)
			fprintf(s->msg, "warning: cannot take the failed command's part out of '%s'\n",
				s->out_path);
		return status;
	}
	if (fflush(s->out) != 0 && !status) {
		clearerr(s->out);
		return cannot_write(e, s->out_path, errno);
	}
	if (!status && s->out_good >= 0)
		s->out_good = ftello(s->out);
	return status;
}

/* A command's `> FILE` (a temporary renamed over FILE) or `>> FILE` (a
 * temporary appended to FILE), each only when the command succeeded. */
typedef struct redirect {
	FILE *f;       /* what the command writes its table to */
	char *tmp;     /* `>`: mob_atomic_open's temporary */
	int append_fd; /* `>>`: FILE open for appending, or -1 */
} redirect;

/* Opens cl's redirection; returns whether FILE already holds tables. */
static int redirect_open(const mob_command_line *cl, redirect *r,
			 mob_error *e)
{
	int nonempty = 0;

	r->tmp = NULL;
	r->append_fd = -1;
	if (cl->redirect_append)
		r->f = append_open(cl->redirect, &r->append_fd, &nonempty, e);
	else if (!(r->f = mob_atomic_open(cl->redirect, &r->tmp)))
		cannot_write(e, cl->redirect, errno);
	if (!r->f) {
		e->has_pos = 1;
		e->off = cl->redirect_off;
		e->len = cl->redirect_len;
		return -1;
	}
	return nonempty;
}

/* Commits the table (ok) or drops it; returns 0 or -1 (e filled). */
static int redirect_close(redirect *r, int ok, const mob_command_line *cl,
			  mob_error *e)
{
	int status = 0;

	if (cl->redirect_append) {
		if (!ok)
			append_abort(r->f, r->append_fd);
		else
			status = append_commit(r->f, r->append_fd,
					       cl->redirect, e);
	} else {
		if (!ok)
			mob_atomic_abort(r->f, r->tmp);
		else if ((status = mob_atomic_commit(r->f, r->tmp)) != 0)
			status = cannot_write(e, cl->redirect, status);
		free(r->tmp);
	}
	return status;
}

/* Runs one command with its redirection, if any. */
static int run_command(mob_session *s, mob_command_line *cl, mob_error *e)
{
	const mob_command *c;
	FILE *saved = s->out;
	int saved_tables = s->tables, status;
	redirect r;

	if (!strcmp(cl->w[0].text, "output"))
		return set_output(s, cl, e);
	c = mob_command_find(cl->w[0].text);
	if (!c)
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[0].off,
				    cl->w[0].len,
				    "unknown command '%s' (try `help`)",
				    cl->w[0].text);
	if (cl->redirect) {
		int held;

		if (!c->writes_table)
			return mob_error_at(e, MOB_ERR_COMMAND,
					    cl->redirect_off, cl->redirect_len,
					    "%s writes no table to redirect",
					    c->name);
		held = redirect_open(cl, &r, e);
		if (held < 0)
			return -1;
		s->out = r.f;
		s->tables = held; /* a blank line before an appended table */
	}
	s->last_err = 0;
	status = c->run(s, cl, e);
	if (cl->redirect) {
		s->out = saved;
		s->tables = saved_tables;
		if (redirect_close(&r, status == 0, cl, e))
			status = -1;
	} else {
		if (status)
			s->tables = saved_tables;
		status = output_settle(s, status, e);
	}
	return status;
}

/* Appends a command that succeeded to the record file, flushed at once
 * so a crash loses nothing.  Only commands at the level where `record`
 * was given (a sourced script is recorded as its `source` line); not
 * record, save (it changes nothing) and quit, but `output`: where the
 * tables go is part of what a replay must remake. */
static void record_command(mob_session *s, const char *line, size_t start,
			   size_t end, const mob_command_line *cl)
{
	static const char *const skip[] = { "record", "save", "quit", "exit",
					     NULL };

	if (!s->record || s->depth != s->record_depth)
		return;
	for (int i = 0; skip[i]; i++)
		if (!strcmp(cl->w[0].text, skip[i]))
			return;
	while (start < end && (line[start] == ' ' || line[start] == '\t'))
		start++;
	while (end > start && (line[end - 1] == ' ' || line[end - 1] == '\t'))
		end--;
	fprintf(s->record, "%.*s\n", (int)(end - start), line + start);
	if (fflush(s->record) != 0)
		fprintf(s->msg, "warning: cannot write the record file\n");
}

/* The word buffer of the current source level (~70 KB: made when the
 * level is first reached), or NULL when out of memory. */
static mob_command_line *line_words(mob_session *s)
{
	mob_command_line **slot = &s->lines[s->depth];

	if (!*slot)
		*slot = calloc(1, sizeof **slot);
	return *slot;
}

int mob_session_run_line(mob_session *s, const char *line)
{
	mob_command_line *clp = line_words(s);
	size_t pos = 0, start, end;
	int failed = 0;
#define cl (*clp)

	if (!clp) {
		mob_error e = { 0 };

		mob_error_set(&e, MOB_ERR_COMMAND, "out of memory");
		mob_session_report(s, line, &e);
		if (s->worst == MOB_ERR_NONE)
			s->worst = MOB_ERR_COMMAND;
		return -1;
	}

	/* --keep-going goes on to the next command of the line, too, but
	 * not after Ctrl-C */
	while ((!failed || (s->keep_going && !(s->cancel && *s->cancel))) &&
	       !s->quit && mob_lex_next_command(line, &pos, &start, &end)) {
		mob_error e = { 0 };
		double t0 = now(), c0 = cpu_now();

		if (mob_lex_words(line, start, end, &cl, &e) == 0 && cl.n == 0)
			continue;
		if (e.kind == MOB_ERR_NONE && run_command(s, &cl, &e) == 0) {
			record_command(s, line, start, end, &cl);
			if (s->time_on)
				fprintf(s->msg, "time: %.3f s, cpu %.3f s, largest "
					"error estimate %.3g\n", now() - t0,
					cpu_now() - c0, s->last_err);
			continue;
		}
		if (e.kind != MOB_ERR_NONE) {
			mob_session_report(s, line, &e);
			if (e.kind > s->worst || s->worst == MOB_ERR_NONE)
				s->worst = e.kind;
		} else if (s->worst == MOB_ERR_NONE) {
			s->worst = MOB_ERR_COMMAND;
		}
		failed = 1;
	}
#undef cl
	return failed ? -1 : 0;
}

/* Reports a line that cannot be run: a read error, a line without end,
 * one too long or holding a NUL byte.  Returns 1 when the rest of the
 * input is still worth reading (with --keep-going): only after a line too
 * long, as binary input (/dev/urandom) would give errors without end. */
static int bad_input(mob_session *s, const mob_lines *r, mob_line_status st,
		     const char *name)
{
	mob_error e = { 0 };
	int go_on = 0;

	if (st == MOB_LINE_ERROR) {
		mob_error_set(&e, MOB_ERR_IO, "cannot read '%s': %s", name,
			      strerror(errno));
	} else if (st == MOB_LINE_NO_END) {
		mob_error_at(&e, MOB_ERR_COMMAND, 0, r->len,
			     "line longer than %ld bytes: the rest of '%s' is not read",
			     MOB_LINE_ENDLESS, name);
	} else if (r->total > r->len) {
		mob_error_at(&e, MOB_ERR_COMMAND, 0, r->len,
			     "line too long (%zu bytes; the limit is %d)",
			     r->total, MOB_MAX_LINE);
		go_on = 1;
	} else {
		mob_error_at(&e, MOB_ERR_COMMAND, strlen(r->buf), 1,
			     "NUL byte in the line: '%s' is no text script, the rest is not read",
			     name);
	}
	mob_session_report(s, r->buf, &e);
	if (e.kind > s->worst || s->worst == MOB_ERR_NONE)
		s->worst = e.kind;
	return go_on;
}

/* With --keep-going a stream is given up after this many failed lines
 * (random text would give errors without end). */
#define MOB_MAX_ERRORS 100

int mob_session_run_stream(mob_session *s, FILE *in, const char *name)
{
	const char *saved_file = s->file;
	long saved_line = s->line;
	mob_lines *r = malloc(sizeof *r);
	int failed = 0, errors = 0;

	if (!r) {
		fprintf(s->msg, "%s: out of memory\n", name);
		s->worst = MOB_ERR_IO;
		return -1;
	}
	s->file = name;
	mob_lines_init(r, in);
	while (!s->quit) {
		mob_line_status st = mob_lines_next(r);

		if (st == MOB_LINE_END)
			break;
		s->line = r->number + (st != MOB_LINE_OK);
		if (st == MOB_LINE_ERROR && errno == EINTR && s->cancel &&
		    *s->cancel)
			break; /* a signal ended the read: no error of the file */
		if (st != MOB_LINE_OK || r->total > r->len ||
		    strlen(r->buf) != r->len) {
			if (!bad_input(s, r, st, name)) {
				failed = 1;
				break;
			}
		} else if (!mob_session_run_line(s, r->buf)) {
			continue;
		}
		failed = 1;
		if (!s->keep_going)
			break;
		if (++errors == MOB_MAX_ERRORS) {
			fprintf(s->msg, "%s: %d errors, the rest is not read\n",
				name, MOB_MAX_ERRORS);
			break;
		}
	}
	free(r);
	s->file = saved_file;
	s->line = saved_line;
	return failed ? -1 : 0;
}

const char *mob_session_path(const mob_session *s, const char *path,
			     char *buf, size_t n, mob_error *e)
{
	struct stat st;

	if (!s->dir || path[0] == '/')
		return path;
	size_t k = strlen(s->dir);

	if ((size_t)snprintf(buf, n, "%s%s%s", s->dir,
			     k && s->dir[k - 1] == '/' ? "" : "/", path) >= n) {
		mob_error_set(e, MOB_ERR_IO, "cannot read '%s/%s': %s", s->dir,
			      path, strerror(ENAMETOOLONG));
		return NULL;
	}
	/* beside the script first, then the current directory (C's
	 * #include "..." too looks on after the includer's directory):
	 * `bench > b.dat; plot data b.dat` writes and reads the same file */
	if (stat(buf, &st) != 0 && stat(path, &st) == 0)
		return path;
	return buf;
}

/* The directory part of path ("sub" of "sub/a.mob", NULL for "a.mob":
 * the current directory needs no prefix), or "/" for "/a.mob". */
static char *directory_of(const char *path)
{
	const char *slash = strrchr(path, '/');
	char *dir;

	if (!slash)
		return NULL;
	if (slash == path)
		return strdup("/");
	dir = malloc((size_t)(slash - path) + 1);
	if (dir)
		snprintf(dir, (size_t)(slash - path) + 1, "%s", path);
	return dir;
}

int mob_session_run_file(mob_session *s, const char *path, mob_error *e)
{
	FILE *in = fopen(path, "r");
	struct stat st;
	char *saved_dir = s->dir;
	int status;

	if (!in)
		return mob_error_set(e, MOB_ERR_IO, "cannot read '%s': %s", path,
				     strerror(errno));
	if (fstat(fileno(in), &st) == 0 && S_ISDIR(st.st_mode)) {
		fclose(in);
		return mob_error_set(e, MOB_ERR_IO, "cannot read '%s': %s", path,
				     strerror(EISDIR));
	}
	s->dir = directory_of(path);
	if (strchr(path, '/') && !s->dir) {
		fclose(in);
		s->dir = saved_dir;
		return mob_error_set(e, MOB_ERR_IO, "out of memory reading '%s'",
				     path);
	}
	s->depth++;
	status = mob_session_run_stream(s, in, path);
	s->depth--;
	free(s->dir);
	s->dir = saved_dir;
	fclose(in);
	return status;
}
