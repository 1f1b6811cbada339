/* exact_cache.c - the projections of exact.h kept across the points of a
 * command (mob_exact_cache): one context per (direction, h, L), built at
 * first use and shared read-only by the threads that evaluate rows. */
#include <stdlib.h>
#include <threads.h>
#include <gsl/gsl_errno.h>
#include "exact.h"

/* A command evaluates one set (or one per figure curve); a scan over z0
 * has a new h at every point, which is not worth keeping: beyond the
 * slots, contexts are built per call as before. */
#define SLOTS 8

struct mob_exact_cache {
	mtx_t lock;
	int n;
	mob_exact_ctx ctx[SLOTS];
	int L[SLOTS];
	/* the tables of Re Delta mu(omega) (exact_table.c), per set */
	int nt;
	mob_exact_table table[SLOTS];
	mob_params table_p[SLOTS];
	mob_dir table_dir[SLOTS];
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
	for (int i = 0; i < c->nt; i++)
		mob_exact_table_free(&c->table[i]);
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

/* The table of (p, dir) in c, built into a new slot when there is none
 * (NULL, status 0, when the slots are full).  A table depends on every
 * parameter that enters the kernels, so the key is the whole set. */
static int cached_table(mob_exact_cache *c, const mob_params *p, mob_dir dir,
			const mob_exact_table **t)
{
	int i = -1, status = GSL_SUCCESS;

	*t = NULL;
	mtx_lock(&c->lock);
	for (int k = 0; k < c->nt && i < 0; k++)
		if (c->table_dir[k] == dir && mob_params_equal(&c->table_p[k], p))
			i = k;
	if (i < 0 && c->nt < SLOTS) {
		status = mob_exact_table_build(p, dir, &c->table[c->nt]);
		if (!status) {
			c->table_p[c->nt] = *p;
			c->table_dir[c->nt] = dir;
			i = c->nt++;
		}
	}
	if (i >= 0)
		*t = &c->table[i];
	mtx_unlock(&c->lock);
	return status;
}

int mob_exact_cache_table(mob_exact_cache *c, const mob_params *p,
			  mob_dir dir, mob_exact_table *own,
			  const mob_exact_table **t)
{
	int status;

	if (c) {
		status = cached_table(c, p, dir, t);
		if (status || *t)
			return status;
	}
	status = mob_exact_table_build(p, dir, own);
	*t = status ? NULL : own;
	return status;
}
