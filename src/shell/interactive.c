/* interactive.c - the terminal experience: prompt, line editing, tab
 * completion, Ctrl-C, history.
 *
 * Readline runs in its callback mode so that this module, not readline,
 * owns the signals: handlers only set flags and wake the prompt through a
 * pipe, and the prompt loop acts on them (clears the line on Ctrl-C,
 * writes the history on SIGTERM).  While a command runs, readline's
 * handler is removed, so the terminal is in its normal mode, and Ctrl-C
 * sets s->cancel, which the evaluator polls between rows. */
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/select.h>
#include <sys/stat.h>
#include <unistd.h>
#include <readline/history.h>
#include <readline/readline.h>
#include "config.h"
#include "args.h"
#include "commands.h"
#include "figures.h"
#include "interactive.h"
#include "quantity.h"
#include "sets.h"
#include "units.h"

/* ---- state shared with readline's callbacks ---------------------------- */

/* Readline's callbacks take no user pointer, so the session they complete
 * against and the line they deliver live here. */
static mob_session *the_session;
static char *got_line;
static int got_done;
static int installed;

static volatile sig_atomic_t ending;  /* SIGTERM or SIGHUP number */
static volatile sig_atomic_t resized; /* SIGWINCH */
static volatile sig_atomic_t stopped; /* SIGTSTP (Ctrl-Z) at the prompt */

/* ---- history ------------------------------------------------------------ */

int mob_interactive_history_path(char *buf, size_t size)
{
	const char *xdg = getenv("XDG_STATE_HOME"), *home = getenv("HOME");
	int n;

	/* the XDG spec says a relative XDG_STATE_HOME is to be ignored */
	if (xdg && xdg[0] == '/')
		n = snprintf(buf, size, "%s/mobsh/history", xdg);
	else if (home && home[0])
		n = snprintf(buf, size, "%s/.local/state/mobsh/history", home);
	else
		return -1;
	return n > 0 && (size_t)n < size ? 0 : -1;
}

/* mkdir -p of the directory part of path, private (0700) as XDG asks. */
static int make_parent_dirs(const char *path)
{
	char dir[PATH_MAX];
	size_t len = strlen(path);

	if (len >= sizeof dir)
		return -1;
	memcpy(dir, path, len + 1);
	for (char *p = dir + 1; *p; p++) {
		if (*p != '/')
			continue;
		*p = '\0';
		if (mkdir(dir, 0700) && errno != EEXIST)
			return -1;
		*p = '/';
	}
	return 0;
}

static void history_load(void)
{
	char path[PATH_MAX];

	stifle_history(MOB_INTERACTIVE_HISTORY_MAX);
	if (mob_interactive_history_path(path, sizeof path) == 0)
		read_history(path); /* a missing file is a first session */
}

/* Writes every entry to f; -1 on a write error. */
static int history_write_lines(FILE *f)
{
	HIST_ENTRY **list = history_list();

	for (int i = 0; list && list[i]; i++)
		if (fputs(list[i]->line, f) == EOF || putc('\n', f) == EOF)
			return -1;
	return fflush(f) == EOF || fsync(fileno(f)) ? -1 : 0;
}

/* Writes the history to a temporary beside the file and renames it over,
 * so a crash or a full disk while writing never loses the old history.
 * Messages go to msg; a session without a usable HOME just has none. */
static void history_save(FILE *msg)
{
	char path[PATH_MAX], tmp[PATH_MAX + 16];
	FILE *f;
	int fd;

	if (mob_interactive_history_path(path, sizeof path))
		return;
	if (make_parent_dirs(path))
		goto fail;
	snprintf(tmp, sizeof tmp, "%s.XXXXXX", path);
	fd = mkstemp(tmp); /* mode 0600: history is private */
	if (fd < 0)
		goto fail;
	f = fdopen(fd, "w");
	if (!f) {
		close(fd);
		unlink(tmp);
		goto fail;
	}
	/* `|`, not `||`: the file is closed even when a write failed */
	if (history_write_lines(f) | fclose(f) || rename(tmp, path)) {
		unlink(tmp);
		goto fail;
	}
	return;
fail:
	fprintf(msg, "mobsh: cannot write the history %s: %s\n", path,
		strerror(errno));
}

/* Appends one line to the history file as soon as it is entered, so
 * that a crash or SIGKILL loses nothing typed; history_save rewrites (and
 * bounds) the file at the end.  Errors are left to history_save. */
static void history_append(const char *line)
{
	char path[PATH_MAX];
	FILE *f;
	int fd;

	if (mob_interactive_history_path(path, sizeof path) ||
	    make_parent_dirs(path))
		return;
	fd = open(path, O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0600);
	if (fd < 0)
		return;
	f = fdopen(fd, "a");
	if (!f) {
		close(fd);
		return;
	}
	fprintf(f, "%s\n", line);
	fclose(f);
}

/* Only non-empty lines, and not the same line twice in a row. */
static void history_add(const char *line)
{
	HIST_ENTRY *last;

	if (!line[strspn(line, " \t")])
		return;
	last = history_length > 0 ? history_get(history_base +
						history_length - 1) : NULL;
	if (last && !strcmp(last->line, line))
		return;
	add_history(line);
	history_append(line);
}

