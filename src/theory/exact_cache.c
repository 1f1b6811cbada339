/* exact_cache.c - the projections of exact.h kept across the points of a
 * command (mob_exact_cache): one context per (direction, h, L), built at
 * first use and shared read-only by the threads that evaluate rows. */
#include <stdlib.h>
#include <string.h>
#include <threads.h>
#include <gsl/gsl_errno.h>
#include "exact.h"
#include "exact_unsteady.h"

/* A command evaluates one set (or one per figure curve); a scan over z0
 * has a new h at every point, which is not worth keeping: beyond the
 * slots, contexts are built per call as before. */
#define SLOTS 8
/* The unsteady solver's geometries are large near contact (56 MB at h
 * = 1.05 par): the cache stops adding them once they take this much. */
#define UGEOM_BYTES ((size_t)64 << 20)

struct mob_exact_cache {
	mtx_t lock;
	int n;
	mob_exact_ctx ctx[SLOTS];
	int L[SLOTS];
	/* the tables of Re Delta mu(omega) per set and direction: steady
	 * (exact_table.c) and with fluid inertia (exact_inertia.c) */
	int nt;
	struct table_slot {
		int inertia;	/* 0 steady, 1 with inertia, 2 its reference */
		const char *part;	/* one part alone, or NULL */
		mob_params p;
		mob_dir dir;
		mob_exact_table steady;
		mob_exact_inertia_table with_inertia;
	} table[SLOTS];
	/* the unsteady solver's polar rules per (direction, h) */
	int nu;
	size_t ubytes;
	struct ugeom_slot {
		mob_dir dir;
		double h;
		mob_exact_unsteady_geom *g;
	} ugeom[SLOTS];
};

int mob_exact_cache_new(mob_exact_cache **out)
{
	mob_exact_cache *c = calloc(1, sizeof *c);

	*out = NULL;
	if (!c)
		return GSL_ENOMEM;
	if (mtx_init(&c->lock, mtx_plain) != thrd_success) {
		free(c);
		return GSL_ENOMEM;
	}
	*out = c;
	return GSL_SUCCESS;
}

void mob_exact_cache_free(mob_exact_cache *c)
{
	if (!c)
		return;
	for (int i = 0; i < c->n; i++)
		mob_exact_ctx_free(&c->ctx[i]);
	for (int i = 0; i < c->nu; i++)
		mob_exact_unsteady_geom_free(c->ugeom[i].g);
	for (int i = 0; i < c->nt; i++)
		if (c->table[i].inertia)	/* 1 or 2 */
			mob_exact_inertia_table_free(&c->table[i].with_inertia);
		else
			mob_exact_table_free(&c->table[i].steady);
	mtx_destroy(&c->lock);
	free(c);
}

/* The slot of (dir, h, L), or -1.  Called with the lock held. */
static int slot_of(const mob_exact_cache *c, mob_dir dir, double h, int L)
{
	for (int i = 0; i < c->n; i++)
		if (c->ctx[i].dir == dir && c->ctx[i].h == h && c->L[i] == L)
			return i;
	return -1;
}

/* The cached context of (dir, h), built into a new slot when there is
 * none; NULL (status 0) when the slots are full.  The build holds the
 * lock, so threads asking for the same h wait for it instead of building
 * it again. */
static int cached(mob_exact_cache *c, mob_dir dir, double h,
		  const mob_exact_ctx **ctx)
{
	int L = mob_exact_degree(h), i, status = GSL_SUCCESS;

	*ctx = NULL;
	mtx_lock(&c->lock);
	i = slot_of(c, dir, h, L);
	if (i < 0 && c->n < SLOTS) {
		status = mob_exact_ctx_init(&c->ctx[c->n], dir, h);
		if (!status) {
			c->L[c->n] = L;
			i = c->n++;
		}
	}
	if (i >= 0)
		*ctx = &c->ctx[i];
	mtx_unlock(&c->lock);
	return status;
}

int mob_exact_cache_get(mob_exact_cache *c, mob_dir dir, double h,
			mob_exact_ctx *own, const mob_exact_ctx **ctx)
{
	int status;

	if (c) {
		status = cached(c, dir, h, ctx);
		if (status || *ctx)
			return status;
	}
	status = mob_exact_ctx_init(own, dir, h);
	*ctx = status ? NULL : own;
	return status;
}

/* The cached unsteady geometry of (dir, h), built into a new slot when
 * there is none (under the lock, as cached()); NULL when the slots are
 * full. */
static int cached_ugeom(mob_exact_cache *c, mob_dir dir, double h,
			const mob_exact_unsteady_geom **g)
{
	int status = GSL_SUCCESS, i;

	*g = NULL;
	mtx_lock(&c->lock);
	for (i = 0; i < c->nu; i++)
		if (c->ugeom[i].dir == dir && c->ugeom[i].h == h)
			break;
	if (i == c->nu && c->nu < SLOTS && c->ubytes < UGEOM_BYTES) {
		status = mob_exact_unsteady_geom_new(dir, h, mob_exact_degree(h),
						     &c->ugeom[i].g);
		if (!status) {
			c->ugeom[i].dir = dir;
			c->ugeom[i].h = h;
			c->ubytes += mob_exact_unsteady_geom_bytes(c->ugeom[i].g);
			c->nu++;
		}
	}
	if (i < c->nu)
		*g = c->ugeom[i].g;
	mtx_unlock(&c->lock);
	return status;
}

