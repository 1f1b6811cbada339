/* pty_harness.c - runs mobsh in a pseudo-terminal and checks the terminal
 * experience: prompt, tab completion, history across sessions, Ctrl-C,
 * Ctrl-D, SIGTERM and SIGHUP.  It is linked against mobsh's libraries so
 * that the completion cases take what should be offered from the command,
 * quantity, option and parameter tables: a new command or option is
 * checked without a new case.
 *
 * Usage: pty_harness [MOBSH]   (default $MOBSH, else ./mobsh)
 *
 * Nothing here sleeps for a fixed time and hopes: every step waits for the
 * text it needs with poll() and a generous deadline, so a slow machine
 * only makes the run slower.  The two limits that are the point of a test
 * (Ctrl-C returns within 2 s) are measured, not slept.  Prints one line
 * per case and at the end `pty: P passed, F failed`; exits 1 on failure,
 * 77 (automake's skip) when no pseudo-terminal can be had. */
#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <ftw.h>
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#include <dirent.h>
#include <limits.h>
#include "args.h"
#include "commands.h"
#include "figures.h"
#include "quantity.h"
#include "sets.h"

#define WAIT_MS 20000      /* generous: a loaded machine is not a failure */
#define CANCEL_MS 2000     /* Ctrl-C must be back at the prompt this fast */
#define BUF_MAX (1 << 20)  /* output kept; older output of long tables goes */
#define BUF_KEEP (1 << 16)
#define LONG_RUN "mobility perp f=1..1e9 n=50000000\r"

typedef struct term {
	pid_t pid;
	int fd;
	char buf[BUF_MAX + 1];
	size_t len, mark; /* output so far; where the next expect looks */
	int status, exited;
} term;

static const char *mobsh;
static char tmpdir[256];
static char workdir[300]; /* mobsh's working directory: its files are known */
static char inputrc[300];
static char why[4096];
static int passed, failed;

/* ---- clocks and messages ---------------------------------------------- */

static long now_ms(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec * 1000L + ts.tv_nsec / 1000000L;
}

/* Remembers why a case failed; returns -1 so a check can `return fail()`. */
static int fail(const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(why, sizeof why, fmt, ap);
	va_end(ap);
	return -1;
}

/* The tail of the output, printable, for failure messages. */
static const char *tail(const term *t)
{
	static char out[240];
	size_t from = t->len > 100 ? t->len - 100 : 0, j = 0;

	for (size_t i = from; i < t->len && j + 5 < sizeof out; i++) {
		unsigned char c = (unsigned char)t->buf[i];

		if (c >= 32 && c < 127)
			out[j++] = (char)c;
		else
			j += (size_t)snprintf(out + j, sizeof out - j, "\\x%02x", c);
	}
	out[j] = '\0';
	return out;
}

/* ---- the terminal ----------------------------------------------------- */

/* In the child: the gnuplot on PATH is tests/scripts/fakes/gnuplot in its
 * "slow" mode (it never ends; its sleeping child's pid goes to
 * TMPDIR/gnuplot.pid).  No other case draws with gnuplot. */
static void gnuplot_never_ends(void)
{
	const char *src = getenv("srcdir"), *path = getenv("PATH");
	char buf[4096 + PATH_MAX], pidfile[300], here[PATH_MAX];

	/* absolute: mobsh runs in workdir */
	if (!(src && *src) && realpath(".", here))
		src = here;
	snprintf(buf, sizeof buf, "%s/tests/scripts/fakes:%s",
		 src && *src ? src : ".", path ? path : "/usr/bin:/bin");
	setenv("PATH", buf, 1);
	setenv("FAKE_GNUPLOT", "slow", 1);
	snprintf(pidfile, sizeof pidfile, "%s/gnuplot.pid", tmpdir);
	setenv("FAKE_GNUPLOT_PIDFILE", pidfile, 1);
}

/* Starts mobsh -q with the extra arguments args (NULL-terminated, or
 * NULL for none) in a fresh pseudo-terminal with a clean, known
 * environment: a dumb terminal (no escape sequences to parse), the
 * harness's inputrc, the working directory workdir, the given state
 * directory (NULL: unset, so HOME is used). */
static int term_start_with(term *t, const char *state,
			   const char *const *args)
{
	enum { MAX_ARGS = 16 };
	const char *argv[MAX_ARGS + 3] = { mobsh, "-q" };
	int n = 2;

	struct winsize ws = { 24, 200, 0, 0 }; /* wide: no line wrapping */

	memset(t, 0, sizeof *t);
	t->pid = forkpty(&t->fd, NULL, NULL, &ws);
	if (t->pid < 0)
		return -1;
	if (t->pid == 0) {
		setenv("TERM", "dumb", 1);
		setenv("INPUTRC", inputrc, 1);
		setenv("LC_ALL", "C", 1);
		setenv("HOME", tmpdir, 1);
		gnuplot_never_ends();
		if (state)
			setenv("XDG_STATE_HOME", state, 1);
		else
			unsetenv("XDG_STATE_HOME");
		for (; args && *args && n < MAX_ARGS + 2; args++)
			argv[n++] = *args;
		argv[n] = NULL;
		if (chdir(workdir))
			_exit(126);
		execv(mobsh, (char *const *)argv);
		perror(mobsh);
		_exit(127);
	}
	fcntl(t->fd, F_SETFL, O_NONBLOCK);
	return 0;
}

static int term_start(term *t, const char *state)
{
	return term_start_with(t, state, NULL);
}

/* Reads what is there, waiting at most ms; -1 once the child closed it. */
static int pump(term *t, int ms)
{
	struct pollfd p = { t->fd, POLLIN, 0 };
	ssize_t r;

	if (poll(&p, 1, ms) <= 0)
		return 0;
	if (t->len + 4096 > BUF_MAX) { /* drop old output, keep the tail */
		size_t cut = t->len - BUF_KEEP;

		memmove(t->buf, t->buf + cut, BUF_KEEP);
		t->len = BUF_KEEP;
		t->mark = t->mark > cut ? t->mark - cut : 0;
	}
	r = read(t->fd, t->buf + t->len, BUF_MAX - t->len);
	if (r > 0) {
		t->len += (size_t)r;
		t->buf[t->len] = '\0';
		return 0;
	}
	return r == 0 || errno != EAGAIN ? -1 : 0;
}

/* Waits up to ms for s in the output after the mark; moves the mark past
 * it.  The text skipped over goes to *before (if not NULL). */
static int expect_in(term *t, const char *s, int ms, char *before,
		     size_t size)
{
	long end = now_ms() + ms;

	for (;;) {
		char *hit;

		t->buf[t->len] = '\0';
		hit = memmem(t->buf + t->mark, t->len - t->mark, s, strlen(s));
		if (hit) {
			if (before)
				snprintf(before, size, "%.*s",
					 (int)(hit - t->buf - t->mark),
					 t->buf + t->mark);
			t->mark = (size_t)(hit - t->buf) + strlen(s);
			return 0;
		}
		if (now_ms() >= end)
			return fail("no '%s' within %d ms; output ends '%s'",
				    s, ms, tail(t));
		if (pump(t, (int)(end - now_ms())) < 0 &&
		    !memmem(t->buf + t->mark, t->len - t->mark, s, strlen(s)))
			return fail("mobsh closed the terminal before '%s'; "
				    "output ends '%s'", s, tail(t));
	}
}

static int expect(term *t, const char *s)
{
	return expect_in(t, s, WAIT_MS, NULL, 0);
}

