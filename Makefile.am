ACLOCAL_AMFLAGS = -I m4
# Each layer's library sees only its own folder and the layers below it
# (DESIGN.md section 1), so an include across layers does not compile:
# theory and render are two leaves, scene sees both, the shell everything
# below it, main and the tests everything.  tests/layers.sh checks it.
THEORY_CPPFLAGS = -I$(top_srcdir)/src/theory
RENDER_CPPFLAGS = -I$(top_srcdir)/src/render
SCENE_CPPFLAGS = -I$(top_srcdir)/src/scene $(THEORY_CPPFLAGS) $(RENDER_CPPFLAGS)
SHELL_CPPFLAGS = -I$(top_srcdir)/src/shell $(SCENE_CPPFLAGS)
AM_CPPFLAGS = -I$(top_srcdir)/src $(SHELL_CPPFLAGS)
AM_CFLAGS = -std=gnu11 $(WARN_CFLAGS) $(OPENMP_CFLAGS) $(GSL_CFLAGS) $(COMPAT_CFLAGS)

# Automake's default "cru": binutils ar ignores 'u' in its default
# deterministic mode and says so for every library.
ARFLAGS = cr

noinst_LIBRARIES = libmobtheory.a libmobref.a libmobscene.a libmobshell.a libmobrender.a

# Special functions and theory: no printing, no globals, no files.
libmobtheory_a_SOURCES = \
	src/theory/result.h src/theory/dims.h \
	src/theory/params.c src/theory/params.h \
	src/theory/expint.c src/theory/expint.h \
	src/theory/quad.c src/theory/quad.h \
	src/theory/steady.c src/theory/steady.h \
	src/theory/steady_tables.c src/theory/steady_tables.h \
	src/theory/closed.c src/theory/closed.h \
	src/theory/unsteady.c src/theory/unsteady.h \
	src/theory/faddeeva.c src/theory/faddeeva.h \
	src/theory/bulk.c src/theory/bulk.h \
	src/theory/timedomain.c src/theory/timedomain.h \
	src/theory/fdt.c src/theory/fdt.h \
	src/theory/fdt_panels.c src/theory/fdt_panels.h \
	src/theory/model.c src/theory/model.h \
	src/theory/vacf_unsteady.c \
	src/theory/wall_unsteady.c src/theory/wall_unsteady.h \
	src/theory/derived.c src/theory/derived.h \
	src/theory/friction.c src/theory/friction.h \
	src/theory/parts.c src/theory/parts.h \
	src/theory/tension.c src/theory/tension.h \
	src/theory/viscous.c src/theory/viscous.h \
	src/theory/order.c src/theory/order.h \
	src/theory/wall_exact.c src/theory/wall_exact.h \
	src/theory/exact.c src/theory/exact.h src/theory/exact_table.c \
	src/theory/exact_cache.c \
	src/theory/exact_unsteady.c src/theory/exact_unsteady.h \
	src/theory/exact_inertia.c \
	src/theory/rotation.c src/theory/rotation.h \
	src/theory/rotation_td.c src/theory/rotation_td.h
libmobtheory_a_CPPFLAGS = $(THEORY_CPPFLAGS)

# Arb references (verify and tests).
libmobref_a_SOURCES = src/theory/reference.h \
	src/theory/ref_steady.c \
	src/theory/ref_unsteady.c \
	src/theory/ref_timedomain.c \
	src/theory/ref_parts.c \
	src/theory/ref_tension.c \
	src/theory/ref_viscous.c \
	src/theory/ref_order.c \
	src/theory/ref_wall_exact.c \
	src/theory/ref_rotation.c src/theory/ref_rotation.h
libmobref_a_CPPFLAGS = $(THEORY_CPPFLAGS)

