AC_PREREQ([2.69])
AC_INIT([mobsh], [0.1.0], [], [mobsh])
AC_CONFIG_SRCDIR([src/main.c])
AC_CONFIG_AUX_DIR([build-aux])
AC_CONFIG_HEADERS([config.h])
AM_INIT_AUTOMAKE([foreign subdir-objects -Wall -Werror parallel-tests color-tests])
AM_SILENT_RULES([yes])

AC_PROG_CC
AM_PROG_AR
AC_PROG_RANLIB
AC_OPENMP

AC_ARG_ENABLE([werror],
  [AS_HELP_STRING([--enable-werror], [treat compiler warnings as errors])],
  [], [enable_werror=no])
WARN_CFLAGS="-Wall -Wextra"
AS_IF([test "x$enable_werror" = xyes], [WARN_CFLAGS="$WARN_CFLAGS -Werror"])
AC_SUBST([WARN_CFLAGS])

AC_ARG_ENABLE([sanitizers],
  [AS_HELP_STRING([--enable-sanitizers],
     [build with AddressSanitizer and UndefinedBehaviorSanitizer])],
  [], [enable_sanitizers=no])
AS_IF([test "x$enable_sanitizers" = xyes], [
  SANITIZE_FLAGS="-fsanitize=address,undefined -fno-omit-frame-pointer"
  CFLAGS="$CFLAGS $SANITIZE_FLAGS"
  LDFLAGS="$LDFLAGS $SANITIZE_FLAGS"])

PKG_PROG_PKG_CONFIG
PKG_CHECK_MODULES([GSL], [gsl])
PKG_CHECK_MODULES([CAIRO], [cairo pangocairo], [],
  [AC_MSG_ERROR([Cairo/Pango not found (Debian: libcairo2-dev libpango1.0-dev)])])
PKG_CHECK_MODULES([READLINE], [readline], [],
  [AC_CHECK_LIB([readline], [readline], [READLINE_LIBS=-lreadline],
     [AC_MSG_ERROR([GNU Readline not found (Debian: libreadline-dev)])])])
PKG_CHECK_MODULES([CHECK], [check], [have_check=yes], [have_check=no])
AM_CONDITIONAL([HAVE_CHECK], [test "x$have_check" = xyes])

dnl Arb ships no .pc file: look for the header and the library by hand.
AC_CHECK_HEADER([acb_hypgeom.h], [],
  [AC_MSG_ERROR([Arb not found (Debian: libflint-arb-dev)])])
AC_CHECK_LIB([flint-arb], [acb_hypgeom_expint], [ARB_LIBS="-lflint-arb -lflint"],
  [AC_CHECK_LIB([arb], [acb_hypgeom_expint], [ARB_LIBS="-larb -lflint"],
     [AC_MSG_ERROR([Arb library not found (Debian: libflint-arb-dev)])], [-lflint])],
  [-lflint])
AC_SUBST([ARB_LIBS])

AC_CHECK_LIB([m], [cos])

AC_CONFIG_FILES([Makefile])
AC_OUTPUT