/* A table's header has come (its units line: the layout on a terminal
 * is aligned columns, elsewhere tsv). */
static int expect_table(term *t)
{
	return expect(t, "# units:");
}

/* ... and its first row: the units line ended, then one more line. */
static int expect_rows(term *t)
{
	return expect_table(t) || expect(t, "\n") || expect(t, "\n");
}

/* Waits for the prompt of set name and checks that no error came first. */
static int expect_prompt(term *t, const char *name)
{
	char prompt[64], before[4096];

	snprintf(prompt, sizeof prompt, "mobsh[%s]> ", name);
	if (expect_in(t, prompt, WAIT_MS, before, sizeof before))
		return -1;
	if (strstr(before, "unknown") || strstr(before, "error") ||
	    strstr(before, "no command"))
		return fail("an error before the prompt: '%s'", before);
	return 0;
}

static void send(term *t, const char *s)
{
	size_t n = strlen(s);

	while (n > 0) {
		ssize_t w = write(t->fd, s, n);

		if (w > 0) {
			s += w;
			n -= (size_t)w;
		} else if (w < 0 && errno != EAGAIN && errno != EINTR) {
			return;
		} else {
			pump(t, 10); /* the child is busy: keep draining */
		}
	}
}

/* Waits up to ms for the child to end, draining its output meanwhile. */
static int wait_exit(term *t, int ms)
{
	long end = now_ms() + ms;

	while (!t->exited) {
		pid_t r = waitpid(t->pid, &t->status, WNOHANG);

		if (r == t->pid) {
			t->exited = 1;
			break;
		}
		if (now_ms() >= end)
			return fail("mobsh still running after %d ms; output "
				    "ends '%s'", ms, tail(t));
		if (pump(t, 20) < 0)
			usleep(10000); /* closed but not yet reaped */
	}
	return 0;
}

static int expect_status(term *t, int ms, int status)
{
	if (wait_exit(t, ms))
		return -1;
	if (!WIFEXITED(t->status))
		return fail("mobsh ended by signal %d, expected exit %d",
			    WTERMSIG(t->status), status);
	if (WEXITSTATUS(t->status) != status)
		return fail("exit status %d, expected %d",
			    WEXITSTATUS(t->status), status);
	return 0;
}

static void term_stop(term *t)
{
	if (!t->exited && t->pid > 0) {
		kill(t->pid, SIGKILL);
		waitpid(t->pid, &t->status, 0);
		t->exited = 1;
	}
	if (t->fd > 0)
		close(t->fd);
	t->fd = -1;
}

/* ---- files ----------------------------------------------------------- */

static void path_in(char *buf, size_t size, const char *name)
{
	snprintf(buf, size, "%s/%s", tmpdir, name);
}

/* The whole of a small file, or "" if it cannot be read. */
static const char *slurp(const char *path)
{
	static char buf[1 << 16];
	FILE *f = fopen(path, "r");
	size_t n = 0;

	buf[0] = '\0';
	if (f) {
		n = fread(buf, 1, sizeof buf - 1, f);
		fclose(f);
	}
	buf[n] = '\0';
	return buf;
}

static int write_file(const char *path, const char *text)
{
	FILE *f = fopen(path, "w");

	if (!f)
		return fail("cannot write %s", path);
	fputs(text, f);
	return fclose(f) ? fail("cannot write %s", path) : 0;
}

static int rm_entry(const char *p, const struct stat *sb, int flag,
		    struct FTW *ftw)
{
	(void)sb; (void)flag; (void)ftw;
	return remove(p);
}

/* ---- the cases ---------------------------------------------------------- */

/* The prompt shows the current set, and follows `new`. */
static int case_prompt(term *t)
{
	if (expect_prompt(t, "rbc"))
		return -1;
	send(t, "new first\r");
	if (expect_prompt(t, "first"))
		return -1;
	send(t, "use rbc\r");
	return expect_prompt(t, "rbc");
}

/* `mob<TAB>` at the start of the line becomes `mobility `. */
static int case_complete_command(term *t)
{
	send(t, "mob\t");
	if (expect(t, "mobility "))
		return -1;
	send(t, "perp f=1e3\r");
	if (expect_table(t))
		return -1;
	return expect_prompt(t, "rbc");
}

/* The direction, an option key from the table and its listed value. */
static int case_complete_option(term *t)
{
	send(t, "mobility pe\t");
	if (expect(t, "perp "))
		return -1;
	send(t, "f=1e3 mod\t");
	if (expect(t, "model="))
		return -1;
	send(t, "unst\t");
	if (expect(t, "unsteady "))
		return -1;
	send(t, "\r");
	if (expect_table(t))
		return -1;
	return expect_prompt(t, "rbc");
}

/* A unit after a number: `f=1k<TAB>` is `f=1kHz`; `set z<TAB>` is z0=. */
static int case_complete_unit(term *t)
{
	send(t, "mobility par f=1k\t");
	if (expect(t, "f=1kHz "))
		return -1;
	send(t, "\r");
	if (expect_table(t) || expect_prompt(t, "rbc"))
		return -1;
	send(t, "new units1\r");
	if (expect_prompt(t, "units1"))
		return -1;
	send(t, "set z\t");
	if (expect(t, "set z0="))
		return -1;
	send(t, "2R\r");
	if (expect_prompt(t, "units1"))
		return -1;
	send(t, "show\r");
	if (expect(t, "z0     = 200 nm"))
		return -1;
	send(t, "use rbc\r");
	return expect_prompt(t, "rbc");
}

/* A set name after `use`. */
static int case_complete_set(term *t)
{
	send(t, "new vesicle1\r");
	if (expect_prompt(t, "vesicle1"))
		return -1;
	send(t, "use rb\t");
	if (expect(t, "use rbc "))
		return -1;
	send(t, "\r");
	if (expect_prompt(t, "rbc"))
		return -1;
	send(t, "use ves\t\r");
	if (expect_prompt(t, "vesicle1"))
		return -1;
	send(t, "use rbc\r");
	return expect_prompt(t, "rbc");
}

/* A file name after `source`. */
static int case_complete_file(term *t)
{
	char path[512], line[600];

	path_in(path, sizeof path, "tabscript.mob");
	if (write_file(path, "new fromfile\n"))
		return -1;
	snprintf(line, sizeof line, "source %s/tabscr\t", tmpdir);
	send(t, line);
	if (expect(t, "tabscript.mob "))
		return -1;
	send(t, "\r");
	if (expect_prompt(t, "fromfile"))
		return -1;
	send(t, "use rbc\r");
	return expect_prompt(t, "rbc");
}

/* A file name after `>>`, with and without a space before it. */
static int case_complete_append(term *t)
{
	char path[512], line[600];

	path_in(path, sizeof path, "tabappend.dat");
	if (write_file(path, ""))
		return -1;
	snprintf(line, sizeof line, "td perp >> %s/tabapp\t", tmpdir);
	send(t, line);
	if (expect(t, "tabappend.dat "))
		return -1;
	send(t, "\r");
	if (expect_prompt(t, "rbc"))
		return -1;
	snprintf(line, sizeof line, "td par>>%s/tabapp\t", tmpdir);
	send(t, line);
	if (expect(t, "tabappend.dat "))
		return -1;
	send(t, "\r");
	if (expect_prompt(t, "rbc"))
		return -1;
	if (strstr(slurp(path), "# td") == NULL ||
	    strstr(strstr(slurp(path), "# td") + 1, "# td") == NULL)
		return fail("%s holds '%s', expected two td tables", path,
			    slurp(path));
	return 0;
}