# Scene layer: series, tables, bench and verify drivers.
libmobscene_a_SOURCES = \
	src/scene/quantity.c src/scene/quantity.h \
	src/scene/series.c src/scene/series.h \
	src/scene/guard.c src/scene/guard.h \
	src/scene/table.c src/scene/table.h \
	src/scene/bench.c src/scene/bench.h \
	src/scene/verify.c src/scene/verify.h \
	src/scene/refrows.c src/scene/refrows.h \
	src/scene/scene.c src/scene/scene.h \
	src/scene/estimate.c src/scene/estimate.h \
	src/scene/alias.c src/scene/alias.h \
	src/scene/simulate.c src/scene/simulate.h \
	src/scene/fit.c src/scene/fit.h
libmobscene_a_CPPFLAGS = $(SCENE_CPPFLAGS)
libmobscene_a_CFLAGS = $(AM_CFLAGS) $(CAIRO_CFLAGS) $(FFTW3_CFLAGS)

# Render: figure description, backend table, ticks and layout, Cairo,
# SVG and gnuplot backends.  Knows nothing of physics.
libmobrender_a_SOURCES = \
	src/render/figure.c src/render/figure.h \
	src/render/backend.h src/render/fail.c \
	src/render/atomic.c src/render/atomic.h \
	src/render/markup.c src/render/markup.h \
	src/render/axes.c src/render/axes.h \
	src/render/layout.c src/render/layout.h \
	src/render/render.c src/render/render.h \
	src/render/cairo.c src/render/cairo_text.h \
	src/render/svg.c \
	src/render/gnuplot.c
libmobrender_a_CPPFLAGS = $(RENDER_CPPFLAGS)
libmobrender_a_CFLAGS = $(AM_CFLAGS) $(CAIRO_CFLAGS)

# Shell: lexer, units, sets, command table, sessions.
libmobshell_a_SOURCES = \
	src/shell/lexer.c src/shell/lexer.h \
	src/shell/units.c src/shell/units.h \
	src/shell/sets.c src/shell/sets.h \
	src/shell/errors.c src/shell/errors.h \
	src/shell/options.c src/shell/options.h \
	src/shell/args.c src/shell/args.h \
	src/shell/commands.c src/shell/commands.h \
	src/shell/figures.c src/shell/figures.h \
	src/shell/session.c src/shell/session.h \
	src/shell/state.c src/shell/state.h \
	src/shell/interactive.c src/shell/interactive.h \
	src/shell/datafile.c src/shell/datafile.h \
	src/shell/estimate_cmd.c src/shell/estimate_cmd.h \
	src/shell/simulate_cmd.c src/shell/simulate_cmd.h \
	src/shell/fit_cmd.c src/shell/fit_cmd.h \
	src/shell/lines.c src/shell/lines.h
libmobshell_a_CPPFLAGS = $(SHELL_CPPFLAGS)

MOB_LIBS = libmobshell.a libmobscene.a libmobrender.a libmobref.a libmobtheory.a \
	$(CAIRO_LIBS) $(ARB_LIBS) $(FFTW3_LIBS) $(GSL_LIBS) $(READLINE_LIBS) $(OPENMP_CFLAGS) -lm

bin_PROGRAMS = mobsh
mobsh_SOURCES = src/main.c
mobsh_LDADD = $(MOB_LIBS)

noinst_HEADERS = src/cmplx_compat.h

# The libFuzzer harness (./configure --enable-fuzzing; scripts/fuzz).
if ENABLE_FUZZING
noinst_PROGRAMS = tests/fuzz/fuzz_session
endif
tests_fuzz_fuzz_session_SOURCES = tests/fuzz/fuzz_session.c
tests_fuzz_fuzz_session_LDADD = $(MOB_LIBS)
tests_fuzz_fuzz_session_LDFLAGS = -fsanitize=fuzzer

dist_man_MANS = man/mobsh.1
examplesdir = $(pkgdatadir)/examples
dist_examples_DATA = examples/fig1_msd.mob examples/fig2_distance.mob \
	examples/fig3_psd.mob examples/fig4_artificial.mob examples/fig5_rbc.mob \
	examples/fig6_unsteady.mob examples/fig7_bulk_inertia.mob \
	examples/fig8_vacf.mob examples/fig9_fit.mob examples/fig10_work_precision.mob \
	examples/fig11_finite_size.mob examples/fig12_tension.mob \
	examples/fig13_rotation.mob examples/fit_rbc.mob

