#include "cubemono/ball/hermitian.h"

#include <flint/fmpq.h>

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace cubemono::ball {

PhaseTable::PhaseTable(long long D, slong prec) : D_(D), prec_(prec) {
  if (D <= 0) throw std::invalid_argument("PhaseTable: the denominator must be positive");
}

const Acb& PhaseTable::operator()(long long k) {
  k %= 2 * D_;
  if (k < 0) k += 2 * D_;
  auto it = cache_.find(k);
  if (it != cache_.end()) return it->second;
  Acb z;
  fmpq_t x;
  fmpq_init(x);
  fmpq_set_si(x, static_cast<slong>(k), static_cast<ulong>(D_));
  // exp(i pi x) = cos(pi x) + i sin(pi x), both enclosed for the rational x.
  arb_sin_cos_pi_fmpq(acb_imagref(z.get()), acb_realref(z.get()), x, prec_);
  fmpq_clear(x);
  return cache_.emplace(k, std::move(z)).first->second;
}

HermitianBallMatrix::HermitianBallMatrix(int n, slong prec)
    : n_(n), prec_(prec), columns_(static_cast<std::size_t>(n)), values_(static_cast<std::size_t>(n)) {
  if (n <= 0) throw std::invalid_argument("HermitianBallMatrix: the size must be positive");
}

void HermitianBallMatrix::add_diagonal(int i, long value) {
  if (finished_) throw std::logic_error("HermitianBallMatrix: entries added after finish()");
  Acb z;
  acb_set_si(z.get(), value);
  columns_.at(static_cast<std::size_t>(i)).push_back(i);
  values_[static_cast<std::size_t>(i)].push_back(std::move(z));
}

void HermitianBallMatrix::add_pair(int i, int j, long c, long long k, PhaseTable& phases) {
  Acb z;
  acb_mul_si(z.get(), phases(k).get(), c, prec_);
  add_entry_pair(i, j, std::move(z));
}

void HermitianBallMatrix::add_pair(int i, int j, const Arb& c, long long k, PhaseTable& phases) {
  Acb z;
  acb_mul_arb(z.get(), phases(k).get(), c.get(), prec_);
  add_entry_pair(i, j, std::move(z));
}

void HermitianBallMatrix::add_entry_pair(int i, int j, Acb z) {
  if (finished_) throw std::logic_error("HermitianBallMatrix: entries added after finish()");
  if (i == j) throw std::invalid_argument("HermitianBallMatrix: add_pair needs i != j");
  Acb w;
  acb_conj(w.get(), z.get());
  columns_.at(static_cast<std::size_t>(i)).push_back(j);
  values_[static_cast<std::size_t>(i)].push_back(std::move(z));
  columns_.at(static_cast<std::size_t>(j)).push_back(i);
  values_[static_cast<std::size_t>(j)].push_back(std::move(w));
}

void HermitianBallMatrix::finish() {
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    std::vector<std::size_t> order(columns_[i].size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return columns_[i][a] < columns_[i][b]; });
    std::vector<int> c;
    std::vector<Acb> v;
    for (std::size_t k : order) {
      // Two entries at one place (a diagonal added twice, two links between the same sites) add up.
      if (!c.empty() && c.back() == columns_[i][k]) {
        acb_add(v.back().get(), v.back().get(), values_[i][k].get(), prec_);
        continue;
      }
      c.push_back(columns_[i][k]);
      v.push_back(std::move(values_[i][k]));
    }
    columns_[i] = std::move(c);
    values_[i] = std::move(v);
  }
  finished_ = true;
}

void HermitianBallMatrix::multiply(const Eigen::MatrixXcd& x, AcbVector& y) const {
  if (!finished_) throw std::logic_error("HermitianBallMatrix: multiply before finish()");
  if (x.rows() != n_) throw std::invalid_argument("HermitianBallMatrix::multiply: sizes differ");
  const slong m = static_cast<slong>(x.cols());
  y = AcbVector(static_cast<slong>(n_) * m);
  std::size_t widest = 0;
  for (const auto& cols : columns_) widest = std::max(widest, cols.size());
  // Row i's entries and the x values they meet, contiguous, for one acb_dot (one rounding per
  // sum). The entries are Acb objects (one acb_struct each), hence the copy into an array.
  AcbVector row(static_cast<slong>(widest)), xe(static_cast<slong>(widest));
  for (int i = 0; i < n_; ++i) {
    const auto& cols = columns_[static_cast<std::size_t>(i)];
    const auto& vals = values_[static_cast<std::size_t>(i)];
    const auto len = static_cast<slong>(cols.size());
    for (slong e = 0; e < len; ++e) acb_set(row[e], vals[static_cast<std::size_t>(e)].get());
    for (slong c = 0; c < m; ++c) {
      for (slong e = 0; e < len; ++e) {
        const std::complex<double> v = x(cols[static_cast<std::size_t>(e)], c);
        acb_set_d_d(xe[e], v.real(), v.imag());  // exact: a double is a ball of radius 0
      }
      acb_dot(y[c * n_ + i], nullptr, 0, row[0], 1, xe[0], 1, len, prec_);
    }
  }
}

double HermitianBallMatrix::norm_bound() const {
  double largest = 0;
  Mag row, m;
  for (std::size_t i = 0; i < values_.size(); ++i) {
    mag_zero(row.get());
    for (const Acb& v : values_[i]) {
      acb_get_mag(m.get(), v.get());
      mag_add(row.get(), row.get(), m.get());
    }
    largest = std::max(largest, row.upper());
  }
  return largest;
}

}  // namespace cubemono::ball
