/* markup.c - one parser of the label markup, several emitters. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "markup.h"

/* A named symbol: its UTF-8 glyph and its LaTeX command. */
typedef struct markup_sym {
	const char *name, *utf8, *latex;
} markup_sym;

static const markup_sym markup_syms[] = {
	{"alpha", "\xce\xb1", "\\alpha"}, {"beta", "\xce\xb2", "\\beta"},
	{"gamma", "\xce\xb3", "\\gamma"}, {"delta", "\xce\xb4", "\\delta"},
	{"epsilon", "\xce\xb5", "\\epsilon"}, {"zeta", "\xce\xb6", "\\zeta"},
	{"eta", "\xce\xb7", "\\eta"}, {"theta", "\xce\xb8", "\\theta"},
	{"kappa", "\xce\xba", "\\kappa"}, {"lambda", "\xce\xbb", "\\lambda"},
	{"mu", "\xce\xbc", "\\mu"}, {"nu", "\xce\xbd", "\\nu"},
	{"xi", "\xce\xbe", "\\xi"}, {"pi", "\xcf\x80", "\\pi"},
	{"rho", "\xcf\x81", "\\rho"}, {"sigma", "\xcf\x83", "\\sigma"},
	{"tau", "\xcf\x84", "\\tau"}, {"phi", "\xcf\x86", "\\phi"},
	{"chi", "\xcf\x87", "\\chi"}, {"psi", "\xcf\x88", "\\psi"},
	{"omega", "\xcf\x89", "\\omega"}, {"Gamma", "\xce\x93", "\\Gamma"},
	{"Delta", "\xce\x94", "\\Delta"}, {"Theta", "\xce\x98", "\\Theta"},
	{"Lambda", "\xce\x9b", "\\Lambda"}, {"Pi", "\xce\xa0", "\\Pi"},
	{"Sigma", "\xce\xa3", "\\Sigma"}, {"Phi", "\xce\xa6", "\\Phi"},
	{"Psi", "\xce\xa8", "\\Psi"}, {"Omega", "\xce\xa9", "\\Omega"},
	{"parallel", "\xe2\x88\xa5", "\\parallel"},
	{"perp", "\xe2\x8a\xa5", "\\perp"},
	{"langle", "\xe2\x9f\xa8", "\\langle"},
	{"rangle", "\xe2\x9f\xa9", "\\rangle"},
	{"infty", "\xe2\x88\x9e", "\\infty"}, {"times", "\xc3\x97", "\\times"},
	{"cdot", "\xc2\xb7", "\\cdot"}, {"pm", "\xc2\xb1", "\\pm"},
	{"approx", "\xe2\x89\x88", "\\approx"}, {"sim", "\xe2\x88\xbc", "\\sim"},
	{"leq", "\xe2\x89\xa4", "\\leq"}, {"geq", "\xe2\x89\xa5", "\\geq"},
	{"partial", "\xe2\x88\x82", "\\partial"},
	{"minus", "\xe2\x88\x92", "-"},
};

typedef struct emitter emitter;

/* What an output format does with each piece of a parsed label. */
typedef struct emit_ops {
	void (*lit)(emitter *e, const char *s, size_t n, int minus);
	void (*sym)(emitter *e, const markup_sym *sym);
	void (*open)(emitter *e, int sup);
	void (*close)(emitter *e, int sup);
	void (*finish)(emitter *e);
} emit_ops;

struct emitter {
	const emit_ops *ops;
	char *out;
	size_t cap, len;
	int overflow;
	int in_math;            /* LaTeX: inside $...$ */
	int depth;              /* script nesting */
	double width;           /* width estimate in em */
	double shift[2];        /* SVG: subscript, superscript shift (pt) */
	double dy;              /* SVG: move owed to the next character (pt) */
	int tag_open;           /* SVG: a script's <tspan ... awaits its '>' */
	int undo_open;          /* SVG: a <tspan dy> back from a script is open */
};

typedef struct parser {
	const char *label, *p;
	emitter *e;
	mob_render_error *err;
	int prev;               /* previous literal byte, 0 at a group start */
} parser;

