/* sets.h - named parameter sets, the parameter table (name, dimension,
 * help) and the presets.  A change is made on a copy and committed only
 * when the whole command is valid, so a rejected command changes nothing. */
#ifndef MOB_SETS_H
#define MOB_SETS_H

#include "errors.h"
#include "params.h"
#include "units.h"

#define MOB_SET_NAME_MAX 32
#define MOB_SET_LABEL_MAX 64
#define MOB_MAX_SETS 64

typedef struct mob_set {
	char name[MOB_SET_NAME_MAX];
	mob_params p;
	double C;       /* ka/ks as the user gave it; NAN when ka was given */
	char preset[16];
	int warned;     /* validity warnings already printed */
	char label[MOB_SET_LABEL_MAX]; /* legend text (markup); "": the name */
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

/* The keys of a set that hold text, not numbers (the theory never sees
 * them): label= is the set's legend entry.  Row i < MOB_SET_TEXTS; a row
 * by name (NULL); its text in s ("" when not given). */
typedef struct mob_set_text {
	const char *name;
	size_t offset;      /* of its char[size] field in mob_set */
	size_t size;
	const char *help;
} mob_set_text;

#define MOB_SET_TEXTS 1

const mob_set_text *mob_set_text_at(int i);
const mob_set_text *mob_set_text_find(const char *name, size_t len);
const char *mob_set_text_get(const mob_set *s, const mob_set_text *t);

/* Stores text (checked as label markup, see markup.h; "" restores the
 * default); -1 with e pointing at the value's len bytes at line offset
 * off when it is too long or not markup. */
int mob_set_text_put(mob_set *s, const mob_set_text *t, const char *text,
		     size_t off, size_t len, mob_error *e);

/* The set's legend entry as markup: its label, or its name shown as it
 * is written (a name's _ is no subscript). */
void mob_set_legend(const mob_set *s, char *buf, size_t n);

/* Every key a set takes, "R z0 eta ... K label", for messages. */
const char *mob_set_key_names(void);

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
