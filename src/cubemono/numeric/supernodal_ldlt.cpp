// The supernodal LDL^H of supernodal_ldlt.h: symbolic analysis, left-looking numeric
// factorization, triangular solves and the quantities of the backward-error bound.
#include "cubemono/numeric/supernodal_ldlt.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace cubemono::detail {

namespace {

// The elimination tree of a's pattern (Liu's algorithm with path compression; only the entries
// above the diagonal are read, both triangles being stored).
std::vector<int> elimination_tree(const SupernodalLDLT::Sparse& a) {
  const int n = static_cast<int>(a.cols());
  std::vector<int> parent(n, -1), ancestor(n, -1);
  for (int k = 0; k < n; ++k)
    for (SupernodalLDLT::Sparse::InnerIterator it(a, k); it; ++it) {
      int i = static_cast<int>(it.row());
      while (i != -1 && i < k) {
        const int next = ancestor[i];
        ancestor[i] = k;
        if (next == -1) parent[i] = k;
        i = next;
      }
    }
  return parent;
}

// A postorder of the forest `parent` (children before their parent, each subtree contiguous):
// order[new] = old.
std::vector<int> tree_postorder(const std::vector<int>& parent) {
  const int n = static_cast<int>(parent.size());
  std::vector<int> head(n, -1), next(n, -1), order, stack;
  order.reserve(n);
  for (int j = n - 1; j >= 0; --j)  // children listed in increasing order
    if (parent[j] != -1) {
      next[j] = head[parent[j]];
      head[parent[j]] = j;
    }
  for (int root = 0; root < n; ++root) {
    if (parent[root] != -1) continue;
    stack.push_back(root);
    while (!stack.empty()) {
      const int p = stack.back();
      const int child = head[p];
      if (child == -1) {
        stack.pop_back();
        order.push_back(p);
      } else {
        head[p] = next[child];
        stack.push_back(child);
      }
    }
  }
  return order;
}

// CHOLMOD's relaxed amalgamation (cholmod_super.c's defaults).
bool worth_merging(double columns, double zero_fraction) {
  if (columns <= 4) return true;
  return (columns <= 16 && zero_fraction < 0.8) || (columns <= 48 && zero_fraction < 0.1) || zero_fraction < 0.05;
}

// Dense LDL^H without pivoting of the leading `cols` columns of the column-major panel p
// (rows x cols, leading dimension rows): on return its strictly lower part holds L (the rows below
// the diagonal block included) and d[0..cols) the pivots. Blocked: each block of columns is
// factored by rank-one updates over all the panel's rows, then the columns right of it are updated
// by one matrix product. False at a zero or non-finite pivot.
bool factor_panel(Eigen::Map<Eigen::MatrixXcd>& p, Eigen::Index cols, double* d) {
  constexpr Eigen::Index kBlock = 48;
  const Eigen::Index rows = p.rows();
  Eigen::MatrixXcd w;
  for (Eigen::Index k0 = 0; k0 < cols; k0 += kBlock) {
    const Eigen::Index k1 = std::min(k0 + kBlock, cols);
    for (Eigen::Index j = k0; j < k1; ++j) {
      const double pivot = p(j, j).real();
      if (!(pivot != 0) || !std::isfinite(pivot)) return false;
      d[j] = pivot;
      const Eigen::Index below = rows - j - 1;
      for (Eigen::Index c = j + 1; c < k1; ++c) {
        const std::complex<double> s = std::conj(p(c, j)) / pivot;
        p.col(c).tail(rows - c) -= p.col(j).tail(rows - c) * s;
      }
      p.col(j).tail(below) /= pivot;
    }
    if (k1 < cols) {
      const Eigen::Index m = cols - k1, bw = k1 - k0;
      w = p.block(k1, k0, m, bw) * Eigen::Map<const Eigen::VectorXd>(d + k0, bw).asDiagonal();
      p.block(k1, k1, rows - k1, m).noalias() -= p.block(k1, k0, rows - k1, bw) * w.adjoint();
    }
  }
  return true;
}

}  // namespace

