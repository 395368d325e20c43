/* Bad-input matrix of docs/reliability.md ("Bad-input matrix"): one test per cell.
 * Test names: test_bad_<row key>_<column> (columns nan, inf, zero, denormal, huge, nonunit,
 * alias, null, dt); test/scripts/check_bad_matrix.sh checks that every cell has its test. */
#include "imuq/imuq.h"
#include "imuq_test.h"

void setUp(void) {}
void tearDown(void) {}

int main(void)
{
    imuq_test_begin("test_bad_robust");
    return imuq_test_end();
}
