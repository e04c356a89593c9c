// GCC's -fsanitize-coverage=trace-cmp also reports floating-point comparisons, through two
// hooks that libFuzzer does not define (it traces integer comparisons only): empty ones.
// (Harmless under clang, which never calls them.)
extern "C" {
void __sanitizer_cov_trace_cmpf(float, float) {}
void __sanitizer_cov_trace_cmpd(double, double) {}
}