/* ---- completion: candidates --------------------------------------------- */

#define MAX_CANDS 512

static struct {
	char *v[MAX_CANDS];
	int n;
	int files;          /* also offer file names */
	int file_from;      /* ... of the text from here on (data=FILE) */
	const char *prefix; /* the text being completed */
} cands;

static void cands_clear(const char *prefix)
{
	for (int i = 0; i < cands.n; i++)
		free(cands.v[i]);
	cands.n = 0;
	cands.files = 0;
	cands.file_from = 0;
	cands.prefix = prefix;
}

/* Adds a candidate if it extends the text being completed (and is new). */
static void cand_add(const char *fmt, ...)
{
	char buf[256];
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(buf, sizeof buf, fmt, ap);
	va_end(ap);
	if (strncmp(buf, cands.prefix, strlen(cands.prefix)) ||
	    cands.n == MAX_CANDS)
		return;
	for (int i = 0; i < cands.n; i++)
		if (!strcmp(cands.v[i], buf))
			return;
	cands.v[cands.n] = strdup(buf);
	if (cands.v[cands.n])
		cands.n++;
}

/* A file name completed after key= (data=FILE): key= before it, and
 * `/` after a directory, as readline adds it only to whole words. */
static char *file_value(const char *text, char *name)
{
	struct stat st;
	size_t k = (size_t)cands.file_from, n = strlen(name);
	char *m = malloc(k + n + 2);

	if (m) {
		int dir = stat(name, &st) == 0 && S_ISDIR(st.st_mode);

		memcpy(m, text, k);
		memcpy(m + k, name, n);
		strcpy(m + k + n, dir ? "/" : "");
	}
	free(name);
	return m;
}

/* Readline's generator: our candidates, then file names if wanted. */
static char *generator(const char *text, int state)
{
	static int i, file_state;
	char *name;

	if (!state)
		i = file_state = 0;
	if (i < cands.n)
		return strdup(cands.v[i++]);
	if (!cands.files)
		return NULL;
	name = rl_filename_completion_function(text + cands.file_from,
					       file_state++);
	return name && cands.file_from ? file_value(text, name) : name;
}

static void add_commands(void)
{
	int n;
	const mob_command *c = mob_command_table(&n);

	for (int i = 0; i < n; i++)
		cand_add("%s", c[i].name);
}

static void add_sets(const char *before, const char *after)
{
	mob_session *s = the_session;

	for (int i = 0; s && i < s->nsets; i++)
		cand_add("%s%s%s", before, s->sets[i].name, after);
}

static void add_presets(void)
{
	int n;
	const mob_preset *p = mob_preset_table(&n);

	for (int i = 0; i < n; i++)
		cand_add("%s", p[i].name);
}

/* Parameter names as `before` NAME `=`, for set, new and scan. */
static void add_params(const char *before)
{
	for (int i = 0; i < MOB_SET_PARAMS; i++)
		cand_add("%s%s=", before, mob_param_at(i)->name);
}

/* Every key of a set (parameters and texts: label=), for set and new. */
static void add_set_keys(const char *before)
{
	add_params(before);
	for (int i = 0; i < MOB_SET_TEXTS; i++)
		cand_add("%s%s=", before, mob_set_text_at(i)->name);
}

/* ---- completion: units ---------------------------------------------------- */

/* Units worth offering; each is offered only where units.c accepts it for
 * the key's dimension, so this list cannot offer what the parser refuses
 * (units.c keeps its own table private). */
static const char *const unit_names[] = {
	"nm", "um", "mm", "m", "R", "mPa.s", "Pa.s", "cP", "kg/m^3",
	"g/cm^3", "K", "uN/m", "mN/m", "nN/m", "N/m", "pN/nm", "pN/um",
	"kT", "J", "zJ", "aJ", "pN.nm", "Hz", "kHz", "MHz", "GHz", "rad/s",
	"krad/s", "Mrad/s", "ps", "ns", "us", "ms", "s",
};

static int unit_fits(const char *unit, mob_dim dim)
{
	char text[32];
	double v;
	mob_units_spec spec = { dim, NULL, 0, 300, 1e-7 };

	snprintf(text, sizeof text, "1%s", unit);
	return mob_units_parse(text, strlen(text), &spec, &v, NULL) == 0;
}

/* The dimension of a key's value.  Parameters come from the parameter
 * table; the axis keys f, omega and t from commands.c's axis tables,
 * which are private, hence repeated here. */
static int key_dim(const char *key, size_t len, mob_dim *dim)
{
	static const struct { const char *key; mob_dim dim; } axes[] = {
		{ "f", MOB_DIM_FREQUENCY }, { "omega", MOB_DIM_ANGFREQ },
		{ "t", MOB_DIM_TIME },
	};
	const mob_param_info *p = mob_param_find(key, len);

	if (p) {
		*dim = p->dim;
		return 0;
	}
	for (size_t i = 0; i < sizeof axes / sizeof axes[0]; i++) {
		if (strlen(axes[i].key) == len && !strncmp(axes[i].key, key, len)) {
			*dim = axes[i].dim;
			return 0;
		}
	}
	return -1;
}