void SupernodalLDLT::analyze(const Sparse& a) {
  if (a.rows() != a.cols() || !a.isCompressed())
    throw std::invalid_argument("SupernodalLDLT: the matrix is not square and compressed");
  n_ = a.cols();
  const int n = static_cast<int>(n_);
  const std::vector<int> parent_old = elimination_tree(a);
  old_of_ = tree_postorder(parent_old);
  std::vector<int> new_of(n);
  for (int j = 0; j < n; ++j) new_of[old_of_[j]] = j;
  std::vector<int> parent(n, -1);
  for (int j = 0; j < n; ++j)
    if (parent_old[old_of_[j]] != -1) parent[j] = new_of[parent_old[old_of_[j]]];

  // Column counts of L below the diagonal: row k of L has an entry in each column met on the
  // walks up the tree from the entries of A's row k (Eigen's analyzePattern does the same).
  std::vector<long> below(n, 0);
  {
    std::vector<int> mark(n, -1);
    for (int k = 0; k < n; ++k) {
      mark[k] = k;
      for (Sparse::InnerIterator it(a, old_of_[k]); it; ++it) {
        int i = new_of[it.row()];
        if (i >= k) continue;
        while (mark[i] != k) {
          ++below[i];
          mark[i] = k;
          i = parent[i];
        }
      }
    }
  }

  // Fundamental supernodes, then relaxed amalgamation from the last one down.
  std::vector<int> fund_first;
  for (int j = 0; j < n; ++j)
    if (j == 0 || parent[j - 1] != j || below[j - 1] != below[j] + 1) fund_first.push_back(j);
  const int nf = static_cast<int>(fund_first.size());
  fund_first.push_back(n);
  std::vector<int> fund_of(n);
  for (int s = 0; s < nf; ++s)
    for (int j = fund_first[s]; j < fund_first[s + 1]; ++j) fund_of[j] = s;
  std::vector<double> block_cols(nf), block_rows(nf), block_true(nf);
  std::vector<char> head(nf, 1);
  for (int s = 0; s < nf; ++s) {
    block_cols[s] = fund_first[s + 1] - fund_first[s];
    block_rows[s] = static_cast<double>(below[fund_first[s]] + 1);
    double t = 0;
    for (int j = fund_first[s]; j < fund_first[s + 1]; ++j) t += static_cast<double>(below[j] + 1);
    block_true[s] = t;
  }
  for (int s = nf - 2; s >= 0; --s) {
    const int last = fund_first[s + 1] - 1;
    if (parent[last] == -1 || fund_of[parent[last]] != s + 1) continue;
    const double cols = block_cols[s] + block_cols[s + 1], rows = block_cols[s] + block_rows[s + 1];
    const double stored = cols * rows - cols * (cols - 1) / 2, truth = block_true[s] + block_true[s + 1];
    if (!worth_merging(cols, (stored - truth) / stored)) continue;
    block_cols[s] = cols;
    block_rows[s] = rows;
    block_true[s] = truth;
    head[s + 1] = 0;
  }
  first_.clear();
  for (int s = 0; s < nf; ++s)
    if (head[s]) first_.push_back(fund_first[s]);
  const int ns = static_cast<int>(first_.size());
  first_.push_back(n);
  super_of_.assign(n, 0);
  for (int s = 0; s < ns; ++s)
    for (int j = first_[s]; j < first_[s + 1]; ++j) super_of_[j] = s;

  // Row patterns: a supernode's own columns, then A's rows below them and its children's rows
  // below them (children come first in the postorder).
  std::vector<int> child_head(ns, -1), child_next(ns, -1);
  for (int s = ns - 1; s >= 0; --s) {
    const int p = parent[first_[s + 1] - 1];
    if (p == -1) continue;
    child_next[s] = child_head[super_of_[p]];
    child_head[super_of_[p]] = s;
  }
  row_start_.assign(ns + 1, 0);
  rows_.clear();
  std::vector<int> mark(n, -1), extra;
  for (int s = 0; s < ns; ++s) {
    const int f = first_[s], l = first_[s + 1] - 1;
    row_start_[s] = rows_.size();
    for (int j = f; j <= l; ++j) rows_.push_back(j);
    extra.clear();
    auto add = [&](int i) {
      if (i > l && mark[i] != s) {
        mark[i] = s;
        extra.push_back(i);
      }
    };
    for (int j = f; j <= l; ++j)
      for (Sparse::InnerIterator it(a, old_of_[j]); it; ++it) add(new_of[it.row()]);
    for (int c = child_head[s]; c != -1; c = child_next[c])
      for (std::size_t t = row_start_[c]; t < row_start_[c + 1]; ++t) add(rows_[t]);
    std::sort(extra.begin(), extra.end());
    rows_.insert(rows_.end(), extra.begin(), extra.end());
    row_start_[s + 1] = rows_.size();
  }
  value_start_.assign(ns + 1, 0);
  std::vector<std::size_t> row_count(n, 0);
  for (int s = 0; s < ns; ++s) {
    const std::size_t cols = first_[s + 1] - first_[s], nrow = row_start_[s + 1] - row_start_[s];
    value_start_[s + 1] = value_start_[s] + cols * nrow;
    for (std::size_t t = 0; t < nrow; ++t) row_count[rows_[row_start_[s] + t]] += std::min(t + 1, cols);
  }
  max_row_count_ = n ? *std::max_element(row_count.begin(), row_count.end()) : 0;
  max_rows_ = 0;
  for (int s = 0; s < ns; ++s) max_rows_ = std::max(max_rows_, row_start_[s + 1] - row_start_[s]);

  // Where each stored entry of a (on or below the diagonal, in the new order) goes.
  auto place = [&](int i, int j) {
    const int s = super_of_[j];
    const auto begin = rows_.begin() + static_cast<std::ptrdiff_t>(row_start_[s]);
    const auto end = rows_.begin() + static_cast<std::ptrdiff_t>(row_start_[s + 1]);
    const auto local_row = std::lower_bound(begin, end, i) - begin;
    return static_cast<std::ptrdiff_t>(value_start_[s]) + (j - first_[s]) * (end - begin) + local_row;
  };
  scatter_.assign(static_cast<std::size_t>(a.nonZeros()), -1);
  for (int oc = 0; oc < n; ++oc)
    for (Sparse::InnerIterator it(a, oc); it; ++it) {
      const int i = new_of[it.row()], j = new_of[oc];
      if (i >= j) scatter_[static_cast<std::size_t>(&it.value() - a.valuePtr())] = place(i, j);
    }
  diagonal_.resize(n);
  for (int j = 0; j < n; ++j) diagonal_[j] = place(j, j);
  values_.assign(value_start_[ns], Complex(0));
  d_.resize(n_);
}

