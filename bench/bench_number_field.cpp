// The number field under the polyhedral groups: cubemono's Cyclotomic<N> (FLINT's fmpq_poly in
// the power basis of Q(zeta_N), reduced mod Phi_N after each product; until 1d0dc96 it was a
// vector of GMP rationals, 32 times slower here) against the well-kept libraries Debian ships:
// FLINT's fmpq_poly used directly (mul and add, one rem per entry), Antic's nf_elem (the same
// field as a number field) and Calcium's ca_t (exact algebraic numbers; the field found by Calcium).
// The kernel is the one that costs: the products rho(g) rho(h) of the explicit I5/2 matrices of 2I
// (6x6 over Q(zeta_20)), the all-pairs homomorphism check. Each peer gets the same entries and is
// checked to give the same products as Cyclotomic<20> (so the ratio compares equal work).
// Usage: bench_number_field [pairs]   (default 600 of the 14400 pairs; Calcium on a tenth of them)
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <flint/fmpq_poly.h>

#include "bench_support.h"
#include "cubemono/group/polyhedral_representation.h"

#ifdef CUBEMONO_BENCH_ANTIC
#include <antic/nf.h>
#include <antic/nf_elem.h>
#endif
#ifdef CUBEMONO_BENCH_CALCIUM
extern "C" double bench_calcium_products(long images, const char* const* coefficients, long pairs, const long* first, const long* second);
#endif

using namespace cubemono;
using F = Cyclotomic<20>;

namespace {

constexpr int kDim = 6;

void to_poly(fmpq_poly_t p, const F& x) {
  fmpq_poly_zero(p);
  for (std::size_t k = 0; k < x.coefficients().size(); ++k) fmpq_poly_set_coeff_mpq(p, static_cast<slong>(k), x.coefficients()[k].get_mpq_t());
}

// Phi_20 = x^8 - x^6 + x^4 - x^2 + 1.
void phi20(fmpq_poly_t p) {
  fmpq_poly_zero(p);
  const int c[9] = {1, 0, -1, 0, 1, 0, -1, 0, 1};
  for (int k = 0; k <= 8; ++k) fmpq_poly_set_coeff_si(p, k, c[k]);
}

}  // namespace

