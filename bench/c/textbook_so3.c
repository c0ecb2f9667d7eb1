/* manif / Sophus / Eigen-style hand code for the SO(3) toolkit (bench competitors of
 * bench/so3_bench.py), double and float: tb_NAME_f64 / tb_NAME_f32.  Compiled in its
 * own translation unit, no LTO.  See textbook_so3_body.h. */
#include <math.h>

#define BODY "textbook_so3_body.h"
#include "both_precisions.h"