bool SupernodalLDLT::factorize(const Sparse& a, double shift) {
  if (a.cols() != n_ || scatter_.size() != static_cast<std::size_t>(a.nonZeros()))
    throw std::invalid_argument("SupernodalLDLT: the matrix is not the analyzed one");
  std::fill(values_.begin(), values_.end(), Complex(0));
  for (std::size_t k = 0; k < scatter_.size(); ++k)
    if (scatter_[k] >= 0) values_[static_cast<std::size_t>(scatter_[k])] += a.valuePtr()[k];
  for (Eigen::Index j = 0; j < n_; ++j) values_[static_cast<std::size_t>(diagonal_[j])] -= shift;

  const int ns = static_cast<int>(supernodes());
  // Supernode d, once factored, waits in the list of the supernode holding its next unused row
  // (rows_[row_start_[d] + next_row[d]]): that is the next supernode it updates.
  std::vector<int> waiting(ns, -1), link(ns, -1);
  std::vector<std::size_t> next_row(ns, 0);
  std::vector<int> local(static_cast<std::size_t>(n_), -1);
  Eigen::MatrixXcd w, c;
  for (int s = 0; s < ns; ++s) {
    const int f = first_[s], l = first_[s + 1] - 1;
    const Eigen::Index cols = l - f + 1;
    const std::size_t r0 = row_start_[s];
    const Eigen::Index nrow = static_cast<Eigen::Index>(row_start_[s + 1] - r0);
    for (Eigen::Index t = 0; t < nrow; ++t) local[rows_[r0 + t]] = static_cast<int>(t);
    Eigen::Map<Eigen::MatrixXcd> panel(values_.data() + value_start_[s], nrow, cols);
    int dd = waiting[s];
    waiting[s] = -1;
    while (dd != -1) {
      const int after = link[dd];
      const std::size_t d0 = row_start_[dd];
      const Eigen::Index drows = static_cast<Eigen::Index>(row_start_[dd + 1] - d0);
      const Eigen::Index dcols = first_[dd + 1] - first_[dd];
      const Eigen::Index p1 = static_cast<Eigen::Index>(next_row[dd]);
      Eigen::Index p2 = p1;
      while (p2 < drows && rows_[d0 + p2] <= l) ++p2;
      const Eigen::Index inside = p2 - p1, reach = drows - p1;
      Eigen::Map<const Eigen::MatrixXcd> ld(values_.data() + value_start_[dd], drows, dcols);
      w = ld.middleRows(p1, inside) * d_.segment(first_[dd], dcols).asDiagonal();
      c.noalias() = ld.middleRows(p1, reach) * w.adjoint();
      for (Eigen::Index jj = 0; jj < inside; ++jj) {
        const Eigen::Index col = rows_[d0 + p1 + jj] - f;
        for (Eigen::Index ii = jj; ii < reach; ++ii) panel(local[rows_[d0 + p1 + ii]], col) -= c(ii, jj);
      }
      next_row[dd] = static_cast<std::size_t>(p2);
      if (p2 < drows) {
        const int target = super_of_[rows_[d0 + p2]];
        link[dd] = waiting[target];
        waiting[target] = dd;
      }
      dd = after;
    }
    if (!factor_panel(panel, cols, d_.data() + f)) return false;
    next_row[s] = static_cast<std::size_t>(cols);
    if (cols < nrow) {
      const int target = super_of_[rows_[r0 + cols]];
      link[s] = waiting[target];
      waiting[target] = s;
    }
  }
  return true;
}