/* Length of the number at the start of v (`1`, `-2.5`, `1e-9`); 0 if none. */
static size_t number_len(const char *v)
{
	size_t i = 0, digits = 0;

	if (v[i] == '+' || v[i] == '-')
		i++;
	for (; (v[i] >= '0' && v[i] <= '9') || v[i] == '.'; i++)
		digits += v[i] != '.';
	if (!digits || v[i - 1] == '.')
		return 0; /* `1.` may be the start of a range `1..` */
	if (v[i] == 'e' || v[i] == 'E') {
		size_t j = i + 1;

		if (v[j] == '+' || v[j] == '-')
			j++;
		if (v[j] < '0' || v[j] > '9')
			return 0; /* still typing the exponent */
		while (v[j] >= '0' && v[j] <= '9')
			j++;
		i = j;
	}
	return i;
}

/* Units after the number in the last part of a value (after `..`). */
static void add_units(const char *text, const char *key, size_t keylen)
{
	const char *value = strchr(text, '=') + 1, *part = value, *d;
	mob_dim dim;
	size_t num;

	while ((d = strstr(part, "..")))
		part = d + 2;
	num = number_len(part);
	if (!num || key_dim(key, keylen, &dim) || dim == MOB_DIM_NONE)
		return;
	for (size_t i = 0; i < sizeof unit_names / sizeof unit_names[0]; i++)
		if (unit_fits(unit_names[i], dim))
			cand_add("%.*s%s", (int)(part + num - text), text,
				 unit_names[i]);
}

/* ---- completion: the words before the cursor ------------------------------ */

#define MAX_CWORDS 64

typedef struct context {
	char buf[1024];
	char *w[MAX_CWORDS]; /* words of this command before the cursor */
	int n;
	int comment;         /* the cursor is in a comment */
	int after_redirect;  /* the word follows `>` or `>>` */
} context;

/* Splits line[0..end) into the words of the command the cursor is in. */
static void context_read(context *c, const char *line, int end)
{
	int start = 0, quoted = 0, i;
	size_t len;

	memset(c, 0, sizeof *c);
	for (i = 0; i < end; i++) {
		if (line[i] == '"')
			quoted = !quoted;
		else if (!quoted && line[i] == ';')
			start = i + 1;
		else if (!quoted && line[i] == '#')
			c->comment = 1;
	}
	for (i = end - 1; i >= start && (line[i] == ' ' || line[i] == '\t'); i--)
		;
	c->after_redirect = i >= start && line[i] == '>';
	len = (size_t)(end - start) < sizeof c->buf - 1 ?
	      (size_t)(end - start) : sizeof c->buf - 1;
	memcpy(c->buf, line + start, len);
	for (char *p = strtok(c->buf, " \t\""); p && c->n < MAX_CWORDS;
	     p = strtok(NULL, " \t\""))
		c->w[c->n++] = p;
}

static int word_is_option(const char *w)
{
	return strchr(w, '=') != NULL;
}

/* ---- completion: options, from the option specs ------------------------- */

/* The `]` that closes the `[` at p (`[size=WxH[in]]`: the last), or NULL. */
static const char *closing_bracket(const char *p)
{
	int depth = 0;

	for (; *p; p++) {
		depth += *p == '[';
		if (*p == ']' && --depth == 0)
			return p;
	}
	return NULL;
}

#define MAX_SPECS 64
#define MAX_USAGE_SPECS 8
#define MAX_USAGE_CHOICES 8

/* The options that apply where the cursor is: a command's own specs, or
 * for a quantity (and plot, panel, verify, scan of one) those built from
 * its row of the quantity table, with the figure options after them; for
 * a command without specs, those its usage line shows. */
typedef struct spec_list {
	mob_option_spec spec[MAX_SPECS]; /* NULL-key terminated */
	int n;
	mob_qspecs qs;
	int nusage;                      /* specs read from the usage line */
	char text[MAX_USAGE_SPECS][64];
	const char *choice[MAX_USAGE_SPECS][MAX_USAGE_CHOICES + 1];
} spec_list;

static void specs_append_one(spec_list *l, const mob_option_spec *o)
{
	if (l->n < MAX_SPECS - 1)
		l->spec[l->n++] = *o;
	l->spec[l->n].key = NULL;
}

static void specs_append(spec_list *l, const mob_option_spec *o)
{
	for (; o && o->key && l->n < MAX_SPECS - 1; o++)
		l->spec[l->n++] = *o;
	l->spec[l->n].key = NULL;
}

/* Whether a usage item's value lists its choices, `cairo|gnuplot` (a
 * placeholder such as `R` or `WxH[in]` has capitals). */
static int usage_value_is_choices(const char *v)
{
	return *v && !v[strspn(v, "abcdefghijklmnopqrstuvwxyz0123456789|")];
}

/* One usage item `key=VALUE` (text, changed in place) as a spec. */
static void spec_from_item(spec_list *l, char *text)
{
	mob_option_spec *o = &l->spec[l->n++];
	const char **choice = l->choice[l->nusage++];
	char *value = strchr(text, '='), *save;
	int n = 0;

	*value++ = '\0';
	memset(o, 0, sizeof *o);
	o->key = text;
	o->kind = MOB_OPT_TEXT;
	o->def = o->doc = "";
	if (!usage_value_is_choices(value))
		return;
	for (char *a = strtok_r(value, "|", &save); a && n < MAX_USAGE_CHOICES;
	     a = strtok_r(NULL, "|", &save))
		choice[n++] = a;
	choice[n] = NULL;
	o->kind = MOB_OPT_CHOICE;
	o->choices = choice;
}