/* Ctrl-C at the prompt drops the line and shows a fresh prompt. */
static int case_ctrl_c_prompt(term *t)
{
	send(t, "xyz");
	if (expect(t, "xyz"))
		return -1;
	send(t, "\003");
	if (expect_in(t, "mobsh[rbc]> ", CANCEL_MS, NULL, 0))
		return -1;
	send(t, "show\r");
	if (expect(t, "set rbc"))
		return -1;
	return expect_prompt(t, "rbc");
}

/* Where the columns of a table line end ("12 31 ..."), the "#" and
 * "units:" leads left out. */
static void column_ends(const char *line, size_t len, char *out, size_t size)
{
	size_t i = 0, used = 0;

	out[0] = '\0';
	while (i < len) {
		size_t start;

		while (i < len && line[i] == ' ')
			i++;
		start = i;
		while (i < len && line[i] != ' ')
			i++;
		if (i > start && !(i - start == 1 && line[start] == '#') &&
		    !(i - start == 6 && !memcmp(line + start, "units:", 6)) &&
		    used < size)
			used += (size_t)snprintf(out + used, size - used, " %zu", i);
	}
}

/* A table typed at the prompt comes in aligned columns: every line ends
 * its columns where the names line does, and no tab; the same table sent
 * to a file (not a terminal) is tsv. */
#define TSV_NAMES "# t\tmsd\tdelta\t"
static int case_table_columns(term *t)
{
	char before[8192], want[512] = "", got[512], file[300], line[400];
	const char *p, *end;
	int lines = 0;

	send(t, "msd par t=1us..1s n=4\r");
	if (expect_in(t, "mobsh[rbc]> ", WAIT_MS, before, sizeof before))
		return -1;
	p = strstr(before, "\n#");
	if (!p)
		return fail("no table in '%s'", before);
	for (p++; *p && *p != '\r' && *p != '\n'; p = end + strspn(end, "\r\n")) {
		end = p + strcspn(p, "\r\n");
		if (memchr(p, '\t', (size_t)(end - p)))
			return fail("a tab in '%.*s'", (int)(end - p), p);
		column_ends(p, (size_t)(end - p), got, sizeof got);
		if (lines++ == 0)
			snprintf(want, sizeof want, "%s", got);
		else if (strcmp(got, want))
			return fail("'%.*s' is not aligned with the names line",
				    (int)(end - p), p);
		if (end[0] == '\r' && end[1] == '\n' && end[2] == '\r')
			break; /* a blank line: the table ended */
	}
	if (lines != 6)
		return fail("%d lines of table, expected 2 header lines and 4 "
			    "rows, in '%s'", lines, before);
	path_in(file, sizeof file, "cols.tsv");
	snprintf(line, sizeof line, "msd par t=1us..1s n=4 > %s\r", file);
	send(t, line);
	if (expect_prompt(t, "rbc"))
		return -1;
	p = slurp(file);
	if (strncmp(p, TSV_NAMES, strlen(TSV_NAMES)) ||
	    !strstr(p, "\n# units: s\tm^2\t"))
		return fail("cols.tsv is not tsv: '%.60s'", p);
	return 0;
}

/* Ctrl-C during a long computation: back at the prompt within 2 s, the
 * session intact, the next command works. */
/* Ctrl-C to a running command: back at the prompt within CANCEL_MS
 * (having said `said` first, unless NULL), and the session still works. */
static int ctrl_c_returns(term *t, const char *said)
{
	long t0 = now_ms();

	send(t, "\003");
	if ((said && expect_in(t, said, CANCEL_MS, NULL, 0))
	    || expect_in(t, "mobsh[rbc]> ", CANCEL_MS, NULL, 0))
		return -1;
	if (now_ms() - t0 > CANCEL_MS)
		return fail("took %ld ms", now_ms() - t0);
	send(t, "show\r");
	if (expect(t, "set rbc"))
		return -1;
	return expect_prompt(t, "rbc");
}

static int case_ctrl_c_running(term *t)
{
	send(t, LONG_RUN);
	if (expect_rows(t))
		return -1; /* rows are streaming */
	return ctrl_c_returns(t, NULL);
}

/* bench at 100 times its points runs for minutes; Ctrl-C stops it as
 * it stops a table (the flag is read every 64 points). */
static int case_ctrl_c_bench(term *t)
{
	send(t, "bench scale=100\r");
	if (expect(t, "ns_per_point"))
		return -1;
	return ctrl_c_returns(t, "interrupted");
}

/* Ctrl-C while gnuplot draws a figure (one that never ends): gnuplot runs
 * in its own process group, so the terminal's SIGINT reaches mobsh only,
 * which kills gnuplot and what it started and leaves no file. */
static int case_ctrl_c_gnuplot(term *t)
{
	char cmd[600], pidfile[300], left[600];
	long pid;
	int i;

	snprintf(pidfile, sizeof pidfile, "%s/gnuplot.pid", tmpdir);
	unlink(pidfile);
	snprintf(cmd, sizeof cmd, "plot msd perp n=20 backend=gnuplot to %s/g.png\r",
		 tmpdir);
	send(t, cmd);
	for (i = 0; i < WAIT_MS / 50 && !*slurp(pidfile); i++)
		pump(t, 50);
	if (!*slurp(pidfile))
		return fail("gnuplot did not start");
	if (ctrl_c_returns(t, "interrupted while gnuplot drew"))
		return -1;
	pid = atol(slurp(pidfile));
	if (pid > 0 && kill((pid_t)pid, 0) == 0) { /* a zombie is dead too */
		char stat[64];

		snprintf(stat, sizeof stat, "/proc/%ld/stat", pid);
		if (!strstr(slurp(stat), ") Z"))
			return fail("gnuplot's child %ld still runs", pid);
	}
	for (i = 0; i < 3; i++) {
		static const char *names[] = { "g.png", "g.gp", "g.dat" };

		snprintf(left, sizeof left, "%s/%s", tmpdir, names[i]);
		if (access(left, F_OK) == 0)
			return fail("%s was left", left);
	}
	return 0;
}

/* Ctrl-D at an empty prompt exits with status 0, and without
 * XDG_STATE_HOME the history goes to ~/.local/state/mobsh/history. */
static int case_ctrl_d(term *t)
{
	char hist[512];

	send(t, "sets\r");
	if (expect_prompt(t, "rbc"))
		return -1;
	send(t, "\004");
	if (expect_status(t, WAIT_MS, 0))
		return -1;
	path_in(hist, sizeof hist, ".local/state/mobsh/history");
	if (!strstr(slurp(hist), "sets\n"))
		return fail("no history in %s", hist);
	return 0;
}

/* History: non-empty lines, no immediate duplicates, in a directory
 * created on the way; read back by the next session (up-arrow). */
static int case_history(term *t)
{
	char state[512], hist[600];
	const char *want = "new histset1\nshow\n";

	path_in(state, sizeof state, "state-h");
	snprintf(hist, sizeof hist, "%s/mobsh/history", state);
	if (term_start(t, state) || expect_prompt(t, "rbc"))
		return -1;
	send(t, "new histset1\r");
	if (expect_prompt(t, "histset1"))
		return -1;
	send(t, "show\r");
	if (expect_prompt(t, "histset1"))
		return -1;
	send(t, "show\r");
	if (expect_prompt(t, "histset1"))
		return -1;
	send(t, "\r");
	if (expect_prompt(t, "histset1"))
		return -1;
	send(t, "\004");
	if (expect_status(t, WAIT_MS, 0))
		return -1;
	term_stop(t);
	if (strcmp(slurp(hist), want))
		return fail("history file holds '%s', expected '%s'",
			    slurp(hist), want);
	if (term_start(t, state) || expect_prompt(t, "rbc"))
		return -1;
	send(t, "\033[A\033[A\r"); /* two lines up: new histset1 */
	if (expect_prompt(t, "histset1"))
		return -1;
	send(t, "\004");
	return expect_status(t, WAIT_MS, 0);
}