namespace {

// One supernode's share of the forward solve L y = b for m right-hand sides at once: t holds the
// supernode's rows (row-major, m complex values a row, as interleaved doubles); column j of the
// panel p (nrow entries) updates the rows below j. m is a template argument so that the inner loop
// over the right-hand sides unrolls.
template <int m>
void forward_panel(double* t, const double* p, long cols, long nrow) {
  for (long j = 0; j < cols; ++j) {
    const double* l = p + 2 * j * nrow;
    double yr[m], yi[m];
    for (int c = 0; c < m; ++c) yr[c] = t[2 * (j * m + c)], yi[c] = t[2 * (j * m + c) + 1];
    for (long q = j + 1; q < nrow; ++q) {
      const double lr = l[2 * q], li = l[2 * q + 1];
      for (int c = 0; c < m; ++c) {
        t[2 * (q * m + c)] -= lr * yr[c] - li * yi[c];
        t[2 * (q * m + c) + 1] -= lr * yi[c] + li * yr[c];
      }
    }
  }
}

// The backward solve's share, L^H x = y: row j of L^H is conj(column j of L). With one
// right-hand side each dot product is split over four partial sums (fixed, so every run rounds
// alike): one running sum waits four cycles per term on the previous addition.
template <int m>
void backward_panel(double* t, const double* p, long cols, long nrow) {
  for (long j = cols - 1; j >= 0; --j) {
    const double* l = p + 2 * j * nrow;
    if constexpr (m == 1) {
      double sr[4] = {}, si[4] = {};  // sum_q conj(l_q) t_q, by q mod 4
      long q = j + 1;
      for (; q + 4 <= nrow; q += 4)
        for (int u = 0; u < 4; ++u) {
          sr[u] += l[2 * (q + u)] * t[2 * (q + u)] + l[2 * (q + u) + 1] * t[2 * (q + u) + 1];
          si[u] += l[2 * (q + u)] * t[2 * (q + u) + 1] - l[2 * (q + u) + 1] * t[2 * (q + u)];
        }
      for (int u = 0; q < nrow; ++q, ++u) {
        sr[u] += l[2 * q] * t[2 * q] + l[2 * q + 1] * t[2 * q + 1];
        si[u] += l[2 * q] * t[2 * q + 1] - l[2 * q + 1] * t[2 * q];
      }
      t[2 * j] -= (sr[0] + sr[1]) + (sr[2] + sr[3]);
      t[2 * j + 1] -= (si[0] + si[1]) + (si[2] + si[3]);
    } else {
      double sr[m] = {}, si[m] = {};  // sum_q conj(l_q) t_q
      for (long q = j + 1; q < nrow; ++q) {
        const double lr = l[2 * q], li = l[2 * q + 1];
        for (int c = 0; c < m; ++c) {
          sr[c] += lr * t[2 * (q * m + c)] + li * t[2 * (q * m + c) + 1];
          si[c] += lr * t[2 * (q * m + c) + 1] - li * t[2 * (q * m + c)];
        }
      }
      for (int c = 0; c < m; ++c) t[2 * (j * m + c)] -= sr[c], t[2 * (j * m + c) + 1] -= si[c];
    }
  }
}

}  // namespace

