/* sets.h - named parameter sets, the parameter table (name, dimension,
 * help) and the presets.  A change is made on a copy and committed only
 * when the whole command is valid, so a rejected command changes nothing. */
#ifndef MOB_SETS_H
#define MOB_SETS_H

#include "errors.h"
#include "params.h"
#include "units.h"

#define MOB_SET_NAME_MAX 32
#define MOB_MAX_SETS 64

typedef struct mob_set {
	char name[MOB_SET_NAME_MAX];
	mob_params p;
	double C;       /* ka/ks as the user gave it; NAN when ka was given */
	char preset[16];
	int warned;     /* validity warnings already printed */
} mob_set;

/* The parameters a user can set: the rows of the theory's parameter
 * table (params.h), and C = ka/ks, which a set keeps as given. */
typedef mob_param_desc mob_param_info;

#define MOB_SET_PARAMS (MOB_P_COUNT_ + 1)

/* Row i (0 <= i < MOB_SET_PARAMS) in the order `show` lists them; the
 * index of a row; a row by name (NULL). */
const mob_param_info *mob_param_at(int i);
int mob_param_index(const mob_param_info *pi);
const mob_param_info *mob_param_find(const char *name, size_t len);
int mob_param_is_C(const mob_param_info *pi);

/* Names of every parameter, "R z0 eta ...", for messages. */
const char *mob_param_names(void);

/* Presets for `new NAME from PRESET`. */
typedef struct mob_preset {
	const char *name;
	const char *source; /* where the values come from */
	void (*fill)(mob_set *s);
} mob_preset;

const mob_preset *mob_preset_find(const char *name);
const mob_preset *mob_preset_table(int *n);

void mob_set_init(mob_set *s, const char *name, const mob_preset *preset);

/* Assigns one parameter (value in SI) to s; C keeps ka = C ks. */
void mob_set_assign(mob_set *s, const mob_param_info *pi, double v);
double mob_set_value(const mob_set *s, const mob_param_info *pi);

/* Checks s; on failure fills e naming the value and the allowed range,
 * and *which with the parameter at fault. */
int mob_set_check(const mob_set *s, mob_error *e, const char **which);

/* What d allows, as words for a message about the value v: its rule, or
 * its working range with units when v lies outside it (written to buf). */
#define MOB_RULE_TEXT_MAX 320
const char *mob_set_rule_text(const mob_param_desc *d, double v, char *buf,
			      size_t n);

/* A set name: letters, digits, _ and -, starting with a letter. */
int mob_set_name_ok(const char *name);

#endif