/* For a command without option specs (scene, render): the bracketed
 * `[key=VALUE]` items of its usage line, `key=a|b` a choice. */
static void specs_from_usage(spec_list *l, const char *usage)
{
	for (const char *p = strchr(usage, '['); p; p = strchr(p + 1, '[')) {
		const char *end = closing_bracket(p);
		size_t n = end ? (size_t)(end - p - 1) : 0;

		if (!end || p[1] < 'a' || p[1] > 'z' ||
		    !memchr(p + 1, '=', n) || n >= sizeof l->text[0] ||
		    l->nusage == MAX_USAGE_SPECS || l->n == MAX_SPECS - 1)
			continue;
		memcpy(l->text[l->nusage], p + 1, n);
		l->text[l->nusage][n] = '\0';
		spec_from_item(l, l->text[l->nusage]);
		p = end; /* past a nested [in] */
	}
	l->spec[l->n].key = NULL;
}

/* What a command's first words name: which uses its quantity must have,
 * and whether it is a figure command. */
static unsigned quantity_use(const mob_command *cmd, int *figure)
{
	*figure = !strcmp(cmd->name, "plot") || !strcmp(cmd->name, "panel");
	if (*figure)
		return MOB_QUSE_PLOT;
	if (!strcmp(cmd->name, "verify"))
		return MOB_QUSE_VERIFY;
	if (!strcmp(cmd->name, "scan"))
		return MOB_QUSE_SCAN;
	return 0;
}

/* The quantity the words name, the index of its word, whether a scan. */
typedef struct quantity_at {
	const mob_quantity_desc *qd;
	int word, scan, data;
} quantity_at;

static void quantity_of_words(const mob_command *cmd, const context *c,
			      quantity_at *qa)
{
	int figure;
	unsigned use = quantity_use(cmd, &figure);

	memset(qa, 0, sizeof *qa);
	if (!use) {
		qa->qd = mob_quantity_find(cmd->name);
		return;
	}
	qa->word = 1;
	qa->scan = use == MOB_QUSE_SCAN;
	if (figure && c->n > 1 && !strcmp(c->w[1], "data")) {
		qa->data = 1;
		return;
	}
	if (figure && c->n > 1 && !strcmp(c->w[1], "scan")) {
		qa->scan = 1;
		qa->word = 2;
		use = MOB_QUSE_SCAN;
	}
	if (c->n > qa->word) {
		qa->qd = mob_quantity_find(c->w[qa->word]);
		if (qa->qd && (qa->qd->uses & use) != use)
			qa->qd = NULL;
	}
}

static void specs_for(const mob_command *cmd, const context *c, spec_list *l)
{
	quantity_at qa;
	int figure;

	l->n = l->nusage = 0;
	l->spec[0].key = NULL;
	quantity_use(cmd, &figure);
	quantity_of_words(cmd, c, &qa);
	if (qa.qd) {
		mob_args_quantity_specs(qa.qd, qa.scan, &l->qs);
		specs_append(l, l->qs.spec);
	} else if (!figure && strcmp(cmd->name, "verify")) {
		if (cmd->options)
			specs_append(l, cmd->options);
		else
			specs_from_usage(l, cmd->usage);
	}
	for (const mob_option_spec *o = cmd->options;
	     figure && !qa.data && o && o->key; o++)
		/* plot's figure options, or panel's; without a direction
		 * (coupling) not those that choose one (dirs=) */
		if (!qa.qd || !qa.qd->no_dir || mob_figures_dirless_takes(o))
			specs_append_one(l, o);
	for (const mob_option_spec *o = cmd->options;
	     figure && qa.data && o && o->key; o++)
		if (mob_figures_data_takes(o)) /* a data panel's own */
			specs_append_one(l, o);
}

/* Has a word before the cursor given this key already? */
static int key_given(const context *c, const char *key)
{
	size_t len = strlen(key);

	for (int i = 1; i < c->n; i++)
		if (!strncmp(c->w[i], key, len) &&
		    (c->w[i][len] == '=' || c->w[i][len] == '\0'))
			return 1;
	return 0;
}

/* The option keys not given yet: `f=`, `model=`, `lin`; a parameter
 * range stands for every parameter (scan). */
static void add_option_keys(const spec_list *l, const context *c)
{
	for (const mob_option_spec *o = l->spec; o->key; o++) {
		if (o->kind == MOB_OPT_PARAM_RANGE)
			add_params("");
		else if (!key_given(c, o->key))
			cand_add(o->kind == MOB_OPT_BARE ? "%s" : "%s=", o->key);
	}
}

/* Is item one of the entries of the list [from, to) (`bulk,wall,`)? */
static int list_has(const char *from, const char *to, const char *item)
{
	size_t n = strlen(item);

	for (const char *p = from; p < to; p += strcspn(p, ",") + 1)
		if (!strncmp(p, item, n) && (p + n == to || p[n] == ','))
			return 1;
	return 0;
}

/* Where the value being typed starts: after `=`, or for a list after
 * its last comma (ref=bulk,wa: at wa). */