/* The history file stays bounded however long it was. */
static int case_history_bounded(term *t)
{
	char state[512], dir[560], hist[600];
	FILE *f;
	int lines = 0;

	path_in(state, sizeof state, "state-b");
	snprintf(dir, sizeof dir, "%s/mobsh", state);
	snprintf(hist, sizeof hist, "%s/history", dir);
	if (mkdir(state, 0700) || mkdir(dir, 0700) || !(f = fopen(hist, "w")))
		return fail("cannot make %s", hist);
	for (int i = 0; i < 1500; i++)
		fprintf(f, "precision %d\n", 1 + i % 17);
	fclose(f);
	if (term_start(t, state) || expect_prompt(t, "rbc"))
		return -1;
	send(t, "sets\r");
	if (expect_prompt(t, "rbc"))
		return -1;
	send(t, "\004");
	if (expect_status(t, WAIT_MS, 0))
		return -1;
	for (const char *p = slurp(hist); *p; p++)
		lines += *p == '\n';
	if (lines < 1 || lines > 1000 || !strstr(slurp(hist), "sets\n"))
		return fail("history has %d lines (want 1..1000 ending in sets)",
			    lines);
	return 0;
}

/* SIGTERM at the prompt writes the history and exits 128 + 15. */
static int case_sigterm(term *t)
{
	char state[512], hist[600];

	path_in(state, sizeof state, "state-t");
	snprintf(hist, sizeof hist, "%s/mobsh/history", state);
	if (term_start(t, state) || expect_prompt(t, "rbc"))
		return -1;
	send(t, "new termset\r");
	if (expect_prompt(t, "termset"))
		return -1;
	kill(t->pid, SIGTERM);
	if (expect_status(t, WAIT_MS, 128 + SIGTERM))
		return -1;
	if (strcmp(slurp(hist), "new termset\n"))
		return fail("history file holds '%s'", slurp(hist));
	return 0;
}

/* SIGKILL (or a crash) gives mobsh no chance to write anything: each line
 * is in the history file as soon as it was entered. */
static int case_sigkill(term *t)
{
	char state[512], hist[600];

	path_in(state, sizeof state, "state-k");
	snprintf(hist, sizeof hist, "%s/mobsh/history", state);
	if (term_start(t, state) || expect_prompt(t, "rbc"))
		return -1;
	send(t, "new killset\r");
	if (expect_prompt(t, "killset"))
		return -1;
	send(t, "show\r");
	if (expect_prompt(t, "killset"))
		return -1;
	kill(t->pid, SIGKILL);
	if (wait_exit(t, WAIT_MS))
		return -1;
	if (strcmp(slurp(hist), "new killset\nshow\n"))
		return fail("history file holds '%s'", slurp(hist));
	return 0;
}

/* SIGHUP during a computation: ends within 2 s, history written, 129. */
static int case_sighup_running(term *t)
{
	char state[512], hist[600];

	path_in(state, sizeof state, "state-u");
	snprintf(hist, sizeof hist, "%s/mobsh/history", state);
	if (term_start(t, state) || expect_prompt(t, "rbc"))
		return -1;
	send(t, LONG_RUN);
	if (expect_rows(t))
		return -1;
	kill(t->pid, SIGHUP);
	if (expect_status(t, CANCEL_MS, 128 + SIGHUP))
		return -1;
	if (!strstr(slurp(hist), "mobility perp"))
		return fail("history file holds '%s'", slurp(hist));
	return 0;
}

/* A table whose rows each take a solve of their own (order=exact with
 * fluid inertia, ~0.05 s a row at 100R) counts its rows on the terminal
 * while it runs, not only at its end: the first count comes before the
 * last row (the wall preset far away, 9 rows, a count every 8: ~0.5 s
 * of CPU natively). */
static int case_progress_slow_rows(term *t)
{
	if (term_start(t, NULL) || expect_prompt(t, "rbc"))
		return -1;
	send(t, "new w from wall z0=100R\r");
	if (expect_prompt(t, "w"))
		return -1;
	send(t, "psd perp f=1e2..1e4 n=9 order=exact model=unsteady > /dev/null\r");
	if (expect(t, "/9"))
		return fail("no row count on the terminal");
	if (!memmem(t->buf, t->len, "8/9", 3))
		return fail("the first count is not before the end: '%s'",
			    tail(t));
	return expect_prompt(t, "w");
}

/* -i after a failing -c or script: the error is shown, the commands
 * before it took effect, and the prompt comes; the exit status at the
 * end still reports the failure. */
static int stays_after_failure(term *t, const char *const *args)
{
	if (term_start_with(t, NULL, args))
		return fail("cannot start mobsh");
	if (expect(t, "unknown command 'foo'") || expect(t, "mobsh[aa]> "))
		return -1;
	send(t, "show\r");
	if (expect(t, "z0     = 300 nm") || expect_prompt(t, "aa"))
		return -1;
	send(t, "\004");
	return expect_status(t, WAIT_MS, 1);
}

static int case_stay_after_c(term *t)
{
	static const char *const args[] = { "-i", "-c", "new aa z0=3R; foo",
					    NULL };

	return stays_after_failure(t, args);
}

static int case_stay_after_script(term *t)
{
	static char path[512];
	static const char *args[] = { "-i", path, NULL };

	path_in(path, sizeof path, "failing.mob");
	if (write_file(path, "new aa z0=3R\nfoo\nnew bb\n"))
		return -1;
	return stays_after_failure(t, args);
}

/* ---- completion lists, checked against the program's tables -------------- */

/* The files mobsh's working directory holds (and no other). */
static const char *const work_files[] = { "alpha.dat", "beta.mob", NULL };

/* The working directory, and an inputrc that lists every completion
 * without asking or paging, on Ctrl-O. */
static int make_workdir(void)
{
	char path[400];

	snprintf(workdir, sizeof workdir, "%s/work", tmpdir);
	snprintf(inputrc, sizeof inputrc, "%s/inputrc", tmpdir);
	if (mkdir(workdir, 0700))
		return -1;
	for (int i = 0; work_files[i]; i++) {
		snprintf(path, sizeof path, "%s/%s", workdir, work_files[i]);
		if (write_file(path, "1 2\n"))
			return -1;
	}
	return write_file(inputrc, "set completion-query-items 10000\n"
			  "set page-completions off\n"
			  "\"\\C-o\": possible-completions\n");
}

#define WORDS_MAX 200

/* A set of words: what was offered, or what should be. */
typedef struct words {
	char w[WORDS_MAX][96];
	int n;
} words;

static int words_has(const words *l, const char *s)
{
	for (int i = 0; i < l->n; i++)
		if (!strcmp(l->w[i], s))
			return 1;
	return 0;
}

static void words_add(words *l, const char *fmt, ...)
{
	char buf[96];
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(buf, sizeof buf, fmt, ap);
	va_end(ap);
	if (l->n < WORDS_MAX && !words_has(l, buf))
		snprintf(l->w[l->n++], sizeof l->w[0], "%s", buf);
}

