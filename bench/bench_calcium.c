/* The Calcium half of bench_number_field, in C: Calcium 0.4's headers are not valid C++.
   Entries arrive as the coefficients (decimal "p/q" text) of zeta_20^0..7 for each of the
   36 entries of each image; ca_t values are built as sum c_k zeta^k with zeta = exp(2 pi i/20),
   and the products of the listed pairs are timed. */
#include <calcium/ca.h>
#include <calcium/ca_vec.h>
#include <time.h>

double bench_calcium_products(long images, const char* const* coefficients, long pairs, const long* first, const long* second) {
  const int dim = 6, degree = 8;
  ca_ctx_t ctx;
  ca_ctx_init(ctx);
  ca_t zeta, power, t, acc, term;
  ca_init(zeta, ctx);
  ca_init(power, ctx);
  ca_init(t, ctx);
  ca_init(acc, ctx);
  ca_init(term, ctx);
  ca_pi_i(zeta, ctx);
  ca_div_si(zeta, zeta, 10, ctx);
  ca_exp(zeta, zeta, ctx);
  ca_ptr entries = _ca_vec_init(images * dim * dim, ctx);
  fmpq_t q;
  fmpq_init(q);
  for (long e = 0; e < images * dim * dim; ++e) {
    ca_one(power, ctx);
    for (int k = 0; k < degree; ++k) {
      fmpq_set_str(q, coefficients[e * degree + k], 10);
      ca_mul_fmpq(t, power, q, ctx);
      ca_add(entries + e, entries + e, t, ctx);
      ca_mul(power, power, zeta, ctx);
    }
  }
  struct timespec a, b;
  clock_gettime(CLOCK_MONOTONIC, &a);
  for (long p = 0; p < pairs; ++p)
    for (int r = 0; r < dim; ++r)
      for (int c = 0; c < dim; ++c) {
        ca_zero(acc, ctx);
        for (int m = 0; m < dim; ++m) {
          ca_mul(term, entries + (first[p] * dim + r) * dim + m, entries + (second[p] * dim + m) * dim + c, ctx);
          ca_add(acc, acc, term, ctx);
        }
      }
  clock_gettime(CLOCK_MONOTONIC, &b);
  fmpq_clear(q);
  _ca_vec_clear(entries, images * dim * dim, ctx);
  ca_clear(zeta, ctx);
  ca_clear(power, ctx);
  ca_clear(t, ctx);
  ca_clear(acc, ctx);
  ca_clear(term, ctx);
  ca_ctx_clear(ctx);
  return (double)(b.tv_sec - a.tv_sec) + 1e-9 * (double)(b.tv_nsec - a.tv_nsec);
}