static const char *value_start(const mob_option_spec *o, const char *text)
{
	const char *eq = strchr(text, '='), *comma = strrchr(eq, ',');

	return (o->kind == MOB_OPT_LIST || o->kind == MOB_OPT_SETS) && comma
	       ? comma + 1 : eq + 1;
}

/* The values of a choice (key=steady) or of a list's next entry, one
 * not given yet (ref=bulk,wa -> ref=bulk,wall). */
static void add_choices(const mob_option_spec *o, const char *text)
{
	const char *eq = strchr(text, '='), *start = value_start(o, text);

	for (int i = 0; o->choices && o->choices[i]; i++)
		if (!list_has(eq + 1, start, o->choices[i]))
			cand_add("%.*s%s", (int)(start - text), text,
				 o->choices[i]);
}

/* The set names for sets=a,b: those not given yet. */
static void add_set_values(const mob_option_spec *o, const char *text)
{
	const char *eq = strchr(text, '='), *start = value_start(o, text);
	mob_session *s = the_session;

	for (int i = 0; s && i < s->nsets; i++)
		if (!list_has(eq + 1, start, s->sets[i].name))
			cand_add("%.*s%s", (int)(start - text), text,
				 s->sets[i].name);
}

/* The columns of the quantity the words name, for y=COLUMN. */
static void add_column_values(const mob_command *cmd, const context *c,
			      const char *text)
{
	const char *eq = strchr(text, '=');
	quantity_at qa;

	quantity_of_words(cmd, c, &qa);
	for (const mob_column *col = qa.qd ? qa.qd->cols : NULL;
	     col && col->name; col++)
		cand_add("%.*s%s", (int)(eq + 1 - text), text, col->name);
}

/* Completes a key=value word: listed values, set names, files, units. */
static void complete_value(const mob_command *cmd, const context *c,
			   const char *text)
{
	const char *eq = strchr(text, '='), *key = text, *dot;
	const mob_option_spec *o;
	spec_list l;

	dot = memchr(text, '.', (size_t)(eq - text));
	if (dot)
		key = dot + 1; /* set NAME.KEY=VALUE */
	specs_for(cmd, c, &l);
	o = mob_option_find(l.spec, key, (size_t)(eq - key));
	if (o && (o->kind == MOB_OPT_CHOICE || o->kind == MOB_OPT_LIST))
		add_choices(o, text);
	if (o && o->kind == MOB_OPT_FILE) {
		cands.files = 1;
		cands.file_from = (int)(eq + 1 - text); /* the name after `=` */
	}
	if (o && o->kind == MOB_OPT_SETS)
		add_set_values(o, text);
	if (o && o->kind == MOB_OPT_COLUMN)
		add_column_values(cmd, c, text);
	add_units(text, key, (size_t)(eq - key));
}

/* plot, panel, verify, scan and the quantities: QUANTITY (or scan
 * QUANTITY, or data FILE), DIR, then the options and a figure's `to`. */
static void complete_on_quantity(const mob_command *cmd, const context *c)
{
	int figure;
	unsigned use = quantity_use(cmd, &figure);
	quantity_at qa;
	spec_list l;

	quantity_of_words(cmd, c, &qa);
	if (use && c->n == qa.word) {
		int nq;
		const mob_quantity_desc *q = mob_quantity_table(&nq);

		for (int i = 0; i < nq; i++)
			if ((q[i].uses & (qa.scan ? MOB_QUSE_SCAN : use)) ==
			    (qa.scan ? MOB_QUSE_SCAN : use))
				cand_add("%s", q[i].name);
		if (figure && qa.word == 1) {
			cand_add("scan");
			cand_add("data");
		}
		return;
	}
	if (qa.data && c->n == 2) {
		cands.files = 1;
		return;
	}
	if (!qa.data && !qa.qd)
		return;
	if (!qa.data && !qa.qd->no_dir && c->n == qa.word + 1) {
		cand_add("par");
		cand_add("perp");
		return;
	}
	specs_for(cmd, c, &l);
	add_option_keys(&l, c);
	if (!strcmp(cmd->name, "plot"))
		cand_add("to");
}

/* One alternative of a usage slot: a placeholder or a literal word. */
static void add_alternative(const char *a)
{
	if (!strcmp(a, "DIR")) {
		cand_add("par");
		cand_add("perp");
	} else if (!strcmp(a, "NAME") || !strcmp(a, "OLD") ||
		   !strcmp(a, "SET")) {
		add_sets("", "");
	} else if (!strcmp(a, "PRESET")) {
		add_presets();
	} else if (!strcmp(a, "COMMAND")) {
		add_commands();
	} else if (!strcmp(a, "FILE")) {
		cands.files = 1;
	} else if (a[0] < 'A' || a[0] > 'Z') {
		cand_add("%s", a); /* on, off, td, ...; N, NEW offer nothing */
	}
}

/* One positional slot of a usage line: `DIR`, `NAME`, `FILE`, `a|b`. */
static void add_slot(const char *slot)
{
	char buf[128], *save;

	snprintf(buf, sizeof buf, "%s", slot);
	for (char *a = strtok_r(buf, "|", &save); a;
	     a = strtok_r(NULL, "|", &save))
		add_alternative(a);
}

#define MAX_SLOTS 8