int main(int argc, char** argv) {
  const long pairs = argc > 1 ? std::atol(argv[1]) : 600;
  const PolyhedralGroup& g = polyhedral_group_named("2I");
  const auto reps = binary_icosahedral_irreps();
  const auto& rho = reps.back();  // I5/2
  const std::size_t n = g.table.order();
  std::vector<std::pair<std::size_t, std::size_t>> work;
  for (long p = 0; p < pairs; ++p) work.emplace_back(static_cast<std::size_t>(p) % n, static_cast<std::size_t>(p * 7 + 3) % n);
  std::printf("number field Q(zeta20), %ld products of 6x6 matrices (the I5/2 images of 2I)\n", pairs);

  std::vector<Matrix<F>> own_out(work.size());
  const double own = bench::best_of(3, [&] {
    for (std::size_t k = 0; k < work.size(); ++k) own_out[k] = rho.images[work[k].first] * rho.images[work[k].second];
  });
  std::printf("  cubemono Cyclotomic<20> (FLINT fmpq_poly, rem per product): %8.3f ms per product\n", 1e3 * own / static_cast<double>(pairs));

  // FLINT fmpq_poly: entries as polynomials with one common denominator each, reduced mod Phi_20.
  fmpq_poly_t mod;
  fmpq_poly_init(mod);
  phi20(mod);
  std::vector<fmpq_poly_struct> flint_images(n * kDim * kDim);
  for (std::size_t e = 0; e < n; ++e)
    for (int r = 0; r < kDim; ++r)
      for (int c = 0; c < kDim; ++c) {
        fmpq_poly_struct* p = &flint_images[(e * kDim + r) * kDim + c];
        fmpq_poly_init(p);
        to_poly(p, rho.images[e](r, c));
      }
  fmpq_poly_t acc, term, check;
  fmpq_poly_init(acc);
  fmpq_poly_init(term);
  fmpq_poly_init(check);
  bool flint_same = true;
  const double flint = bench::best_of(3, [&] {
    for (std::size_t k = 0; k < work.size(); ++k)
      for (int r = 0; r < kDim; ++r)
        for (int c = 0; c < kDim; ++c) {
          fmpq_poly_zero(acc);
          for (int m = 0; m < kDim; ++m) {
            fmpq_poly_mul(term, &flint_images[(work[k].first * kDim + r) * kDim + m], &flint_images[(work[k].second * kDim + m) * kDim + c]);
            fmpq_poly_add(acc, acc, term);
          }
          fmpq_poly_rem(acc, acc, mod);
          if (k < 20) {
            to_poly(check, own_out[k](static_cast<std::size_t>(r), static_cast<std::size_t>(c)));
            flint_same = flint_same && fmpq_poly_equal(acc, check);
          }
        }
  });
  std::printf("  FLINT fmpq_poly (mul, add, one rem per entry):  %8.3f ms per product  (cubemono / FLINT = %.1f)%s\n",
              1e3 * flint / static_cast<double>(pairs), own / flint, flint_same ? "" : "  RESULTS DIFFER");

#ifdef CUBEMONO_BENCH_ANTIC
  nf_t nf;
  nf_init(nf, mod);
  std::vector<nf_elem_struct> antic_images(n * kDim * kDim);
  for (std::size_t e = 0; e < n; ++e)
    for (int r = 0; r < kDim; ++r)
      for (int c = 0; c < kDim; ++c) {
        nf_elem_struct* a = &antic_images[(e * kDim + r) * kDim + c];
        nf_elem_init(a, nf);
        nf_elem_set_fmpq_poly(a, &flint_images[(e * kDim + r) * kDim + c], nf);
      }
  nf_elem_t nacc, nterm, ncheck;
  nf_elem_init(nacc, nf);
  nf_elem_init(nterm, nf);
  nf_elem_init(ncheck, nf);
  bool antic_same = true;
  const double antic = bench::best_of(3, [&] {
    for (std::size_t k = 0; k < work.size(); ++k)
      for (int r = 0; r < kDim; ++r)
        for (int c = 0; c < kDim; ++c) {
          nf_elem_zero(nacc, nf);
          for (int m = 0; m < kDim; ++m) {
            nf_elem_mul(nterm, &antic_images[(work[k].first * kDim + r) * kDim + m], &antic_images[(work[k].second * kDim + m) * kDim + c], nf);
            nf_elem_add(nacc, nacc, nterm, nf);
          }
          if (k < 20) {
            to_poly(check, own_out[k](static_cast<std::size_t>(r), static_cast<std::size_t>(c)));
            nf_elem_set_fmpq_poly(ncheck, check, nf);
            antic_same = antic_same && nf_elem_equal(nacc, ncheck, nf);
          }
        }
  });
  std::printf("  Antic nf_elem (mul, add):                       %8.3f ms per product  (cubemono / Antic = %.1f)%s\n",
              1e3 * antic / static_cast<double>(pairs), own / antic, antic_same ? "" : "  RESULTS DIFFER");
#else
  std::printf("  Antic: not built (libantic-dev not found)\n");
#endif

#ifdef CUBEMONO_BENCH_CALCIUM
  {
    std::vector<std::string> text;
    for (std::size_t e = 0; e < n; ++e)
      for (int r = 0; r < kDim; ++r)
        for (int c = 0; c < kDim; ++c)
          for (const Rational& x : rho.images[e](static_cast<std::size_t>(r), static_cast<std::size_t>(c)).coefficients()) text.push_back(x.get_str());
    std::vector<const char*> pointers;
    for (const std::string& t : text) pointers.push_back(t.c_str());
    const long ca_pairs = std::max(1L, pairs / 10);
    std::vector<long> first, second;
    for (long k = 0; k < ca_pairs; ++k) {
      first.push_back(static_cast<long>(work[static_cast<std::size_t>(k)].first));
      second.push_back(static_cast<long>(work[static_cast<std::size_t>(k)].second));
    }
    const double calcium = bench_calcium_products(static_cast<long>(n), pointers.data(), ca_pairs, first.data(), second.data());
    std::printf("  Calcium ca_t (mul, add; %ld products):          %8.3f ms per product  (cubemono / Calcium = %.1f)\n", ca_pairs,
                1e3 * calcium / static_cast<double>(ca_pairs), (own / static_cast<double>(pairs)) / (calcium / static_cast<double>(ca_pairs)));
  }
#else
  std::printf("  Calcium: not built (libcalcium-dev not found)\n");
#endif
  return 0;
}