/* The words of a not in b, space-separated, into buf. */
static void words_minus(const words *a, const words *b, char *buf, size_t n)
{
	size_t used = 0;

	buf[0] = '\0';
	for (int i = 0; i < a->n && used < n; i++)
		if (!words_has(b, a->w[i]))
			used += (size_t)snprintf(buf + used, n - used, " %s",
						 a->w[i]);
}

/* Mismatches of a case, collected so that one run shows them all. */
static char mismatch_log[3500];
static int mismatches;

static void mismatch(const char *fmt, ...)
{
	size_t used = strlen(mismatch_log);
	va_list ap;

	mismatches++;
	if (used + 8 >= sizeof mismatch_log)
		return;
	va_start(ap, fmt);
	vsnprintf(mismatch_log + used, sizeof mismatch_log - used, fmt, ap);
	va_end(ap);
}

static int mismatches_reset(void)
{
	mismatch_log[0] = '\0';
	mismatches = 0;
	return 0;
}

static int mismatches_result(void)
{
	return mismatches ? fail("%d wrong:%s", mismatches, mismatch_log) : 0;
}

/* The words of readline's list of completions in text, the output
 * after the typed line: a list starts on a new line and ends at the
 * prompt; none if readline only rang. */
static void read_list(const char *text, words *got)
{
	const char *p = text, *stop;

	got->n = 0;
	if (strncmp(p, "\r\n", 2))
		return;
	stop = strstr(p, "mobsh[");
	if (!stop)
		stop = p + strlen(p);
	while (p < stop) {
		size_t n;

		p += strspn(p, " \t\r\n\a");
		n = strcspn(p, " \t\r\n\a");
		if (p + n > stop)
			n = (size_t)(stop - p);
		if (n)
			words_add(got, "%.*s", (int)n, p);
		p += n;
	}
}

/* What readline offers for line (possible-completions, Ctrl-O here),
 * without running it: the line is killed and a numbered comment entered,
 * whose echo marks where the output ends.  Readline (8.1 on) inserts a
 * single match instead of listing it when the completion before failed
 * (until one finds a common prefix), so `he` is completed between two
 * probes. */
static int offered(term *t, const char *line, words *got)
{
	static int sync;
	char end[32], before[1 << 15];

	send(t, line);
	if (expect(t, line))
		return -1;
	snprintf(end, sizeof end, "#sync%d", ++sync);
	send(t, "\017\025he\017\025");
	send(t, end);
	send(t, "\r");
	if (expect_in(t, end, WAIT_MS, before, sizeof before))
		return -1;
	read_list(before, got);
	return expect_prompt(t, "rbc");
}

/* Checks what line offers against want; a mismatch is noted, only a
 * broken session is an error. */
static int offers(term *t, const char *line, const words *want)
{
	words got;
	char missing[1000], extra[1000];

	if (offered(t, line, &got))
		return -1;
	words_minus(want, &got, missing, sizeof missing);
	words_minus(&got, want, extra, sizeof extra);
	if (*missing || *extra)
		mismatch(" [`%s<Tab>` lacks {%s } offers {%s }]", line, missing,
			 extra);
	return 0;
}

/* ---- what completion should offer, from the tables ---------------------- */

/* The sets of the completion session (made by completion_session). */
static const char *const session_sets[] = { "rbc", "tabset1", "tabset2",
					    NULL };

static void want_sets(words *w, const char *before, const char *after)
{
	for (int i = 0; session_sets[i]; i++)
		words_add(w, "%s%s%s", before, session_sets[i], after);
}

static void want_files(words *w, const char *before)
{
	for (int i = 0; work_files[i]; i++)
		words_add(w, "%s%s", before, work_files[i]);
}

static void want_commands(words *w)
{
	int n;
	const mob_command *c = mob_command_table(&n);

	for (int i = 0; i < n; i++)
		words_add(w, "%s", c[i].name);
}

static void want_params(words *w)
{
	for (int i = 0; i < MOB_SET_PARAMS; i++)
		words_add(w, "%s=", mob_param_at(i)->name);
}

/* A set's keys (set and new): its parameters and its texts (label=). */
static void want_set_keys(words *w)
{
	want_params(w);
	for (int i = 0; i < MOB_SET_TEXTS; i++)
		words_add(w, "%s=", mob_set_text_at(i)->name);
}

/* The quantities with all bits of use. */
static void want_quantities(words *w, unsigned use)
{
	int n;
	const mob_quantity_desc *q = mob_quantity_table(&n);

	for (int i = 0; i < n; i++)
		if ((q[i].uses & use) == use)
			words_add(w, "%s", q[i].name);
}

/* After `data FILE`: data= (given already) and the options a data
 * panel refuses (mob_figures_data_takes), into skip (NULL-ended). */
static void data_refuses(const mob_option_spec *specs, const char **skip,
			 size_t max)
{
	size_t n = 0;

	skip[n++] = "data";
	for (const mob_option_spec *o = specs; o->key && n + 1 < max; o++)
		if (!mob_figures_data_takes(o))
			skip[n++] = o->key;
	skip[n] = NULL;
}

/* The figure options a quantity without a direction (coupling) refuses,
 * into skip (NULL-terminated). */
static void dirless_refuses(const mob_option_spec *specs, const char **skip,
			    size_t max)
{
	size_t n = 0;

	for (const mob_option_spec *o = specs; o->key && n + 1 < max; o++)
		if (!mob_figures_dirless_takes(o))
			skip[n++] = o->key;
	skip[n] = NULL;
}

static int refused(const char *const *skip, const char *key)
{
	for (; skip && *skip; skip++)
		if (!strcmp(*skip, key))
			return 1;
	return 0;
}

/* The keys of specs as completion offers them: `n=`, `lin`, and every
 * parameter for a parameter range. */
static void want_keys(words *w, const mob_option_spec *o,
		      const char *const *skip)
{
	for (; o && o->key; o++) {
		if (refused(skip, o->key))
			continue;
		if (o->kind == MOB_OPT_PARAM_RANGE)
			want_params(w);
		else
			words_add(w, o->kind == MOB_OPT_BARE ? "%s" : "%s=",
				  o->key);
	}
}

/* The option keys a command's usage line shows in brackets, for a
 * command without option specs (scene, render). */
static void want_usage_keys(words *w, const char *usage)
{
	for (const char *p = strchr(usage, '['); p; p = strchr(p + 1, '[')) {
		size_t n = strcspn(p + 1, "=] ");

		if (p[1 + n] == '=')
			words_add(w, "%.*s=", (int)n, p + 1);
	}
}

static int is_figure(const mob_command *c)
{
	return !strcmp(c->name, "plot") || !strcmp(c->name, "panel");
}

/* One alternative of a usage slot, as the words it stands for. */
static void want_alternative(const mob_command *c, const char *a, words *w)
{
	if (!strcmp(a, "DIR")) {
		words_add(w, "par");
		words_add(w, "perp");
	} else if (!strcmp(a, "NAME") && !strcmp(c->name, "new")) {
		/* a new set's name: nothing to offer */
	} else if (!strcmp(a, "NAME") || !strcmp(a, "OLD") ||
		   !strcmp(a, "SET")) {
		want_sets(w, "", "");
	} else if (!strcmp(a, "NAME.KEY=VALUE")) {
		want_sets(w, "", ".");
	} else if (!strcmp(a, "KEY=VALUE")) {
		want_set_keys(w);
	} else if (!strcmp(a, "COMMAND")) {
		want_commands(w);
	} else if (!strcmp(a, "FILE")) {
		want_files(w, "");
	} else if (!strcmp(a, "QUANTITY") && !is_figure(c)) {
		/* verify QUANTITY: the quantities that have a reference */
		want_quantities(w, MOB_QUSE_VERIFY);
	} else if (!strcmp(a, "QUANTITY")) {
		/* plot and panel read the same words: also `scan QUANTITY
		 * DIR KEY=A..B` and `data FILE` */
		want_quantities(w, MOB_QUSE_PLOT);
		words_add(w, "scan");
		words_add(w, "data");
	} else if (a[0] < 'A' || a[0] > 'Z') {
		words_add(w, "%s", a); /* a literal word: on, off, td, - */
	} /* N, NEW: nothing */
}