# The figures of the README, made by the examples from this very build.
figures: mobsh$(EXEEXT)
	$(MKDIR_P) $(srcdir)/docs
	cd $(srcdir)/docs && for f in $(abs_srcdir)/examples/*.mob; do \
		$(abs_builddir)/mobsh$(EXEEXT) "$$f" || exit 1; done
.PHONY: figures

EXTRA_DIST = README.md scripts tests/scripts tests/run-scripts.sh \
	tests/scripts-1of2.sh tests/scripts-2of2.sh tests/steady_tables.sh \
	tests/layers.sh tests/statics.sh tests/runner.sh .ci man/mobsh.1.in tools

# Tests: unit tests against Arb (Check) and script tests of the language.
if HAVE_CHECK
TEST_UNITS = tests/test_expint tests/test_steady tests/test_closed tests/test_unsteady \
	tests/test_timedomain tests/test_fdt tests/test_model tests/test_units \
	tests/test_render tests/test_friction tests/test_table tests/test_verify \
	tests/test_wall_exact tests/test_order tests/test_fdt_panels tests/test_bench tests/test_bulk \
	tests/test_property tests/test_estimate tests/test_tension \
	tests/test_viscous \
	tests/test_simulate tests/test_fit tests/test_vacf_unsteady \
	tests/test_wall_unsteady \
	tests/test_rotation tests/test_exact \
	tests/test_exact_membrane \
	tests/test_exact_quantities \
	tests/test_exact_unsteady \
	tests/test_exact_inertia tests/test_quad
else
TEST_UNITS =
endif
check_PROGRAMS = $(TEST_UNITS) tests/pty_harness
tests_pty_harness_SOURCES = tests/pty_harness.c
# linked against the libraries: completion is checked against their tables
tests_pty_harness_LDADD = $(MOB_LIBS) -lutil
TEST_LIBS = $(MOB_LIBS) $(CHECK_LIBS)
TEST_CFLAGS = $(AM_CFLAGS) $(CHECK_CFLAGS)
tests_test_expint_SOURCES = tests/test_expint.c tests/tol.h tests/check_run.h
tests_test_expint_LDADD = $(TEST_LIBS)
tests_test_expint_CFLAGS = $(TEST_CFLAGS)
tests_test_quad_SOURCES = tests/test_quad.c tests/tol.h tests/check_run.h
tests_test_quad_LDADD = $(TEST_LIBS)
tests_test_quad_CFLAGS = $(TEST_CFLAGS)
tests_test_steady_SOURCES = tests/test_steady.c tests/tol.h tests/check_run.h
tests_test_steady_LDADD = $(TEST_LIBS)
tests_test_steady_CFLAGS = $(TEST_CFLAGS)
tests_test_closed_SOURCES = tests/test_closed.c tests/tol.h tests/check_run.h
tests_test_closed_LDADD = $(TEST_LIBS)
tests_test_closed_CFLAGS = $(TEST_CFLAGS)
tests_test_unsteady_SOURCES = tests/test_unsteady.c tests/tol.h tests/check_run.h
tests_test_unsteady_LDADD = $(TEST_LIBS)
tests_test_unsteady_CFLAGS = $(TEST_CFLAGS)
tests_test_timedomain_SOURCES = tests/test_timedomain.c tests/tol.h tests/check_run.h
tests_test_timedomain_LDADD = $(TEST_LIBS)
tests_test_timedomain_CFLAGS = $(TEST_CFLAGS)
tests_test_fdt_SOURCES = tests/test_fdt.c tests/tol.h tests/check_run.h
tests_test_fdt_LDADD = $(TEST_LIBS)
tests_test_fdt_CFLAGS = $(TEST_CFLAGS)
tests_test_friction_SOURCES = tests/test_friction.c tests/tol.h tests/check_run.h
tests_test_friction_LDADD = $(TEST_LIBS)
tests_test_friction_CFLAGS = $(TEST_CFLAGS)
tests_test_fdt_panels_SOURCES = tests/test_fdt_panels.c tests/tol.h tests/check_run.h
tests_test_fdt_panels_LDADD = $(TEST_LIBS)
tests_test_fdt_panels_CFLAGS = $(TEST_CFLAGS)
tests_test_order_SOURCES = tests/test_order.c tests/tol.h tests/check_run.h
tests_test_order_LDADD = $(TEST_LIBS)
tests_test_order_CFLAGS = $(TEST_CFLAGS)

tests_test_exact_SOURCES = tests/test_exact.c tests/tol.h tests/check_run.h \
	tests/physics_checks.c tests/physics_checks.h
tests_test_exact_LDADD = $(TEST_LIBS)
tests_test_exact_CFLAGS = $(TEST_CFLAGS)
tests_test_exact_membrane_SOURCES = tests/test_exact_membrane.c tests/tol.h tests/check_run.h \
	tests/physics_checks.c tests/physics_checks.h
tests_test_exact_membrane_LDADD = $(TEST_LIBS)
tests_test_exact_membrane_CFLAGS = $(TEST_CFLAGS)
tests_test_exact_quantities_SOURCES = tests/test_exact_quantities.c tests/tol.h tests/check_run.h
tests_test_exact_quantities_LDADD = $(TEST_LIBS)
tests_test_exact_quantities_CFLAGS = $(TEST_CFLAGS)
tests_test_exact_unsteady_SOURCES = tests/test_exact_unsteady.c tests/tol.h tests/check_run.h
tests_test_exact_unsteady_LDADD = $(TEST_LIBS)
tests_test_exact_unsteady_CFLAGS = $(TEST_CFLAGS)
tests_test_exact_inertia_SOURCES = tests/test_exact_inertia.c tests/check_run.h
tests_test_exact_inertia_LDADD = $(TEST_LIBS)
tests_test_exact_inertia_CFLAGS = $(TEST_CFLAGS)
tests_test_wall_exact_SOURCES = tests/test_wall_exact.c tests/tol.h tests/check_run.h
tests_test_wall_exact_LDADD = $(TEST_LIBS)
tests_test_wall_exact_CFLAGS = $(TEST_CFLAGS)
tests_test_verify_SOURCES = tests/test_verify.c tests/check_run.h
tests_test_verify_LDADD = $(TEST_LIBS)
tests_test_verify_CFLAGS = $(TEST_CFLAGS)
tests_test_bench_SOURCES = tests/test_bench.c tests/check_run.h
tests_test_bench_LDADD = $(TEST_LIBS)
tests_test_bench_CFLAGS = $(TEST_CFLAGS)
tests_test_property_SOURCES = tests/test_property.c tests/check_run.h
tests_test_property_LDADD = $(TEST_LIBS)
tests_test_property_CFLAGS = $(TEST_CFLAGS)
tests_test_model_SOURCES = tests/test_model.c tests/tol.h tests/check_run.h
tests_test_model_LDADD = $(TEST_LIBS)
tests_test_model_CFLAGS = $(TEST_CFLAGS)
tests_test_vacf_unsteady_SOURCES = tests/test_vacf_unsteady.c tests/tol.h tests/check_run.h
tests_test_vacf_unsteady_LDADD = $(TEST_LIBS)
tests_test_vacf_unsteady_CFLAGS = $(TEST_CFLAGS)
tests_test_wall_unsteady_SOURCES = tests/test_wall_unsteady.c tests/tol.h tests/check_run.h
tests_test_wall_unsteady_LDADD = $(TEST_LIBS)
tests_test_wall_unsteady_CFLAGS = $(TEST_CFLAGS)
tests_test_bulk_SOURCES = tests/test_bulk.c tests/tol.h tests/check_run.h
tests_test_bulk_LDADD = $(TEST_LIBS)
tests_test_bulk_CFLAGS = $(TEST_CFLAGS)
tests_test_units_SOURCES = tests/test_units.c tests/tol.h tests/check_run.h
tests_test_units_LDADD = $(TEST_LIBS)
tests_test_units_CFLAGS = $(TEST_CFLAGS)

tests_test_table_SOURCES = tests/test_table.c tests/check_run.h
tests_test_table_LDADD = $(TEST_LIBS)
tests_test_table_CFLAGS = $(TEST_CFLAGS)

tests_test_tension_SOURCES = tests/test_tension.c tests/tol.h tests/check_run.h \
	tests/physics_checks.c tests/physics_checks.h
tests_test_tension_LDADD = $(TEST_LIBS)
tests_test_tension_CFLAGS = $(TEST_CFLAGS)
tests_test_viscous_SOURCES = tests/test_viscous.c tests/tol.h tests/check_run.h \
	tests/physics_checks.c tests/physics_checks.h
tests_test_viscous_LDADD = $(TEST_LIBS)
tests_test_viscous_CFLAGS = $(TEST_CFLAGS)

tests_test_rotation_SOURCES = tests/test_rotation.c tests/tol.h tests/check_run.h
tests_test_rotation_LDADD = $(TEST_LIBS)
tests_test_rotation_CFLAGS = $(TEST_CFLAGS)

tests_test_estimate_SOURCES = tests/test_estimate.c tests/check_run.h
tests_test_estimate_LDADD = $(TEST_LIBS)
tests_test_estimate_CFLAGS = $(TEST_CFLAGS)

tests_test_simulate_SOURCES = tests/test_simulate.c tests/check_run.h
tests_test_simulate_LDADD = $(TEST_LIBS)
tests_test_simulate_CFLAGS = $(TEST_CFLAGS)

tests_test_fit_SOURCES = tests/test_fit.c tests/check_run.h
tests_test_fit_LDADD = $(TEST_LIBS)
tests_test_fit_CFLAGS = $(TEST_CFLAGS)

tests_test_render_SOURCES = tests/test_render.c tests/check_run.h
tests_test_render_LDADD = libmobrender.a $(CAIRO_LIBS) $(CHECK_LIBS) $(GSL_LIBS) -lm
tests_test_render_CFLAGS = $(AM_CFLAGS) $(CAIRO_CFLAGS) $(CHECK_CFLAGS)

# The script cases run in two shares at once (tests/run-scripts.sh,
# MOBSH_SHARD), listed first: make -j2 starts the longest tests first and
# the short ones fill the other core.  MOB_STATIC_TESTS run no code of ours
# (they compile, grep or generate; tests/runner.sh runs the script runner
# on stand-in cases): scripts/check runs MOB_RUNNING_TESTS in its
# sanitizer build (make check TESTS='$(MOB_RUNNING_TESTS)').
MOB_SCRIPT_TESTS = tests/scripts-1of2.sh tests/scripts-2of2.sh
MOB_STATIC_TESTS = tests/steady_tables.sh tests/layers.sh tests/statics.sh \
	tests/runner.sh
MOB_RUNNING_TESTS = $(MOB_SCRIPT_TESTS) $(TEST_UNITS) tests/pty_harness
TESTS = $(MOB_RUNNING_TESTS) $(MOB_STATIC_TESTS)
TESTS_ENVIRONMENT = MOBSH=$(abs_builddir)/mobsh srcdir=$(abs_srcdir); export MOBSH srcdir; \
	MOB_CC="$(CC)" MOB_CFLAGS="$(AM_CFLAGS) $(CFLAGS) $(CAIRO_CFLAGS)"; \
	MOB_THEORY_CPPFLAGS="$(THEORY_CPPFLAGS)" MOB_RENDER_CPPFLAGS="$(RENDER_CPPFLAGS)"; \
	MOB_SCENE_CPPFLAGS="$(SCENE_CPPFLAGS)" MOB_SHELL_CPPFLAGS="$(SHELL_CPPFLAGS)"; \
	export MOB_CC MOB_CFLAGS MOB_THEORY_CPPFLAGS MOB_RENDER_CPPFLAGS; \
	export MOB_SCENE_CPPFLAGS MOB_SHELL_CPPFLAGS;
