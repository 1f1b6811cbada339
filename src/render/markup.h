/* markup.h - the small label markup shared by the backends.
 *
 *   \alpha \beta \Delta \mu ...   Greek letters and a few symbols by name
 *   _x  _{...}                    subscript (one character or a group)
 *   ^x  ^{...}                    superscript
 *   {...}                         grouping
 *   \\ \_ \^ \{ \}                the literal character
 *
 * Everything else is literal UTF-8.  Each converter writes a
 * NUL-terminated string into out (cap bytes) and returns 0, or returns -1
 * with a message naming the label and the problem.
 */
#ifndef MOB_RENDER_MARKUP_H
#define MOB_RENDER_MARKUP_H

#include <stddef.h>
#include "backend.h"

/* A '-' is written as the minus sign U+2212 by every converter but
 * plain text (LaTeX: a math-mode -) where it starts a number, a symbol
 * or a word at the start of a group or after one of " ([{=,/", or
 * stands between spaces; elsewhere it is a hyphen (hard-wall). */

/* Pango markup: &<>'" escaped, scripts as 70 % spans with a baseline
 * shift (sized in points at any raster scale). */
int mob_markup_to_pango(const char *in, char *out, size_t cap,
	mob_render_error *err);

/* gnuplot enhanced text: _{} ^{} kept, the minus sign U+2212, gnuplot's enhanced-mode specials
 * (^ _ @ & ~ { } \) escaped with a backslash.  The result still has to be
 * quoted as a gnuplot string (mob_markup_gnuplot_quote). */
int mob_markup_to_gnuplot(const char *in, char *out, size_t cap,
	mob_render_error *err);

/* LaTeX (for gnuplot's cairolatex): text escaped, Greek letters and
 * scripts in math mode. */
int mob_markup_to_latex(const char *in, char *out, size_t cap,
	mob_render_error *err);

/* SVG text content: & < > escaped, scripts as <tspan font-size="70%">
 * moved by a dy of sup points up or sub points down (as far as Pango
 * moves them at the label's size), and the text after a script moved
 * back to the baseline by a <tspan dy> (dy, not baseline-shift, which
 * Firefox ignores). */
int mob_markup_to_svg(const char *in, double sup, double sub, char *out,
	size_t cap, mob_render_error *err);

/* Plain UTF-8 text without scripts (for estimates and fallbacks). */
int mob_markup_to_plain(const char *in, char *out, size_t cap,
	mob_render_error *err);

/* Quote s as a double-quoted gnuplot string constant in which every
 * character other than letters, digits, space and -+.,:/()[]=*<>|!%
 * is an octal escape, so that no backquote, $, @, quote, backslash,
 * newline or ; reaches gnuplot's command parser. */
int mob_markup_gnuplot_quote(const char *s, char *out, size_t cap,
	mob_render_error *err);

/* Number of characters (UTF-8 code points) the plain text would show,
 * with script characters counted at 0.7. */
double mob_markup_width_em(const char *in);

#endif
