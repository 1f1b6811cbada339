/* state.h - the session as a script: `save` writes it, `record` starts
 * with it.  Replaying the script through `source` rebuilds the same sets,
 * current set and settings, so save -> source -> save gives the same file. */
#ifndef MOB_STATE_H
#define MOB_STATE_H

#include <stdio.h>
#include "session.h"

/* Writes the whole state (a `reset` first, then every set with every
 * parameter in the shortest text that parses back to the same double). */
int mob_state_write(mob_session *s, FILE *out);

/* Back to the state of a new session: the set rbc, default settings. */
void mob_state_reset(mob_session *s);

#endif