static void put(emitter *e, const char *s, size_t n)
{
	if (e->len + n >= e->cap) {
		e->overflow = 1;
		return;
	}
	memcpy(e->out + e->len, s, n);
	e->len += n;
	e->out[e->len] = '\0';
}

static void puts_(emitter *e, const char *s)
{
	put(e, s, strlen(s));
}

/* ---- Pango ---- */

static void pango_lit(emitter *e, const char *s, size_t n, int minus)
{
	if (minus) { puts_(e, "\xe2\x88\x92"); return; }
	switch (*s) {
	case '&': puts_(e, "&amp;"); break;
	case '<': puts_(e, "&lt;"); break;
	case '>': puts_(e, "&gt;"); break;
	case '\'': puts_(e, "&apos;"); break;
	case '"': puts_(e, "&quot;"); break;
	default: put(e, s, n);
	}
}

static void pango_sym(emitter *e, const markup_sym *sym)
{
	puts_(e, sym->utf8);
}

/* A script as a relative size and a baseline shift, not <sup>/<sub>:
 * Pango 1.50 sizes those (font_scale) in device units, so under the
 * raster scale of a PNG a superscript grew with the dpi. */
static void pango_open(emitter *e, int sup)
{
	puts_(e, sup ? "<span size=\"70%\" baseline_shift=\"superscript\">"
		: "<span size=\"70%\" baseline_shift=\"subscript\">");
}

static void pango_close(emitter *e, int sup)
{
	(void)sup;
	puts_(e, "</span>");
}

static void nothing(emitter *e)
{
	(void)e;
}

static const emit_ops pango_ops = {pango_lit, pango_sym, pango_open,
	pango_close, nothing};

/* ---- gnuplot enhanced text ---- */

static void gp_lit(emitter *e, const char *s, size_t n, int minus)
{
	if (minus) { puts_(e, "\xe2\x88\x92"); return; }
	if (n == 1 && strchr("^_@&~{}\\", *s))
		put(e, "\\", 1);
	put(e, s, n);
}

static void gp_open(emitter *e, int sup)
{
	puts_(e, sup ? "^{" : "_{");
}

static void gp_close(emitter *e, int sup)
{
	(void)sup;
	puts_(e, "}");
}

static const emit_ops gnuplot_ops = {gp_lit, pango_sym, gp_open, gp_close,
	nothing};

/* ---- LaTeX ---- */

static void tex_math(emitter *e, int on)
{
	if (on != e->in_math)
		puts_(e, "$");
	e->in_math = on;
}

static void tex_lit(emitter *e, const char *s, size_t n, int minus)
{
	static const char *const special[][2] = {
		{"#", "\\#"}, {"$", "\\$"}, {"%", "\\%"}, {"&", "\\&"},
		{"_", "\\_"}, {"{", "\\{"}, {"}", "\\}"},
		{"~", "\\textasciitilde{}"}, {"^", "\\textasciicircum{}"},
		{"\\", "\\textbackslash{}"}, {"<", "\\textless{}"},
		{">", "\\textgreater{}"}, {"|", "\\textbar{}"},
	};
	if (minus) { /* a minus sign, not a hyphen: math mode */
		tex_math(e, 1);
		puts_(e, "-");
		return;
	}
	if (e->depth == 0)
		tex_math(e, 0);
	for (size_t i = 0; n == 1 && i < sizeof special / sizeof special[0]; i++)
		if (*s == special[i][0][0]) {
			if (e->depth > 0 && (*s == '~' || *s == '^' || *s == '\\'))
				puts_(e, "\\mathrm{");
			puts_(e, special[i][1]);
			if (e->depth > 0 && (*s == '~' || *s == '^' || *s == '\\'))
				puts_(e, "}");
			return;
		}
	put(e, s, n);
}

static void tex_sym(emitter *e, const markup_sym *sym)
{
	tex_math(e, 1);
	puts_(e, sym->latex);
	puts_(e, "{}");
}

static void tex_open(emitter *e, int sup)
{
	tex_math(e, 1);
	puts_(e, sup ? "^{" : "_{");
}