/* What `CMD <Tab>` should offer: the first positional slot of each form
 * of its usage line (`record FILE | record off`), and the options when
 * they come first (`bench [scale=S]`, `render [backend=..] to FILE`). */
static void want_second_word(const mob_command *c, words *w)
{
	size_t nlen = strlen(c->name);
	const char *p = c->usage + nlen;

	while (p && *p) {
		char tok[128], *save;
		size_t n;

		p += strspn(p, " ");
		n = strcspn(p, " ");
		if (*p == '[' && memchr(p, '=', n)) {
			if (c->options)
				want_keys(w, c->options, NULL);
			else
				want_usage_keys(w, c->usage);
			p = strchr(p, ']'); /* an option: the slot is still to come */
			p = p ? p + 1 + strspn(p + 1, "]") : NULL;
			continue;
		}
		snprintf(tok, sizeof tok, "%.*s", (int)n, p + (*p == '['));
		tok[strcspn(tok, "]")] = '\0';
		if (strcmp(tok, "|")) {
			for (char *a = strtok_r(tok, "|", &save); a;
			     a = strtok_r(NULL, "|", &save))
				want_alternative(c, a, w);
			if (*p == '[' && c->options)
				want_keys(w, c->options, NULL); /* [NAME] */
		}
		/* the next form: `| NAME ...` */
		p = strstr(p, "| ");
		while (p && strncmp(p + 2, c->name, nlen))
			p = strstr(p + 1, "| ");
		if (p)
			p += 2 + nlen;
	}
}

/* ---- the completion cases ------------------------------------------------ */

/* A session in workdir with the sets of session_sets, at the rbc prompt. */
static int completion_session(term *t)
{
	if (term_start(t, NULL) || expect_prompt(t, "rbc"))
		return -1;
	for (int i = 1; session_sets[i]; i++) {
		char line[64];

		snprintf(line, sizeof line, "new %s\r", session_sets[i]);
		send(t, line);
		if (expect_prompt(t, session_sets[i]))
			return -1;
	}
	send(t, "use rbc\r");
	return expect_prompt(t, "rbc") || mismatches_reset();
}

/* `<Tab>` on an empty line (and after `;`) offers every command. */
static int case_tab_first_word(term *t)
{
	words want = { .n = 0 };

	if (completion_session(t))
		return -1;
	want_commands(&want);
	if (offers(t, "", &want) || offers(t, "sets; ", &want))
		return -1;
	return mismatches_result();
}

/* `CMD <Tab>` offers what the first slot of CMD's usage line names, for
 * every command of the table. */
static int case_tab_second_word(term *t)
{
	int n;
	const mob_command *c = mob_command_table(&n);

	if (completion_session(t))
		return -1;
	for (int i = 0; i < n; i++) {
		words want = { .n = 0 };
		char line[64];

		want_second_word(&c[i], &want);
		snprintf(line, sizeof line, "%s ", c[i].name);
		if (offers(t, line, &want))
			return -1;
	}
	return mismatches_result();
}

/* What `line` should offer: the directions. */
static int offers_dirs(term *t, const char *line)
{
	words want = { .n = 0 };

	want_alternative(mob_command_find("msd"), "DIR", &want);
	return offers(t, line, &want);
}

/* The words after a quantity's place: for plot and panel `Q DIR`, `scan
 * Q DIR`, `data FILE`, `to FILE` (plot); for verify and scan `Q DIR`. */
static int case_tab_quantity_words(term *t)
{
	static const char *const cmds[] = { "plot", "panel", "verify", "scan",
					    NULL };
	int nq;
	const mob_quantity_desc *q = mob_quantity_table(&nq);
	char line[128];

	if (completion_session(t))
		return -1;
	for (int k = 0; cmds[k]; k++) {
		int figure = k < 2;
		unsigned use = figure ? MOB_QUSE_PLOT : !strcmp(cmds[k], "verify")
			       ? MOB_QUSE_VERIFY : MOB_QUSE_SCAN;
		words want = { .n = 0 };

		for (int i = 0; i < nq; i++) {
			for (int scan = 0; scan < 1 + figure; scan++) {
				/* a quantity of one component takes no DIR */
				if (!(q[i].uses & (scan ? MOB_QUSE_SCAN : use)) ||
				    q[i].no_dir)
					continue;
				snprintf(line, sizeof line, "%s %s%s ", cmds[k],
					 scan ? "scan " : "", q[i].name);
				if (offers_dirs(t, line))
					return -1;
			}
		}
		if (!figure)
			continue;
		want_quantities(&want, MOB_QUSE_SCAN);
		snprintf(line, sizeof line, "%s scan ", cmds[k]);
		if (offers(t, line, &want))
			return -1;
		want.n = 0;
		want_files(&want, "");
		snprintf(line, sizeof line, "%s data ", cmds[k]);
		if (offers(t, line, &want) ||
		    offers(t, "plot msd perp to ", &want))
			return -1;
	}
	return mismatches_result();
}

/* Where options are typed: the words before them and the specs that
 * apply there (a quantity's, a figure's, a command's own). */
typedef struct option_place {
	char line[128];
	const mob_option_spec *specs[2];
	const char *const *skip; /* keys of specs[1] refused here */
	int to;                  /* a figure's `to FILE` */
	const mob_quantity_desc *qd; /* the quantity typed, for y= */
} option_place;

/* The values of one key=value option: choices, a list's next entry,
 * set names, file names. */
static int check_values(term *t, const option_place *pl,
			const mob_option_spec *o)
{
	words want = { .n = 0 };
	char line[256];

	snprintf(line, sizeof line, "%s%s=", pl->line, o->key);
	switch (o->kind) {
	case MOB_OPT_CHOICE:
	case MOB_OPT_LIST:
		for (int i = 0; o->choices[i]; i++)
			words_add(&want, "%s=%s", o->key, o->choices[i]);
		break;
	case MOB_OPT_SETS:
		want_sets(&want, line + strlen(pl->line), "");
		break;
	case MOB_OPT_FILE:
		want_files(&want, line + strlen(pl->line));
		break;
	case MOB_OPT_COLUMN: /* y=: the quantity's columns */
		if (!pl->qd)
			return 0;
		for (const mob_column *col = pl->qd->cols; col->name; col++)
			words_add(&want, "%s=%s", o->key, col->name);
		break;
	default:
		return 0; /* numbers and text: units are checked elsewhere */
	}
	if (offers(t, line, &want))
		return -1;
	if (o->kind != MOB_OPT_LIST && o->kind != MOB_OPT_SETS)
		return 0;
	/* after a comma, the entries not given yet */
	want.n = 0;
	snprintf(line, sizeof line, "%s%s=%s,", pl->line, o->key,
		 o->kind == MOB_OPT_LIST ? o->choices[0] : session_sets[0]);
	for (int i = 1; o->kind == MOB_OPT_LIST && o->choices[i]; i++)
		words_add(&want, "%s%s", line + strlen(pl->line), o->choices[i]);
	for (int i = 1; o->kind == MOB_OPT_SETS && session_sets[i]; i++)
		words_add(&want, "%s%s", line + strlen(pl->line), session_sets[i]);
	return offers(t, line, &want);
}