template <int m>
void SupernodalLDLT::solve_columns(Eigen::MatrixXcd& b, Eigen::Index first) const {
  // Each column of L is streamed once forward and once backward for all m right-hand sides, its
  // supernode's rows gathered into a contiguous buffer: the solves are bound by reading L, so m
  // right-hand sides cost little more than one. The complex products are written out in real
  // arithmetic, which the compiler vectorizes.
  const int ns = static_cast<int>(supernodes());
  work_.resize(static_cast<std::size_t>(n_) * m);
  buffer_.resize(max_rows_ * m);
  Complex* x = work_.data();  // row-major: x[i * m + c]
  double* t = reinterpret_cast<double*>(buffer_.data());
  for (Eigen::Index i = 0; i < n_; ++i)
    for (int c = 0; c < m; ++c) x[i * m + c] = b(old_of_[i], first + c);
  // Supernode s's rows of x into t, as interleaved doubles; returns its column and row counts.
  auto gather = [&](int s) {
    const long cols = first_[s + 1] - first_[s];
    const int* r = rows_.data() + row_start_[s];
    const long nrow = static_cast<long>(row_start_[s + 1] - row_start_[s]);
    for (long q = 0; q < nrow; ++q)
      for (int c = 0; c < m; ++c) t[2 * (q * m + c)] = x[r[q] * m + c].real(), t[2 * (q * m + c) + 1] = x[r[q] * m + c].imag();
    return std::pair<long, long>(cols, nrow);
  };
  for (int s = 0; s < ns; ++s) {  // L y = b
    const auto [cols, nrow] = gather(s);
    forward_panel<m>(t, reinterpret_cast<const double*>(values_.data() + value_start_[s]), cols, nrow);
    const int* r = rows_.data() + row_start_[s];
    for (long q = 0; q < nrow; ++q)
      for (int c = 0; c < m; ++c) x[r[q] * m + c] = Complex(t[2 * (q * m + c)], t[2 * (q * m + c) + 1]);
  }
  for (Eigen::Index i = 0; i < n_; ++i)
    for (int c = 0; c < m; ++c) x[i * m + c] /= d_[i];
  for (int s = ns - 1; s >= 0; --s) {  // L^H x = y
    const auto [cols, nrow] = gather(s);
    backward_panel<m>(t, reinterpret_cast<const double*>(values_.data() + value_start_[s]), cols, nrow);
    const long f = first_[s];
    for (long j = 0; j < cols; ++j)
      for (int c = 0; c < m; ++c) x[(f + j) * m + c] = Complex(t[2 * (j * m + c)], t[2 * (j * m + c) + 1]);
  }
  for (Eigen::Index i = 0; i < n_; ++i)
    for (int c = 0; c < m; ++c) b(old_of_[i], first + c) = x[i * m + c];
}

