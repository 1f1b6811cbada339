/* check_run.h - the one way every unit-test program runs its suite:
 * GSL's abort-on-error handler off (the theory checks statuses), all
 * tests run, the exit status says whether any failed. */
#ifndef MOB_CHECK_RUN_H
#define MOB_CHECK_RUN_H

#include <check.h>
#include <stdlib.h>
#include <gsl/gsl_errno.h>

static inline int mob_check_run(Suite *suite)
{
	SRunner *sr = srunner_create(suite);
	int failed;

	gsl_set_error_handler_off();
	srunner_run_all(sr, CK_NORMAL);
	failed = srunner_ntests_failed(sr);
	srunner_free(sr);
	return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}

#endif