/* At pl: every key, then every key's values. */
static int check_place(term *t, const option_place *pl)
{
	words want = { .n = 0 };

	want_keys(&want, pl->specs[0], NULL);
	want_keys(&want, pl->specs[1], pl->skip);
	if (pl->to)
		words_add(&want, "to");
	if (offers(t, pl->line, &want))
		return -1;
	for (int k = 0; k < 2; k++)
		for (const mob_option_spec *o = pl->specs[k]; o && o->key; o++)
			if (!(k && refused(pl->skip, o->key)) &&
			    check_values(t, pl, o))
				return -1;
	return 0;
}

/* plot and panel: each plottable quantity, each scan, data FILE; the
 * quantity's options, then the figure's. */
static int check_figure_places(term *t, const mob_command *c)
{
	int nq;
	const mob_quantity_desc *q = mob_quantity_table(&nq);
	/* the command's own figure options: plot's, or those panel takes */
	option_place pl = { .specs = { NULL, c->options },
			    .to = !strcmp(c->name, "plot") };
	mob_qspecs qs;
	const char *skip[64];

	const char *dirless[64];

	dirless_refuses(c->options, dirless, sizeof dirless / sizeof dirless[0]);
	for (int i = 0; i < nq; i++) {
		for (int scan = 0; scan < 2; scan++) {
			if (!(q[i].uses & (scan ? MOB_QUSE_SCAN : MOB_QUSE_PLOT)))
				continue;
			mob_args_quantity_specs(&q[i], scan, &qs);
			pl.specs[0] = qs.spec;
			pl.qd = &q[i];
			/* a quantity of one component takes no DIR, nor the
			 * options that choose directions (dirs=) */
			pl.skip = q[i].no_dir ? dirless : NULL;
			snprintf(pl.line, sizeof pl.line, "%s %s%s %s", c->name,
				 scan ? "scan " : "", q[i].name,
				 q[i].no_dir ? "" : "perp ");
			if (check_place(t, &pl))
				return -1;
		}
	}
	pl.specs[0] = NULL;
	pl.qd = NULL;
	data_refuses(c->options, skip, sizeof skip / sizeof skip[0]);
	pl.skip = skip;
	snprintf(pl.line, sizeof pl.line, "%s data %s ", c->name, work_files[0]);
	return check_place(t, &pl);
}

/* verify and scan: each quantity they take, with its options. */
static int check_quantity_places(term *t, const mob_command *c, unsigned use)
{
	int nq;
	const mob_quantity_desc *q = mob_quantity_table(&nq);
	option_place pl = { .specs = { NULL, NULL } };
	mob_qspecs qs;

	for (int i = 0; i < nq; i++) {
		if ((q[i].uses & use) != use)
			continue;
		mob_args_quantity_specs(&q[i], use == MOB_QUSE_SCAN, &qs);
		pl.specs[0] = qs.spec;
		snprintf(pl.line, sizeof pl.line, "%s %s perp ", c->name,
			 q[i].name);
		if (check_place(t, &pl))
			return -1;
	}
	return 0;
}

/* A command without option specs (scene, render): the values its usage
 * line lists, `[backend=cairo|gnuplot]`, at `CMD backend=`. */
static int check_usage_values(term *t, const mob_command *c)
{
	for (const char *p = strchr(c->usage, '['); p; p = strchr(p + 1, '[')) {
		size_t k = strcspn(p + 1, "=] "), n;
		const char *v = p + 2 + k;
		words want = { .n = 0 };
		char line[128];

		n = strspn(v, "abcdefghijklmnopqrstuvwxyz|");
		if (p[1 + k] != '=' || !n || v[n] != ']')
			continue; /* not key=a|b */
		for (const char *a = v; a < v + n; a += strcspn(a, "|]") + 1)
			words_add(&want, "%.*s=%.*s", (int)k, p + 1,
				  (int)strcspn(a, "|]"), a);
		snprintf(line, sizeof line, "%s %.*s=", c->name, (int)k, p + 1);
		if (offers(t, line, &want))
			return -1;
	}
	return 0;
}

/* Every option key and every listed value of every command, at every
 * place it is typed, from the option specs. */
static int case_tab_options(term *t)
{
	int n;
	const mob_command *c = mob_command_table(&n);

	if (completion_session(t))
		return -1;
	for (int i = 0; i < n; i++) {
		option_place pl = { .specs = { c[i].options, NULL } };
		int bad;

		if (is_figure(&c[i]))
			bad = check_figure_places(t, &c[i]);
		else if (!strcmp(c[i].name, "verify"))
			bad = check_quantity_places(t, &c[i], MOB_QUSE_VERIFY);
		else if (!strcmp(c[i].name, "scan"))
			bad = check_quantity_places(t, &c[i], MOB_QUSE_SCAN);
		else if (!c[i].options)
			bad = check_usage_values(t, &c[i]);
		else if (!strcmp(c[i].name, "estimate")) {
			/* the estimator and its trace come first */
			snprintf(pl.line, sizeof pl.line, "estimate psd x.dat ");
			bad = check_place(t, &pl);
		} else if (!strcmp(c[i].name, "fit")) {
			/* the quantity and its direction come first */
			snprintf(pl.line, sizeof pl.line, "fit psd perp ");
			bad = check_place(t, &pl);
		} else {
			/* a quantity's options (and those of any command
			 * whose usage starts NAME DIR) come after its
			 * direction */
			size_t len = strlen(c[i].name);
			int dir = mob_quantity_find(c[i].name) ||
				  !strncmp(c[i].usage + len, " DIR", 4);

			snprintf(pl.line, sizeof pl.line, "%s %s", c[i].name,
				 dir ? "perp " : "");
			bad = check_place(t, &pl);
		}
		if (bad)
			return -1;
	}
	return mismatches_result();
}

/* The examples of the issue: a prefix, a list after a comma, and the
 * keys given already not offered again. */
static int case_tab_plot(term *t)
{
	static const char *const given[] = { "t", "sets", NULL };
	words want = { .n = 0 };
	mob_qspecs qs;

	if (completion_session(t))
		return -1;
	want_quantities(&want, MOB_QUSE_PLOT);
	for (int i = want.n - 1; i >= 0; i--)
		if (want.w[i][0] != 'm')
			memcpy(want.w[i], want.w[--want.n], sizeof want.w[0]);
	if (offers(t, "plot m", &want))
		return -1;
	want.n = 0;
	words_add(&want, "ref=bulk,wall");
	words_add(&want, "ref=bulk,wall:exact");
	if (offers(t, "plot msd perp ref=bulk,", &want))
		return -1;
	want.n = 0;
	mob_args_quantity_specs(mob_quantity_find("msd"), 0, &qs);
	want_keys(&want, qs.spec, given);
	want_keys(&want, mob_figures_plot_specs(), given);
	words_add(&want, "to");
	if (offers(t, "plot msd perp t=1us..1s sets=rbc ", &want))
		return -1;
	return mismatches_result();
}

/* Tab after data= completes a file name: a directory with its `/` and
 * no space, so the name goes on, then the file with a space. */
