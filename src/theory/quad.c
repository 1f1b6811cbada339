/* PLACEHOLDER: being written. */
#include "quad.h"
