/* fuzz_session.c - libFuzzer harness: arbitrary bytes, split into lines,
 * run by a fresh session through mob_session_run_line, as a script run
 * with keep_going would.  Tables and messages go to /dev/null; the
 * process works in a fresh directory under $TMPDIR, so files that a script
 * names (output, > FILE, render ... to FILE, record, save) stay inside
 * it, and PATH points there too, so no gnuplot is run.  Each input gets
 * MOB_FUZZ_CPU_SECONDS of CPU time, after which its commands are
 * cancelled as Ctrl-C would (s->cancel): a table of 10^7 points is a
 * legitimate request, not a hang.
 *
 * Built by ./configure --enable-fuzzing (tests/fuzz/fuzz_session), which
 * scripts/fuzz does in build-fuzz/, and run by scripts/fuzz. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <signal.h>
#include <sys/time.h>
#include <unistd.h>
#include "session.h"

#define MOB_FUZZ_CPU_SECONDS 2

static FILE *devnull;
static volatile sig_atomic_t cancel;

static void on_prof(int sig)
{
	(void)sig;
	cancel = 1;
}

static void budget(int seconds)
{
	struct itimerval t = { { 0, 0 }, { seconds, 0 } };

	setitimer(ITIMER_PROF, &t, NULL);
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
	const char *dir = getenv("TMPDIR");
	char tmpl[4096];

	(void)argc;
	(void)argv;
	snprintf(tmpl, sizeof tmpl, "%s/mobsh-fuzz.XXXXXX", dir ? dir : "/tmp");
	if (!mkdtemp(tmpl) || chdir(tmpl) != 0) {
		perror("mobsh fuzz: temporary directory");
		exit(1);
	}
	setenv("PATH", tmpl, 1);
	devnull = fopen("/dev/null", "w");
	if (!devnull) {
		perror("/dev/null");
		exit(1);
	}
	signal(SIGPROF, on_prof);
	/* `output -` returns tables to stdout itself */
	dup2(fileno(devnull), STDOUT_FILENO);
	return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	mob_session s;
	char *buf = malloc(size + 1);
	size_t i = 0;

	if (!buf)
		return 0;
	memcpy(buf, data, size);
	buf[size] = '\0';
	mob_session_init(&s);
	s.out = devnull;
	s.msg = devnull;
	s.file = "fuzz";
	s.keep_going = 1;
	s.cancel = &cancel;
	cancel = 0;
	budget(MOB_FUZZ_CPU_SECONDS);
	while (i < size && !s.quit) {
		char *line = buf + i, *nl = memchr(line, '\n', size - i);
		size_t n = nl ? (size_t)(nl - line) : size - i;

		line[n] = '\0';
		i += n + 1;
		s.line++;
		/* the stream reader refuses a line holding NUL; so do we */
		if (strlen(line) != n)
			continue;
		if (n && line[n - 1] == '\r')
			line[n - 1] = '\0';
		mob_session_run_line(&s, line);
	}
	budget(0);
	mob_session_free(&s);
	free(buf);
	return 0;
}