typedef struct usage_slots {
	char slot[MAX_SLOTS][64];
	int n, required;
	int options_first; /* options shown before the first slot (render) */
} usage_slots;

/* Where the next form of a usage line starts (`record FILE | record off`:
 * at the bar before the second `record`), or NULL. */
static const char *next_form(const char *p, const char *name, size_t nlen)
{
	for (p = strchr(p, '|'); p; p = strchr(p + 1, '|')) {
		const char *w = p + 1 + strspn(p + 1, " ");

		if (!strncmp(w, name, nlen) && (w[nlen] == ' ' || !w[nlen]))
			return p;
	}
	return NULL;
}

/* Adds the positional slots of one form, [p, end), to u: the i-th slot of
 * every form is one slot with alternatives.  A bracketed placeholder
 * (`[NAME]`) is optional; key=value items and bare words are options,
 * which the option docs describe. */
static void form_read(const char *p, const char *end, usage_slots *u,
		      int *required)
{
	int i = 0;

	*required = 0;
	while (p < end && i < MAX_SLOTS) {
		const char *b, *e;
		int opt;

		p += strspn(p, " ");
		if (p >= end)
			break;
		opt = *p == '[';
		b = p + opt;
		e = opt ? closing_bracket(p) : p + strcspn(p, " ");
		if (!e || e > end)
			break;
		p = e + opt;
		if (opt && i == 0 && memchr(b, '=', (size_t)(e - b)))
			u->options_first = 1;
		if (memchr(b, '=', (size_t)(e - b)) || memchr(b, ' ', (size_t)(e - b)) ||
		    (opt && (*b < 'A' || *b > 'Z')) || !strncmp(b, "...", 3))
			continue;
		if (i < u->n) {
			size_t l = strlen(u->slot[i]);

			snprintf(u->slot[i] + l, sizeof u->slot[0] - l, "|%.*s",
				 (int)(e - b), b);
		} else {
			snprintf(u->slot[i], sizeof u->slot[0], "%.*s",
				 (int)(e - b), b);
			u->n = i + 1;
		}
		if (!opt && *required == i)
			(*required)++;
		i++;
	}
}

/* Whether a form ([p, end) after the command's name) is ruled out by the
 * line's first argument `first` (NULL: not typed yet): its first slot is
 * words (`psd|msd`, `traj`), none of them first.  So `fit psd perp`
 * completes as `fit psd|msd DIR`, not as `fit traj TRAJ DIR`. */
static int form_excluded(const char *p, const char *end, const char *first)
{
	size_t len, flen;

	p += strspn(p, " ");
	len = strcspn(p, " ");
	if (!first || p >= end || *p < 'a' || *p > 'z' || memchr(p, '=', len))
		return 0;
	flen = strlen(first);
	for (const char *a = p; a < p + len;) {
		size_t n = strcspn(a, "| ");

		if (n == flen && !strncmp(a, first, n))
			return 0;
		a += n + 1;
	}
	return 1;
}

/* The positional slots of a usage line (`mobility DIR [f=..]`: DIR), of
 * the forms the first argument (NULL: none yet) allows. */
static void usage_read(const char *usage, const char *first, usage_slots *u)
{
	size_t nlen = strcspn(usage, " ");
	const char *form = usage;

	memset(u, 0, sizeof *u);
	u->required = MAX_SLOTS;
	while (form) {
		const char *next = next_form(form + nlen, usage, nlen);
		const char *end = next ? next : form + strlen(form);
		int required;

		if (form_excluded(form + nlen, end, first)) {
			form = next ? next + 1 + strspn(next + 1, " ") : NULL;
			continue;
		}
		form_read(form + nlen, end, u, &required);
		if (required < u->required)
			u->required = required; /* the shortest form */
		form = next ? next + 1 + strspn(next + 1, " ") : NULL;
	}
}

/* Positional arguments before the cursor: not key=value, not `> FILE`,
 * not a bare option word. */
static int positional_count(const context *c, const spec_list *l)
{
	int n = 0;

	for (int i = 1; i < c->n; i++) {
		const mob_option_spec *o;

		if (c->w[i][0] == '>') {
			i += c->w[i][1] == '\0';
			continue;
		}
		o = mob_option_find(l->spec, c->w[i], strlen(c->w[i]));
		if (!word_is_option(c->w[i]) && !(o && o->kind == MOB_OPT_BARE))
			n++;
	}
	return n;
}

/* A word that is neither the command nor key=value: positional slots from
 * the usage line, then, once the required ones are given (or where the
 * usage shows options first), option keys. */
static void complete_generic(const mob_command *cmd, const context *c)
{
	spec_list l;
	usage_slots u;
	int pos;

	specs_for(cmd, c, &l);
	pos = positional_count(c, &l);
	usage_read(cmd->usage, c->n > 1 ? c->w[1] : NULL, &u);
	if (pos < u.n)
		add_slot(u.slot[pos]);
	if (pos >= u.required || u.options_first)
		add_option_keys(&l, c);
}

/* set KEY=VALUE or NAME.KEY=VALUE. */
static void complete_set(const char *text)
{
	const char *dot = strchr(text, '.');
	char before[64];

	if (dot) {
		snprintf(before, sizeof before, "%.*s", (int)(dot + 1 - text),
			 text);
		add_set_keys(before);
		return;
	}
	add_set_keys("");
	add_sets("", ".");
}

