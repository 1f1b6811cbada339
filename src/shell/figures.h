/* figures.h - the figure commands of the command table (figures.c). */
#ifndef MOB_FIGURES_H
#define MOB_FIGURES_H

#include "errors.h"
#include "lexer.h"
#include "options.h"
#include "session.h"

/* The options of plot and panel besides those of their quantity. */
const mob_option_spec *mob_figures_plot_specs(void);
/* Whether panel takes it too (size, dpi and backend belong to the scene
 * and to render). */
int mob_figures_panel_takes(const mob_option_spec *o);
/* Whether a panel of data alone (plot data FILE) takes it: not the
 * options that choose among a quantity's curves (sets=, ref=, y=...). */
int mob_figures_data_takes(const mob_option_spec *o);
/* Whether a quantity without a direction (coupling) takes it: not the
 * options that choose directions (dirs=). */
int mob_figures_dirless_takes(const mob_option_spec *o);

int mob_figures_plot(mob_session *s, mob_command_line *cl, mob_error *e);
int mob_figures_scene(mob_session *s, mob_command_line *cl, mob_error *e);
int mob_figures_panel(mob_session *s, mob_command_line *cl, mob_error *e);
int mob_figures_render(mob_session *s, mob_command_line *cl, mob_error *e);

/* Drops the scene being built (its data and how it was made): an empty
 * 1x1 scene, as in a new session. */
void mob_figures_clear(mob_session *s);

#endif
