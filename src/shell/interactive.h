/* interactive.h - the terminal side of mobsh: a GNU Readline prompt that
 * shows the current set, tab completion driven by the command, quantity,
 * option-spec, parameter and set tables, Ctrl-C that cancels a computation (or clears the line at
 * the prompt), and history kept across sessions in
 * $XDG_STATE_HOME/mobsh/history (default ~/.local/state/mobsh/history). */
#ifndef MOB_INTERACTIVE_H
#define MOB_INTERACTIVE_H

#include <stddef.h>
#include "session.h"

/* Most lines kept in the history file. */
#define MOB_INTERACTIVE_HISTORY_MAX 1000

/* Reads and runs lines from the terminal until Ctrl-D, `quit` or `exit`,
 * then writes the history.  s->cancel must point at the flag the SIGINT
 * handler sets.  SIGTERM and SIGHUP write the history and end the process
 * with status 128 + the signal's number.  quiet leaves out the banner. */
void mob_interactive_run(mob_session *s, int quiet);

/* The history file's path into buf; -1 when neither XDG_STATE_HOME (an
 * absolute path) nor HOME is set, or buf is too small. */
int mob_interactive_history_path(char *buf, size_t size);

#endif
