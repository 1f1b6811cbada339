/* commands.h - the command table: name, handler, usage, one-line help,
 * options with defaults and an example.  `help` and the man page's
 * command section are generated from it, so they cannot drift apart. */
#ifndef MOB_COMMANDS_H
#define MOB_COMMANDS_H

#include <stdio.h>
#include "errors.h"
#include "lexer.h"
#include "options.h"
#include "session.h"


typedef struct mob_command {
	const char *name;
	int (*run)(mob_session *s, mob_command_line *cl, mob_error *e);
	const char *usage;
	const char *help;
	const mob_option_spec *options; /* NULL-key terminated, or NULL */
	const char *example;
	int writes_table;              /* accepts `> FILE` */
} mob_command;

const mob_command *mob_command_table(int *n);
const mob_command *mob_command_find(const char *name);

/* The man page's COMMANDS section (roff), generated from the table. */
void mob_commands_write_man(FILE *out);

#endif
