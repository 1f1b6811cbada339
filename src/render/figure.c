/* figure.c - palette, reference styles and sizes. */
#include <math.h>

#include "figure.h"

const unsigned mob_figure_palette[MOB_COLOUR_COUNT] = {
	0x000000, 0xE69F00, 0x56B4E9, 0x009E73,
	0xF0E442, 0x0072B2, 0xD55E00, 0xCC79A7,
};

mob_style mob_figure_style_bulk(void)
{
	return (mob_style){.colour = MOB_COLOUR_BLACK, .dash = MOB_DASH_DASHED};
}

mob_style mob_figure_style_wall(void)
{
	return (mob_style){.colour = MOB_COLOUR_BLUE, .dash = MOB_DASH_DASHDOT};
}

int mob_figure_dash(const mob_style *st, double *width, double pattern[4])
{
	static const double dashed[] = {6, 3}, dashdot[] = {6, 2.5, 1.2, 2.5},
		dotted[] = {0.1, 2.5};
	double w = st->width > 0 ? st->width : 1.5, k = w > 1.5 ? w / 1.5 : 1;
	const double *pat = NULL;
	int n = 0;
	switch (st->dash) {
	case MOB_DASH_DASHED: pat = dashed; n = 2; break;
	case MOB_DASH_DASHDOT: pat = dashdot; n = 4; break;
	case MOB_DASH_DOTTED: pat = dotted; n = 2; break;
	default: break;
	}
	for (int i = 0; i < n; i++)
		pattern[i] = pat[i] * k;
	*width = w;
	return n;
}

unsigned mob_figure_colour(int colour)
{
	return mob_figure_palette[colour >= 0 && colour < MOB_COLOUR_COUNT
		? colour : 0];
}

mob_stroke mob_figure_stroke(const mob_style *st)
{
	mob_stroke k;
	k.rgb = mob_figure_colour(st->colour);
	k.ndash = mob_figure_dash(st, &k.width, k.dash);
	k.round_caps = st->dash == MOB_DASH_DOTTED;
	return k;
}

mob_stroke mob_figure_marker_stroke(const mob_style *st)
{
	mob_style line = *st;
	line.dash = MOB_DASH_SOLID;
	line.width = 1;
	return mob_figure_stroke(&line);
}

static double figure_dpi(const mob_figure *fig)
{
	return fig->dpi > 0 ? fig->dpi : 96;
}

void mob_figure_size_pt(const mob_figure *fig, double *w, double *h)
{
	double fw = fig->width > 0 ? fig->width : 800;
	double fh = fig->height > 0 ? fig->height : 600;
	if (fig->unit == MOB_SIZE_INCHES && fig->width > 0 && fig->height > 0) {
		*w = fw * 72;
		*h = fh * 72;
	} else {
		*w = fw * 72 / figure_dpi(fig);
		*h = fh * 72 / figure_dpi(fig);
	}
}

void mob_figure_size_px(const mob_figure *fig, int *w, int *h)
{
	double pw, ph;
	mob_figure_size_pt(fig, &pw, &ph);
	*w = (int)lround(pw * figure_dpi(fig) / 72);
	*h = (int)lround(ph * figure_dpi(fig) / 72);
}