int mob_exact_cache_unsteady_geom(mob_exact_cache *c, mob_dir dir, double h,
				  mob_exact_unsteady_geom **own,
				  const mob_exact_unsteady_geom **g)
{
	int status;

	*own = NULL;
	if (c) {
		status = cached_ugeom(c, dir, h, g);
		if (status || *g)
			return status;
	}
	status = mob_exact_unsteady_geom_new(dir, h, mob_exact_degree(h), own);
	*g = *own;
	return status;
}

/* Builds the table of slot s (its kind, set and direction filled). */
static int slot_build(struct table_slot *s)
{
	if (s->inertia == 2)
		return mob_exact_inertia_table_build_reference(&s->p, s->dir,
							       &s->with_inertia);
	return s->inertia
		? mob_exact_inertia_table_build_part(&s->p, s->dir, s->part,
						     &s->with_inertia)
		: mob_exact_table_build_part(&s->p, s->dir, s->part,
					     &s->steady);
}

static int same_part(const char *a, const char *b)
{
	return a == b || (a && b && !strcmp(a, b));
}

/* The slot of (inertia, part, p, dir) in c, built when there is none
 * (NULL, status 0, when the slots are full).  A table depends on every
 * parameter that enters the kernels, so the key is the whole set. */
static int cached_table(mob_exact_cache *c, int inertia, const char *part,
			const mob_params *p, mob_dir dir,
			const struct table_slot **t)
{
	int i = -1, status = GSL_SUCCESS;

	*t = NULL;
	mtx_lock(&c->lock);
	for (int k = 0; k < c->nt && i < 0; k++)
		if (c->table[k].inertia == inertia && c->table[k].dir == dir &&
		    same_part(c->table[k].part, part) &&
		    mob_params_equal(&c->table[k].p, p))
			i = k;
	if (i < 0 && c->nt < SLOTS) {
		struct table_slot *s = &c->table[c->nt];

		s->inertia = inertia;
		s->part = part;
		s->p = *p;
		s->dir = dir;
		status = slot_build(s);
		if (!status)
			i = c->nt++;
	}
	if (i >= 0)
		*t = &c->table[i];
	mtx_unlock(&c->lock);
	return status;
}

int mob_exact_cache_part_table(mob_exact_cache *c, const mob_params *p,
			       mob_dir dir, const char *part,
			       mob_exact_table *own, const mob_exact_table **t)
{
	const struct table_slot *s;
	int status;

	if (c) {
		status = cached_table(c, 0, part, p, dir, &s);
		*t = s ? &s->steady : NULL;
		if (status || *t)
			return status;
	}
	status = mob_exact_table_build_part(p, dir, part, own);
	*t = status ? NULL : own;
	return status;
}

int mob_exact_cache_table(mob_exact_cache *c, const mob_params *p,
			  mob_dir dir, mob_exact_table *own,
			  const mob_exact_table **t)
{
	return mob_exact_cache_part_table(c, p, dir, NULL, own, t);
}

/* The inertial table of kind 1 (fast, of part or the whole: NULL) or 2
 * (reference, the whole membrane's). */
static int cache_inertia(mob_exact_cache *c, int kind, const char *part,
			 const mob_params *p, mob_dir dir,
			 mob_exact_inertia_table *own,
			 const mob_exact_inertia_table **t)
{
	const struct table_slot *s;
	int status;

	if (c) {
		status = cached_table(c, kind, part, p, dir, &s);
		*t = s ? &s->with_inertia : NULL;
		if (status || *t)
			return status;
	}
	status = kind == 2
		? mob_exact_inertia_table_build_reference(p, dir, own)
		: mob_exact_inertia_table_build_part(p, dir, part, own);
	*t = status ? NULL : own;
	return status;
}

int mob_exact_cache_inertia_table(mob_exact_cache *c, const mob_params *p,
				  mob_dir dir, mob_exact_inertia_table *own,
				  const mob_exact_inertia_table **t)
{
	return cache_inertia(c, 1, NULL, p, dir, own, t);
}

int mob_exact_cache_inertia_part_table(mob_exact_cache *c,
				       const mob_params *p, mob_dir dir,
				       const char *part,
				       mob_exact_inertia_table *own,
				       const mob_exact_inertia_table **t)
{
	return cache_inertia(c, 1, part, p, dir, own, t);
}

int mob_exact_cache_inertia_reference_table(
	mob_exact_cache *c, const mob_params *p, mob_dir dir,
	mob_exact_inertia_table *own, const mob_exact_inertia_table **t)
{
	return cache_inertia(c, 2, NULL, p, dir, own, t);
}