void SupernodalLDLT::solve_in_place(Eigen::MatrixXcd& b) const {
  // Four right-hand sides a pass at most (the Lanczos blocks are 1, 2 or 4 wide), then two, then one.
  Eigen::Index c = 0;
  for (; c + 4 <= b.cols(); c += 4) solve_columns<4>(b, c);
  for (; c + 2 <= b.cols(); c += 2) solve_columns<2>(b, c);
  for (; c < b.cols(); ++c) solve_columns<1>(b, c);
}

Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> SupernodalLDLT::postorder() const {
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> q(n_);
  for (Eigen::Index j = 0; j < n_; ++j) q.indices()[old_of_[j]] = static_cast<int>(j);
  return q;
}

SupernodalLDLT::Sparse SupernodalLDLT::unit_lower() const {
  std::vector<Eigen::Triplet<Complex>> entries;
  for (int s = 0; s < static_cast<int>(supernodes()); ++s) {
    const Eigen::Index f = first_[s], cols = first_[s + 1] - f;
    const std::size_t r0 = row_start_[s];
    const Eigen::Index nrow = static_cast<Eigen::Index>(row_start_[s + 1] - r0);
    const Complex* p = values_.data() + value_start_[s];
    for (Eigen::Index j = 0; j < cols; ++j) {
      entries.emplace_back(static_cast<int>(f + j), static_cast<int>(f + j), Complex(1));
      for (Eigen::Index t = j + 1; t < nrow; ++t)
        if (p[j * nrow + t] != Complex(0)) entries.emplace_back(rows_[r0 + t], static_cast<int>(f + j), p[j * nrow + t]);
    }
  }
  Sparse l(n_, n_);
  l.setFromTriplets(entries.begin(), entries.end());
  return l;
}

long SupernodalLDLT::negative_pivots() const {
  long negative = 0;
  for (Eigen::Index i = 0; i < d_.size(); ++i) negative += d_[i] < 0 ? 1 : 0;
  return negative;
}

double SupernodalLDLT::magnitude_row_max() const {
  // |z| as sqrt(re^2 + im^2), not std::abs (hypot): its overflow guard is not needed here (an
  // overflow makes the bound infinite, the count undecided), and it costs.
  auto magnitude = [](Complex z) { return std::sqrt(z.real() * z.real() + z.imag() * z.imag()); };
  const int ns = static_cast<int>(supernodes());
  Eigen::VectorXd scaled = Eigen::VectorXd::Ones(n_);  // (|L^H| 1)_j = 1 + sum_{i > j} |L_ij|, then times |d_j|
  for (int s = 0; s < ns; ++s) {
    const Eigen::Index f = first_[s], cols = first_[s + 1] - f;
    const Eigen::Index nrow = static_cast<Eigen::Index>(row_start_[s + 1] - row_start_[s]);
    const Complex* p = values_.data() + value_start_[s];
    for (Eigen::Index j = 0; j < cols; ++j)
      for (Eigen::Index t = j + 1; t < nrow; ++t) scaled[f + j] += magnitude(p[j * nrow + t]);
  }
  scaled = scaled.cwiseProduct(d_.cwiseAbs());
  Eigen::VectorXd rows = scaled;  // (|L| y)_i = y_i + sum_{j < i} |L_ij| y_j
  for (int s = 0; s < ns; ++s) {
    const Eigen::Index f = first_[s], cols = first_[s + 1] - f;
    const std::size_t r0 = row_start_[s];
    const Eigen::Index nrow = static_cast<Eigen::Index>(row_start_[s + 1] - r0);
    const Complex* p = values_.data() + value_start_[s];
    for (Eigen::Index j = 0; j < cols; ++j)
      for (Eigen::Index t = j + 1; t < nrow; ++t) rows[rows_[r0 + t]] += magnitude(p[j * nrow + t]) * scaled[f + j];
  }
  return n_ ? rows.maxCoeff() : 0.0;
}

}  // namespace cubemono::detail
