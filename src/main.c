/* main.c - mobsh: options, batch versus interactive, exit status. */
#include <getopt.h>
#include <locale.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <gsl/gsl_errno.h>
#include "config.h"
#include "commands.h"
#include "errors.h"
#include "interactive.h"
#include "session.h"

static volatile sig_atomic_t interrupted;
static volatile sig_atomic_t ending; /* SIGTERM or SIGHUP number */
static mob_session *volatile the_session;

static void on_sigint(int sig)
{
	(void)sig;
	interrupted = 1;
}

/* SIGTERM, SIGHUP in a script: stop the running computation (its `> FILE`
 * temporary is removed) and run no further command. */
static void on_end(int sig)
{
	ending = sig;
	interrupted = 1;
	if (the_session)
		the_session->quit = 1;
}

/* After SIGTERM/SIGHUP: die of the signal, as a shell expects. */
static void end_by_signal(mob_session *s, int sig)
{
	mob_session_free(s);
	fflush(stdout);
	signal(sig, SIG_DFL);
	raise(sig);
	exit(128 + sig);
}

static void usage(FILE *f)
{
	fprintf(f,
		"Usage: mobsh [OPTION]... [SCRIPT.mob]...\n"
		"Shell for the theory of a particle diffusing near an elastic membrane.\n"
		"\n"
		"  -c COMMANDS    run COMMANDS (';' separates them), then exit\n"
		"  -i             stay interactive after the scripts and -c (also\n"
		"                 when one failed)\n"
		"  -q             no banner\n"
		"  -k, --keep-going  go on after a failing command\n"
		"  -h, --help     show this help and exit\n"
		"  -V, --version  show the version and exit\n"
		"\n"
		"Standard input that is not a terminal is read as a script.\n"
		"Exit status: 0 success, 1 a command failed, 2 bad usage,\n"
		"3 a file could not be read or written, 4 a computation failed.\n"
		"See mobsh(1) and `help` inside the shell.\n");
}

static int exit_status(const mob_session *s)
{
	return mob_error_exit_status(s->worst);
}

/* Runs the scripts, then the -c commands; the first that fails ends the
 * run unless --keep-going (s->worst tells). */
static void run_batch(mob_session *s, char **scripts, int nscripts,
		     const char *commands)
{
	for (int i = 0; i < nscripts && !s->quit; i++) {
		mob_error e = { 0 };

		if (mob_session_run_file(s, scripts[i], &e)) {
			if (e.kind != MOB_ERR_NONE) {
				fprintf(stderr, "mobsh: %s\n", e.msg);
				s->worst = e.kind;
			}
			if (!s->keep_going)
				return;
		}
	}
	if (commands) {
		s->file = "-c";
		s->line = 1;
		mob_session_run_line(s, commands);
	}
}

/* -i: the prompt after the scripts and -c, also when one of them failed
 * (so the state they left can be looked at); their failure stays in the
 * exit status, which typed errors do not change. */
static void stay_interactive(mob_session *s, int quiet)
{
	mob_errkind worst = s->worst;

	mob_interactive_run(s, quiet);
	s->worst = worst;
}

int main(int argc, char **argv)
{
	static const struct option longopts[] = {
		{ "help", no_argument, NULL, 'h' },
		{ "version", no_argument, NULL, 'V' },
		{ "keep-going", no_argument, NULL, 'k' },
		{ "commands-man", no_argument, NULL, 'M' },
		{ NULL, 0, NULL, 0 }
	};
	const char *commands = NULL;
	int opt, stay = 0, quiet = 0, status;
	mob_session s;
	struct sigaction sa;

	setlocale(LC_ALL, "");
	setlocale(LC_NUMERIC, "C"); /* tables always use '.' */
	gsl_set_error_handler_off();
	mob_session_init(&s);
	while ((opt = getopt_long(argc, argv, "c:iqkhV", longopts, NULL)) != -1) {
		switch (opt) {
		case 'c': commands = optarg; break;
		case 'i': stay = 1; break;
		case 'q': quiet = 1; break;
		case 'k': s.keep_going = 1; break;
		case 'M': /* for scripts/gen-man: the man page's command list */
			mob_commands_write_man(stdout);
			return MOB_EXIT_OK;
		case 'h': usage(stdout); return MOB_EXIT_OK;
		case 'V':
			printf("mobsh (mobsh) %s\n"
			       "Written by the mobsh developers.\n",
			       PACKAGE_VERSION);
			return MOB_EXIT_OK;
		default:
			usage(stderr);
			return MOB_EXIT_USAGE;
		}
	}
	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on_sigint;
	sigaction(SIGINT, &sa, NULL);
	the_session = &s;
	sa.sa_handler = on_end;
	sigaction(SIGTERM, &sa, NULL);
	sigaction(SIGHUP, &sa, NULL);
	/* Past a file size limit (ulimit -f) a write then fails with EFBIG
	 * and is reported like a full disk, instead of killing mobsh with
	 * its temporary files left behind. */
	signal(SIGXFSZ, SIG_IGN);
	s.cancel = &interrupted;
	if (optind == argc && !commands) {
		if (isatty(STDIN_FILENO))
			mob_interactive_run(&s, quiet);
		else
			mob_session_run_stream(&s, stdin, "-");
	} else {
		run_batch(&s, argv + optind, argc - optind, commands);
		if (stay && !s.quit)
			stay_interactive(&s, quiet);
	}
	if (ending)
		end_by_signal(&s, ending);
	status = exit_status(&s);
	mob_session_free(&s);
	if (fflush(stdout) != 0 && status == 0)
		status = MOB_EXIT_IO;
	return status;
}