static void tex_finish(emitter *e)
{
	tex_math(e, 0);
}

static const emit_ops latex_ops = {tex_lit, tex_sym, tex_open, gp_close,
	tex_finish};

/* ---- SVG text ---- */

static void svg_place(emitter *e);

/* XML text: & < > escaped; the control characters XML 1.0 does not
 * allow shown as U+FFFD. */
static void svg_lit(emitter *e, const char *s, size_t n, int minus)
{
	svg_place(e);
	if (minus) { puts_(e, "\xe2\x88\x92"); return; }
	switch (*s) {
	case '&': puts_(e, "&amp;"); break;
	case '<': puts_(e, "&lt;"); break;
	case '>': puts_(e, "&gt;"); break;
	default:
		if ((unsigned char)*s < 0x20)
			puts_(e, "\xef\xbf\xbd");
		else
			put(e, s, n);
	}
}

/* Scripts move by dy, which every SVG viewer honours (Firefox ignores
 * baseline-shift).  A dy moves the current position at the first
 * character of its element and the move stays, so each script owes the
 * text after it the opposite move; a move is written on the element of
 * the next character (the script's own <tspan>, or a <tspan dy> that
 * returns to the baseline), never on one that holds no character. */

/* The shift of a script at the current nesting, in points, up > 0:
 * Pango's shift at the label's size, 70 % smaller at each level. */
static double svg_raise(const emitter *e, int sup)
{
	double k = 1;
	for (int i = 0; i < e->depth; i++)
		k *= 0.7;
	return (sup ? 1 : -1) * k * e->shift[sup];
}

static void svg_end_undo(emitter *e)
{
	if (e->undo_open)
		puts_(e, "</tspan>");
	e->undo_open = 0;
}

/* Before a character: the move it owes, on the open script tag or on a
 * <tspan dy> of its own. */
static void svg_place(emitter *e)
{
	char buf[48];
	int owed = fabs(e->dy) >= 5e-4;
	if (owed)
		snprintf(buf, sizeof buf, " dy=\"%.3f\"", e->dy);
	if (e->tag_open) {
		if (owed)
			puts_(e, buf);
		puts_(e, ">");
		e->tag_open = 0;
	} else if (owed) {
		puts_(e, "<tspan");
		puts_(e, buf);
		puts_(e, ">");
		e->undo_open = 1;
	}
	e->dy = 0;
}

/* A script's tag waits for its first character (which carries the
 * move); one that opens at once (a script in a script) is closed bare. */
static void svg_end_tag(emitter *e)
{
	if (e->tag_open)
		puts_(e, ">");
	e->tag_open = 0;
}

static void svg_open(emitter *e, int sup)
{
	svg_end_undo(e);
	svg_end_tag(e);
	puts_(e, "<tspan font-size=\"70%\"");
	e->tag_open = 1;
	e->dy -= svg_raise(e, sup);
}

static void svg_close(emitter *e, int sup)
{
	svg_end_undo(e);
	svg_end_tag(e);
	puts_(e, "</tspan>");
	e->dy += svg_raise(e, sup);
}

static void svg_finish(emitter *e)
{
	svg_end_undo(e);
}

static void svg_sym(emitter *e, const markup_sym *sym)
{
	svg_place(e);
	puts_(e, sym->utf8);
}

static const emit_ops svg_ops = {svg_lit, svg_sym, svg_open, svg_close,
	svg_finish};

/* ---- plain text and width ---- */

static void plain_lit(emitter *e, const char *s, size_t n, int minus)
{
	(void)minus;
	put(e, s, n);
	e->width += e->depth > 0 ? 0.7 : 1.0;
}

static void plain_sym(emitter *e, const markup_sym *sym)
{
	puts_(e, sym->utf8);
	e->width += e->depth > 0 ? 0.7 : 1.0;
}

static void plain_script(emitter *e, int sup)
{
	(void)e;
	(void)sup;
}

static const emit_ops plain_ops = {plain_lit, plain_sym, plain_script,
	plain_script, nothing};

/* ---- the parser ---- */

