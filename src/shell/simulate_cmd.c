/* simulate_cmd.c - `simulate DIR [trap] [dt=..] [n=..] [seed=..]
 * [model=..]`: option words into the simulator's settings, its statuses
 * into messages that name the value, the path written as every table
 * (formats, units line, > FILE).  No numerics here. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "args.h"
#include "simulate.h"
#include "simulate_cmd.h"
#include "table.h"

#define SEED_MAX 4294967295L
/* a path whose covariance is off by more than this (relative to its
 * variance) gets a warning: far below the statistical error of any
 * estimate from it, but said */
#define SIM_WARN_RELERR 1e-3

enum { S_TRAP, S_DT, S_N, S_SEED, S_MODEL };

static const char *const model_names[] = { "steady", "unsteady", NULL };

static const mob_option_spec specs[] = {
	{ "trap", MOB_OPT_BARE, NULL, MOB_DIM_NONE, "",
	  "the bead in the set's trap K: stationary positions with the covariance of the psd (its spectrum aliased at dt, by FFT); without it the free particle: stationary increments with the covariance of the msd, x starts at 0", S_TRAP },
	{ "dt", MOB_OPT_NUMBER, NULL, MOB_DIM_TIME, "10us",
	  "sampling interval", S_DT },
	{ "n", MOB_OPT_COUNT, NULL, MOB_DIM_NONE, "10000",
	  "number of samples (2 .. 1e8)", S_N },
	{ "seed", MOB_OPT_COUNT, NULL, MOB_DIM_NONE, "1",
	  "of the generator (1 .. 4294967295): GSL's mt19937 with gsl_ran_gaussian_ziggurat, the same path on every machine", S_SEED },
	{ "model", MOB_OPT_CHOICE, model_names, MOB_DIM_NONE, "steady",
	  "unsteady: with fluid inertia (the msd by the FDT integral, ~0.1 s an evaluation: ~700 of them for a free path of 1e6 samples, fewer for shorter ones)", S_MODEL },
	{ NULL, 0, NULL, 0, NULL, NULL, 0 }
};

const mob_option_spec *mob_simulate_cmd_specs(void)
{
	return specs;
}

/* What the words say, and the words to put a caret on. */
typedef struct sim_args {
	mob_sim_opts o;
	const mob_word *dir_w, *trap_w, *n_w, *dt_w;
} sim_args;

static int parse_count(const mob_word *w, long lo, long max, long *v,
		       mob_error *e)
{
	if (mob_units_parse_count(w->value, strlen(w->value), w->text, max, v,
				  NULL) || *v < lo)
		return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
				    strlen(w->value),
				    "%.*s = %s must be a whole number from %ld to %ld",
				    (int)mob_args_key_len(w), w->text, w->value,
				    lo, max);
	return 0;
}

static int parse_dt(mob_session *s, const mob_word *w, double *dt,
		    mob_error *e)
{
	if (mob_args_parse_number(s, w, w->value, strlen(w->value), 0,
				  MOB_DIM_TIME, 0, dt, e))
		return -1;
	if (!(*dt > 0) || !isfinite(*dt))
		return mob_error_at(e, MOB_ERR_COMMAND, w->value_off,
				    strlen(w->value),
				    "dt = %s must be positive and finite (the sampling interval)",
				    w->value);
	return 0;
}

/* One option word into a. */
static int parse_option(mob_session *s, const mob_word *w, sim_args *a,
			mob_error *e)
{
	const mob_option_spec *o = mob_option_of_word(specs, w, e);
	char allowed[160];
	long v;
	int choice;

	if (!o)
		return -1;
	switch (o->id) {
	case S_TRAP:
		a->o.trap = 1;
		a->trap_w = w;
		return 0;
	case S_DT:
		a->dt_w = w;
		return parse_dt(s, w, &a->o.dt, e);
	case S_N:
		a->n_w = w;
		if (parse_count(w, 2, MOB_SIM_MAX_N, &v, e))
			return -1;
		a->o.n = (size_t)v;
		return 0;
	case S_SEED:
		if (parse_count(w, 1, SEED_MAX, &v, e))
			return -1;
		a->o.seed = (unsigned long)v;
		return 0;
	case S_MODEL:
		mob_option_choices_text(o, ", ", allowed, sizeof allowed);
		if (mob_args_parse_choice(w, o->choices, &choice, allowed, e))
			return -1;
		a->o.model = choice ? MOB_UNSTEADY : MOB_STEADY;
		return 0;
	}
	return 0;
}

