// The cyclotomic polynomials and the field operations of cyclotomic.h that do not depend on N.
#include "cubemono/exact/cyclotomic.h"

#include <map>
#include <mutex>


namespace cubemono::cyclotomic_detail {

namespace {

// a / b for polynomials with b monic and the division exact (a = q b).
std::vector<Rational> exact_quotient(std::vector<Rational> a, const std::vector<Rational>& b) {
  const std::size_t db = b.size() - 1;
  std::vector<Rational> q(a.size() - db);
  for (std::size_t k = a.size(); k-- > db;) {
    const Rational lead = a[k];
    q[k - db] = lead;
    for (std::size_t j = 0; j <= db; ++j) a[k - db + j] -= lead * b[j];
  }
  for (std::size_t k = 0; k < db; ++k)
    if (a[k] != 0) throw std::logic_error("cyclotomic polynomial: a division left a remainder");
  return q;
}

std::vector<Rational> compute_phi(int n) {
  // x^n - 1 = prod_{d | n} Phi_d(x).
  std::vector<Rational> p(static_cast<std::size_t>(n) + 1);
  p[0] = -1;
  p[static_cast<std::size_t>(n)] = 1;
  for (int d = 1; d < n; ++d)
    if (n % d == 0) p = exact_quotient(p, cyclotomic_polynomial(d));
  return p;
}

}  // namespace

const std::vector<Rational>& cyclotomic_polynomial(int n) {
  if (n < 1) throw std::invalid_argument("cyclotomic_polynomial: n = " + std::to_string(n) + " is not positive");
  // Cached per n; a map's elements never move, so the references handed out stay valid.
  static std::map<int, std::vector<Rational>> cache;
  static std::recursive_mutex lock;
  std::lock_guard<std::recursive_mutex> guard(lock);
  auto it = cache.find(n);
  if (it == cache.end()) it = cache.emplace(n, compute_phi(n)).first;
  return it->second;
}

int euler_phi(int n) {
  int out = n;
  for (int m = n, p = 2; m > 1; ++p) {
    if (p * p > m) p = m;
    if (m % p == 0) {
      out -= out / p;
      while (m % p == 0) m /= p;
    }
  }
  return out;
}

const fmpq_poly_struct* cyclotomic_modulus(int n) {
  // One fmpq_poly per n, built from the Rational coefficients; std::map nodes never move. The
  // cache is never destroyed: a static map's destructor would free its nodes but not the FLINT
  // coefficients they point to (LeakSanitizer reports that), and a Cyclotomic with static storage
  // elsewhere may still reduce modulo Phi_n while statics are torn down.
  static std::map<int, fmpq_poly_struct>& cache = *new std::map<int, fmpq_poly_struct>();
  static std::mutex lock;
  std::lock_guard<std::mutex> guard(lock);
  auto it = cache.find(n);
  if (it == cache.end()) {
    const std::vector<Rational>& phi = cyclotomic_polynomial(n);
    it = cache.emplace(n, fmpq_poly_struct{}).first;
    fmpq_poly_init(&it->second);
    for (std::size_t k = 0; k < phi.size(); ++k) fmpq_poly_set_coeff_mpq(&it->second, static_cast<slong>(k), phi[k].get_mpq_t());
  }
  return &it->second;
}

std::string to_text(const std::vector<Rational>& c, const std::string& name) {
  std::string out;
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (c[k] == 0) continue;
    const bool negative = c[k] < 0;
    const Rational a = negative ? Rational(-c[k]) : c[k];
    out += out.empty() ? (negative ? "-" : "") : (negative ? " - " : " + ");
    if (k == 0) out += to_string(a);
    else {
      if (a != 1) out += to_string(a) + "*";
      out += name + (k == 1 ? "" : "^" + std::to_string(k));
    }
  }
  return out.empty() ? "0" : out;
}

}  // namespace cubemono::cyclotomic_detail