static int parse_fail(parser *ps, const char *what)
{
	return mob_render_fail(ps->err, "label \"%s\": %s at offset %d", ps->label,
		what, (int)(ps->p - ps->label));
}

static size_t utf8_len(unsigned char c)
{
	if (c < 0x80) return 1;
	if ((c & 0xe0) == 0xc0) return 2;
	if ((c & 0xf0) == 0xe0) return 3;
	if ((c & 0xf8) == 0xf0) return 4;
	return 1;
}

/* Whether the n-byte sequence at s is well-formed UTF-8 (no overlong
 * forms, surrogates or code points past U+10FFFF), as Pango requires. */
static int utf8_valid(const unsigned char *s, size_t n)
{
	if (s[0] < 0x80)
		return 1;
	if (n == 1 || s[0] == 0xc0 || s[0] == 0xc1 || s[0] > 0xf4)
		return 0;
	for (size_t i = 1; i < n; i++)
		if ((s[i] & 0xc0) != 0x80)
			return 0;
	return !((s[0] == 0xe0 && s[1] < 0xa0) || (s[0] == 0xed && s[1] >= 0xa0)
		 || (s[0] == 0xf0 && s[1] < 0x90) || (s[0] == 0xf4 && s[1] >= 0x90));
}

/* One literal character (UTF-8 sequence) at ps->p. */
static int parse_char(parser *ps)
{
	size_t n = utf8_len((unsigned char)*ps->p);
	for (size_t i = 1; i < n; i++)
		if (ps->p[i] == '\0')
			return parse_fail(ps, "truncated UTF-8 sequence");
	if (!utf8_valid((const unsigned char *)ps->p, n))
		return parse_fail(ps, "invalid UTF-8");
	int c = (unsigned char)*ps->p;
	int next = (unsigned char)ps->p[1];
	int minus = c == '-' && (ps->prev == 0 || strchr(" ([{=,/", ps->prev))
		&& (isdigit(next) || next == '.' || next == '\\' || isalpha(next)
			|| (ps->prev == ' ' && next == ' '));
	ps->e->ops->lit(ps->e, ps->p, n, minus);
	ps->prev = c;
	ps->p += n;
	return 0;
}

/* A backslash escape: a literal special or a named symbol. */
static int parse_escape(parser *ps)
{
	const char *q = ps->p + 1;
	if (*q && strchr("\\_^{}", *q)) {
		ps->e->ops->lit(ps->e, q, 1, 0);
		ps->prev = (unsigned char)*q;
		ps->p = q + 1;
		return 0;
	}
	size_t n = 0;
	while (isalpha((unsigned char)q[n]))
		n++;
	for (size_t i = 0; n && i < sizeof markup_syms / sizeof markup_syms[0]; i++)
		if (strlen(markup_syms[i].name) == n
		    && strncmp(markup_syms[i].name, q, n) == 0) {
			ps->e->ops->sym(ps->e, &markup_syms[i]);
			ps->prev = 'a';
			ps->p = q + n;
			if (*ps->p == ' ' && n)
				ps->p++;        /* "\mu m" -> "μm": TeX's space rule */
			return 0;
		}
	return parse_fail(ps, n ? "unknown name after '\\' (known: \\alpha, "
		"\\Delta, \\mu, \\parallel, \\perp, \\langle, ...)"
		: "'\\' must precede a name or one of \\ _ ^ { }");
}

static int parse_seq(parser *ps, int depth);

/* The argument of _ or ^: a group, an escape or one character. */
static int parse_script(parser *ps, int sup, int depth)
{
	ps->p++;
	if (*ps->p == '\0' || strchr("_^}", *ps->p))
		return parse_fail(ps, sup ? "'^' needs an argument"
			: "'_' needs an argument");
	ps->e->ops->open(ps->e, sup);
	ps->e->depth++;
	int st;
	ps->prev = 0;
	if (*ps->p == '{') {
		ps->p++;
		st = parse_seq(ps, depth + 1);
	} else if (*ps->p == '\\') {
		st = parse_escape(ps);
	} else {
		st = parse_char(ps);
	}
	ps->e->depth--;
	ps->e->ops->close(ps->e, sup);
	ps->prev = 'a';
	return st;
}