/* new NAME [from SET|PRESET] [KEY=VALUE ...]: the name is new, so
 * nothing is offered for it. */
static void complete_new(const context *c)
{
	if (c->n < 2)
		return;
	if (!strcmp(c->w[c->n - 1], "from")) {
		add_sets("", "");
		add_presets();
		return;
	}
	if (c->n == 2)
		cand_add("from");
	add_set_keys("");
}

/* Fills cands for the word text that starts at offset start. */
static void complete_word(const char *text, int start)
{
	context c;
	const mob_command *cmd;
	int figure;

	context_read(&c, rl_line_buffer, start);
	if (c.comment)
		return;
	if (c.after_redirect || (c.n > 0 && !strcmp(c.w[c.n - 1], "to"))) {
		cands.files = 1; /* `> FILE`, `>> FILE`, a figure's `to FILE` */
		return;
	}
	if (c.n == 0) {
		add_commands();
		return;
	}
	cmd = mob_command_find(c.w[0]);
	if (!cmd)
		return;
	if (strchr(text, '='))
		complete_value(cmd, &c, text);
	else if (!strcmp(cmd->name, "set"))
		complete_set(text);
	else if (!strcmp(cmd->name, "new"))
		complete_new(&c);
	else if (quantity_use(cmd, &figure) || mob_quantity_find(cmd->name))
		complete_on_quantity(cmd, &c);
	else
		complete_generic(cmd, &c);
}

/* Readline's entry point.  Never falls back to readline's default file
 * completion: files are offered only where a file is expected. */
static char **complete(const char *text, int start, int end)
{
	char **m;
	size_t len;

	(void)end;
	rl_attempted_completion_over = 1;
	cands_clear(text);
	complete_word(text, start);
	m = rl_completion_matches(text, generator);
	/* `model=`, `rbc.`, `data=dir/`: the user goes on typing, so no
	 * space */
	if (m && !m[1] && (len = strlen(m[0])) &&
	    (((m[0][len - 1] == '=' || m[0][len - 1] == '.') &&
	      !rl_filename_completion_desired) ||
	     (cands.file_from && m[0][len - 1] == '/')))
		rl_completion_suppress_append = 1;
	return m;
}

/* ---- signals ------------------------------------------------------------ */

/* Every handler writes a byte to this pipe, which the prompt waits on
 * beside the terminal.  Blocking signals around select() would not do:
 * the OpenMP worker threads have them unblocked, and a signal the kernel
 * hands to one of them would never wake the main thread. */
static int wake_pipe[2] = { -1, -1 };

static void wake(void)
{
	int saved = errno;

	if (wake_pipe[1] >= 0 && write(wake_pipe[1], "", 1) < 0) {
		/* full: the prompt is already being woken */
	}
	errno = saved;
}

/* SIGINT: the flag the evaluator polls (main's, through s->cancel). */
static void on_int(int sig)
{
	(void)sig;
	if (the_session && the_session->cancel)
		*the_session->cancel = 1;
	wake();
}

static void on_end(int sig)
{
	ending = sig;
	if (the_session && the_session->cancel)
		*the_session->cancel = 1; /* stop a running computation */
	wake();
}

static void on_winch(int sig)
{
	(void)sig;
	resized = 1;
	wake();
}

static void on_tstp(int sig)
{
	(void)sig;
	stopped = 1;
	wake();
}

static void set_handler(int sig, void (*handler)(int), int flags,
			struct sigaction *old)
{
	struct sigaction sa;

	memset(&sa, 0, sizeof sa);
	sa.sa_handler = handler;
	sa.sa_flags = flags;
	sigaction(sig, &sa, old);
}

/* The signals this module handles, and what was there before. */
static const int handled[] = { SIGINT, SIGTERM, SIGHUP, SIGWINCH, SIGTSTP };
#define N_HANDLED (sizeof handled / sizeof handled[0])
static struct sigaction saved[N_HANDLED];

/* Non-blocking both ends: a handler must never wait on a full pipe. */
static int open_wake_pipe(void)
{
	if (pipe(wake_pipe))
		return -1;
	for (int i = 0; i < 2; i++) {
		int fl = fcntl(wake_pipe[i], F_GETFL);

		if (fl < 0 || fcntl(wake_pipe[i], F_SETFL, fl | O_NONBLOCK) ||
		    fcntl(wake_pipe[i], F_SETFD, FD_CLOEXEC)) {
			close(wake_pipe[0]);
			close(wake_pipe[1]);
			return -1;
		}
	}
	return 0;
}

/* No SA_RESTART for SIGINT, SIGTERM, SIGHUP: a table write blocked on a
 * stopped terminal must return so the command can end. */
static void signals_setup(void)
{
	void (*const fn[N_HANDLED])(int) = { on_int, on_end, on_end,
					      on_winch, on_tstp };

	if (wake_pipe[0] < 0 && open_wake_pipe())
		wake_pipe[0] = wake_pipe[1] = -1;
	for (size_t i = 0; i < N_HANDLED; i++)
		set_handler(handled[i], fn[i],
			    handled[i] == SIGWINCH || handled[i] == SIGTSTP ?
			    SA_RESTART : 0, &saved[i]);
}