static int case_tab_file_value(term *t)
{
	char line[600];

	if (completion_session(t))
		return -1;
	snprintf(line, sizeof line, "plot msd perp data=%s/wor\t", tmpdir);
	send(t, line);
	send(t, "alp\t");
	if (expect(t, "ha.dat "))
		return -1;
	send(t, "\025#done\r");
	return expect_prompt(t, "rbc");
}

/* Tab after a quantity's at= completes a file name as after data=. */
static int case_tab_at_file(term *t)
{
	char line[600];

	if (completion_session(t))
		return -1;
	snprintf(line, sizeof line, "psd perp at=%s/wor\t", tmpdir);
	send(t, line);
	send(t, "alp\t");
	if (expect(t, "ha.dat "))
		return -1;
	send(t, "\025#done\r");
	return expect_prompt(t, "rbc");
}

/* After a y=COLUMN option, help lists the columns of each quantity a
 * figure draws or scans, "msd: t, msd, delta, ...", from the table. */
static int expect_columns(term *t)
{
	int nq;
	const mob_quantity_desc *q = mob_quantity_table(&nq);

	for (int i = 0; i < nq; i++) {
		char item[300];
		size_t used;

		if (!(q[i].uses & (MOB_QUSE_PLOT | MOB_QUSE_SCAN)))
			continue;
		used = (size_t)snprintf(item, sizeof item, "%s: ", q[i].name);
		for (const mob_column *col = q[i].cols; col->name; col++)
			used += (size_t)snprintf(item + used, sizeof item - used,
						 "%s%s", col == q[i].cols ? "" : ", ",
						 col->name);
		if (expect(t, item))
			return -1;
	}
	return 0;
}

/* `help CMD` lists each option of CMD's specs with its values, in the
 * order of the specs, for every command that has specs. */
static int case_help_options(term *t)
{
	int n;
	const mob_command *c = mob_command_table(&n);

	if (completion_session(t))
		return -1;
	for (int i = 0; i < n; i++) {
		char line[64], item[200], v[120];

		if (!c[i].options)
			continue;
		snprintf(line, sizeof line, "help %s\r", c[i].name);
		send(t, line);
		if (expect(t, "options:"))
			return -1;
		for (const mob_option_spec *o = c[i].options; o->key; o++) {
			mob_option_value_text(o, v, sizeof v);
			snprintf(item, sizeof item, "\n  %s%s%s ", o->key,
				 o->kind == MOB_OPT_BARE ? "" : "=", v);
			if (expect(t, item))
				return fail("help %s lists no '%s'", c[i].name,
					    item + 3);
			if (o->kind == MOB_OPT_COLUMN && expect_columns(t))
				return fail("help %s lists no columns for %s=",
					    c[i].name, o->key);
		}
		if (expect_prompt(t, "rbc"))
			return -1;
	}
	return 0;
}

/* ---- running ------------------------------------------------------------ */

typedef struct test_case {
	const char *name;
	int (*run)(term *t);
	int shared; /* runs in the shared session at the rbc prompt */
} test_case;

static const test_case cases[] = {
	{ "prompt shows the current set", case_prompt, 1 },
	{ "completes a command name", case_complete_command, 1 },
	{ "completes a direction, an option key and its value",
	  case_complete_option, 1 },
	{ "completes a unit and a parameter name", case_complete_unit, 1 },
	{ "completes a set name", case_complete_set, 1 },
	{ "completes a file name after source", case_complete_file, 1 },
	{ "completes a file name after >>", case_complete_append, 1 },
	{ "a table at the prompt comes in aligned columns, to a file in tsv",
	  case_table_columns, 1 },
	{ "Ctrl-C at the prompt clears the line", case_ctrl_c_prompt, 1 },
	{ "Ctrl-C cancels a computation within 2 s", case_ctrl_c_running, 1 },
	{ "Ctrl-C cancels bench within 2 s", case_ctrl_c_bench, 1 },
	{ "Ctrl-C stops gnuplot drawing, no file left", case_ctrl_c_gnuplot, 1 },
	{ "Ctrl-D exits with status 0", case_ctrl_d, 1 },
	{ "history written and recalled by the next session", case_history, 0 },
	{ "history stays bounded", case_history_bounded, 0 },
	{ "SIGTERM writes the history, exit 143", case_sigterm, 0 },
	{ "SIGKILL loses no history line", case_sigkill, 0 },
	{ "SIGHUP during a computation, exit 129", case_sighup_running, 0 },
	{ "a table of slow rows counts them while it runs",
	  case_progress_slow_rows, 0 },
	{ "-i: the prompt after a failing -c", case_stay_after_c, 0 },
	{ "-i: the prompt after a failing script", case_stay_after_script, 0 },
	{ "Tab on an empty line offers every command", case_tab_first_word, 0 },
	{ "Tab after each command offers its usage's first slot",
	  case_tab_second_word, 0 },
	{ "Tab after a quantity, scan, data and to", case_tab_quantity_words,
	  0 },
	{ "Tab offers every option key and listed value, from the specs",
	  case_tab_options, 0 },
	{ "Tab after plot: prefixes, lists, keys given", case_tab_plot, 0 },
	{ "Tab after data= completes a directory, then a file",
	  case_tab_file_value, 0 },
	{ "Tab after at= completes a file", case_tab_at_file, 0 },
	{ "help CMD lists every option with its values", case_help_options, 0 },
};

static void report(int i, const char *name, int bad)
{
	if (bad) {
		printf("FAIL %d - %s: %s\n", i + 1, name, why);
		failed++;
	} else {
		printf("ok %d - %s\n", i + 1, name);
		passed++;
	}
	fflush(stdout);
}

/* A fresh shared session at its first prompt (after a case broke it). */
static int restart(term *t)
{
	term_stop(t);
	return term_start(t, NULL) || expect_prompt(t, "rbc");
}

int main(int argc, char **argv)
{
	static term shared, own;
	int ncases = (int)(sizeof cases / sizeof cases[0]), fresh = 1;
	const char *tmp = getenv("TMPDIR");
	static char program[PATH_MAX];

	mobsh = argc > 1 ? argv[1] : getenv("MOBSH") ? getenv("MOBSH")
						      : "./mobsh";
	if (realpath(mobsh, program))
		mobsh = program; /* it runs in workdir */
	signal(SIGPIPE, SIG_IGN);
	snprintf(tmpdir, sizeof tmpdir, "%s/mobsh-pty.XXXXXX",
		 tmp && *tmp ? tmp : "/tmp");
	if (!mkdtemp(tmpdir) || make_workdir()) {
		perror(tmpdir);
		return 99;
	}
	if (term_start(&shared, NULL)) {
		printf("pty: skipped, no pseudo-terminal: %s\n", strerror(errno));
		return 77;
	}
	for (int i = 0; i < ncases; i++) {
		int bad;

		/* each shared case starts at the rbc prompt; case 1 checks
		 * the first one, a case that failed leaves a new session */
		if (cases[i].shared && !fresh && restart(&shared)) {
			report(i, cases[i].name, 1);
			continue;
		}
		bad = cases[i].run(cases[i].shared ? &shared : &own) != 0;
		fresh = !bad;
		if (!cases[i].shared)
			term_stop(&own);
		report(i, cases[i].name, bad);
	}
	term_stop(&shared);
	nftw(tmpdir, rm_entry, 16, FTW_DEPTH | FTW_PHYS);
	printf("pty: %d passed, %d failed\n", passed, failed);
	return failed ? 1 : 0;
}