/* The simulator's failure as a message. */
static int report(mob_session *s, const sim_args *a, int status,
		  const mob_sim_info *info, mob_error *e)
{
	const mob_set *set = mob_session_set(s);

	switch (status) {
	case MOB_SIM_ENEGEIG:
		return mob_error_set(e, MOB_ERR_NUMERIC,
				     "simulate: the circulant embedding of the covariance has a negative eigenvalue %.6g m^2 (the smallest; the largest is %.6g m^2, rounding and the covariance's error allow down to -%.3g m^2): it is not a covariance at n = %zu, dt = %g s",
				     info->min_eig, info->max_eig, info->eig_tol,
				     a->o.n, a->o.dt);
	case MOB_SIM_ETHEORY:
		return mob_error_set(e, MOB_ERR_NUMERIC,
				     "simulate: the theory of set %s failed at %s = %g %s (%s)",
				     set->name, a->o.trap ? "omega" : "t",
				     info->fail_x, a->o.trap ? "rad/s" : "s",
				     gsl_strerror(info->theory_status));
	case MOB_SIM_ECANCEL:
		return mob_error_set(e, MOB_ERR_COMMAND, "interrupted");
	case MOB_SIM_EDOM:
		return mob_error_set(e, MOB_ERR_COMMAND,
				     "simulate: n = %zu, dt = %g s or the seed is out of range",
				     a->o.n, a->o.dt);
	default:
		return mob_error_set(e, MOB_ERR_NUMERIC,
				     "simulate: out of memory for a path of %zu samples (circulant of %zu)",
				     a->o.n, info->N);
	}
}

static int write_path(mob_session *s, const double *x, size_t n, double dt,
		      mob_error *e)
{
	static const char *names[] = { "t", "x" };
	static const char *units[] = { "s", "m" };
	mob_table t;

	mob_table_begin(&t, s->out, s->table_format, s->precision, names,
			units, 2, s->tables++ == 0);
	for (size_t k = 0; k < n; k++) {
		double row[2] = { (double)k * dt, x[k] };

		if (mob_table_row(&t, row, 2))
			break;
	}
	if (ferror(s->out) || fflush(s->out))
		return mob_error_set(e, MOB_ERR_IO, "cannot write the table");
	return 0;
}

/* A trapped path whose covariance is not the theory's to SIM_WARN_RELERR
 * (the membrane's long-time tail wrapping around the circulant). */
static void warn_inexact(mob_session *s, const mob_sim_info *info)
{
	double rel = info->wrap_relerr + info->spec_relerr;

	if (rel > SIM_WARN_RELERR)
		fprintf(s->msg,
			"warning: simulate trap: the path's covariance is the theory's to ~%.2g of kT/K only (the slow tail of C(t) wraps around a period of %zu samples; a longer n makes it smaller)\n",
			rel, info->N);
}

int mob_simulate_cmd(mob_session *s, mob_command_line *cl, mob_error *e)
{
	sim_args a = { { MOB_PERP, 0, 1e-5, 10000, 1, MOB_STEADY,
			 MOB_BEND_EXACT }, NULL, NULL, NULL, NULL };
	mob_set *set = mob_session_set(s);
	mob_sim_info info;
	double *x;
	int status;

	if (cl->n < 2 || cl->w[1].value)
		return mob_error_at(e, MOB_ERR_COMMAND, cl->w[cl->n < 2 ? 0 : 1].off,
				    cl->w[cl->n < 2 ? 0 : 1].len,
				    "simulate needs a direction (par, perp)");
	if (mob_args_parse_dir(&cl->w[1], &a.o.dir, e))
		return -1;
	for (int i = 2; i < cl->n; i++)
		if (parse_option(s, &cl->w[i], &a, e))
			return -1;
	if (a.o.trap && !(set->p.K > 0))
		return mob_error_at(e, MOB_ERR_COMMAND, a.trap_w->off,
				    a.trap_w->len,
				    "trap needs a trap stiffness K > 0 (set %s has K = 0 N/m; set K=..)",
				    set->name);
	mob_session_warn_once(s, set);
	x = malloc(a.o.n * sizeof *x);
	if (!x)
		return report(s, &a, MOB_SIM_ENOMEM, &(mob_sim_info){ 0 }, e);
	status = mob_simulate(&set->p, &a.o, x, &info, s->cancel);
	if (status) {
		free(x);
		return report(s, &a, status, &info, e);
	}
	if (a.o.trap)
		warn_inexact(s, &info);
	status = write_path(s, x, a.o.n, a.o.dt, e);
	free(x);
	return status;
}