/* Items up to the end (depth 0) or the closing brace (depth > 0). */
static int parse_seq(parser *ps, int depth)
{
	while (*ps->p) {
		int st = 0;
		switch (*ps->p) {
		case '\\': st = parse_escape(ps); break;
		case '_': st = parse_script(ps, 0, depth); break;
		case '^': st = parse_script(ps, 1, depth); break;
		case '{':
			ps->p++;
			ps->prev = 0;
			st = parse_seq(ps, depth + 1);
			break;
		case '}':
			if (depth == 0)
				return parse_fail(ps, "'}' without '{'");
			ps->p++;
			return 0;
		default: st = parse_char(ps);
		}
		if (st)
			return st;
	}
	return depth ? parse_fail(ps, "missing '}'") : 0;
}

static int convert(const emit_ops *ops, const char *in, char *out, size_t cap,
	mob_render_error *err, double *width, const double shift[2])
{
	if (cap == 0)
		return mob_render_fail(err, "no room for a converted label");
	emitter e = {.ops = ops, .out = out, .cap = cap};
	if (shift) {
		e.shift[0] = shift[0];
		e.shift[1] = shift[1];
	}
	out[0] = '\0';
	parser ps = {.label = in ? in : "", .p = in ? in : "", .e = &e,
		.err = err};
	if (parse_seq(&ps, 0))
		return -1;
	ops->finish(&e);
	if (width)
		*width = e.width;
	if (e.overflow)
		return mob_render_fail(err, "label \"%.60s\" is too long "
			"(at most %zu bytes once converted)", ps.label, cap - 1);
	return 0;
}

int mob_markup_to_pango(const char *in, char *out, size_t cap,
	mob_render_error *err)
{
	return convert(&pango_ops, in, out, cap, err, NULL, NULL);
}

int mob_markup_to_gnuplot(const char *in, char *out, size_t cap,
	mob_render_error *err)
{
	return convert(&gnuplot_ops, in, out, cap, err, NULL, NULL);
}

int mob_markup_to_latex(const char *in, char *out, size_t cap,
	mob_render_error *err)
{
	return convert(&latex_ops, in, out, cap, err, NULL, NULL);
}

int mob_markup_to_svg(const char *in, double sup, double sub, char *out,
	size_t cap, mob_render_error *err)
{
	double shift[2] = {sub, sup};
	return convert(&svg_ops, in, out, cap, err, NULL, shift);
}

int mob_markup_to_plain(const char *in, char *out, size_t cap,
	mob_render_error *err)
{
	return convert(&plain_ops, in, out, cap, err, NULL, NULL);
}

double mob_markup_width_em(const char *in)
{
	char buf[1024];
	double w = 0;
	if (convert(&plain_ops, in, buf, sizeof buf, NULL, &w, NULL))
		return (double)strlen(in ? in : "");
	return w;
}

/* ---- gnuplot string constants ---- */

int mob_markup_gnuplot_quote(const char *s, char *out, size_t cap,
	mob_render_error *err)
{
	emitter e = {.out = out, .cap = cap};
	if (cap == 0)
		return mob_render_fail(err, "no room for a quoted string");
	out[0] = '\0';
	put(&e, "\"", 1);
	for (const unsigned char *p = (const unsigned char *)(s ? s : ""); *p; p++) {
		char oct[8];
		if (isalnum(*p) || *p >= 0x80 || strchr(" -+.,:/()[]=*<>|!%_^{}&~", *p)) {
			put(&e, (const char *)p, 1);
		} else if (*p == '\\') {
			puts_(&e, "\\\\");
		} else if (*p == '\n') {
			puts_(&e, "\\n");
		} else {
			snprintf(oct, sizeof oct, "\\%03o", *p);
			puts_(&e, oct);
		}
	}
	put(&e, "\"", 1);
	if (e.overflow)
		return mob_render_fail(err, "string \"%.60s\" is too long to quote "
			"(at most %zu bytes)", s, cap - 1);
	return 0;
}
