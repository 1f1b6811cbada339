/* state.h - the session as a script: `save` writes it, `record` starts
 * with it.  Replaying the script through `source` rebuilds the same sets,
 * current set, settings (precision, time, output) and the scene being
 * built, so save -> source -> save gives the same file. */
#ifndef MOB_STATE_H
#define MOB_STATE_H

#include <stdio.h>
#include "lexer.h"
#include "session.h"

/* Writes the whole state (a `reset` first, the settings, then every set
 * with every parameter in the shortest text that parses back to the same
 * double, then the scene). */
int mob_state_write(mob_session *s, FILE *out);

/* Back to the state of a new session: the set rbc, default settings, no
 * scene.  Where tables go is left as it is (a saved script says it). */
void mob_state_reset(mob_session *s);

/* The words of a command as one line that the lexer reads back as the
 * same words (quoted where needed); malloc'd, NULL when out of memory. */
char *mob_state_command_text(const mob_word *w, int n);

#endif