static void signals_restore(void)
{
	for (size_t i = 0; i < N_HANDLED; i++)
		sigaction(handled[i], &saved[i], NULL);
}

static void drain_wake_pipe(void)
{
	char buf[64];

	while (wake_pipe[0] >= 0 && read(wake_pipe[0], buf, sizeof buf) > 0)
		;
}

/* SIGTERM or SIGHUP: the terminal back to normal, the history kept, the
 * output file committed, and the status a shell expects. */
static void finish(mob_session *s, int sig)
{
	if (installed)
		rl_callback_handler_remove();
	installed = 0;
	history_save(s->msg);
	mob_session_free(s);
	fflush(stdout);
	exit(128 + sig);
}

/* ---- the prompt loop -------------------------------------------------- */

static void on_line(char *line)
{
	rl_callback_handler_remove(); /* terminal back to normal for output */
	installed = 0;
	got_line = line;
	got_done = 1;
}

/* Ctrl-C at the prompt: drop the line, show a fresh prompt. */
static void clear_line(void)
{
	rl_free_line_state();
	rl_callback_sigcleanup(); /* leave i-search, completion listing */
	rl_replace_line("", 0);
	rl_echo_signal_char(SIGINT);
	rl_crlf();
	rl_on_new_line();
	rl_redisplay();
}

/* Ctrl-Z at the prompt: the terminal back to normal, stop for real, and
 * on `fg` readline's mode and the line back (what readline does itself
 * when it owns the signals). */
static void suspend(void)
{
	rl_deprep_terminal();
	set_handler(SIGTSTP, SIG_DFL, 0, NULL);
	raise(SIGTSTP);
	set_handler(SIGTSTP, on_tstp, SA_RESTART, NULL);
	rl_prep_terminal(1);
	rl_forced_update_display();
}

/* What the signals asked for since the last look. */
static void handle_signals(mob_session *s)
{
	drain_wake_pipe();
	if (ending)
		finish(s, ending);
	if (*s->cancel) {
		*s->cancel = 0;
		clear_line();
	}
	if (resized) {
		resized = 0;
		rl_resize_terminal();
	}
	if (stopped) {
		stopped = 0;
		suspend();
	}
}

/* Waits for one line at the prompt; NULL at end of input. */
static char *read_line(mob_session *s)
{
	char prompt[MOB_SET_NAME_MAX + 16];
	fd_set fds;
	int fd, top;

	snprintf(prompt, sizeof prompt, "mobsh[%s]> ",
		 mob_session_set(s)->name);
	got_done = 0;
	got_line = NULL;
	*s->cancel = 0;
	rl_callback_handler_install(prompt, on_line);
	installed = 1;
	fd = fileno(rl_instream ? rl_instream : stdin);
	top = fd > wake_pipe[0] ? fd : wake_pipe[0];
	while (!got_done) {
		handle_signals(s);
		FD_ZERO(&fds);
		FD_SET(fd, &fds);
		if (wake_pipe[0] >= 0)
			FD_SET(wake_pipe[0], &fds);
		if (select(top + 1, &fds, NULL, NULL, NULL) < 0) {
			if (errno != EINTR)
				on_line(NULL); /* the terminal is gone */
		} else if (FD_ISSET(fd, &fds)) {
			rl_callback_read_char();
		}
	}
	return got_line;
}

/* Runs one typed line; Ctrl-C cancels it through s->cancel. */
static void run_line(mob_session *s, const char *line)
{
	history_add(line);
	s->file = "-";
	s->line++;
	s->worst = MOB_ERR_NONE;
	*s->cancel = 0;
	set_handler(SIGTSTP, SIG_DFL, 0, NULL); /* Ctrl-Z stops a computation */
	mob_session_run_line(s, line);
	fflush(s->out);
	set_handler(SIGTSTP, on_tstp, SA_RESTART, NULL);
	if (ending)
		finish(s, ending);
}

/* Readline settings: our completion, our signal handling. */
static void readline_setup(void)
{
	rl_readline_name = "mobsh"; /* for $if mobsh in ~/.inputrc */
	rl_catch_signals = 0;
	rl_catch_sigwinch = 0;
	rl_attempted_completion_function = complete;
	/* `=` stays inside a word so `model=st` completes as one */
	rl_completer_word_break_characters = " \t\n;>";
	rl_completer_quote_characters = "\"";
	rl_filename_quote_characters = " \t;#>";
}

void mob_interactive_run(mob_session *s, int quiet)
{
	static volatile sig_atomic_t own_cancel;
	char *line;

	the_session = s;
	if (!s->cancel)
		s->cancel = &own_cancel;
	s->interactive = 1;
	readline_setup();
	history_load();
	signals_setup();
	if (!quiet)
		printf("mobsh %s - type `help`, Ctrl-D to leave\n",
		       PACKAGE_VERSION);
	while (!s->quit && (line = read_line(s))) {
		run_line(s, line);
		free(line);
	}
	if (!s->quit)
		putchar('\n'); /* Ctrl-D: leave the caller's prompt on a new line */
	signals_restore();
	history_save(s->msg);
	cands_clear("");
	s->worst = MOB_ERR_NONE; /* typed errors do not fail the session */
}
