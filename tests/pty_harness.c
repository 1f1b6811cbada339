/* pty_harness.c - runs mobsh in a pseudo-terminal and checks the terminal
 * experience: prompt, tab completion, history across sessions, Ctrl-C,
 * Ctrl-D, SIGTERM and SIGHUP.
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
static char why[512];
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

/* Starts mobsh -q on a new pty with a clean, known environment: a dumb
 * terminal (no escape sequences to parse), no ~/.inputrc, the given state
 * directory (NULL: unset, so HOME is used). */
/* In the child: the gnuplot on PATH is tests/scripts/fakes/gnuplot in its
 * "slow" mode (it never ends; its sleeping child's pid goes to
 * TMPDIR/gnuplot.pid).  No other case draws with gnuplot. */
static void gnuplot_never_ends(void)
{
	const char *src = getenv("srcdir"), *path = getenv("PATH");
	char buf[4096], pidfile[300];

	snprintf(buf, sizeof buf, "%s/tests/scripts/fakes:%s",
		 src && *src ? src : ".", path ? path : "/usr/bin:/bin");
	setenv("PATH", buf, 1);
	setenv("FAKE_GNUPLOT", "slow", 1);
	snprintf(pidfile, sizeof pidfile, "%s/gnuplot.pid", tmpdir);
	setenv("FAKE_GNUPLOT_PIDFILE", pidfile, 1);
}

/* Starts mobsh -q with the extra arguments args (NULL-terminated, or
 * NULL for none) in a fresh pseudo-terminal. */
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
		setenv("INPUTRC", "/dev/null", 1);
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
	{ "-i: the prompt after a failing -c", case_stay_after_c, 0 },
	{ "-i: the prompt after a failing script", case_stay_after_script, 0 },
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

	mobsh = argc > 1 ? argv[1] : getenv("MOBSH") ? getenv("MOBSH")
						      : "./mobsh";
	signal(SIGPIPE, SIG_IGN);
	snprintf(tmpdir, sizeof tmpdir, "%s/mobsh-pty.XXXXXX",
		 tmp && *tmp ? tmp : "/tmp");
	if (!mkdtemp(tmpdir)) {
		perror("mkdtemp");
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
