/* Textbook C versions of the seed's formulas (bench competitors), double and
 * float: tb_NAME_f64 / tb_NAME_f32.  See textbook_body.h. */
#include <math.h>

#include "textbook.h"

#define T double
#define F(name) tb_##name##_f64
#define M(fn) fn
#include "textbook_body.h"
#undef T
#undef F
#undef M

#define T float
#define F(name) tb_##name##_f32
#define M(fn) fn##f
#include "textbook_body.h"
#undef T
#undef F
#undef M
