/* estimate_cmd.h - `estimate psd|msd TRAJ [options]`: reads a position
 * trace (datafile.c), hands it to the scene's estimators (estimate.h)
 * and writes their table. */
#ifndef MOB_ESTIMATE_CMD_H
#define MOB_ESTIMATE_CMD_H

#include "errors.h"
#include "lexer.h"
#include "options.h"
#include "session.h"

int mob_estimate_cmd(mob_session *s, mob_command_line *cl, mob_error *e);

/* The options of both estimators, for the command table (help, man). */
const mob_option_spec *mob_estimate_cmd_specs(void);

#endif
